#pragma once
// The imaginary-wall outflow of Section 4.2. Beyond the outlet line X_out stand `layers` columns of
// fixed imaginary particles at spacing l0 (volume l0^2, porosity 1) from the bottom z_b up to the wall
// height H_ow, with hydrostatic pressure P_o = rho0 g (z_b + H_ow - z_o). They act only on the pressure
// gradient of the fluid particles a within 2 h_a of X_out, Eq. (8):
//   Xi_a = - sum_o (1/rho_a) F_o dV_o grad_a W_ao (P_a + P_o),   F_o = (X_out - x_a) / (2 h_a),
// so that the wall's weight fades to nothing as a particle reaches the line; particles past X_out
// leave the domain (Kind::Removed at the next neighbour build) and their mass is counted.
//
// H_ow is fixed (the paper tunes it by trial to 90-100 % of the experimental depth), or adjusted
// during a spin-up (OutflowControl): every interval the wall rises by gain times the drop of the
// water surface from X_l to X_r (the surface is parallel to the bed when the drop vanishes); it
// freezes once the drop and the depth at X_m have stayed within tolerance for `settle` intervals, or
// at the end of the spin-up.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "boundaries/fix.hpp"

namespace gs {

struct OutflowControl {
  double x_l = 0.0, x_m = 0.0, x_r = 0.0;  // sections of the measuring zone, m
  double interval = 1.0;                   // s between adjustments
  double gain = 0.5;                       // wall rise per unit surface drop
  double tolerance = 0.002;                // drop and depth change counted as steady, m
  int settle = 3;                          // steady intervals in a row before freezing
  double spin_up = 25.0;                   // s: freeze at the latest then
  double z_floor = 0.0;                    // the water level is searched above this (the crest)
};

struct OutflowSpec {
  double x_out = 0.0;        // the outlet line X_out, m
  double z_b = 0.0;          // the rigid bottom, m
  double wall_height = 0.0;  // H_ow above z_b, m (the start value when controlled)
  double spacing = 0.0;      // l0
  int layers = 3;
  std::optional<OutflowControl> control;
  // Eq. (8)'s force on the fluid; the incompressible scheme turns it off: its mesh takes the wall's
  // hydrostatic pressure as open-boundary cells instead, its particle equation the imaginary particles
  // as neighbours of known pressure (for_each_imaginary).
  bool pressure_force = true;
  // Eq. (8)'s relaxing factor F_o = (X_out - x_a) / 2h (the paper's); false: F_o = 1, the wall's full
  // weight up to the line (outflow.relaxing_factor = "none", docs/model-choices.md).
  bool relaxing_factor = true;
};

class ImaginaryWallOutflow final : public Fix {
 public:
  explicit ImaginaryWallOutflow(const OutflowSpec& spec);
  [[nodiscard]] std::string_view name() const override { return "imaginary_wall_outflow"; }
  void before_neighbour_build(SimState& state) override;
  void after_force(const SimState& state, double* ax, double* az) override;
  void end_of_step(SimState& state) override;
  // The outflow counts, the wall height and its controller.
  void save(io::CheckpointWriter& w) const override;
  void load(const io::CheckpointReader& r) override;

  [[nodiscard]] double wall_height() const { return height_; }
  [[nodiscard]] bool frozen() const { return !spec_.control || frozen_; }
  // When the controlled wall froze (negative while it is still adjusted).
  [[nodiscard]] double frozen_at() const { return frozen_at_; }
  // Whether it froze because the surface was level and the depth steady for `settle` adjustments in a
  // row (false when the spin-up ended first, or before it froze).
  [[nodiscard]] bool froze_level() const { return spec_.control && steady_ >= spec_.control->settle; }
  [[nodiscard]] double mass_out() const { return mass_out_; }
  [[nodiscard]] std::size_t particles_out() const { return count_out_; }
  // The water surface at X_l, X_m, X_r of the last adjustment (controlled walls only; NaN before the first).
  [[nodiscard]] const std::array<double, 3>& surface() const { return surface_; }
  [[nodiscard]] const OutflowSpec& spec() const { return spec_; }

  // The imaginary particles within `reach` of (x, z), in columns at X_out + (c + 1/2) l0 and rows at
  // z_b + j l0, j = 1..rows (the wall's surface half a spacing above the top row): fn(dx, dz, z_o) with
  // r_a - r_o = (dx, dz). Each has volume l0^2 and the hydrostatic pressure pressure(z_o).
  template <class Fn>
  void for_each_imaginary(double x, double z, double reach, Fn&& fn) const {
    const double l0 = spec_.spacing;
    const int rows = static_cast<int>(std::floor(height_ / l0 - 0.5 + 1e-9));
    const int j_lo = std::max(1, static_cast<int>(std::floor((z - reach - spec_.z_b) / l0)));
    const int j_hi = std::min(rows, static_cast<int>(std::ceil((z + reach - spec_.z_b) / l0)));
    for (int c = 0; c < spec_.layers; ++c) {
      const double dx = x - (spec_.x_out + (c + 0.5) * l0);
      if (dx * dx >= reach * reach) continue;
      for (int j = j_lo; j <= j_hi; ++j) {
        const double z_o = spec_.z_b + j * l0, dz = z - z_o;
        if (dx * dx + dz * dz < reach * reach) fn(dx, dz, z_o);
      }
    }
  }
  // P_o = rho0 g (z_b + H_ow - z_o), for rho0 g = rho_g.
  [[nodiscard]] double pressure(double rho_g, double z_o) const { return rho_g * (spec_.z_b + height_ - z_o); }

 private:
  void adjust(SimState& state);

  OutflowSpec spec_;
  double height_;
  double mass_out_ = 0.0;
  std::size_t count_out_ = 0;
  bool frozen_ = false;
  double frozen_at_ = -1.0;
  double next_adjustment_ = 0.0;
  int steady_ = 0;
  std::array<double, 3> surface_;
};

}  // namespace gs
