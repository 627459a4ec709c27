#pragma once
// Time-averaged layer profiles of a uniform channel, periodic in x (the comparison with the column model,
// as scripts/compare_column.py makes it from snapshots): fluid particles are binned into horizontal
// layers and averaged over the samples added:
//   u: the streamwise velocity;
//   resolved: -rho <u~ w~>, u~ and w~ the deviations from the layer's time-averaged velocity;
//   modelled: the modelled shear stress rho nu_t (du/dz + dw/dx) of the turbulence closure;
// and the water surface z_ws is the trough plus the volume m / (rho phi) of the particles above it
// per unit length.
#include <span>
#include <vector>

#include "column/column_model.hpp"
#include "particles/particle_set.hpp"

namespace gs {

struct ChannelProfile {
  std::vector<double> z, u, resolved, modelled;  // per layer with particles (layer centres)
  double z_ws = 0.0;
  double bin = 0.0;  // layer height
  int samples = 0;
};

class ChannelAverager {
 public:
  // Layers of height `bin` from z_min; rho the fluid density; the surface from the trough and the
  // channel's periodic length.
  ChannelAverager(double z_min, double z_max, double bin, double rho, double trough, double length);
  // One sample; modelled may be empty (no closure: zero).
  void add(const ParticleSet& ps, std::span<const double> modelled);
  [[nodiscard]] ChannelProfile result() const;

 private:
  double z_min_, bin_, rho_, trough_, length_;
  std::vector<double> n_, u_, w_, uw_, tau_;
  double volume_ = 0.0;
  int samples_ = 0;
};

struct ColumnComparison {
  double rms_u = 0.0;       // RMS over the depth of (u_SPH - u_column) / u_surface of the column
  double stress_max = 0.0;  // largest |total - rho g S0 (z_ws - z)| in the free flow, over rho g S0 (z_ws - z_c)
  double stress_rms = 0.0;  // its RMS
};

// The profile against the column model's solution; rho_g_s0 = rho g sin(slope angle); z_c the crest.
// The free flow is z_c < z < z_ws - 1.5 layers (the top layer straddles the surface).
ColumnComparison compare_with_column(const ChannelProfile& p, const ColumnProfile& column, double rho_g_s0, double z_c);

}  // namespace gs
