#include "wcsph/wcsph_style.hpp"

#include "wcsph/wcsph_scheme.hpp"

namespace gs::wcsph {

namespace {

using config::Range;

void add_options(config::Schema& s) {
  s.section_doc("wcsph",
                "The weakly compressible scheme (paper Eqs. 1-3, predictor-corrector). The speed of sound keeps "
                "density variations under 1 % when it is ten times the largest flow speed; with `sound_speed = 0` "
                "it is `sound_speed_factor` times the case's reference speed (sqrt(2 g H) for a column or tank of "
                "depth H, the centre-line speed F L^2/(8 nu) for Poiseuille flow).");
  s.real("wcsph.sound_speed", 0.0, "m/s", "speed of sound c0; 0 picks it from the reference speed",
         Range{}.at_least(0));
  s.real("wcsph.sound_speed_factor", 10.0, "-", "c0 over the reference speed when sound_speed = 0",
         Range{}.above(1).at_most(1000));
  s.boolean("wcsph.clamp_wall_density", true,
            "keep wall particles at or above rho0, so that a wall never pulls fluid (as DualSPHysics does); "
            "inactive under water");
  s.boolean("wcsph.hydrostatic_split", false,
            "below wcsph.hydrostatic_split_level the pressure term sees P less the hydrostatic increment, which "
            "acts as a body force instead (an exact split that cuts the lattice's pressure shear stress; not in "
            "the paper, docs/model-choices.md)");
  s.real("wcsph.hydrostatic_split_level", 0.0, "m", "level z_s of the hydrostatic split (needed when it is on)")
      .derived();
  s.real("wcsph.density_diffusion", 0.0, "-",
         "delta of the density diffusion term of delta-SPH (Molteni & Colagrossi 2009), typically 0.1; not in "
         "the paper; with a hydrostatic split it smooths only the density's deviation from hydrostatic; 0: off",
         Range{}.at_least(0));
  s.string("wcsph.pressure_gradient", "symmetric", {"symmetric", "corrected"},
           "symmetric: Eq. (2)'s first term, -sum_b m_b/phi_b (P_a + P_b)/(rho_a rho_b) grad_a W_ab; corrected: the "
           "Taylor-series-consistent -(1/rho_a) sum_b V_b (P_b - P_a) L_a grad_a W_ab with the kernel correction "
           "L_a of numerics.kernel_gradient_correction, exact for linear P, not momentum-conserving, no skeleton "
           "share (bed.skeleton_pressure_force does not apply), blended into Eq. (2) where the support is truncated or "
           "disordered; noisier than the symmetric form in still water (docs/verification.md, \"Still water\"); not "
           "in the paper (docs/model-choices.md)");
  s.real("wcsph.pressure_gradient_max_truncation", 0.01, "-",
         "with pressure_gradient = \"corrected\", each share of particle a is (1 - w) Eq. (2) + w the consistent "
         "form with w = max(0, 1 - h_a |sum_b V_b grad_a W_ab| / this): h |sum_b V_b grad W| is 0 inside a regular "
         "lattice, 0.56 on the top row of a free surface and 0.034 on the second; the consistent form's self term "
         "is unstable where it is not small (docs/model-choices.md)",
         Range{}.above(0));
  s.integer("wcsph.shepard_interval", 30, "-", "steps between Shepard density filters (0: never)", Range{}.at_least(0));
  s.real("numerics.max_density_variation", 0.2, "-",
         "the run stops as unstable once |rho/rho0 - 1| of a fluid particle exceeds this", Range{}.above(0))
      .when("numerics.scheme", {"wcsph"});
}

std::unique_ptr<PressureScheme> make(const config::CaseFile& c, double reference_speed) {
  Parameters p;
  p.c0 = c.real("wcsph.sound_speed");
  if (p.c0 == 0.0) p.c0 = c.real("wcsph.sound_speed_factor") * reference_speed;
  if (!(p.c0 > 0.0))
    throw config::CaseError(
        {c.locate("wcsph.sound_speed", "the case has no reference speed (no driving force): give the speed of sound")});
  p.shepard_interval = static_cast<int>(c.integer("wcsph.shepard_interval"));
  p.clamp_wall_density = c.boolean("wcsph.clamp_wall_density");
  p.density_diffusion = c.real("wcsph.density_diffusion");
  if (c.boolean("wcsph.hydrostatic_split")) p.hydrostatic_split_level = c.real("wcsph.hydrostatic_split_level");
  p.kernel_gradient_correction = c.boolean("numerics.kernel_gradient_correction");
  p.corrected_pressure_gradient = c.string("wcsph.pressure_gradient") == "corrected";
  p.correction_min_determinant = c.real("numerics.kernel_correction_min_determinant");
  p.correction_max_truncation = c.real("wcsph.pressure_gradient_max_truncation");
  return std::make_unique<WcsphScheme>(p);
}

void warn(const config::CaseFile& c, std::vector<std::string>& warnings) {
  if (c.string("geometry.type") == "uniform_channel")
    warnings.push_back(
        "with WCSPH the free flow of a uniform channel runs slower than the column model's, the more so the "
        "coarser the particles (docs/verification.md); the isph scheme follows the column model more closely");
}

}  // namespace

SchemeStyle style() {
  return {"wcsph", "the paper's weakly compressible scheme (Eqs. 1-3, predictor-corrector)", add_options, make, warn};
}

}  // namespace gs::wcsph
