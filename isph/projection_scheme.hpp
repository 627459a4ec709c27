#pragma once
// The incompressible scheme: a projection in the manner of Shao & Lo (2003), with porosity. One step
// from t^n, a single stage:
//   1. forces at t^n without pressure: gravity, laminar viscosity, the turbulent stress (Eq. 2);
//   2. time step from the velocity CFL, viscous and force limits (no speed of sound);
//   3. prediction u* = (u^n + dt a) / (1 + dt K), the drag of Eq. (6) implicit as in WCSPH;
//   4. projection: the pressure that makes div(phi u) = 0, by one of two strategies
//      (pressure_projection.hpp: on the background mesh or on the particles), then the correction
//      u^{n+1} = u* - dt / (rho0 (1 + dt K)) grad p and the move.
// Particle density stays rho0; particle pressure is the projection's.
#include <memory>
#include <string>
#include <vector>

#include "equations/kernel_correction.hpp"
#include "isph/pressure_projection.hpp"
#include "sim/pressure_scheme.hpp"

namespace gs::isph {

// The corrected kernel gradient of Khayyer et al. (2008) in the viscous and turbulent terms
// (numerics.kernel_gradient_correction), with the determinant below which L falls back to the identity.
struct GradientCorrection {
  bool on = false;
  double min_determinant = KernelCorrection::default_min_determinant;
};

class ProjectionScheme final : public PressureScheme {
 public:
  ProjectionScheme(std::unique_ptr<PressureProjection> projection, GradientCorrection correction)
      : projection_(std::move(projection)), gradient_(correction), correction_(correction.min_determinant) {}
  [[nodiscard]] std::string_view name() const override { return "isph"; }
  void initialise(SimState& state, StepContext& ctx) override;
  [[nodiscard]] int stages() const override { return 1; }
  // Gravity and the pair terms of Eq. (2) without pressure.
  void forces(SimState& state, StepContext& ctx, int stage) override;
  [[nodiscard]] double signal_speed(double max_flow_speed) const override { return max_flow_speed; }
  // The prediction, then the projection's correction and move.
  double integrate(SimState& state, StepContext& ctx, int stage, double dt) override;
  [[nodiscard]] std::string summary() const override;
  [[nodiscard]] std::string summary_toml() const override;
  [[nodiscard]] std::size_t bytes() const override;
  void save(io::CheckpointWriter& w) const override { projection_->save(w); }
  void load(const io::CheckpointReader& r) override { projection_->load(r); }
  [[nodiscard]] const PressureProjection& projection() const { return *projection_; }

 private:
  template <class Group>
  void sweep_pairs(SimState& state, StepContext& ctx);
  void resize(std::size_t n);

  std::unique_ptr<PressureProjection> projection_;
  GradientCorrection gradient_;
  KernelCorrection correction_;  // with gradient_.on
  std::vector<double> us_, ws_, fluid_volume_, wall_volume_;
};

}  // namespace gs::isph
