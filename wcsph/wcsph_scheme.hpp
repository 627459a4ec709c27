#pragma once
// The paper's weakly compressible scheme: Eqs. (1)-(3) with a predictor-corrector time integrator
// (Monaghan 1989) and a Shepard density filter. In a porous medium the drag of Eq. (6) is
// semi-implicit: each half step divides the velocity by 1 + dt/2 K, K = K_v + K_d |u^n|, and the
// corrector's f^{n+1} = 2 f^{n+1/2} - f^n then keeps a steady drag balance exact.
#include <optional>
#include <vector>

#include "equations/kernel_correction.hpp"
#include "equations/shepard.hpp"
#include "sim/pressure_scheme.hpp"
#include "wcsph/equation_of_state.hpp"
#include "wcsph/hydrostatic_split.hpp"

namespace gs::wcsph {

struct Parameters {
  double c0 = 0.0;            // speed of sound, m/s
  int shepard_interval = 30;  // steps between Shepard filters (0: never)
  // Wall particles never drop below rho0, so a dry or draining wall cannot pull fluid onto it.
  // Inactive under water (the paper's flume bottom); needed where walls emerge (dam break).
  bool clamp_wall_density = true;
  // Hydrostatic split: below this level the pair terms see P - p_h(z) and the hydrostatic part p_h
  // acts as a body force (hydrostatic_split.hpp). The symmetric pressure term then no longer
  // multiplies the depth's pressure into the lattice's shear anisotropy (docs/model-choices.md).
  // Off when not set.
  std::optional<double> hydrostatic_split_level;
  // delta of the density diffusion term (delta-SPH, not in the paper); 0: off.
  double density_diffusion = 0.0;
  // Options beyond the paper (docs/model-choices.md), off by default: the corrected kernel gradient of
  // Khayyer et al. (2008) in the viscous and turbulent terms, the Taylor-series-consistent pressure
  // gradient instead of Eq. (2)'s symmetric one, the determinant below which L falls back to the
  // identity and the truncation above which the pressure keeps Eq. (2)'s form (kernel_correction.hpp).
  bool kernel_gradient_correction = false;
  bool corrected_pressure_gradient = false;
  double correction_min_determinant = KernelCorrection::default_min_determinant;
  double correction_max_truncation = KernelCorrection::default_max_truncation;
  [[nodiscard]] bool needs_correction() const { return kernel_gradient_correction || corrected_pressure_gradient; }
};

class WcsphScheme final : public PressureScheme {
 public:
  explicit WcsphScheme(Parameters p)
      : params_(p), correction_(p.correction_min_determinant, p.correction_max_truncation) {}
  [[nodiscard]] std::string_view name() const override { return "wcsph"; }
  void initialise(SimState& state, StepContext& ctx) override;
  // The predictor and the corrector.
  [[nodiscard]] int stages() const override { return 2; }
  void reordered(const std::vector<std::uint32_t>& order) override;
  // Every shepard_interval steps, the Shepard filter and Eq. (3).
  void begin_step(SimState& state, StepContext& ctx) override;
  // Rates at t^n (stage 0) and t^{n+1/2} (stage 1): one pair sweep, the hydrostatic split's body force and
  // Eq. (8) at the hydrostatic-pressure open boundaries.
  void forces(SimState& state, StepContext& ctx, int stage) override;
  [[nodiscard]] double signal_speed(double max_flow_speed) const override { return params_.c0 + max_flow_speed; }
  // Stage 0: the predictor's half step; stage 1: the corrector.
  double integrate(SimState& state, StepContext& ctx, int stage, double dt) override;
  [[nodiscard]] std::string summary() const override;
  [[nodiscard]] std::string summary_toml() const override;
  [[nodiscard]] std::size_t bytes() const override;
  // Nothing carries over beyond the driver's turbulent stress: the preset rates are the body force
  // alone, which the first sweep after a load presets again to the same values.
  void load(const io::CheckpointReader& r) override;
  [[nodiscard]] const Parameters& parameters() const { return params_; }

 private:
  // Eq. (3) for particle i, after the wall density floor (Parameters::clamp_wall_density).
  void apply_eos(ParticleSet& ps, std::size_t i) const;
  void update_pressure(ParticleSet& ps) const;
  // Rates start from the body force (gravity on fluid, nothing on walls); the integration loops
  // preset them for the next sweep so that no separate pass is needed.
  void preset_rates(const SimState& state, StepContext& ctx, std::size_t i);
  template <class Group>
  void sweep_pairs(SimState& state, StepContext& ctx);
  // Before a sweep: the split's pair pressure and the density the diffusion smooths, as configured.
  void prepare_pair_fields(const SimState& state);
  // After a sweep: the split's hydrostatic part as a body force.
  void add_hydrostatic_force(const SimState& state, StepContext& ctx);
  [[nodiscard]] HydrostaticSplit split(const SimState& state) const;
  void resize(std::size_t n);

  Parameters params_;
  EquationOfState eos_{0.0, 0.0};
  ShepardFilter shepard_;
  KernelCorrection correction_;                   // L per particle, when an option needs it
  std::vector<double> drho_;                      // rate of change of density (the accelerations are the driver's)
  std::vector<double> x0_, z0_, u0_, w0_, rho0_;  // state at the start of the step
  bool rates_preset_ = false;                     // drho_ and the accelerations hold the body force
  std::vector<double> rho_diff_;                  // density the diffusion term smooths, less its hydrostatic part
  std::vector<double> p_pair_;                    // pressure the pair terms see under a hydrostatic split
};

}  // namespace gs::wcsph
