#pragma once
// The pair terms of Eq. (2) and the closure's velocity gradient with the corrected kernel gradient of
// Khayyer, Gotoh & Shao (2008) (kernel_correction.hpp), and the Taylor-series-consistent pressure
// gradient; options beyond the paper (docs/model-choices.md). Each is its counterpart in
// sph_terms.hpp or velocity_gradient.hpp with grad_a W_ab replaced by L_a grad_a W_ab in a's share and
// grad_b W_ba by L_b grad_b W_ba in b's. The shares of a pair then no longer cancel: the terms trade
// exact conservation of linear momentum for first-order consistency.
#include "closures/turbulence.hpp"
#include "equations/kernel_correction.hpp"
#include "equations/sph_terms.hpp"

namespace gs {

// Eq. (2), third term, with r_ab . L_a grad_a W_ab for a and r_ba . L_b grad_b W_ba = r_ab . (bx, bz) for b.
inline VectorShare laminar_viscous_term(const Side& A, const Side& B, const Pair& pr, const PairFactors& f, double mu,
                                        const CorrectedGradients& g) {
  const double k = mu * f.inv_r2 * f.inv_rho2 * f.inv_phi2;
  const double ka = k * (pr.dx * g.ax + pr.dz * g.az), kb = k * (pr.dx * g.bx + pr.dz * g.bz);
  const double dphi = A.phi - B.phi;
  const double su = dphi * (A.u - B.u), sw = dphi * (A.w - B.w);
  const double fu = 2.0 * (A.phi * A.u - B.phi * B.u), fw = 2.0 * (A.phi * A.w - B.phi * B.w);
  return {B.m * ka * (su + fu), B.m * ka * (sw + fw), A.m * kb * (su - fu), A.m * kb * (sw - fw)};
}

// Eq. (2), fourth term: - sum_b m_b/phi_b (L_a grad_a W_ab) . (phi_a tau_a + phi_b tau_b)/(rho_a rho_b).
inline VectorShare stress_term(const Side& A, const Side& B, const Stress& ta, const Stress& tb, const PairFactors& f,
                               const CorrectedGradients& g) {
  const double sxx = A.phi * ta.xx + B.phi * tb.xx, sxz = A.phi * ta.xz + B.phi * tb.xz,
               szz = A.phi * ta.zz + B.phi * tb.zz;
  const double k = f.inv_rho2 * f.inv_phi2;
  const double ca = -B.m * A.phi * k, cb = A.m * B.phi * k;
  return {ca * (g.ax * sxx + g.az * sxz), ca * (g.ax * sxz + g.az * szz), cb * (g.bx * sxx + g.bz * sxz),
          cb * (g.bx * sxz + g.bz * szz)};
}

// The closure's velocity gradient, grad u_a = sum_b V_b (u_b - u_a) (x) L_a grad_a W_ab: exact for a
// linear velocity field wherever L_a is not the fallback.
inline void add_velocity_gradient(const Side& A, const Side& B, const CorrectedGradients& g, VelocityGradient& ga,
                                  VelocityGradient& gb) {
  const double du = B.u - A.u, dw = B.w - A.w;
  const double va = A.m / (A.rho * A.phi), vb = B.m / (B.rho * B.phi);
  ga.dudx += vb * du * g.ax;
  ga.dudz += vb * du * g.az;
  ga.dwdx += vb * dw * g.ax;
  ga.dwdz += vb * dw * g.az;
  gb.dudx += va * du * g.bx;
  gb.dudz += va * du * g.bz;
  gb.dwdx += va * dw * g.bx;
  gb.dwdz += va * dw * g.bz;
}

// The Taylor-series-consistent pressure gradient (the remedy the paper's Section 3 names, after Khayyer
// et al. 2017b): -(1/rho_a) grad P_a with grad P_a = sum_b V_b (P_b - P_a) L_a grad_a W_ab and
// V_b = m_b / (rho_b phi_b), so that V_b / rho_a = m_b phi_a / (rho_a rho_b phi_a phi_b) as in Eq. (2)'s
// first term. Eq. (2)'s form tends to the same -(1/rho_a) grad P, but carries the zeroth-order error
// 2 P_a sum_b V_b grad_a W_ab, which this form has not (nor a skeleton share to split). Exact for linear P,
// not momentum-conserving.
// Its self term -P_a sum_b V_b L_a grad_a W_ab destabilises a particle whose support is truncated or
// disordered: moving along S_a = sum_b V_b grad_a W_ab lowers its density (Eq. 1) and P_a, which pushes it
// further, at a rate of about c0 |S_a| (Eq. 2's +P_a term restores it instead). Each share is therefore the
// blend (1 - w) Eq. (2) + w consistent with the weight w of its own particle (kernel_correction.hpp): 1 on a
// regular support, falling to 0 as S grows (a free surface, disorder), so that the force stays continuous as
// a particle's neighbourhood changes. wa, wb are the weights of a and b.
inline VectorShare corrected_pressure_term(const Side& A, const Side& B, const Pair& pr, const PairFactors& f,
                                           const CorrectedGradients& g, double wa, double wb) {
  const double k = f.inv_rho2 * f.inv_phi2, gx = pr.F * pr.dx, gz = pr.F * pr.dz;
  const double sum = A.p + B.p, diff = B.p - A.p;
  const double ca = -B.m * A.phi * k, cb = A.m * B.phi * k;
  const double sa = ca * (1.0 - wa) * sum, da = ca * wa * diff, sb = cb * (1.0 - wb) * sum, db = -cb * wb * diff;
  return {sa * gx + da * g.ax, sa * gz + da * g.az, sb * gx + db * g.bx, sb * gz + db * g.bz};
}

}  // namespace gs
