#pragma once
// Pair terms of the SPHAM equations (paper Eqs. 1 and 2), with porosity in every term.
// Each returns the share of particle a and of particle b of one pair, so that a pair is evaluated once.
#include "equations/pair_loop.hpp"
#include "equations/tensors.hpp"
#include "equations/term_variants.hpp"

namespace gs {

// The fields of one particle that the pair terms read.
struct Side {
  double u, w, rho, p, m, phi;
};
inline Side load_side(const ParticleSet& ps, std::uint32_t i) {
  return {ps.u[i], ps.w[i], ps.rho[i], ps.p[i], ps.m[i], ps.phi[i]};
}
// The same with the pressure taken from another array (e.g. a hydrostatic split's).
inline Side load_side(const ParticleSet& ps, const double* pressure, std::uint32_t i) {
  return {ps.u[i], ps.w[i], ps.rho[i], pressure[i], ps.m[i], ps.phi[i]};
}

// The reciprocals a pair needs, from a single division.
struct PairFactors {
  double inv_rho2;  // 1 / (rho_a rho_b)
  double inv_phi2;  // 1 / (phi_a phi_b)
  double inv_r2;    // 1 / (|r_ab|^2 + eta^2)
};
inline PairFactors pair_factors(const Side& A, const Side& B, const Pair& pr, double eta2) {
  const double rho2 = A.rho * B.rho, phi2 = A.phi * B.phi, r2 = pr.r2 + eta2;
  const double inv = 1.0 / (rho2 * phi2 * r2);
  return {inv * phi2 * r2, inv * rho2 * r2, inv * rho2 * phi2};
}

struct ScalarShare {
  double a, b;
};
struct VectorShare {
  double xa, za, xb, zb;
};

// Eq. (1): d rho_a/dt = sum_b m_b/(phi_a phi_b) (phi u)_ab . grad_a W_ab.
inline ScalarShare continuity_term(const Side& A, const Side& B, const Pair& pr, const PairFactors& f) {
  const double fu = A.phi * A.u - B.phi * B.u;
  const double fw = A.phi * A.w - B.phi * B.w;
  const double s = (fu * pr.dx + fw * pr.dz) * pr.F * f.inv_phi2;
  return {B.m * s, A.m * s};
}

// Density diffusion of delta-SPH (Molteni & Colagrossi 2009; not in the paper): adds
// delta h c0 lap(rho*) to Eq. (1), with the Laplacian 2 sum_b V_b (rho*_a - rho*_b) F r^2/(r^2 + eta^2)
// and V_b = m_b / (rho_b phi_b). rho* is the density less a linear hydrostatic profile (after
// Fourtakas et al. 2019), so that the diffusion does not act on the hydrostatic stratification.
// dhc = delta h c0.
inline ScalarShare density_diffusion_term(const Side& A, const Side& B, double rsa, double rsb, const Pair& pr,
                                          const PairFactors& f, double dhc) {
  const double va = A.m * B.rho * B.phi * f.inv_rho2 * f.inv_phi2, vb = B.m * A.rho * A.phi * f.inv_rho2 * f.inv_phi2;
  const double k = 2.0 * dhc * (rsa - rsb) * pr.F * pr.r2 * f.inv_r2;
  return {vb * k, -va * k};
}

// Eq. (2), first term: - sum_b m_b/phi_b (P_a + P_b)/(rho_a rho_b) grad_a W_ab.
// (m_b / phi_b = m_b phi_a / (phi_a phi_b).)
// The weight splits as 1/phi_b = (1/phi_a + 1/phi_b)/2 + (1/phi_b - 1/phi_a)/2. The first half conserves
// the pair's momentum; the second pushes a and b the same way and is the pressure force the solid
// skeleton exerts where the porosity changes (P grad phi in the continuum). With SkeletonForce::Vertical
// that second half keeps only its vertical component, which is exact for a horizontally layered bed
// (docs/model-choices.md, "Pressure force of the skeleton"); the vertical forces are those of Eq. (2).
template <SkeletonForce Skeleton = SkeletonForce::AsPrinted>
inline VectorShare pressure_term(const Side& A, const Side& B, const Pair& pr, const PairFactors& f) {
  const double s = (A.p + B.p) * f.inv_rho2 * pr.F * f.inv_phi2;
  if constexpr (Skeleton == SkeletonForce::AsPrinted) {
    const double sa = -B.m * A.phi * s, sb = A.m * B.phi * s;
    return {sa * pr.dx, sa * pr.dz, sb * pr.dx, sb * pr.dz};
  } else {
    const double mean = 0.5 * (A.phi + B.phi) * s, skeleton = -0.5 * (A.phi - B.phi) * s * pr.dz;
    return {-B.m * mean * pr.dx, B.m * (skeleton - mean * pr.dz), A.m * mean * pr.dx, A.m * (skeleton + mean * pr.dz)};
  }
}

// Eq. (2), third term (laminar viscosity):
// sum_b mu m_b/(phi_a phi_b) (r_ab . grad_a W_ab)/(|r_ab|^2 + eta^2) (phi_ab u_ab + 2 (phi u)_ab)/(rho_a rho_b).
// For b the pair swaps: phi_ab u_ab keeps its sign, (phi u)_ab changes it. eta^2 = 0.01 h^2 keeps r -> 0 finite.
inline VectorShare laminar_viscous_term(const Side& A, const Side& B, const Pair& pr, const PairFactors& f, double mu) {
  const double k = mu * pr.F * pr.r2 * f.inv_r2 * f.inv_rho2 * f.inv_phi2;
  const double dphi = A.phi - B.phi;
  const double su = dphi * (A.u - B.u), sw = dphi * (A.w - B.w);
  const double fu = 2.0 * (A.phi * A.u - B.phi * B.u), fw = 2.0 * (A.phi * A.w - B.phi * B.w);
  return {B.m * k * (su + fu), B.m * k * (sw + fw), A.m * k * (su - fu), A.m * k * (sw - fw)};
}

// Eq. (2), fourth term: - sum_b m_b/phi_b grad_a W_ab . (phi_a tau_a + phi_b tau_b)/(rho_a rho_b).
inline VectorShare stress_term(const Side& A, const Side& B, const Stress& ta, const Stress& tb, const Pair& pr,
                               const PairFactors& f) {
  const double sxx = A.phi * ta.xx + B.phi * tb.xx, sxz = A.phi * ta.xz + B.phi * tb.xz,
               szz = A.phi * ta.zz + B.phi * tb.zz;
  const double gx = pr.F * pr.dx, gz = pr.F * pr.dz;
  const double k = f.inv_rho2 * f.inv_phi2;
  const double vx = (gx * sxx + gz * sxz) * k, vz = (gx * sxz + gz * szz) * k;
  return {-B.m * A.phi * vx, -B.m * A.phi * vz, A.m * B.phi * vx, A.m * B.phi * vz};
}

}  // namespace gs
