#include "isph/isph_style.hpp"

#include "isph/mesh_projection.hpp"
#include "isph/particle_projection.hpp"
#include "isph/projection_scheme.hpp"
#include "mesh/solvers.hpp"

namespace gs::isph {

namespace {

using config::Range;

void add_options(config::Schema& s) {
  s.section_doc("isph",
                "The incompressible scheme (not in the paper): a projection (Shao & Lo 2003) whose pressure Poisson "
                "equation div(phi / (rho (1 + dt K)) grad p) = div(phi u*) / dt is solved on a background mesh with "
                "a ghost-fluid free surface (docs/model-choices.md, \"Incompressible scheme\"). The time step has no "
                "speed of sound: numerics.cfl applies to the flow speed.");
  s.string("isph.linear_solver", "cholmod", {"cholmod", "petsc"},
           "cholmod: SuiteSparse's sparse Cholesky (direct); petsc: PETSc KSP on a DMDA, also under mpirun");
  s.string("isph.petsc_options", "", {},
           "PETSc options database entries for the solve (default -ksp_type cg -pc_type hypre -ksp_rtol 1e-10), "
           "e.g. \"-pc_type gamg -ksp_rtol 1e-8\"");
  s.real("isph.mesh_spacing", 0.0, "m", "side of the mesh cells; 0: the particle spacing l0", Range{}.at_least(0));
  s.real("isph.mesh_headroom", 0.0, "m",
         "mesh above the highest particle of the start; fluid above the mesh falls freely", Range{}.at_least(0));
  s.real("isph.volume_relaxation_time", 0.5, "s",
         "time over which the projection removes a cell's volume excess (stops volume drift; the fraction "
         "min(1, dt / time) per step); 0: off",
         Range{}.at_least(0));
  s.string("isph.pressure_equation", "mesh", {"mesh", "particle"},
           "where the pressure Poisson equation is solved: mesh, the background mesh above; particle, on the "
           "particles (clear water or a porous bed; free-surface particles p = 0, walls by hydrostatic "
           "extrapolation, inflow dummies and the imaginary wall as known pressures; a shear flow needs "
           "shifting.type = \"optimised\"; docs/model-choices.md, \"Particle pressure Poisson "
           "equation\"). isph.linear_solver picks SuiteSparse (UMFPACK for this unsymmetric matrix) or PETSc "
           "(default -ksp_type gmres -pc_type ilu, right preconditioning, rtol 1e-10)");
  const std::vector<std::string> particle{"particle"};
  s.string("isph.ppe_source", "standard", {"standard", "higher_order"},
           "source of the particle PPE: standard, (rho0/dt) sum_b V_b u*_ba . grad W (Cummins & Rudman 1999); "
           "higher_order, the kernel-exact rate of the kernel density with the corrected kernel gradient (after "
           "Khayyer & Gotoh 2009), exact for linear velocity fields")
      .when("isph.pressure_equation", particle);
  s.string("isph.ppe_laplacian", "standard", {"standard", "higher_order"},
           "Laplacian of the particle PPE: standard, 2 sum_b V_b p_ab F r^2/(r^2 + eta^2) (Shao & Lo 2003); "
           "higher_order, sum_b V_b p_ba (W'' - W'/r)/2, from the divergence of the kernel's gradient (after "
           "Khayyer & Gotoh 2010)")
      .when("isph.pressure_equation", particle);
  s.boolean("isph.ppe_linear_correction", true,
            "make the particle PPE's Laplacian exact for linear fields, lap(p) - grad p . sum_b V_b k_ab r_ba with "
            "the corrected gradient (zero in a full lattice; near the free surface it removes the error of the "
            "second row, whose support is cut, that lifts the surface; docs/model-choices.md)")
      .when("isph.pressure_equation", particle);
  s.real("isph.ppe_divergence_feedback", 0.1, "-",
         "fraction beta of the divergence of u^n in the particle PPE's source, D(u* - (1 - beta) u^n): 1 is the "
         "textbook D(u*), which feeds the correction's residual divergence back every step and sends the dam "
         "break apart (docs/model-choices.md); 0 removes only what this step's forces add",
         Range{}.at_least(0).at_most(1))
      .when("isph.pressure_equation", particle);
  s.real("isph.ppe_wall_stop_distance", 0.5, "l0",
         "fluid particles closer than this to a wall particle lose their velocity towards it (a free-surface "
         "particle has p = 0 and nothing else holds it off a wall); 0: off",
         Range{}.at_least(0).at_most(1))
      .when("isph.pressure_equation", particle);
  s.boolean("isph.error_compensation", false,
            "add the error-compensating source of Khayyer & Gotoh (2011) to the particle PPE: |eps| D - |dt D| "
            "eps/dt, eps the kernel density's relative error, where the support is full")
      .when("isph.pressure_equation", particle);
  s.real("isph.free_surface_threshold", 1.5, "-",
         "a fluid particle is on the free surface (p = 0) where div r = -sum_b V_b F r^2 is below this (2 in "
         "the bulk; Lee et al. 2008)",
         Range{}.above(0).at_most(2))
      .when("isph.pressure_equation", particle);
}

std::unique_ptr<PressureProjection> make_projection(const config::CaseFile& c) {
  if (c.string("isph.pressure_equation") == "particle") {
    ParticleProjectionParameters p;
    p.linear_solver = c.string("isph.linear_solver");
    p.petsc_options = c.string("isph.petsc_options");
    p.ppe.higher_order_source = c.string("isph.ppe_source") == "higher_order";
    p.ppe.higher_order_laplacian = c.string("isph.ppe_laplacian") == "higher_order";
    p.ppe.error_compensation = c.boolean("isph.error_compensation");
    p.ppe.linear_laplacian = c.boolean("isph.ppe_linear_correction");
    p.ppe.surface_threshold = c.real("isph.free_surface_threshold");
    p.ppe.min_determinant = c.real("numerics.kernel_correction_min_determinant");
    p.divergence_feedback = c.real("isph.ppe_divergence_feedback");
    p.wall_stop_distance = c.real("isph.ppe_wall_stop_distance");
    return std::make_unique<ParticleProjection>(p);
  }
  MeshProjectionParameters p;
  p.linear_solver = c.string("isph.linear_solver");
  p.petsc_options = c.string("isph.petsc_options");
  p.mesh_spacing = c.real("isph.mesh_spacing");
  p.mesh_headroom = c.real("isph.mesh_headroom");
  p.volume_relaxation_time = c.real("isph.volume_relaxation_time");
  return std::make_unique<MeshProjection>(p);
}

std::unique_ptr<PressureScheme> make(const config::CaseFile& c, double reference_speed) {
  (void)reference_speed;  // no speed of sound
  return std::make_unique<ProjectionScheme>(
      make_projection(c),
      GradientCorrection{c.boolean("numerics.kernel_gradient_correction"),
                         c.real("numerics.kernel_correction_min_determinant")});
}

void warn(const config::CaseFile& c, std::vector<std::string>& warnings) {
  const std::string& layout = c.string("geometry.type");
  const bool bed = layout == "uniform_channel" || layout == "open_channel";
  if (bed && c.string("isph.pressure_equation") == "particle" && c.string("shifting.type") != "optimised")
    warnings.push_back(
        "without optimised shifting the particle pressure equation's particles lose their order in a shear flow "
        "within seconds; shifting.type = \"optimised\" runs them (docs/model-choices.md, \"Shear flow needs "
        "particle shifting\")");
  if (layout == "open_channel" && c.real("isph.mesh_headroom") < 0.05)
    warnings.push_back(
        "isph.mesh_headroom is under 0.05 m: the surface rises over the inflow zone, and where it reaches the "
        "top of the mesh the projection goes unstable (the bed files set 0.25 m)");
}

// The mesh pressure equation with PETSc is the one solve that is shared between MPI ranks.
bool shares_ranks(const config::CaseFile& c) {
  return c.string("isph.linear_solver") == "petsc" && c.string("isph.pressure_equation") == "mesh";
}

}  // namespace

SchemeStyle style() {
  return {"isph",        "the incompressible projection, on a background mesh or on the particles",
          add_options,   make,
          warn,          shares_ranks,
          mesh::petsc_rank, mesh::abort_ranks};
}

}  // namespace gs::isph
