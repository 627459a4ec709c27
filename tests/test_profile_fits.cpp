// Velocity-profile analysis of Kazemi et al. (2020), Sections 5.4-5.5, on synthetic profiles with known
// answers: log-law z_d and u_* (Eq. 9), sigmoid alpha and beta (Eq. 10), layer RMSE, smoothing, gradients,
// mean relative error and convergence rate.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/profile_fits.hpp"

namespace gs {
namespace {

// Bed B1 of Table 1.
constexpr double kTrough = 0.0366, kCrest = 0.0876;
constexpr double kKappa = 0.41;

// Eq. (9) profile: a few roughness-layer points (ignored by the fit), z_c itself, then every 5 mm above z_c.
struct Profile {
  std::vector<double> z, u;
};

constexpr double kZd = kTrough + 0.035, kUStar = 0.04, kUc = 0.3;

double log_law(double z) { return kUc + kUStar / kKappa * std::log((z - kZd) / (kCrest - kZd)); }

Profile log_profile(int above, double noise = 0.0) {
  Profile p{{0.05, 0.07, kCrest}, {0.1, 0.2, kUc}};
  for (int k = 1; k <= above; ++k) {
    const double z = kCrest + 0.005 * k;
    p.z.push_back(z);
    p.u.push_back(log_law(z) + noise * std::sin(1.7 * k + 0.3));
  }
  return p;
}

// Eq. (10) profile every 3 mm over the roughness layer z_t <= z <= z_c (18 points).
constexpr double kAlpha = 12.0, kBeta = 6.0;

Profile sigmoid_samples(double alpha, double beta, SigmoidArgument form = SigmoidArgument::Linear) {
  Profile p;
  for (int k = 0; k <= 17; ++k) {
    const double z = kTrough + 0.003 * k;
    p.z.push_back(z);
    p.u.push_back(sigmoid_profile(z, alpha, beta, kTrough, kCrest, kUStar, form).u);
  }
  return p;
}

TEST(LogLawFit, RecoversZdAndShearVelocityOfExactProfile) {
  const Profile p = log_profile(25);
  const LogLawFit fit = fit_log_law(p.z, p.u, kTrough, kCrest);
  EXPECT_NEAR(fit.z_d, kZd, 1e-9);
  EXPECT_NEAR(fit.u_star, kUStar, 1e-9);
  EXPECT_GT(fit.r2, 1.0 - 1e-12);
  EXPECT_EQ(fit.points, 25);
}

TEST(LogLawFit, ReportsZdRelativeToRoughnessLayer) {
  const Profile p = log_profile(25);
  EXPECT_NEAR(fit_log_law(p.z, p.u, kTrough, kCrest).relative_z_d, 0.035 / (kCrest - kTrough), 1e-9);
}

TEST(LogLawFit, FindsZdWithinTwoMillimetresOfNoisyProfile) {
  const Profile p = log_profile(25, 5e-3);  // +-5 mm/s on a 0.2 m/s rise: R^2 near 0.995, as in Table 4
  const LogLawFit fit = fit_log_law(p.z, p.u, kTrough, kCrest);
  EXPECT_NEAR(fit.z_d, kZd, 2e-3);
  EXPECT_NEAR(fit.u_star, kUStar, 0.1 * kUStar);
  EXPECT_LT(fit.r2, 1.0);
  EXPECT_GT(fit.r2, 0.99);
}

TEST(LogLawFit, IgnoresPointsAboveZMax) {
  Profile p = log_profile(20);
  const double z_max = p.z.back();
  for (int k = 1; k <= 4; ++k) {  // a "surface" layer far off the log law
    p.z.push_back(z_max + 0.005 * k);
    p.u.push_back(0.0);
  }
  const LogLawFit fit = fit_log_law(p.z, p.u, kTrough, kCrest, z_max);
  EXPECT_NEAR(fit.z_d, kZd, 1e-9);
  EXPECT_NEAR(fit.u_star, kUStar, 1e-9);
  EXPECT_EQ(fit.points, 20);
}

TEST(LogLawFit, ThrowsWithFewerThanThreePointsAboveCrest) {
  const Profile p = log_profile(2);
  EXPECT_THROW(fit_log_law(p.z, p.u, kTrough, kCrest), std::invalid_argument);
  const Profile q = log_profile(10);
  EXPECT_THROW(fit_log_law(q.z, q.u, kTrough, kCrest, kCrest + 0.011), std::invalid_argument);
}

TEST(SigmoidFit, RecoversAlphaAndBetaOfExactProfile) {
  const Profile p = sigmoid_samples(kAlpha, kBeta);
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar);
  EXPECT_NEAR(fit.alpha, kAlpha, 1e-6);
  EXPECT_NEAR(fit.beta, kBeta, 1e-6);
}

TEST(SigmoidFit, ExactProfileHasUnitR2InBothParts) {
  const Profile p = sigmoid_samples(kAlpha, kBeta);
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar);
  EXPECT_GT(fit.r2_lower, 1.0 - 1e-10);
  EXPECT_GT(fit.r2_upper, 1.0 - 1e-10);
  EXPECT_GT(fit.r2, 1.0 - 1e-10);
}

