#include "fixes/particle_shifting_style.hpp"

#include "fixes/particle_shifting.hpp"

namespace gs {

namespace {

using config::Range;

void add_options(config::Schema& s) {
  s.section_doc("shifting",
                "Particle shifting (not in the paper), for either scheme: at the end of every step fluid "
                "particles move by delta r = -D grad C down the gradient of their concentration C = sum V_b W_ab, "
                "with D = coefficient h U_max dt, and u, w, p and rho follow to first order (docs/model-choices.md, "
                "\"Particle shifting\"). Off by default: the paper's scheme has none.");
  s.string("shifting.type", "none", {"none", "fickian", "optimised"},
           "none; fickian: Lind et al. (2012), the shift normal to the free surface dropped for free-surface "
           "particles; optimised: Khayyer, Gotoh & Shimizu (2017a), dropped for every particle within one kernel "
           "support of the free surface");
  const std::vector<std::string> on{"fickian", "optimised"};
  s.real("shifting.coefficient", 2.0, "-", "A of the diffusion coefficient D = A h U_max dt (Skillen et al. 2013)",
         Range{}.above(0).at_most(10))
      .when("shifting.type", on);
  s.real("shifting.max_shift", 0.2, "-", "largest shift in one step, in particle spacings l0",
         Range{}.above(0).at_most(1))
      .when("shifting.type", on);
  s.real("shifting.surface_concentration", 0.8, "-",
         "a fluid particle whose concentration C is below this lies on the free surface", Range{}.above(0).below(1))
      .when("shifting.type", on);
}

void add(const config::CaseFile& c, StyleContext& ctx) {
  const std::string& type = c.string("shifting.type");
  if (type == "none") return;
  ctx.state.fixes.add(std::make_unique<ParticleShifting>(
      ShiftingSpec{type == "optimised" ? ShiftingType::Optimised : ShiftingType::Fickian, c.real("shifting.coefficient"),
                   c.real("shifting.max_shift"), c.real("shifting.surface_concentration")}));
}

}  // namespace

FixStyle particle_shifting_style() { return {"particle_shifting", add_options, add}; }

}  // namespace gs
