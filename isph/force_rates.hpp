#pragma once
// The ISPH prediction group: Eq. (2) without its pressure term, in one pass over the pairs (the
// laminar viscous term, and with Turbulence::SubParticleStress the turbulent stress term and the
// velocity gradient for the closure). The pressure comes from the projection instead. With
// KernelGradient::Corrected the terms use the corrected kernel gradient L grad W (corrected_terms.hpp).
#include "equations/viscous_stress_terms.hpp"

namespace gs::isph {

template <Turbulence T = Turbulence::Laminar, KernelGradient G = KernelGradient::Plain>
struct ForceRates {
  static constexpr bool needs_W = false;
  static constexpr bool with_stress = T == Turbulence::SubParticleStress;
  static constexpr bool needs_correction = G == KernelGradient::Corrected;
  const ParticleSet& ps;
  double* ax;
  double* az;
  double mu, eta2;
  const Stress* tau = nullptr;       // with_stress only
  VelocityGradient* grad = nullptr;  // zeroed before the sweep; with_stress only
  CorrectionView correction{};       // needs_correction only

  struct Acc {
    Side A;
    double ax, az;
    VelocityGradient g;
    CorrectionMatrix L;
  };
  Acc begin(std::uint32_t a) const {
    Acc acc{load_side(ps, a), 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}};
    if constexpr (needs_correction) acc.L = correction.at(a);
    return acc;
  }
  void interact(Acc& acc, const Pair& pr) {
    const Side B = load_side(ps, pr.b);
    const PairFactors f = pair_factors(acc.A, B, pr, eta2);
    [[maybe_unused]] CorrectedGradients g{};
    if constexpr (needs_correction) g = corrected_gradients(pr, acc.L, correction.at(pr.b));
    VectorShare m{0.0, 0.0, 0.0, 0.0};
    add_viscous_and_stress_terms<T, G>(m, acc.A, B, pr, f, g, mu, tau, acc.g, grad);
    acc.ax += m.xa;
    acc.az += m.za;
    ax[pr.b] += m.xb;
    az[pr.b] += m.zb;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    ax[a] += acc.ax;
    az[a] += acc.az;
    if constexpr (with_stress) add_to(grad[a], acc.g);
  }
};

}  // namespace gs::isph
