#pragma once
// Particle shifting: a fix that moves fluid particles down the gradient of their concentration at the
// end of every step, to undo the disorder that Lagrangian motion builds up (not in the paper).
//
// Fickian shifting (Lind, Xu, Stansby & Rogers 2012), with the diffusion coefficient of Skillen, Lind,
// Stansby & Rogers (2013):
//   delta r_a = -D grad C_a,   C_a = sum_b V_b W_ab (with a's own term),   D = A h U dt,
// where U is the largest fluid speed of the step and V_b = m_b / (rho_b phi_b) (docs/model-choices.md).
// The shift is capped at `max_shift` l0 per step. Near the free surface the shift normal to it is dropped,
// delta r_a = -D (I - n_a n_a) grad C_a with n_a = -grad C_a / |grad C_a|:
//   Fickian:   for free-surface particles only (C_a < surface_concentration), as Lind et al. do;
//   Optimised: for every particle within one kernel support of a free-surface particle, the optimised
//              particle shifting of Khayyer, Gotoh & Shimizu (2017a), which keeps the particles next
//              to the surface from being pushed through it.
// Within `wall_distance` l0 of a wall particle the part of the shift towards the walls is dropped: fluid
// crowded beside a wall (the porous inflow zone where the fluid stalls beside the dummies) spreads
// towards it as well as away, and nothing in -D grad C stops it at the wall. Further out the shift is
// free both ways, so that the guard does not ratchet particles off the walls.
// After the shift, every field f = u, w, p, rho is carried to the new position to first order,
// f_a += delta r_a . grad f_a, with grad f_a = sum_b V_b (f_b - f_a) grad_a W_ab.
#include <string_view>
#include <vector>

#include "fixes/fix.hpp"

namespace gs {

enum class ShiftingType { Fickian, Optimised };

struct ShiftingSpec {
  ShiftingType type = ShiftingType::Optimised;
  double coefficient = 2.0;            // A of D = A h U dt (Skillen et al. 2013)
  double max_shift = 0.2;              // largest shift per step, in particle spacings
  double surface_concentration = 0.8;  // C_a below which a particle lies on the free surface
  double wall_distance = 0.75;         // within this many l0 of a wall particle, no shift towards the walls
};

class ParticleShifting final : public Fix {
 public:
  explicit ParticleShifting(ShiftingSpec spec) : spec_(spec) {}
  [[nodiscard]] std::string_view name() const override { return "particle_shifting"; }
  void setup(SimState& state) override;
  void end_of_step(SimState& state) override;
  void save(io::CheckpointWriter& w) const override;
  void load(const io::CheckpointReader& r) override;
  [[nodiscard]] const ShiftingSpec& spec() const { return spec_; }
  // The concentration C and its gradient of the last step (for tests and diagnostics).
  [[nodiscard]] const std::vector<double>& concentration() const { return c_; }
  // How many particles counted as on the free surface in the last step.
  [[nodiscard]] std::size_t surface_particles() const { return surface_count_; }

 private:
  void resize(std::size_t n);
  ShiftingSpec spec_;
  double last_time_ = 0.0;  // the time at the end of the previous step: dt = time - last_time_
  std::size_t surface_count_ = 0;
  // Per particle: C, grad C, grad u, grad w, grad p, grad rho, the wall part of grad C (towards the
  // walls), the surface normal (unnormalised), volume, the squared distance to the nearest wall
  // particle, and the surface flags.
  std::vector<double> c_, cx_, cz_, ux_, uz_, wx_, wz_, px_, pz_, rx_, rz_, tx_, tz_, nx_, nz_, volume_, wall_r2_;
  std::vector<char> surface_, near_surface_;
};

}  // namespace gs