TEST(SigmoidFit, ConvergesForSteepProfile) {
  const Profile p = sigmoid_samples(8.0, 20.0);  // nearly a step: the mean-slope start underestimates beta
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar);
  EXPECT_NEAR(fit.alpha, 8.0, 1e-6);
  EXPECT_NEAR(fit.beta, 20.0, 1e-6);
}

TEST(SigmoidFit, IgnoresPointsOutsideRoughnessLayer) {
  Profile p = sigmoid_samples(kAlpha, kBeta);
  p.z.insert(p.z.begin(), {kTrough - 0.01, kTrough - 0.005});
  p.u.insert(p.u.begin(), {5.0, -5.0});
  p.z.insert(p.z.end(), {kCrest + 0.005, kCrest + 0.01});
  p.u.insert(p.u.end(), {0.0, 9.0});
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar);
  EXPECT_NEAR(fit.alpha, kAlpha, 1e-6);
  EXPECT_NEAR(fit.beta, kBeta, 1e-6);
}

TEST(SigmoidFit, PartR2UsesEachPartsOwnMean) {
  Profile p = sigmoid_samples(kAlpha, kBeta);
  for (std::size_t i = 0; i < p.u.size(); ++i) p.u[i] += 0.005 * std::sin(2.3 * i);
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar);
  const double z_a = 0.5 * (kTrough + kCrest);
  for (const bool lower : {true, false}) {
    std::vector<double> obs, pred;
    for (std::size_t i = 0; i < p.z.size(); ++i) {
      if ((p.z[i] <= z_a) != lower) continue;
      obs.push_back(p.u[i]);
      pred.push_back(sigmoid_profile(p.z[i], fit.alpha, fit.beta, kTrough, kCrest, kUStar).u);
    }
    double mean = 0.0, ss_res = 0.0, ss_tot = 0.0;
    for (double o : obs) mean += o / obs.size();
    for (std::size_t i = 0; i < obs.size(); ++i) {
      ss_res += (obs[i] - pred[i]) * (obs[i] - pred[i]);
      ss_tot += (obs[i] - mean) * (obs[i] - mean);
    }
    EXPECT_NEAR(lower ? fit.r2_lower : fit.r2_upper, 1.0 - ss_res / ss_tot, 1e-12) << (lower ? "lower" : "upper");
  }
}

TEST(SigmoidFit, ThrowsWithFewerThanThreePointsInRoughnessLayer) {
  const std::vector<double> z{kTrough - 0.01, kTrough + 0.01, kCrest - 0.01, kCrest + 0.01};
  const std::vector<double> u{0.0, 0.1, 0.4, 0.6};
  EXPECT_THROW(fit_sigmoid(z, u, kTrough, kCrest, kUStar), std::invalid_argument);
}

TEST(SigmoidProfile, IsHalfAmplitudeAtRoughnessLayerCentre) {
  const SigmoidValue v = sigmoid_profile(0.5 * (kTrough + kCrest), kAlpha, kBeta, kTrough, kCrest, kUStar);
  EXPECT_NEAR(v.u, 0.5 * kUStar * kAlpha, 1e-15);
  EXPECT_NEAR(v.dudz, kUStar * kAlpha * kBeta / 4.0 / (kCrest - kTrough), 1e-12);
}

