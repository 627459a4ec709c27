#pragma once
// The SPH velocity gradient the turbulence closure reads (Section 3.3):
//   grad u_a = sum_b V_b (u_b - u_a) (x) grad_a W_ab,  V_b = m_b / (rho_b phi_b).
// One pair adds V_b (u_b - u_a) grad_a W to a and V_a (u_a - u_b) grad_b W = V_a (u_b - u_a) grad_a W to b.
#include "closures/turbulence.hpp"
#include "equations/sph_terms.hpp"

namespace gs {

inline void add_velocity_gradient(const Side& A, const Side& B, const Pair& pr, VelocityGradient& ga,
                                  VelocityGradient& gb) {
  const double du = B.u - A.u, dw = B.w - A.w, gx = pr.F * pr.dx, gz = pr.F * pr.dz;
  const double va = A.m / (A.rho * A.phi), vb = B.m / (B.rho * B.phi);
  ga.dudx += vb * du * gx;
  ga.dudz += vb * du * gz;
  ga.dwdx += vb * dw * gx;
  ga.dwdz += vb * dw * gz;
  gb.dudx += va * du * gx;
  gb.dudz += va * du * gz;
  gb.dwdx += va * dw * gx;
  gb.dwdz += va * dw * gz;
}

inline void add_to(VelocityGradient& g, const VelocityGradient& d) {
  g.dudx += d.dudx;
  g.dudz += d.dudz;
  g.dwdx += d.dwdx;
  g.dwdz += d.dwdz;
}

}  // namespace gs
