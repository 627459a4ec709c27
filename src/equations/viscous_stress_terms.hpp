#pragma once
// The viscous part of Eq. (2) for one pair, as both schemes' equation groups add it: the laminar
// viscous term, and with Turbulence::SubParticleStress the turbulent stress term and the pair's share of
// the velocity gradient that the closure reads. With KernelGradient::Corrected every term uses the
// corrected kernel gradients g (corrected_terms.hpp, an option) instead of grad W.
#include "equations/corrected_terms.hpp"
#include "equations/velocity_gradient.hpp"

namespace gs {

// Adds the terms to m, the laminar one first (the order of the sums is part of a run's numbers).
template <Turbulence T, KernelGradient G>
inline void add_viscous_and_stress_terms(VectorShare& m, const Side& A, const Side& B, const Pair& pr,
                                         const PairFactors& f, [[maybe_unused]] const CorrectedGradients& g, double mu,
                                         [[maybe_unused]] const Stress* tau, [[maybe_unused]] VelocityGradient& grad_a,
                                         [[maybe_unused]] VelocityGradient* grad) {
  VectorShare v;
  if constexpr (G == KernelGradient::Corrected)
    v = laminar_viscous_term(A, B, pr, f, mu, g);
  else
    v = laminar_viscous_term(A, B, pr, f, mu);
  m = {m.xa + v.xa, m.za + v.za, m.xb + v.xb, m.zb + v.zb};
  if constexpr (T == Turbulence::SubParticleStress) {
    VectorShare t;
    if constexpr (G == KernelGradient::Corrected) {
      t = stress_term(A, B, tau[pr.a], tau[pr.b], f, g);
      add_velocity_gradient(A, B, g, grad_a, grad[pr.b]);
    } else {
      t = stress_term(A, B, tau[pr.a], tau[pr.b], pr, f);
      add_velocity_gradient(A, B, pr, grad_a, grad[pr.b]);
    }
    m = {m.xa + t.xa, m.za + t.za, m.xb + t.xb, m.zb + t.zb};
  }
}

}  // namespace gs
