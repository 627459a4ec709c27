#pragma once
// The strategy of the projection scheme (projection_scheme.hpp) that finds the pressure: from the
// predicted velocities it solves a pressure Poisson equation, corrects the fluid's velocity with the
// pressure gradient and moves the particles. Two strategies: on the background mesh
// (mesh_projection.hpp) and on the particles (particle_projection.hpp); isph.pressure_equation picks one.
#include <span>
#include <string>
#include <string_view>

#include "io/checkpoint.hpp"
#include "mesh/linear_solver.hpp"
#include "sim/state.hpp"
#include "sim/step_context.hpp"

namespace gs::isph {

// The prediction of a step, per particle: u* = (u^n + dt a) / (1 + dt K) of the fluid (the prescribed
// velocity of inflow dummies, 0 on walls), and the bulk volumes the pressure equation reads.
struct Prediction {
  std::span<double> us, ws;
  std::span<const double> fluid_volume;  // m / (rho0 phi) of fluid particles and inflow dummies, 0 elsewhere
  std::span<const double> wall_volume;   // m / rho0 of wall particles, 0 elsewhere
};

class PressureProjection {
 public:
  virtual ~PressureProjection() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Once, on the set-up's particles (the mesh is laid over them).
  virtual void initialise(const SimState& state) = 0;
  // The pressure of t^{n+1}, the corrected velocity of the fluid and the move over dt, with the step's
  // open boundaries (ctx.open_boundaries) as known pressures. Returns the largest displacement.
  virtual double project(SimState& state, StepContext& ctx, Prediction& prediction, double dt) = 0;
  [[nodiscard]] virtual std::string summary() const = 0;
  [[nodiscard]] virtual std::string summary_toml() const = 0;
  [[nodiscard]] virtual std::size_t bytes() const = 0;
  virtual void save(io::CheckpointWriter& w) const { (void)w; }
  virtual void load(const io::CheckpointReader& r) { (void)r; }
  [[nodiscard]] const mesh::SolveReport& last_solve() const { return last_solve_; }

 protected:
  mesh::SolveReport last_solve_;
};

}  // namespace gs::isph
