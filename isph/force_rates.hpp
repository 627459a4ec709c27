#pragma once
// The ISPH prediction group: Eq. (2) without its pressure term, in one pass over the pairs (the
// laminar viscous term, and with WithStress the turbulent stress term and the velocity gradient for
// the closure). The pressure comes from the projection on the mesh instead.
#include "equations/velocity_gradient.hpp"

namespace gs::isph {

template <bool WithStress = false>
struct ForceRates {
  static constexpr bool needs_W = false;
  static constexpr bool with_stress = WithStress;
  const ParticleSet& ps;
  double* ax;
  double* az;
  double mu, eta2;
  const Stress* tau = nullptr;       // WithStress only
  VelocityGradient* grad = nullptr;  // zeroed before the sweep; WithStress only

  struct Acc {
    Side A;
    double ax, az;
    VelocityGradient g;
  };
  Acc begin(std::uint32_t a) const { return {load_side(ps, a), 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}}; }
  void interact(Acc& acc, const Pair& pr) {
    const Side B = load_side(ps, pr.b);
    const PairFactors f = pair_factors(acc.A, B, pr, eta2);
    VectorShare m = laminar_viscous_term(acc.A, B, pr, f, mu);
    if constexpr (WithStress) {
      const VectorShare t = stress_term(acc.A, B, tau[pr.a], tau[pr.b], pr, f);
      m = {m.xa + t.xa, m.za + t.za, m.xb + t.xb, m.zb + t.zb};
      add_velocity_gradient(acc.A, B, pr, acc.g, grad[pr.b]);
    }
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
