#pragma once
// Where the solid skeleton is and how it drags on the fluid particles: a layered bed (the porosity
// profile of Section 3.1 and the drag of Eq. 6 with its roughness layer) or a uniform porous block
// (Ergun's drag everywhere).
#include <optional>

#include "closures/drag.hpp"
#include "closures/porosity_profile.hpp"

namespace gs {

class PorousMedium {
 public:
  // vertical_skeleton_force: the skeleton's share of the pressure term acts along grad phi, which is
  // vertical in a layered bed (sph_terms.hpp, pressure_term); false keeps Eq. (2) as printed.
  static PorousMedium layered(const PorosityProfile& profile, const DragLaw& drag, bool vertical_skeleton_force) {
    return PorousMedium(profile, 1.0, drag, vertical_skeleton_force);
  }
  static PorousMedium uniform(double phi, const DragLaw& drag) { return PorousMedium(std::nullopt, phi, drag, false); }

  [[nodiscard]] double porosity(double z) const { return profile_ ? (*profile_)(z) : phi_; }
  // K_v and K_d of Eq. (6) at elevation z for porosity phi: form drag alone in the roughness layer.
  [[nodiscard]] DragLaw::Coefficients drag(double z, double phi) const {
    const bool roughness = profile_ && z > profile_->layers().z_t && z <= profile_->layers().z_c;
    return drag_.coefficients(phi, roughness);
  }
  [[nodiscard]] const DragLaw& drag_law() const { return drag_; }
  [[nodiscard]] bool vertical_skeleton_force() const { return vertical_skeleton_force_; }

 private:
  PorousMedium(std::optional<PorosityProfile> profile, double phi, const DragLaw& drag, bool vertical)
      : profile_(std::move(profile)), phi_(phi), drag_(drag), vertical_skeleton_force_(vertical) {}
  std::optional<PorosityProfile> profile_;
  double phi_;
  DragLaw drag_;
  bool vertical_skeleton_force_;
};

}  // namespace gs
