#pragma once
// Where the solid skeleton is and how it drags on the fluid particles: a layered bed (the porosity
// profile of Section 3.1 and the drag of Eq. 6 with its roughness layer) or a uniform porous block
// (Ergun's drag everywhere). A layered bed fed by the porous inflow (Section 4.1) also has its inflow
// zone: porosity phi_in up to X_1, a linear transition into the bed's profile from X_1 to X_2, and
// Ergun's coefficients (c1, c2) everywhere upstream of X_2 (the modified ranges of Eq. 6). A layout
// built from shapes has porous zones instead: phi(x, z) is a zone's porosity inside its outline and 1
// outside, with the zone's Ergun drag of Eq. (6).
#include <array>
#include <optional>
#include <vector>

#include "closures/drag.hpp"
#include "closures/porosity_profile.hpp"
#include "geometry/polygon.hpp"

namespace gs {

class PorousMedium {
 public:
  // vertical_skeleton_force: the skeleton's share of the pressure term acts along grad phi, which is
  // vertical in a layered bed (sph_terms.hpp, pressure_term); false keeps Eq. (2) as printed.
  static PorousMedium layered(const PorosityProfile& profile, const DragLaw& drag, bool vertical_skeleton_force) {
    return PorousMedium(profile, 1.0, drag, vertical_skeleton_force);
  }
  static PorousMedium uniform(double phi, const DragLaw& drag) { return PorousMedium(std::nullopt, phi, drag, false); }

  struct Zone {
    Polygon outline;
    double phi;    // porosity inside the outline
    DragLaw drag;  // Ergun's coefficients and the zone's grain size
  };
  // Zones of uniform porosity in clear water; the first zone holding a point gives its porosity. The
  // skeleton's share of the pressure term keeps both components, as the faces need not be horizontal.
  static PorousMedium zones(std::vector<Zone> zones) {
    PorousMedium m(std::nullopt, 1.0, DragLaw{}, false);
    m.zones_ = std::move(zones);
    return m;
  }
  [[nodiscard]] const std::vector<Zone>& zone_list() const { return zones_; }

  struct InflowZone {
    double x1, x2;  // the transition X_1 to X_2, m
    double phi_in;  // porosity of the inflow region and the constant-phi zone
  };
  void set_inflow_zone(const InflowZone& zone) { inflow_ = zone; }
  [[nodiscard]] const std::optional<InflowZone>& inflow_zone() const { return inflow_; }

  // The bed's porosity at elevation z, away from any inflow zone.
  [[nodiscard]] double porosity(double z) const { return profile_ ? (*profile_)(z) : phi_; }
  [[nodiscard]] double porosity(double x, double z) const {
    if (!zones_.empty()) {
      const Zone* zone = zone_at(x, z);
      return zone ? zone->phi : 1.0;
    }
    if (!inflow_ || x >= inflow_->x2) return porosity(z);
    if (x <= inflow_->x1) return inflow_->phi_in;
    const double s = (x - inflow_->x1) / (inflow_->x2 - inflow_->x1);
    return inflow_->phi_in + s * (porosity(z) - inflow_->phi_in);
  }
  // grad phi = (d phi/dx, d phi/dz) at (x, z), of the functions above (0 in and out of a zone: its
  // jump at the outline has no pointwise gradient).
  [[nodiscard]] std::array<double, 2> porosity_gradient(double x, double z) const {
    if (!zones_.empty()) return {0.0, 0.0};
    const double slope = profile_ ? profile_->slope(z) : 0.0;
    if (!inflow_ || x >= inflow_->x2) return {0.0, slope};
    if (x <= inflow_->x1) return {0.0, 0.0};
    const double w = inflow_->x2 - inflow_->x1, s = (x - inflow_->x1) / w;
    return {(porosity(z) - inflow_->phi_in) / w, s * slope};
  }
  // K_v and K_d of Eq. (6) at (x, z) for porosity phi: form drag alone in the roughness layer
  // (downstream of X_2 when there is an inflow zone).
  [[nodiscard]] DragLaw::Coefficients drag(double x, double z, double phi) const {
    if (!zones_.empty()) {
      const Zone* zone = zone_at(x, z);
      return zone ? zone->drag.coefficients(phi, false) : DragLaw::Coefficients{0.0, 0.0};
    }
    const bool roughness =
        profile_ && z > profile_->layers().z_t && z <= profile_->layers().z_c && (!inflow_ || x >= inflow_->x2);
    return drag_.coefficients(phi, roughness);
  }
  [[nodiscard]] const DragLaw& drag_law() const { return drag_; }
  // The porosity at (x, z) and the drag coefficients there, with one search of the zones.
  struct Local {
    double phi;
    DragLaw::Coefficients drag;
  };
  [[nodiscard]] Local at(double x, double z) const {
    if (!zones_.empty()) {
      const Zone* zone = zone_at(x, z);
      return zone ? Local{zone->phi, zone->drag.coefficients(zone->phi, false)} : Local{1.0, {0.0, 0.0}};
    }
    const double phi = porosity(x, z);
    return {phi, drag(x, z, phi)};
  }
  [[nodiscard]] bool vertical_skeleton_force() const { return vertical_skeleton_force_; }

 private:
  [[nodiscard]] const Zone* zone_at(double x, double z) const {
    for (const Zone& zone : zones_)
      if (zone.outline.contains(x, z)) return &zone;
    return nullptr;
  }
  PorousMedium(std::optional<PorosityProfile> profile, double phi, const DragLaw& drag, bool vertical)
      : profile_(std::move(profile)), phi_(phi), drag_(drag), vertical_skeleton_force_(vertical) {}
  std::optional<PorosityProfile> profile_;
  std::optional<InflowZone> inflow_;
  std::vector<Zone> zones_;
  double phi_;
  DragLaw drag_;
  bool vertical_skeleton_force_;
};

}  // namespace gs
