#pragma once
// Open boundaries as descriptions that every pressure scheme imposes its own way (Section 4): a region
// of the flume beyond a vertical line, of one of two kinds, with its values at the current time.
//   PrescribedVelocity   (the porous inflow, Section 4.1): upstream of the line the water moves with a
//                        given velocity under hydrostatic pressure to a given surface; the region's
//                        particles are the inflow dummies (Kind::Inflow), which no scheme integrates.
//   HydrostaticPressure  (the imaginary-wall outflow, Section 4.2): downstream of the line stands a
//                        lattice of imaginary particles under hydrostatic pressure to the wall's top.
// WCSPH imposes the pressure boundary through Eq. (8)'s force (wcsph/imaginary_wall_force.hpp); the mesh
// projection takes both as open cells of known pressure; the particle pressure equation takes the
// dummies and the imaginary particles as neighbours of known pressure. A fix (fixes/fix.hpp) publishes
// the descriptions of the boundaries it maintains; the schemes read only these.
#include <algorithm>
#include <cmath>

namespace gs {

// The imaginary particles of a hydrostatic-pressure boundary: `layers` columns at x_line + (c + 1/2) l0
// and rows at z_b + j l0, j = 1..rows, up to the wall height H above z_b (the wall's surface half a
// spacing above the top row). Each has volume l0^2, porosity 1 and the pressure
// P_o = rho0 g (z_b + H - z_o).
struct ImaginaryLattice {
  double x_line = 0.0;   // X_out, m
  double z_b = 0.0;      // the rigid bottom, m
  double height = 0.0;   // H_ow above z_b, m
  double spacing = 0.0;  // l0, m
  int layers = 3;

  [[nodiscard]] double volume() const { return spacing * spacing; }
  [[nodiscard]] double pressure(double rho_g, double z_o) const { return rho_g * (z_b + height - z_o); }
  // The imaginary particles within `reach` of (x, z): fn(dx, dz, z_o) with r_a - r_o = (dx, dz).
  template <class Fn>
  void for_each(double x, double z, double reach, Fn&& fn) const {
    const double l0 = spacing;
    const int rows = static_cast<int>(std::floor(height / l0 - 0.5 + 1e-9));
    const int j_lo = std::max(1, static_cast<int>(std::floor((z - reach - z_b) / l0)));
    const int j_hi = std::min(rows, static_cast<int>(std::ceil((z + reach - z_b) / l0)));
    for (int c = 0; c < layers; ++c) {
      const double dx = x - (x_line + (c + 0.5) * l0);
      if (dx * dx >= reach * reach) continue;
      for (int j = j_lo; j <= j_hi; ++j) {
        const double z_o = z_b + j * l0, dz = z - z_o;
        if (dx * dx + dz * dz < reach * reach) fn(dx, dz, z_o);
      }
    }
  }
};

enum class OpenBoundaryKind { PrescribedVelocity, HydrostaticPressure };

// How Eq. (8) weights the imaginary wall for a fluid particle at distance X_out - x_a from the line:
// Linear, the paper's F_o = (X_out - x_a) / (2 h_a); None, F_o = 1 (outflow.relaxing_factor).
enum class RelaxingFactor { Linear, None };

struct OpenBoundary {
  OpenBoundaryKind kind = OpenBoundaryKind::PrescribedVelocity;
  // The line: the region lies upstream of it (x < line) for a prescribed velocity, downstream for a
  // hydrostatic pressure.
  double line = 0.0;
  double surface = 0.0;   // the level of the region's hydrostatic pressure rho0 g (surface - z), m
  double velocity = 0.0;  // the prescribed streamwise velocity at this time (PrescribedVelocity), m/s
  ImaginaryLattice lattice;  // HydrostaticPressure only
  RelaxingFactor relaxing_factor = RelaxingFactor::Linear;  // HydrostaticPressure only

  [[nodiscard]] bool is(OpenBoundaryKind k) const { return kind == k; }
};

}  // namespace gs
