#pragma once
// Structure-of-arrays particle store shared by both pressure schemes.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gs {

// What a particle is. Fluid particles solve the SPHAM equations and move; wall particles are
// dynamic boundary particles (Dalrymple & Knio 2001): continuity and the equation of state, no motion.
// Inflow particles are the porous inflow's dummies (Section 4.1): they carry a prescribed velocity
// and pressure, move with that velocity and solve nothing. A Removed particle has left the domain
// (it passed the outlet); the next neighbour build drops it, so no sweep ever sees one.
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Inflow = 2, Removed = 3 };
inline constexpr const char* kind_legend = "0=fluid 1=wall 2=inflow";
// Whether a particle stands for fluid as a neighbour (in kernel sums over the fluid): fluid and inflow.
inline bool fluid_like(Kind k) { return k == Kind::Fluid || k == Kind::Inflow; }

struct ParticleSet {
  // Coordinates in the vertical x-z plane of the flume: x streamwise, z upward (m).
  std::vector<double> x, z;
  std::vector<double> u, w;  // intrinsic-average velocity (m/s)
  std::vector<double> rho;   // intrinsic-average fluid density (kg/m^3)
  std::vector<double> p;     // pressure (Pa)
  std::vector<double> m;     // fluid mass (kg per m of width in 2D)
  std::vector<double> phi;   // porosity (-), 1 in clear water
  std::vector<Kind> kind;
  // Persistent identity: a particle keeps its id while the neighbour builds reorder the arrays, so
  // that it can be followed from snapshot to snapshot. Ids are given in order of creation and never
  // reused; next_id is the id of the next particle added.
  std::vector<std::uint32_t> id;
  std::uint32_t next_id = 0;

  [[nodiscard]] std::size_t size() const { return x.size(); }
  void reserve(std::size_t n);
  void shrink_to_fit();
  // Appends a particle at rest with zero pressure and the next id.
  void add(Kind k, double x0, double z0, double mass, double density, double porosity = 1.0);
  // Reorders every array so that new index i holds old index order[i]; particles not in order are
  // dropped. scratch is reused storage, one double a particle; it is left holding nothing of use.
  void permute(std::span<const std::uint32_t> order, std::vector<double>& scratch);
  [[nodiscard]] std::size_t count(Kind k) const;
};

}  // namespace gs
