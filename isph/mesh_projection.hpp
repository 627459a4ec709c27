#pragma once
// The pressure on the Eulerian background mesh (mesh/projection.hpp): the particles' predicted flux is
// spread to a MAC mesh, div(phi / (rho0 (1 + dt K)) grad p) = div(phi u*) / dt is solved there with a
// ghost-fluid free surface and a volume relaxation that keeps the particle volume from drifting, and
// u^{n+1} = u* - dt / (rho0 (1 + dt K)) grad p is interpolated back at x^n. Open boundaries are open
// cells of known pressure: the inflow region with its prescribed velocity, the outlet beyond X_out with
// its hydrostatic pressure.
#include <memory>
#include <string>
#include <vector>

#include "isph/pressure_projection.hpp"
#include "mesh/projection.hpp"

namespace gs::isph {

struct MeshProjectionParameters {
  std::string linear_solver = "cholmod";  // "cholmod" or "petsc" (mesh/linear_solver.hpp)
  std::string petsc_options;              // inserted into PETSc's options database
  double mesh_spacing = 0.0;              // m; 0: the particle spacing l0
  double mesh_headroom = 0.0;             // m of mesh above the highest particle at the start
  // Time over which the projection removes a cell's volume excess: gamma = min(1, dt / time) per step
  // (0: off). A time, not a fraction per step: with the small steps of a dam break a fixed fraction
  // acts within milliseconds on the fill's particle-scale noise and holds the draining column up.
  double volume_relaxation_time = 0.5;
};

class MeshProjection final : public PressureProjection {
 public:
  explicit MeshProjection(MeshProjectionParameters p) : params_(std::move(p)) {}
  [[nodiscard]] std::string_view name() const override { return "mesh"; }
  void initialise(const SimState& state) override;
  double project(SimState& state, StepContext& ctx, Prediction& prediction, double dt) override;
  [[nodiscard]] std::string summary() const override;
  [[nodiscard]] std::string summary_toml() const override;
  [[nodiscard]] std::size_t bytes() const override;
  // The mesh pressure, the next solve's initial guess (PETSc's iterations start from it). The mesh
  // itself is the one initialise() lays over the set-up's particles.
  void save(io::CheckpointWriter& w) const override;
  void load(const io::CheckpointReader& r) override;
  [[nodiscard]] const mesh::Projection& projection() const { return *projection_; }

 private:
  // The step's open boundaries as open regions of the mesh.
  void set_open_regions(const SimState& state, const StepContext& ctx);

  MeshProjectionParameters params_;
  std::unique_ptr<mesh::Projection> projection_;
  std::unique_ptr<mesh::LinearSolver> solver_;
  std::vector<double> pressure_;  // on the mesh cells, the initial guess of the next solve
  std::vector<mesh::OpenRegion> open_regions_;
};

}  // namespace gs::isph
