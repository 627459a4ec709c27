#pragma once
// The porous inflow of Section 4.1: layers of inflow dummy particles (Kind::Inflow) upstream of the
// inflow line X_in carry the prescribed velocity U_in and hydrostatic pressure and solve nothing;
// the schemes move them with U_in. Once one has crossed X_in it becomes a fluid particle, and a new
// dummy with its elevation, mass, pressure and density enters at the inlet threshold, `layers`
// lattice spacings upstream, so that the dummies stay a lattice that feeds the discharge
//   rho0 q = rho0 phi_in U_in (rows x row spacing)   per unit width.
// Conversions and entries wait for the next neighbour build (a dummy overshoots X_in by at most half
// the neighbour skin); the mass let in is counted for the run's mass balance.
//
// Not in the paper: the dummies' velocity ramps up linearly from 0 to U_in over `ramp_time`, since
// dummies that start at U_in against fluid at rest strike it like a piston (a pressure pulse of
// rho c0 U_in under WCSPH); fluid that a surge pushes back into the inflow region moves with the
// dummies there (the region solves no equations), so that it is carried out again instead of
// clumping between them; and fluid that still gets past the inlet threshold leaves the domain there,
// counted as mass lost through the inlet.
#include <cstddef>

#include "fixes/fix.hpp"

namespace gs {

struct InflowSpec {
  double x_in = 0.0;       // the inflow line X_in, m
  double spacing = 0.0;    // streamwise spacing of the dummies, m
  int layers = 3;          // dummy columns upstream of X_in
  double velocity = 0.0;   // U_in, m/s
  double ramp_time = 0.0;  // s to reach U_in from rest; 0: U_in from the start
  double surface = 0.0;    // the inflow's water surface, the level of the dummies' hydrostatic pressure, m
  [[nodiscard]] double velocity_at(double t) const {
    return ramp_time > 0.0 && t < ramp_time ? velocity * t / ramp_time : velocity;
  }
};

class PorousInflow final : public Fix {
 public:
  explicit PorousInflow(const InflowSpec& spec);
  [[nodiscard]] std::string_view name() const override { return "porous_inflow"; }
  // Checks that the state has dummies and sets their velocity.
  void setup(SimState& state) override;
  void before_neighbour_build(SimState& state) override;
  // The inflow region upstream of X_in as a prescribed-velocity boundary at the state's time.
  void open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const override;
  // The velocity of the dummies and of any fluid in the inflow region for the next step.
  void end_of_step(SimState& state) override;
  // What the inflow let in, and what left back upstream past the inlet threshold.
  void flux(BoundaryFlux& sum) const override;
  // The mass and particle counts (the dummies themselves are particles of the state).
  void save(io::CheckpointWriter& w) const override;
  void load(const io::CheckpointReader& r) override;

  [[nodiscard]] const InflowSpec& spec() const { return spec_; }
  [[nodiscard]] double mass_in() const { return mass_in_; }
  [[nodiscard]] std::size_t particles_in() const { return count_in_; }
  // Fluid that left upstream, past the inlet threshold.
  [[nodiscard]] double mass_back() const { return mass_back_; }
  [[nodiscard]] std::size_t particles_back() const { return count_back_; }

 private:
  void set_velocity(SimState& state) const;

  InflowSpec spec_;
  double mass_in_ = 0.0, mass_back_ = 0.0;
  std::size_t count_in_ = 0, count_back_ = 0;
};

}  // namespace gs