TEST(SigmoidProfile, SlopeIsDerivativeOfValue) {
  constexpr double h = 1e-6;
  for (double z = kTrough; z <= kCrest; z += 0.005) {
    const double u_plus = sigmoid_profile(z + h, kAlpha, kBeta, kTrough, kCrest, kUStar).u;
    const double u_minus = sigmoid_profile(z - h, kAlpha, kBeta, kTrough, kCrest, kUStar).u;
    EXPECT_NEAR(sigmoid_profile(z, kAlpha, kBeta, kTrough, kCrest, kUStar).dudz, (u_plus - u_minus) / (2 * h), 1e-6)
        << "z = " << z;
  }
}

// A linear reference every 10 mm from 0 to 0.2 m.
Profile linear_reference() {
  Profile p;
  for (int k = 0; k <= 20; ++k) {
    p.z.push_back(0.01 * k);
    p.u.push_back(0.1 + 2.0 * p.z.back());
  }
  return p;
}

TEST(LayerRmse, OfProfileShiftedByConstantIsTheShift) {
  const Profile ref = linear_reference();
  Profile model;  // on a finer grid: interpolated at the reference points
  for (int k = 0; k <= 80; ++k) {
    model.z.push_back(0.0025 * k);
    model.u.push_back(0.1 + 2.0 * model.z.back() + 0.03);
  }
  const ProfileError e = layer_rmse(model.z, model.u, ref.z, ref.u, 0.045, 0.155);
  EXPECT_NEAR(e.value, 0.03, 1e-12);
  EXPECT_EQ(e.points, 11);
}

TEST(LayerRmse, CountsOnlyPointsInLayer) {
  const Profile ref = linear_reference();
  Profile model = ref;
  for (std::size_t i = 0; i < model.z.size(); ++i)
    model.u[i] += (model.z[i] > 0.045 && model.z[i] < 0.155) ? 0.03 : 1.0;
  const ProfileError e = layer_rmse(model.z, model.u, ref.z, ref.u, 0.045, 0.155);
  EXPECT_NEAR(e.value, 0.03, 1e-12);
  EXPECT_EQ(e.points, 11);
}

TEST(LayerRmse, SkipsReferencePointsOutsideModel) {
  const Profile ref = linear_reference();
  const std::vector<double> z_model{0.045, 0.105}, u_model{0.19 + 0.01, 0.31 + 0.01};
  const ProfileError e = layer_rmse(z_model, u_model, ref.z, ref.u, 0.0, 0.2);
  EXPECT_NEAR(e.value, 0.01, 1e-12);
  EXPECT_EQ(e.points, 6);
}

TEST(LayerRmse, ThrowsWithNoReferencePointInLayer) {
  const Profile ref = linear_reference();
  EXPECT_THROW(layer_rmse(ref.z, ref.u, ref.z, ref.u, 0.041, 0.049), std::invalid_argument);
}

