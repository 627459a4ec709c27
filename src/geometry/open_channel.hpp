#pragma once
// The open channel of the paper's eight cases (Sections 4 and 5, Fig. 1): a flume of length
// 8 H_t_in fed through the porous inflow and drained past the imaginary wall.
//   - The porous layer runs from the rigid bottom z_b = z_t - H_p up to the trough z_t.
//   - The inflow depth is H_t_in = H_p + 1.5 (z_ws - z_t), its porosity phi_in = 0.75.
//   - The inflow velocity U_in = q / (phi_in H_t_in) with q = Q / B_w.
//   - The porosity is phi_in up to X_1 = X_in + H_c and changes linearly into the bed's profile by
//     X_2 = X_in + 4 H_c (H_c = z_ws - z_c).
//   - The outlet lies at X_out = X_in + 8 H_t_in.
//   - The measuring zone runs from X_l = X_in + 4.5 H_t_in to X_r = X_in + 6.5 H_t_in, with its
//     middle X_m.
// X_in = 0.
#include "closures/porous_medium.hpp"
#include "geometry/layouts.hpp"

namespace gs {

struct OpenChannelSpec {
  double z_b = 0.0, z_t = 0.0, z_c = 0.0;  // bottom, roughness trough and crest, m
  double z_ws = 0.0;                       // the experiment's water surface (Table 1), m
  double discharge = 0.0;                  // q = Q / B_w, m^2/s
  double inflow_porosity = 0.75;           // phi_in
  double inflow_depth_factor = 1.5;        // H_t_in = H_p + factor (z_ws - z_t)
  int inflow_layers = 3;
  double transition_start = 1.0, transition_end = 4.0;  // (X_1 - X_in) / H_c and (X_2 - X_in) / H_c
  double length_factor = 8.0;                           // (X_out - X_in) / H_t_in
  double zone_start = 4.5, zone_end = 6.5;              // (X_l - X_in) / H_t_in and (X_r - X_in) / H_t_in
};

// The lengths and the inflow lattice that a spec and a particle spacing give.
struct OpenChannelGeometry {
  double x_in = 0.0, x_1 = 0.0, x_2 = 0.0, x_out = 0.0;
  double x_l = 0.0, x_m = 0.0, x_r = 0.0;
  double inflow_depth = 0.0;     // H_t_in, m
  double inflow_surface = 0.0;   // z_b + H_t_in, m
  double free_flow_depth = 0.0;  // H_c, m
  // The dummies' lattice: `rows` rows at z_b + j row_spacing (j = 1..rows, so that the surface lies
  // half a row above the top one) and columns `column_spacing` apart, l0 / sqrt(phi_in) as near as
  // whole rows allow. The velocity makes the lattice carry q exactly:
  // U_in = q / (phi_in rows row_spacing), within half a row of q / (phi_in H_t_in).
  int rows = 0;
  double row_spacing = 0.0, column_spacing = 0.0;
  double inflow_velocity = 0.0;  // U_in, m/s
};

OpenChannelGeometry open_channel_geometry(const OpenChannelSpec& spec, double l0);

// Particles at the start: the dummies upstream of X_in; fluid at rest up to the inflow surface, on
// the inflow lattice to halfway through the transition and on the bed's rows (spaced l0 / sqrt(phi))
// beyond, up to X_out; the bottom wall from the inlet threshold to past the imaginary wall. Pressure
// is hydrostatic below the inflow surface everywhere. `bed` gives the bed's porosity by elevation.
Layout open_channel_layout(const OpenChannelSpec& spec, const OpenChannelGeometry& geometry, const WallSpec& walls,
                           int outflow_layers, const FluidProperties& fluid, const PorousMedium& bed);

}  // namespace gs
