#pragma once
// The hydrostatic part that the split takes out of the pair terms (Parameters::hydrostatic_split_level):
//   p_h(z) = rho0 |g_z| R(z_s - z),  R'(d) = 0 (d <= 0), 3t^2 - 2t^3 with t = d/w (0 < d < w), 1 (d >= w),
// so R(d) = w (t^3 - t^4/2) in the ramp and d - w/2 below it: the gradient ramps smoothly from 0 at z_s to
// the full hydrostatic one over the width w, with a continuous curvature. A kink at z_s would not be
// seen sharply by the kernel sums: their gradient of the remaining pressure would blend over the
// support while the body force switched on at once, a force dipole of about 0.3 g at z_s (and a jump of
// curvature still leaves 0.04 g). With w = 8h (four kernel supports) the pair sums follow the ramp to
// a few per cent of g (PairTerms.HydrostaticSplitKeepsTheVerticalRatesAcrossItsLevel).
#include <algorithm>

namespace gs::wcsph {

struct HydrostaticSplit {
  [[nodiscard]] static double ramp_width(double h) { return 8.0 * h; }
  double level;  // z_s, m
  double width;  // w, m
  double k;      // rho0 |g_z|, Pa/m

  [[nodiscard]] double pressure(double z) const {
    const double d = level - z;
    if (d <= 0.0) return 0.0;
    if (d >= width) return k * (d - 0.5 * width);
    const double t = d / width;
    return k * width * t * t * t * (1.0 - 0.5 * t);
  }
  // -d p_h / dz: the upward force per unit volume that replaces p_h in the pair terms.
  [[nodiscard]] double lift(double z) const {
    const double d = level - z;
    if (d <= 0.0) return 0.0;
    const double t = std::min(1.0, d / width);
    return k * t * t * (3.0 - 2.0 * t);
  }
};

}  // namespace gs::wcsph
