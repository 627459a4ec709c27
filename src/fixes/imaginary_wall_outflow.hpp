#pragma once
// The imaginary-wall outflow of Section 4.2. Beyond the outlet line X_out stand `layers` columns of
// fixed imaginary particles at spacing l0 (volume l0^2, porosity 1) from the bottom z_b up to the wall
// height H_ow, with hydrostatic pressure P_o = rho0 g (z_b + H_ow - z_o) (boundaries/open_boundary.hpp,
// ImaginaryLattice). The fix publishes that lattice as a hydrostatic-pressure open boundary, which each
// scheme imposes its own way (WCSPH through Eq. 8's force); particles past X_out leave the domain
// (Kind::Removed at the next neighbour build) and their mass is counted.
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
#include <string_view>

#include "fixes/fix.hpp"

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
  // Eq. (8)'s relaxing factor (outflow.relaxing_factor, docs/model-choices.md).
  RelaxingFactor relaxing_factor = RelaxingFactor::Linear;
};

// The start of the line the controlled wall writes to the log when it freezes, followed by
// "<height> m at t = <time> s": what the analysis reads to tell a settled wall from a moving one.
inline constexpr std::string_view wall_freeze_note = "imaginary wall: H_ow frozen at ";

class ImaginaryWallOutflow final : public Fix {
 public:
  explicit ImaginaryWallOutflow(const OutflowSpec& spec);
  [[nodiscard]] std::string_view name() const override { return "imaginary_wall_outflow"; }
  void before_neighbour_build(SimState& state) override;
  // The wall as a hydrostatic-pressure boundary beyond X_out, at its present height.
  void open_boundaries(const SimState& state, std::vector<OpenBoundary>& out) const override;
  void end_of_step(SimState& state) override;
  // What left past X_out.
  void flux(BoundaryFlux& sum) const override;
  // Once, when the controlled wall froze: the height it found, and whether the surface was level.
  std::string note(const SimState& state) override;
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

  // The lattice of imaginary particles at the present wall height.
  [[nodiscard]] ImaginaryLattice lattice() const {
    return {spec_.x_out, spec_.z_b, height_, spec_.spacing, spec_.layers};
  }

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
  bool freeze_noted_ = false;
  std::array<double, 3> surface_;
};

}  // namespace gs
