#pragma once
// Velocity-profile analysis of Kazemi et al. (2020), Sections 5.4-5.5: the log law above the roughness
// crest (Eq. 9, Table 4), the sigmoid in the roughness layer (Eq. 10, Table 5), layer RMSE (Table 3),
// smoothing and gradients of measured profiles, and the mean relative error with its convergence rate
// (Fig. 16).
//
// A profile is a pair of spans z[] (strictly ascending) and values[] of the same size. Every function
// throws std::invalid_argument when a profile is too short, its sizes differ or z is not ascending.
#include <limits>
#include <span>
#include <vector>

namespace gs {

struct LogLawFit {
  double z_d = 0.0;           // zero-plane displacement
  double u_star = 0.0;        // shear velocity
  double r2 = 0.0;            // coefficient of determination over the fitted points
  double relative_z_d = 0.0;  // (z_d - z_t) / (z_c - z_t), Table 4's column
  int points = 0;             // fitted points: z_c < z <= z_max
};

// Eq. (9) with z_R = z_c and u_R = u_c (u linearly interpolated at z_c):
//   u = u_c + (u_* / kappa) ln((z - z_d) / (z_c - z_d)),
// fitted to the points with z_c < z <= z_max (at least three). z_d = z_t + k step, k = 0, 1, ... while
// z_d < z_c; for each z_d, u_* is the least-squares slope through the origin of u - u_c against
// ln((z - z_d) / (z_c - z_d)) / kappa, and R^2 = 1 - SS_res / SS_tot. Returns the z_d with the highest R^2
// (the lowest such z_d on ties). z_c must lie within the profile.
LogLawFit fit_log_law(std::span<const double> z, std::span<const double> u, double z_t, double z_c,
                      double z_max = std::numeric_limits<double>::infinity(), double kappa = 0.41, double step = 1e-3);

// The sigmoid's argument: X itself (Eq. 10), or X + X^3, which Section 5.3 proposes so that the fitted
// curve keeps a longer linear middle part (its third derivative at X = 0 cancels).
enum class SigmoidArgument { Linear, Cubic };

// g(X): X, or X + X^3.
double sigmoid_argument(SigmoidArgument form, double x);

struct SigmoidFit {
  SigmoidArgument form = SigmoidArgument::Linear;
  double alpha = 0.0, beta = 0.0;
  double r2_lower = 0.0;  // z_t <= z <= z_a, with that part's own mean; NaN if it has under two distinct values
  double r2_upper = 0.0;  // z_a < z <= z_c, likewise
  double r2 = 0.0;        // all fitted points z_t <= z <= z_c
};

// Eq. (10): Y = alpha / (1 + exp(-beta g(X))), Y = u / u_*, X = (z - z_a) / Delta_s, Delta_s = z_c - z_t,
// z_a = z_t + Delta_s / 2; alpha and beta by Levenberg-Marquardt least squares on Y over the points with
// z_t <= z <= z_c (at least three). u_star is given (e.g. from fit_log_law). Starts from beta = 4 (mean dY/dX) / Y(top
// point), alpha its linear least-squares amplitude; throws std::runtime_error if the iteration does not converge.
// g(X) = X is the paper's Eq. (10); g(X) = X + X^3 its proposed variant (`form`).
SigmoidFit fit_sigmoid(std::span<const double> z, std::span<const double> u, double z_t, double z_c, double u_star,
                       SigmoidArgument form = SigmoidArgument::Linear);

struct SigmoidValue {
  double u = 0.0;     // u_* alpha / (1 + e^{-beta g})
  double dudz = 0.0;  // u_* alpha beta g'(X) e^{-beta g} / (1 + e^{-beta g})^2 / Delta_s
};

// Eq. (10) (or its variant) and its z-derivative at height z, for plotting a fit against a profile.
SigmoidValue sigmoid_profile(double z, double alpha, double beta, double z_t, double z_c, double u_star,
                             SigmoidArgument form = SigmoidArgument::Linear);

struct ProfileError {
  double value = 0.0;
  int points = 0;  // reference points used
};

// RMSE of a model profile against a reference in the layer z_lo <= z <= z_hi (Table 3):
//   sqrt(mean over reference points of (u_m(z_r) - u_r)^2),
// u_m linearly interpolated at each reference point; reference points outside the model's z range are
// skipped. Both bounds are inclusive: for the free flow z > z_c pass z_lo = std::nextafter(z_c, inf).
// Throws if no reference point is used.
ProfileError layer_rmse(std::span<const double> z_model, std::span<const double> model, std::span<const double> z_ref,
                        std::span<const double> ref, double z_lo, double z_hi);

// Three-point moving average (the paper's smoothing of experimental gradients):
//   s_i = (v_{i-1} + v_i + v_{i+1}) / 3 for interior i, by index (not weighted by z spacing).
// The two end values are kept as they are: a two-point mean there would belong to the midpoint and shift
// the end of the profile. Sequences shorter than three are returned unchanged.
std::vector<double> moving_average_3(std::span<const double> values);

// du/dz on a non-uniform z by three-point Lagrange differences (exact for quadratics), with h_- = z_i - z_{i-1},
// h_+ = z_{i+1} - z_i:
//   interior: du/dz = -h_+ / (h_- (h_- + h_+)) u_{i-1} + (h_+ - h_-) / (h_- h_+) u_i + h_- / (h_+ (h_- + h_+)) u_{i+1};
//   ends: the one-sided three-point formulas; two points: the two-point difference.
std::vector<double> profile_gradient(std::span<const double> z, std::span<const double> u);

// Mean relative error of a model profile against a reference (Section 5.4, after Wang et al. 2019):
//   Er = mean over reference points of |u_m(z_r) - u_r| / |u_r|,
// u_m linearly interpolated; reference points outside the model's z range, and those with
// |u_r| <= tiny max|u_r|, are skipped. Throws if no reference point is used.
ProfileError mean_relative_error(std::span<const double> z_model, std::span<const double> model,
                                 std::span<const double> z_ref, std::span<const double> ref, double tiny = 1e-6);

// Convergence rate (Fig. 16): the least-squares slope of log(Er) against log(l0) over pairs (l0[i], er[i]),
// all positive, at least two distinct l0.
double convergence_rate(std::span<const double> l0, std::span<const double> er);

}  // namespace gs
