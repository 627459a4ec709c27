#pragma once
// The 1D column model: the steady, uniform, double-averaged streamwise momentum balance that the SPH
// model must reach in a uniform channel,
//   d/dz [ phi (nu0 + l_m^2 |du/dz|) du/dz ] + phi (g S0 - A(u, z)) = 0,   A = (K_v + K_d |u|) u (Eq. 6),
// with u = 0 at the rigid bottom z_b and no stress at the water surface z_ws, using the same
// porosity, drag and mixing-length code as the particles.
//
// Finite volumes on a uniform grid of cells between z_b and z_ws, solved by Newton's method (a
// tridiagonal system per iteration) until the velocity changes by less than 1e-12 relatively.
#include <vector>

#include "closures/bed_closures.hpp"

namespace gs {

struct ColumnInput {
  const BedClosures* bed;
  double z_ws;                   // water surface, m
  double nu0 = 1e-6;             // m^2/s
  double force = 9.81 * 0.0027;  // downstream body force per unit mass, g S0 (+ any extra), m/s^2
  double rho = 1000.0;
  int cells = 800;
  double l0 = 0.005;  // Smagorinsky filter width (the SPH particle spacing), m
};

// Cell-centred profiles. du/dz and the stress are the means of the two face values the solver
// balances, so that in the free flow the stress is exactly rho g S0 (z_ws - z).
struct ColumnProfile {
  std::vector<double> z, u, dudz, phi, mixing_length;
  std::vector<double> stress;  // modelled shear stress rho (nu0 + nu_t) du/dz (intrinsic: the face flux / phi), Pa
  double discharge = 0.0;      // q = integral of phi u dz, m^2/s
  double z_ws = 0.0;
  int iterations = 0;
  bool converged = false;
};

ColumnProfile solve_column(const ColumnInput& in);

// The water surface that carries discharge q (m^2/s), by bisection between just above the crest and
// z_c + 5 m; std::invalid_argument if q lies outside what that range carries.
ColumnProfile solve_column_for_discharge(ColumnInput in, double q);

// u(z) of a column profile, linear between cell centres, zero at the bottom, constant above the top.
double interpolate_profile(const ColumnProfile& p, double z);

}  // namespace gs
