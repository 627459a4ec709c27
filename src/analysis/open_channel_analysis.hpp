#pragma once
// The analysis of an open-channel run (paper Sections 5.1 and 5.3-5.5), from its snapshots:
//   - a fixed grid over the measuring zone X_l..X_r (analysis.grid_spacing) with the particle
//     quantities averaged at its nodes (grid_average.hpp);
//   - per snapshot at X_m: the water depth z_ws - z_b, the discharge q (the integral of the smoothed
//     flux sum_b (m_b / rho_b) u_b W over the column, which counts the mass carried whatever the
//     particles' nominal volumes add up to) and the depth-averaged velocity q / (z_ws - z_b);
//   - the time-mean surface's fall over the zone, against the bed slope, and the depth against the
//     column model's normal depth for the run's discharge and, when the run is one of the paper's tests
//     (paper_cases.hpp), the experiment's (the paper's test of the wall height H_ow, Section 5.1);
//   - steadiness: the means of depth and depth-averaged velocity at X_m over consecutive 5 s blocks
//     changing by less than 2 % from some time on (reported as that time), with the outlet wall settled
//     (outlet_wall.hpp); uniformity: the depth-averaged time-mean velocity at X_l, X_m and X_r within 2 %
//     of their mean;
//   - time-averaged profiles at X_m over the window: u, du/dz, the resolved shear stress
//     -rho <u' w'> (u', w' the deviations at the node from its time mean), the modelled one and their
//     sum; u at X_l and X_r;
//   - the log law (Eq. 9) above z_c and the sigmoid (Eq. 10) in the roughness layer, and beside it the
//     sigmoid with X + X^3 in place of X (Section 5.3) (profile_fits.hpp);
//   - RMSE of u and du/dz in the roughness layer (z_a <= z <= z_c) and the free flow (z > z_c)
//     against a reference profile (Table 3);
//   - noise: the RMS deviation of particle pressure from the hydrostatic pressure of the time-averaged
//     surface, rho |g_z| (z_ws(x) - z), over rho |g_z| (z_ws - z_b), and the RMS of particle u about the
//     zone's time-averaged profile u(z), over u_* = sqrt(g_x (z_ws - z_c)); both over fluid particles
//     in the zone and the window.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/outlet_wall.hpp"
#include "analysis/profile_fits.hpp"

namespace gs {

struct ReferenceProfile {
  std::string name;                // where it comes from, for the summary
  std::vector<double> z, u, dudz;  // dudz: the reference's own, or its smoothed gradient
};

// A measured profile: CSV with columns z [m], u [m/s] and optionally dudz [1/s]; without dudz the
// gradient is taken by three-point differences and smoothed by a three-point moving average, as the
// paper smooths the experimental gradients. Lines starting with # are comments; the first other line
// is the header.
ReferenceProfile read_reference_profile(const std::filesystem::path& csv);

struct OpenChannelAnalysisOptions {
  double window_start = -1.0, window_end = -1.0;  // s; negative: the case's
  std::string reference_csv;                      // empty: the column model at the run's own depth
};

struct OpenChannelAnalysis {
  // The run and the zone.
  std::string case_name, scheme;
  double l0 = 0.0, window_start = 0.0, window_end = 0.0;
  int snapshots = 0;  // in the window
  double x_in = 0.0, x_1 = 0.0, x_2 = 0.0, x_out = 0.0, x_l = 0.0, x_m = 0.0, x_r = 0.0;
  double z_b = 0.0, z_t = 0.0, z_c = 0.0, z_a = 0.0, z_ws = 0.0, grid_spacing = 0.0;
  // Steadiness (of the flow's series, and with the outlet wall settled) and uniformity.
  bool flow_steady = false, steady = false;
  double steady_from = -1.0, depth_change = 0.0, velocity_change = 0.0;  // changes: the last block's
  double ubar_x_l = 0.0, ubar_x_m = 0.0, ubar_x_r = 0.0, uniformity = 0.0;
  bool uniform = false;
  // Flow.
  double depth = 0.0, discharge_x_m = 0.0, discharge_in = 0.0, discharge_error = 0.0, wall_height = 0.0;
  double u_star = 0.0;
  OutletWall outlet;
  // The paper's test this run is (Table 1's id; empty when its inputs are none of them), and the column
  // model's normal depth for the run's discharge (NaN when the column model carries it at no depth).
  std::string paper_test;
  double column_depth = 0.0;
  // The paper's test of H_ow (Section 5.1): the surface parallel to the bed and the depth near the
  // experiment's. In the model's frame the bed is level (gravity is tilted by S0), so a surface parallel to
  // the bed is level: surface_fall is the time-mean z_ws(X_l) - z_ws(X_r), surface_slope that over
  // X_r - X_l, to be read against bed_slope S0.
  double experiment_depth = 0.0;  // Table 1's z_ws - z_b of the paper's test; NaN for a run that is none
  double case_depth = 0.0;        // the case's flow.water_surface - z_b
  double surface_fall = 0.0, surface_slope = 0.0, bed_slope = 0.0;
  // Fits and errors (ok false when the fit could not be made; message says why).
  LogLawFit log_law;
  bool log_law_ok = false;
  SigmoidFit sigmoid, sigmoid_cubic;  // Eq. (10), and with X + X^3 in place of X (Section 5.3)
  bool sigmoid_ok = false, sigmoid_cubic_ok = false;
  std::string fit_message;
  std::string reference;
  bool reference_is_column_model = false;
  double rmse_u_roughness = 0.0, rmse_dudz_roughness = 0.0, rmse_u_free = 0.0, rmse_dudz_free = 0.0;
  // Noise.
  double pressure_noise = 0.0, velocity_scatter = 0.0;
  // Series per snapshot (all snapshots).
  std::vector<double> time, depth_series, ubar_series, discharge_series, surface_x_l, surface_x_r;
  // Time-averaged profiles at X_m (NaN where undefined).
  std::vector<double> z, u, dudz, resolved, modelled, total, u_x_l, u_x_r, phi, u_reference, dudz_reference;
};

OpenChannelAnalysis analyse_open_channel(const std::filesystem::path& run, const OpenChannelAnalysisOptions& options);

// Writes run/analysis/summary.toml, profiles.csv and series.csv.
void write_open_channel_analysis(const std::filesystem::path& run, const OpenChannelAnalysis& a);

// A few lines for the terminal.
std::string describe(const OpenChannelAnalysis& a);

}  // namespace gs
