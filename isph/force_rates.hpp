#pragma once
// The ISPH prediction group: Eq. (2) without its pressure term, in one pass over the pairs (the
// laminar viscous term, and with WithStress the turbulent stress term and the velocity gradient for
// the closure). The pressure comes from the projection on the mesh instead. With CorrectedGradient the
// terms use the corrected kernel gradient L grad W (corrected_terms.hpp; an option).
#include "equations/viscous_stress_terms.hpp"

namespace gs::isph {

template <bool WithStress = false, bool CorrectedGradient = false>
struct ForceRates {
  static constexpr bool needs_W = false;
  static constexpr bool with_stress = WithStress;
  static constexpr bool needs_correction = CorrectedGradient;
  const ParticleSet& ps;
  double* ax;
  double* az;
  double mu, eta2;
  const Stress* tau = nullptr;       // WithStress only
  VelocityGradient* grad = nullptr;  // zeroed before the sweep; WithStress only
  CorrectionView correction{};       // CorrectedGradient only

  struct Acc {
    Side A;
    double ax, az;
    VelocityGradient g;
    CorrectionMatrix L;
  };
  Acc begin(std::uint32_t a) const {
    Acc acc{load_side(ps, a), 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}};
    if constexpr (CorrectedGradient) acc.L = correction.at(a);
    return acc;
  }
  void interact(Acc& acc, const Pair& pr) {
    const Side B = load_side(ps, pr.b);
    const PairFactors f = pair_factors(acc.A, B, pr, eta2);
    [[maybe_unused]] CorrectedGradients g{};
    if constexpr (CorrectedGradient) g = corrected_gradients(pr, acc.L, correction.at(pr.b));
    VectorShare m{0.0, 0.0, 0.0, 0.0};
    add_viscous_and_stress_terms<WithStress, CorrectedGradient>(m, acc.A, B, pr, f, g, mu, tau, acc.g, grad);
    acc.ax += m.xa;
    acc.az += m.za;
    ax[pr.b] += m.xb;
    az[pr.b] += m.zb;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    ax[a] += acc.ax;
    az[a] += acc.az;
    if constexpr (WithStress) add_to(grad[a], acc.g);
  }
};

}  // namespace gs::isph
