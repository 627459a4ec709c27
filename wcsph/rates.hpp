#pragma once
// The WCSPH equation group: continuity (Eq. 1) and the pair terms of momentum (Eq. 2) fused
// into one pass over the pairs. With Turbulence::SubParticleStress, the turbulent stress term of Eq. (2)
// is added from a per-particle stress field, and the same sweep sums the velocity gradient
// (velocity_gradient.hpp) from which the closure makes the stress of the next sweep; without it, both
// are compiled out. KernelGradient::Corrected and PressureGradient::Consistent switch to the terms of
// corrected_terms.hpp (options beyond the paper), which read the per-particle correction matrices L
// (kernel_correction.hpp).
#include "equations/viscous_stress_terms.hpp"

namespace gs::wcsph {

// The variants (term_variants.hpp): the turbulence term, the skeleton share of the pressure term
// (sph_terms.hpp, pressure_term), the kernel gradient of the viscous and stress terms and of the velocity
// gradient, the pressure gradient (the consistent one, corrected_pressure_term, has no skeleton share),
// and density diffusion in continuity.
template <Turbulence T = Turbulence::Laminar, SkeletonForce S = SkeletonForce::AsPrinted,
          KernelGradient G = KernelGradient::Plain, PressureGradient P = PressureGradient::Symmetric,
          DensityDiffusion D = DensityDiffusion::Off>
struct Rates {
  static constexpr bool consistent_pressure = P == PressureGradient::Consistent;
  static_assert(!(consistent_pressure && S == SkeletonForce::Vertical),
                "the consistent pressure term has no skeleton share");
  static constexpr bool needs_W = false;
  static constexpr bool with_stress = T == Turbulence::SubParticleStress;
  static constexpr bool density_diffusion = D == DensityDiffusion::Delta;
  static constexpr bool needs_correction = G == KernelGradient::Corrected || consistent_pressure;
  const ParticleSet& ps;
  double* drho;
  double* ax;
  double* az;
  double mu, eta2;
  const Stress* tau = nullptr;       // one per particle, in the paper's sign (see sph_terms.hpp); with_stress only
  VelocityGradient* grad = nullptr;  // one per particle, zeroed before the sweep; with_stress only
  // The pressure the pair terms use: the particles' own, or that less a hydrostatic part which the
  // scheme applies as a body force (Parameters::hydrostatic_split_level).
  const double* pressure = ps.p.data();
  // With DensityDiffusion::Delta, between fluid particles (sph_terms.hpp): delta h c0 and the density
  // it smooths (the scheme passes rho less its hydrostatic part).
  double delta_h_c0 = 0.0;
  const double* diffused_density = ps.rho.data();
  CorrectionView correction{};  // needs_correction only

  struct Acc {
    Side A;
    double drho, ax, az;
    VelocityGradient g;
    CorrectionMatrix L;
    double w;  // the weight of a's consistent pressure form (consistent_pressure)
  };
  Acc begin(std::uint32_t a) const {
    Acc acc{load_side(ps, pressure, a), 0.0, 0.0, 0.0, {0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}, 0.0};
    if constexpr (needs_correction) acc.L = correction.at(a);
    if constexpr (consistent_pressure) acc.w = correction.consistent[a];
    return acc;
  }
  void interact(Acc& acc, const Pair& pr) {
    const Side B = load_side(ps, pressure, pr.b);
    const PairFactors f = pair_factors(acc.A, B, pr, eta2);
    [[maybe_unused]] CorrectedGradients g{};
    if constexpr (needs_correction) g = corrected_gradients(pr, acc.L, correction.at(pr.b));
    ScalarShare c = continuity_term(acc.A, B, pr, f);
    if constexpr (D == DensityDiffusion::Delta) {
      if (ps.kind[pr.a] == Kind::Fluid && ps.kind[pr.b] == Kind::Fluid) {
        const ScalarShare d =
            density_diffusion_term(acc.A, B, diffused_density[pr.a], diffused_density[pr.b], pr, f, delta_h_c0);
        c = {c.a + d.a, c.b + d.b};
      }
    }
    VectorShare m;
    if constexpr (consistent_pressure)
      m = corrected_pressure_term(acc.A, B, pr, f, g, acc.w, correction.consistent[pr.b]);
    else
      m = pressure_term<S>(acc.A, B, pr, f);
    add_viscous_and_stress_terms<T, G>(m, acc.A, B, pr, f, g, mu, tau, acc.g, grad);
    acc.drho += c.a;
    acc.ax += m.xa;
    acc.az += m.za;
    drho[pr.b] += c.b;
    ax[pr.b] += m.xb;
    az[pr.b] += m.zb;
  }
  void finish(std::uint32_t a, const Acc& acc) {
    drho[a] += acc.drho;
    ax[a] += acc.ax;
    az[a] += acc.az;
    if constexpr (with_stress) add_to(grad[a], acc.g);
  }
};

}  // namespace gs::wcsph