TEST(ProfileSmoothing, MovingAverageOfLinearSequenceIsItself) {
  const std::vector<double> v{3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0};
  const std::vector<double> s = moving_average_3(v);
  ASSERT_EQ(s.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(s[i], v[i], 1e-15) << i;
}

TEST(ProfileSmoothing, MovingAverageMeansThreeAdjacentPointsAndKeepsEnds) {
  const std::vector<double> s = moving_average_3(std::vector<double>{0.0, 3.0, 0.0, 3.0, 6.0});
  const std::vector<double> expected{0.0, 1.0, 2.0, 3.0, 6.0};
  ASSERT_EQ(s.size(), expected.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(s[i], expected[i], 1e-15) << i;
}

TEST(ProfileGradient, IsExactForQuadraticOnNonUniformGrid) {
  const std::vector<double> z{0.0, 0.01, 0.013, 0.025, 0.04, 0.041, 0.06};
  std::vector<double> u;
  for (double zi : z) u.push_back(1.0 + 3.0 * zi - 40.0 * zi * zi);
  const std::vector<double> g = profile_gradient(z, u);
  ASSERT_EQ(g.size(), z.size());
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(g[i], 3.0 - 80.0 * z[i], 1e-10) << "z = " << z[i];
}

TEST(ProfileRelativeError, OfScaledProfileIsTheScale) {
  const Profile ref = linear_reference();
  Profile model = ref;
  for (double& u : model.u) u *= 1.05;
  const ProfileError e = mean_relative_error(model.z, model.u, ref.z, ref.u);
  EXPECT_NEAR(e.value, 0.05, 1e-12);
  EXPECT_EQ(e.points, 21);
}

TEST(ProfileRelativeError, SkipsZeroReference) {
  Profile ref = linear_reference();
  ref.u[4] = 0.0;
  Profile model = ref;
  for (double& u : model.u) u *= 1.05;
  const ProfileError e = mean_relative_error(model.z, model.u, ref.z, ref.u);
  EXPECT_NEAR(e.value, 0.05, 1e-12);
  EXPECT_EQ(e.points, 20);
}

TEST(ProfileConvergence, RateOfPowerLawIsItsExponent) {
  const std::vector<double> l0{0.009, 0.007, 0.005, 0.003};
  std::vector<double> er;
  for (double l : l0) er.push_back(0.7 * std::pow(l, 0.9));
  EXPECT_NEAR(convergence_rate(l0, er), 0.9, 1e-12);
}

TEST(ProfileConvergence, ThrowsForNonPositiveError) {
  EXPECT_THROW(convergence_rate(std::vector<double>{0.005, 0.003}, std::vector<double>{0.1, 0.0}),
               std::invalid_argument);
}

TEST(ProfileConvergence, ThrowsForSingleSpacing) {
  EXPECT_THROW(convergence_rate(std::vector<double>{0.005, 0.005}, std::vector<double>{0.1, 0.2}),
               std::invalid_argument);
}

TEST(ProfileInput, ThrowsWhenSizesDiffer) {
  const std::vector<double> z{0.05, 0.07, kCrest, 0.09, 0.1, 0.11, 0.12}, u{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  EXPECT_THROW(fit_log_law(z, u, kTrough, kCrest), std::invalid_argument);
  EXPECT_THROW(fit_sigmoid(z, u, kTrough, kCrest, kUStar), std::invalid_argument);
  EXPECT_THROW(layer_rmse(z, u, z, z, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(layer_rmse(z, z, z, u, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(profile_gradient(z, u), std::invalid_argument);
  EXPECT_THROW(mean_relative_error(z, u, z, z), std::invalid_argument);
  EXPECT_THROW(convergence_rate(z, u), std::invalid_argument);
}

TEST(ProfileInput, ThrowsWhenZIsNotAscending) {
  const std::vector<double> z{0.05, 0.07, kCrest, 0.1, 0.095, 0.11}, u{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  EXPECT_THROW(fit_log_law(z, u, kTrough, kCrest), std::invalid_argument);
  EXPECT_THROW(fit_sigmoid(z, u, kTrough, kCrest, kUStar), std::invalid_argument);
  EXPECT_THROW(layer_rmse(z, u, z, u, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(profile_gradient(z, u), std::invalid_argument);
  EXPECT_THROW(mean_relative_error(z, u, z, u), std::invalid_argument);
}

TEST(SigmoidFit, WithXPlusXCubedRecoversAlphaAndBetaOfItsExactProfile) {
  const Profile p = sigmoid_samples(kAlpha, kBeta, SigmoidArgument::Cubic);
  const SigmoidFit fit = fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar, SigmoidArgument::Cubic);
  EXPECT_NEAR(fit.alpha, kAlpha, 1e-6);
  EXPECT_NEAR(fit.beta, kBeta, 1e-6);
  EXPECT_GT(fit.r2_lower, 1.0 - 1e-10);
  EXPECT_GT(fit.r2_upper, 1.0 - 1e-10);
  // Eq. (10) cannot follow that profile's longer linear middle exactly.
  EXPECT_LT(fit_sigmoid(p.z, p.u, kTrough, kCrest, kUStar).r2, 1.0 - 1e-4);
}

TEST(SigmoidFit, WithXPlusXCubedTheGradientIsTheDerivativeOfTheProfile) {
  // du/dz of sigmoid_profile against a central difference of its u, across the roughness layer.
  const double dz = 1e-6;
  for (int k = 0; k <= 10; ++k) {
    const double z = kTrough + 0.1 * k * (kCrest - kTrough);
    const auto at = [&](double zz) {
      return sigmoid_profile(zz, kAlpha, kBeta, kTrough, kCrest, kUStar, SigmoidArgument::Cubic);
    };
    const double difference = (at(z + dz).u - at(z - dz).u) / (2 * dz);
    EXPECT_NEAR(at(z).dudz, difference, 1e-6 * std::abs(difference) + 1e-9) << "z = " << z;
  }
}

}  // namespace
}  // namespace gs
