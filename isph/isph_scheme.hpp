#pragma once
// The incompressible scheme: a projection in the manner of Shao & Lo (2003), with porosity, whose
// pressure Poisson equation is solved on the Eulerian background mesh (mesh/projection.hpp).
// One step from t^n:
//   1. forces at t^n without pressure: gravity, laminar viscosity, the turbulent stress (Eq. 2);
//   2. time step from the velocity CFL, viscous and force limits (no speed of sound);
//   3. prediction u* = (u^n + dt a) / (1 + dt K), the drag of Eq. (6) implicit as in WCSPH;
//   4. projection: the pressure that makes div(phi u) = 0 on the mesh, with a volume relaxation
//      that keeps the particle volume from drifting;
//   5. correction u^{n+1} = u* - dt / (rho0 (1 + dt K)) grad p at x^n, then x^{n+1} = x^n + dt u^{n+1}.
// Particle density stays rho0; particle pressure is the mesh pressure at the particle.
#include <memory>
#include <string>
#include <vector>

#include "equations/kernel_correction.hpp"
#include "isph/particle_ppe.hpp"
#include "isph/sparse_solve.hpp"
#include "mesh/linear_solver.hpp"
#include "mesh/projection.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/turbulent_stress.hpp"

namespace gs::isph {

struct Parameters {
  std::string linear_solver = "cholmod";  // "cholmod" or "petsc" (mesh/linear_solver.hpp)
  std::string petsc_options;              // inserted into PETSc's options database
  double mesh_spacing = 0.0;              // m; 0: the particle spacing l0
  double mesh_headroom = 0.0;             // m of mesh above the highest particle at the start
  // Time over which the projection removes a cell's volume excess: gamma = min(1, dt / time) per step
  // (0: off).
  // A time, not a fraction per step: with the small steps of a dam break a fixed fraction acts within
  // milliseconds on the fill's particle-scale noise and holds the draining column up (docs/verification.md).
  double volume_relaxation_time = 0.5;
  // Option of issue 6 (docs/model-choices.md), off by default: the corrected kernel gradient of
  // Khayyer et al. (2008) in the viscous and turbulent terms, with the determinant below which L falls
  // back to the identity (kernel_correction.hpp).
  bool kernel_gradient_correction = false;
  double correction_min_determinant = KernelCorrection::default_min_determinant;
  // "mesh" (the default, above) or "particle": the pressure Poisson equation on the particles
  // (isph/particle_ppe.hpp), with these options; no inflow or outflow.
  std::string pressure_equation = "mesh";
  PpeOptions ppe;
  // The fraction of the divergence of u^n that the particle PPE's source includes (1: D(u*), the
  // textbook source; 0: D(u* - u^n), only what this step's forces add).
  double ppe_divergence_feedback = 0.1;
  // Fluid particles closer than this (in l0) to a wall particle lose their velocity towards it (0: off).
  double wall_stop_distance = 0.5;
};

class IsphScheme final : public PressureScheme {
 public:
  explicit IsphScheme(Parameters p) : params_(std::move(p)), correction_(params_.correction_min_determinant) {}
  [[nodiscard]] std::string_view name() const override { return "isph"; }
  void initialise(SimState& state) override;
  StepInfo advance(SimState& state) override;
  [[nodiscard]] std::string summary() const override;
  [[nodiscard]] std::string summary_toml() const override;
  [[nodiscard]] std::size_t bytes() const override;
  void snapshot_fields(const SimState& state, std::vector<io::ScalarField>& fields) override;
  // The turbulent stress and the mesh pressure, the next solve's initial guess (PETSc's iterations
  // start from it). The mesh itself is the one initialise() lays over the set-up's particles.
  void save(io::CheckpointWriter& w) const override;
  void load(const io::CheckpointReader& r) override;
  [[nodiscard]] const mesh::Projection& projection() const { return *projection_; }
  // The particle pressure equation (pressure_equation = "particle"; null otherwise).
  [[nodiscard]] const ParticlePpe* particle_ppe() const { return ppe_.get(); }
  [[nodiscard]] const mesh::SolveReport& last_solve() const { return last_solve_; }

 private:
  // The porous inflow and the imaginary wall, if the state has them, as open regions of the mesh: the
  // inflow with its velocity U_in through X_in, the wall with its hydrostatic pressure (instead of
  // Eq. 8's force, which the outflow then leaves out).
  void set_open_boundaries(const SimState& state);
  void resize(std::size_t n);
  // Gravity plus the pair terms of Eq. (2) without pressure, into ax_, az_.
  void sweep_forces(SimState& state);
  template <class Group>
  void sweep_pairs(SimState& state);
  // Steps 4-5 with the particle pressure equation: solve, correction on the particles, move.
  void project_on_particles(SimState& state, double dt, StepInfo& info);

  Parameters params_;
  std::unique_ptr<mesh::Projection> projection_;
  std::unique_ptr<mesh::LinearSolver> solver_;
  mesh::SolveReport last_solve_;
  TurbulentStressField stress_;
  KernelCorrection correction_;  // with kernel_gradient_correction
  std::vector<double> ax_, az_, us_, ws_, drag_, fluid_volume_, wall_volume_;
  std::vector<double> pressure_;  // on the mesh cells, the initial guess of the next solve
  std::vector<mesh::OpenRegion> open_regions_;
  std::unique_ptr<ParticlePpe> ppe_;
  std::unique_ptr<SparseSolver> sparse_solver_;
  std::vector<double> unknowns_;  // the particle system's solution
  std::vector<double> src_u_, src_w_;
};

}  // namespace gs::isph
