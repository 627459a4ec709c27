#pragma once
// The particle pressure Poisson equation of the incompressible scheme (isph.pressure_equation =
// "particle"; docs/model-choices.md, "Particle pressure Poisson equation"), beside the mesh
// one, in clear water and in a porous bed, with the porous inflow and the imaginary-wall outflow.
//
// Unknowns: the pressure of every fluid particle that is not on the free surface and of every wall
// particle with a fluid neighbour.
//   fluid row a:   -div(c grad p)_a = -(rho0 / dt) D_a (+ ECS),  with D_a the divergence of the
//                  superficial velocity phi u* at a and c = phi / (1 + dt K) (K the drag rate of Eq. 6,
//                  implicit as in the prediction; c = 1 in clear water);
//   surface:       p = 0 where div r_a = -sum_b V_b F_ab r_ab^2 < surface_threshold (Lee et al. 2008);
//   wall row w:    p_w - sum_f W_wf p_f / sum_f W_wf = rho0 sum_f W_wf g . (r_w - r_f) / sum_f W_wf
//                  (the hydrostatic extrapolation of Adami, Hu & Adams 2012 for walls at rest; above
//                  the water it is negative, the continuation of the hydrostatic field: clamping it
//                  at 0 pushed the fluid at the contact line down and off the wall).
// Walls enter the divergence with the predicted velocity dt g (a wall at rest that the pressure holds
// up), so that still water has D = 0 and the hydrostatic field solves the system.
// Open boundaries (Sections 4.1 and 4.2) are Dirichlet data, as the mesh scheme's open cells:
//   inflow dummies are neighbours of known (hydrostatic) pressure, with their prescribed velocity plus
//                  the dt g that pressure holds up, and bulk volume m / (rho0 phi_in);
//   the imaginary wall's particles (volume l0^2, porosity 1, pressure P_o = rho0 g (z_b + H_ow - z_o))
//                  are neighbours of known pressure in the Laplacian, the correction matrix, the position
//                  divergence and the gradient, with the velocity of the fluid particle that sees them
//                  (a zero gradient across the outlet). Eq. (8)'s fading weight F_o belongs to the
//                  weakly compressible force; here the wall holds the outlet's pressure as a boundary.
// Volumes are bulk volumes V_b = m_b / (rho0 phi_b) (walls m_b / rho0); a pair's kernel has the mean of
// the two smoothing lengths (scaled with porosity in a bed).
// Divergence D_a (grad_a W_ab = F_ab r_ab); in a porous medium phi_a div(u*)_a + u*_a . grad phi_a with
// grad phi from the porosity profile, and a wall shows a the velocity k_a dt g (k = 1 / (1 + dt K)) of a
// wall at rest, so that still water has D = 0 in the bed as well:
//   standard:     sum_b V_b (u*_b - u*_a) . grad_a W_ab (Cummins & Rudman 1999; Shao & Lo's
//                 density-invariant source with rho* from the discrete continuity equation);
//   higher_order: -(1/rho) D rho_a/Dt, the kernel-exact rate of the kernel density, with the corrected
//                 gradient L_a grad_a W_ab, L_a = (sum_b V_b r_ba (x) grad_a W_ab)^-1 (after Khayyer &
//                 Gotoh 2009 and the corrected ISPH of Khayyer, Gotoh & Shao 2008): exact for linear fields.
// Laplacian lap(p)_a = sum_b V_b k_ab (p_b - p_a); with porosity div(c grad p)_a = sum_b V_b c_ab k_ab
// (p_b - p_a), c_ab the harmonic mean of c_a and c_b (c_a beside a wall):
//   standard:     k = -2 F r^2 / (r^2 + eta^2), eta^2 = 0.01 h^2 (Cummins & Rudman 1999, Shao & Lo 2003);
//   higher_order: k = (W'' - W'/r) / 2, Khayyer & Gotoh's (2010) 2D form from the divergence of the
//                 kernel's gradient, w'' - w'/r, with the factor 1/2 that makes it exact for quadratic
//                 fields with a normalised kernel (its second moment, int r^2 (W'' - W'/r) dA, is 8,
//                 against 4 for -2 W'/r).
// Error-compensating source (Khayyer & Gotoh 2011), with eps_a = rho^_a / rho^_0 - 1 the error of the
// kernel density rho^_a = sum_b rho0 V_b W_ab against its value on a full lattice:
//   D_a += |eps_a| D_a - |dt D_a| eps_a / dt, only where the support is full (neither a surface particle
//   nor a neighbour of one).
// The scheme passes u* - (1 - beta) u^n as the velocity (isph.ppe_divergence_feedback = beta).
// Groups of unknowns with no path to the surface are pinned to p = 0 at one particle.
// Gradient for the correction: L_a sum_b V_b (p_b - p_a) grad_a W_ab, first-order consistent (Bonet &
// Lok 1999). The symmetric sum_b V_b (p_a + p_b) grad_a W_ab sent still water apart within 6 steps (the
// pressure's kernel-deficiency error at the surface and walls).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "equations/kernel_correction.hpp"
#include "isph/sparse_solve.hpp"
#include "sim/state.hpp"

