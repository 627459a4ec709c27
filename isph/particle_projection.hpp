#pragma once
// The pressure on the particles themselves (isph/particle_ppe.hpp): the particle pressure Poisson
// equation assembled from the predicted velocities, solved by UMFPACK or PETSc (isph/sparse_solve.hpp),
// the fluid corrected with the first-order consistent pressure gradient, a kinematic stop at the walls,
// then the move. Open boundaries are neighbours of known pressure: the inflow dummies, and the
// imaginary particles of a hydrostatic-pressure boundary. No mesh is built.
#include <memory>
#include <string>
#include <vector>

#include "isph/particle_ppe.hpp"
#include "isph/pressure_projection.hpp"
#include "isph/sparse_solve.hpp"

namespace gs::isph {

struct ParticleProjectionParameters {
  std::string linear_solver = "cholmod";  // "cholmod" (UMFPACK) or "petsc"
  std::string petsc_options;
  PpeOptions ppe;
  // The fraction of the divergence of u^n that the source includes (1: D(u*), the textbook source;
  // 0: D(u* - u^n), only what this step's forces add).
  double divergence_feedback = 0.1;
  // Fluid particles closer than this (in l0) to a wall particle lose their velocity towards it (0: off).
  double wall_stop_distance = 0.5;
};

class ParticleProjection final : public PressureProjection {
 public:
  explicit ParticleProjection(ParticleProjectionParameters p) : params_(std::move(p)), ppe_(params_.ppe) {}
  [[nodiscard]] std::string_view name() const override { return "particle"; }
  void initialise(const SimState& state) override;
  double project(SimState& state, StepContext& ctx, Prediction& prediction, double dt) override;
  [[nodiscard]] std::string summary() const override;
  [[nodiscard]] std::string summary_toml() const override;
  [[nodiscard]] std::size_t bytes() const override;
  [[nodiscard]] const ParticlePpe& ppe() const { return ppe_; }

 private:
  ParticleProjectionParameters params_;
  ParticlePpe ppe_;
  std::unique_ptr<SparseSolver> solver_;
  std::vector<double> unknowns_;  // the system's solution
  std::vector<double> src_u_, src_w_;
};

}  // namespace gs::isph
