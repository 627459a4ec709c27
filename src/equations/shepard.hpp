#pragma once
// Shepard density filter (paper Section 5: every 30 steps): for every fluid particle a,
//   rho_a <- sum_b (m_b/phi_b) W_ab / sum_b (m_b/(rho_b phi_b)) W_ab,
// the kernel average of density with particle volumes V_b = m_b/(rho_b phi_b), normalised so that a
// truncated support (free surface) does not bias it. Sums run over fluid and inflow particles (fluid_like),
// a itself included.
#include <vector>

#include "equations/pair_loop.hpp"

namespace gs {

class ShepardFilter {
 public:
  template <class Kernel>
  void apply(const NeighbourList& nl, ParticleSet& ps, const Domain& domain, const Kernel& kernel);

 private:
  std::vector<double> num_, den_;
};

namespace detail {
struct ShepardSums {
  static constexpr bool needs_W = true;
  const ParticleSet& ps;
  double* num;
  double* den;
  struct Acc {
    double num, den;
  };
  Acc begin(std::uint32_t) const { return {0.0, 0.0}; }
  void interact(Acc& acc, const Pair& pr) {
    if (!fluid_like(ps.kind[pr.a]) || !fluid_like(ps.kind[pr.b])) return;
    const double vb = ps.m[pr.b] / ps.phi[pr.b], va = ps.m[pr.a] / ps.phi[pr.a];
    acc.num += vb * pr.W;
    acc.den += vb / ps.rho[pr.b] * pr.W;
    num[pr.b] += va * pr.W;
    den[pr.b] += va / ps.rho[pr.a] * pr.W;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    num[a] += acc.num;
    den[a] += acc.den;
  }
};
}  // namespace detail

template <class Kernel>
void ShepardFilter::apply(const NeighbourList& nl, ParticleSet& ps, const Domain& domain, const Kernel& kernel) {
  const std::size_t n = ps.size();
  num_.assign(n, 0.0);
  den_.assign(n, 0.0);
  detail::ShepardSums sums{ps, num_.data(), den_.data()};
  for_each_pair(nl, ps, domain, kernel, sums);
  const double w0 = kernel.W(0.0);
  const std::vector<double>& scale = nl.smoothing_scale();  // W(0) scales as 1/h^2
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    if (ps.kind[a] != Kind::Fluid) continue;
    const double va = ps.m[a] / ps.phi[a];
    const double wa = scale.empty() ? w0 : w0 / (scale[a] * scale[a]);
    ps.rho[a] = (num_[a] + va * wa) / (den_[a] + va / ps.rho[a] * wa);
  }
}

}  // namespace gs
