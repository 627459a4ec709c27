#pragma once
// The corrected kernel gradient of Khayyer, Gotoh & Shao (2008), after Bonet & Lok (1999); an option
// beyond the paper (docs/model-choices.md):
//   L_a = M_a^-1,  M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,  V_b = m_b / (rho_b phi_b),
// and a pair term uses L_a grad_a W_ab in place of grad_a W_ab. As grad_a W_ab = F r_ab and
// x_b - x_a = -r_ab, M_a = -sum_b V_b F r_ab (x) r_ab is symmetric, and so is L_a: three numbers per
// particle. sum_b V_b (f_b - f_a) L_a grad_a W_ab is then exact for every linear f, also where the support
// is truncated (a free surface). The sums run over every neighbour (fluid, wall, inflow dummy), with each
// pair's smoothing length (h_ab under scaled smoothing) and the volumes of the other pair terms.
//
// Where M_a is ill-conditioned, det M_a < min_determinant (a splash, a particle with few neighbours; det M
// is about 0.98 inside a regular lattice and 0.39 on the top row of a free surface), L_a is the identity:
// the uncorrected gradient. Walls and inflow dummies keep the identity too: their sums miss the pairs
// without fluid, and no rate of theirs is used.
//
// The same sweep sums S_a = sum_b V_b grad_a W_ab: zero on a full regular support, h |S| = 0.56 on the top
// row of a free surface and 0.034 on the second (cubic spline, h = 1.2 l0). The consistent pressure gradient
// is unstable where S_a is not small (corrected_terms.hpp), so each fluid particle gets the weight
// w_a = max(0, 1 - h_a |S_a| / max_truncation) of the consistent form against Eq. (2)'s (0 also where L_a
// fell back).
#include <cstdint>
#include <optional>
#include <vector>

#include "equations/pair_loop.hpp"
#include "equations/tensors.hpp"

namespace gs {

// Read access to the per-particle matrices (structure of arrays).
struct CorrectionView {
  const double* xx = nullptr;
  const double* xz = nullptr;
  const double* zz = nullptr;
  // w, the weight of the consistent pressure form against Eq. (2)'s (corrected_terms.hpp).
  const double* consistent = nullptr;
  [[nodiscard]] CorrectionMatrix at(std::uint32_t i) const { return {xx[i], xz[i], zz[i]}; }
};

// One pair's grad_a W_ab = F r_ab corrected by L_a (for a's share) and by L_b (for b's share: b's own
// corrected gradient is L_b grad_b W_ba = -(bx, bz)).
struct CorrectedGradients {
  double ax, az, bx, bz;
};
inline CorrectedGradients corrected_gradients(const Pair& pr, const CorrectionMatrix& la, const CorrectionMatrix& lb) {
  const double gx = pr.F * pr.dx, gz = pr.F * pr.dz;
  return {la.xx * gx + la.xz * gz, la.xz * gx + la.zz * gz, lb.xx * gx + lb.xz * gz, lb.xz * gx + lb.zz * gz};
}

// L = M^-1 of a symmetric moment matrix M = (xx, xz, zz), or nothing where det M is below min_determinant.
inline std::optional<CorrectionMatrix> invert_moments(double xx, double xz, double zz, double min_determinant) {
  const double det = xx * zz - xz * xz;
  if (!(det >= min_determinant)) return std::nullopt;
  const double inv = 1.0 / det;
  return CorrectionMatrix{zz * inv, -xz * inv, xx * inv};
}

class KernelCorrection {
 public:
  static constexpr double default_min_determinant = 0.1;
  static constexpr double default_max_truncation = 0.01;
  explicit KernelCorrection(double min_determinant = default_min_determinant,
                            double max_truncation = default_max_truncation)
      : min_det_(min_determinant), max_trunc_(max_truncation) {}

  // Sums M over all pairs and inverts it for every fluid particle. No allocation once the arrays have
  // reached the particle count.
  template <class Kernel>
  void compute(const NeighbourList& nl, const ParticleSet& ps, const Domain& domain, const Kernel& kernel);
  [[nodiscard]] CorrectionView view() const { return {xx_.data(), xz_.data(), zz_.data(), consistent_.data()}; }
  // Fluid particles that fell back to the identity at the last compute, and those whose pressure term keeps
  // Eq. (2)'s symmetric form alone (w = 0).
  [[nodiscard]] std::size_t fallbacks() const { return fallbacks_; }
  [[nodiscard]] std::size_t symmetric_pressure() const { return symmetric_pressure_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  void resize_and_zero(std::size_t n);
  // M to L in place (identity where ill-conditioned or not fluid), and the pressure's choice of form.
  void invert(const ParticleSet& ps, double h, const std::vector<double>& scale);

  double min_det_, max_trunc_;
  std::vector<double> xx_, xz_, zz_, consistent_, sx_, sz_;
  std::size_t fallbacks_ = 0, symmetric_pressure_ = 0;
};

namespace detail {
// M_a += -V_b F r (x) r and M_b += -V_a F r (x) r (r_ba (x) grad_b W_ba is the same dyad).
// and S_a += V_b grad_a W_ab, S_b += V_a grad_b W_ba = -V_a grad_a W_ab.
struct CorrectionSums {
  static constexpr bool needs_W = false;
  const ParticleSet& ps;
  double* xx;
  double* xz;
  double* zz;
  double* sx;
  double* sz;
  struct Acc {
    double xx, xz, zz, sx, sz;
  };
  Acc begin(std::uint32_t) const { return {0.0, 0.0, 0.0, 0.0, 0.0}; }
  void interact(Acc& acc, const Pair& pr) {
    const double va = ps.m[pr.a] / (ps.rho[pr.a] * ps.phi[pr.a]), vb = ps.m[pr.b] / (ps.rho[pr.b] * ps.phi[pr.b]);
    const double gx = pr.F * pr.dx, gz = pr.F * pr.dz;
    const double dxx = -gx * pr.dx, dxz = -gx * pr.dz, dzz = -gz * pr.dz;
    acc.xx += vb * dxx;
    acc.xz += vb * dxz;
    acc.zz += vb * dzz;
    acc.sx += vb * gx;
    acc.sz += vb * gz;
    xx[pr.b] += va * dxx;
    xz[pr.b] += va * dxz;
    zz[pr.b] += va * dzz;
    sx[pr.b] -= va * gx;
    sz[pr.b] -= va * gz;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    xx[a] += acc.xx;
    xz[a] += acc.xz;
    zz[a] += acc.zz;
    sx[a] += acc.sx;
    sz[a] += acc.sz;
  }
};
}  // namespace detail

template <class Kernel>
void KernelCorrection::compute(const NeighbourList& nl, const ParticleSet& ps, const Domain& domain,
                               const Kernel& kernel) {
  resize_and_zero(ps.size());
  detail::CorrectionSums sums{ps, xx_.data(), xz_.data(), zz_.data(), sx_.data(), sz_.data()};
  for_each_pair(nl, ps, domain, kernel, sums);
  invert(ps, kernel.h, nl.smoothing_scale());
}

}  // namespace gs