namespace gs::isph {

struct PpeOptions {
  bool higher_order_source = false;
  bool higher_order_laplacian = false;
  bool error_compensation = false;
  // The Laplacian made exact for linear fields (where the support is cut by the surface or disorder):
  // lap(p)_a - grad p_a . e_a, e_a = sum_b V_b k_ab r_ba, grad p_a the corrected gradient; with porosity
  // c_a (lap(p)_a - grad p_a . e_a) + grad c_a . grad p_a, grad c_a in the divergence's form (so that the
  // hydrostatic field solves still water over a bed exactly).
  bool linear_laplacian = true;
  double surface_threshold = 1.5;  // div r below it: free surface (2 in the bulk of a 2D lattice)
  // Below this det of the moment matrix (1 in the bulk; near-singular for a few neighbours on a line) a
  // fluid particle keeps the uncorrected gradient (numerics.kernel_correction_min_determinant).
  double min_determinant = KernelCorrection::default_min_determinant;
};

class ParticlePpe {
 public:
  explicit ParticlePpe(PpeOptions o = {}) : opt_(o) {}
  [[nodiscard]] const PpeOptions& options() const { return opt_; }

  // Classifies the particles and assembles the system from the predicted velocities (us, ws of every
  // particle; walls: dt g) and the drag rates K (empty: none) for a step dt, with the imaginary wall of
  // a hydrostatic-pressure open boundary, if any, as neighbours of known pressure. The storage is kept
  // from call to call.
  const SparseSystem& assemble(const SimState& s, std::span<const double> us, std::span<const double> ws,
                               std::span<const double> drag, double dt, const ImaginaryLattice* wall = nullptr);
  // The unknowns of a particle pressure (the initial guess), and back: p of every particle (0 on the
  // surface and for walls without fluid neighbours); inflow dummies keep theirs.
  void gather(std::span<const double> p, std::vector<double>& x) const;
  void scatter(const SimState& s, const std::vector<double>& x, std::span<double> p) const;
  // The corrected pressure gradient at the fluid particles (0 elsewhere).
  void gradient(const SimState& s, std::span<const double> p, std::span<double> gx, std::span<double> gz) const;
  // A kinematic stop at the walls, as the mesh scheme's keep_out_of_walls (a free-surface particle has
  // p = 0, and nothing else holds it off a wall): a fluid particle closer to the walls than `reach`
  // (m; measured by its wall kernel sum c = sum_w V_w W against c at `reach` from a flat wall of the
  // lattice) loses its velocity along -n, n = -sum_w V_w grad W the direction away from the walls.
  void stop_at_walls(SimState& s, double reach);
  // lap(f) at the fluid particles by the chosen Laplacian (0 elsewhere; c = 1), with the geometry
  // (volumes, correction matrices, moments) of the last assemble() on the same positions.
  void laplacian(const SimState& s, std::span<const double> f, std::span<double> out) const;

  // Of the last assemble(), per particle:
  [[nodiscard]] std::span<const double> divergence() const { return div_u_; }  // D_a, without ECS
  [[nodiscard]] std::span<const double> position_divergence() const { return div_r_; }
  [[nodiscard]] std::span<const double> kernel_density() const { return rho_hat_; }
  [[nodiscard]] bool on_surface(std::size_t i) const { return unknown_[i] < 0 && surface_[i]; }
  [[nodiscard]] std::size_t surface_count() const { return surface_count_; }
  // Rows whose support was too thin for the linear correction (they keep the plain weights).
  [[nodiscard]] std::size_t plain_rows() const { return plain_rows_; }
  // Groups of unknowns cut off from the free surface, pinned at one particle to p = 0.
  [[nodiscard]] std::size_t pinned_groups() const { return pinned_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  const SparseSystem& build(const SimState& s);  // steps 2-4 of assemble(): unknowns, rows, right-hand side
  void pin_floating_groups();

  PpeOptions opt_;
  double dt_ = 0.0;
  bool porous_ = false;  // the last assemble() had a porous medium
  // Per particle: bulk volume, drag factor k and grad c (x, z), c = phi k.
  std::vector<double> vol_, k_, gc_;
  double rho_hat0_ = 0.0, rho_hat0_h_ = -1.0;  // kernel density of a full lattice, for the h it was made for
  // Per particle: div r, kernel density, correction-matrix sums (xx, xz, zz), velocity-gradient sums
  // (xx, xz, zx, zz), the wall rows' weight and right-hand side, D, the diagonals.
  std::vector<double> div_r_, rho_hat_, m_, g_, wsum_, wrhs_, div_u_, diag_, diag_plain_;
  std::vector<double> inv_;  // the correction matrices L_a (xx, xz, zx, zz)
  // Per particle: the weights times the known pressures of its neighbours (dummies, imaginary wall),
  // with and without the linear correction, and whether it has such a neighbour.
  std::vector<double> known_, known_plain_;
  std::vector<unsigned char> held_;
  std::optional<ImaginaryLattice> outflow_;        // the imaginary wall of the last assemble(), if any
  std::vector<double> e_;                          // the Laplacian's first moments (linear_laplacian)
  std::vector<unsigned char> surface_, near_surface_;
  std::vector<int> count_, unknown_, cursor_, rows_;  // rows_: the particle of each unknown
  // Each unknown row's slots (its diagonal first), filled by the matrix sweep, then compacted.
  std::vector<int> slot_begin_, slot_column_;
  std::vector<double> slot_value_, slot_plain_;
  std::size_t surface_count_ = 0, plain_rows_ = 0, pinned_ = 0;
  std::vector<unsigned char> reached_;  // the search for floating groups
  std::vector<int> queue_;
  SparseSystem system_;
  std::vector<double> wall_c_, wall_nx_, wall_nz_;  // stop_at_walls
  double stop_c_ = 0.0, stop_reach_ = -1.0, stop_h_ = -1.0;
};

}  // namespace gs::isph
