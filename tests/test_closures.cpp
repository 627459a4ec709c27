// The closures of Section 3: porosity profile, drag (Eq. 6) and mixing length (Eq. 7).
#include <gtest/gtest.h>

#include <cmath>

#include "closures/drag.hpp"
#include "closures/mixing_length.hpp"
#include "closures/porosity_profile.hpp"
#include "closures/porous_medium.hpp"
#include "closures/turbulence.hpp"

namespace {

// Bed B1 (Table 1): z_t = 36.6 mm, z_c = 87.6 mm; z_m at the default z_t + Delta_s / 2.
gs::PorosityLayers b1(double z_m = 0.0621) { return {0.0366, 0.0876, z_m, 0.22}; }

}  // namespace

TEST(PorosityProfile, LimitsAreExact) {
  for (double zm : {0.0621, 0.058, 0.067}) {
    const gs::PorosityProfile phi(b1(zm));
    EXPECT_DOUBLE_EQ(phi(0.0366), 0.22) << "z_m = " << zm;
    EXPECT_DOUBLE_EQ(phi(0.0876), 1.0);
    EXPECT_DOUBLE_EQ(phi(-1.0), 0.22);
    EXPECT_DOUBLE_EQ(phi(1.0), 1.0);
  }
  // Centred interface layer: symmetric about z_m, which takes the mean porosity.
  const gs::PorosityProfile centred(b1(0.0621));
  EXPECT_NEAR(centred(0.0621), 0.61, 1e-12);
  EXPECT_NEAR(centred(0.0621 - 0.01) + centred(0.0621 + 0.01), 1.22, 1e-12);
}

TEST(PorosityProfile, ContinuousWithContinuousSlopeAndMonotone) {
  for (double zm : {0.0621, 0.055, 0.069}) {
    const gs::PorosityProfile phi(b1(zm));
    const double dz = 1e-7;
    double prev = phi(0.03);
    for (double z = 0.03; z < 0.095; z += 1e-5) {
      const double v = phi(z);
      EXPECT_GE(v, prev - 1e-15) << "not monotone at z = " << z;
      EXPECT_NEAR(phi(z + dz) - phi(z - dz), 2 * dz * phi.slope(z), 1e-9) << "slope at " << z;
      EXPECT_NEAR(phi.slope(z + dz), phi.slope(z - dz), 2e-3 * phi.slope(zm) + 1e-9) << "slope jumps at " << z;
      prev = v;
    }
  }
}

// The interface layer is 0.5 Delta_s thick: its slope is (1 - phi0) / (0.5 Delta_s), and with the default
// splines (each reaching to the trough or crest) phi at its edges is phi0 + (1 - phi0)/8 and 1 - (1 - phi0)/8.
TEST(PorosityProfile, InterfaceLayerIsHalfTheRoughnessLayer) {
  const gs::PorosityProfile phi(b1(0.0621));
  const double ds = 0.0876 - 0.0366, s = (1.0 - 0.22) / (0.5 * ds);
  EXPECT_NEAR(phi.slope(0.0621), s, 1e-9 * s);
  EXPECT_NEAR(phi(0.0621 - 0.25 * ds), 0.22 + 0.78 / 8, 1e-12);
  EXPECT_NEAR(phi(0.0621 + 0.25 * ds), 1.0 - 0.78 / 8, 1e-12);
  // Off centre, with narrow splines, the straight part keeps that slope and passes through the mean at z_m.
  gs::PorosityLayers off = b1(0.058);
  off.r_t = 0.002;
  off.r_c = 0.004;
  const gs::PorosityProfile p2(off);
  EXPECT_NEAR(p2.slope(0.058), s, 1e-9 * s);
  EXPECT_NEAR(p2(0.058), 0.61, 1e-12);
  EXPECT_DOUBLE_EQ(p2(0.058 - 0.25 * ds - 0.002), 0.22);
  EXPECT_DOUBLE_EQ(p2(0.058 + 0.25 * ds + 0.004), 1.0);
}

TEST(PorosityProfile, InterfaceLayerOutsideTheRoughnessLayerIsAnError) {
  EXPECT_THROW(gs::PorosityProfile(b1(0.045)), std::invalid_argument);  // z_m - Delta_s/4 < z_t
  EXPECT_THROW(gs::PorosityProfile(b1(0.080)), std::invalid_argument);
}

// The porosity gradient that the particle pressure equation uses, against central differences of the
// porosity itself: through the bed's profile and across the inflow zone's transition X_1 to X_2.
TEST(PorousMedium, PorosityGradientMatchesDifferencesOfThePorosity) {
  gs::PorousMedium bed = gs::PorousMedium::layered(gs::PorosityProfile(b1(0.0621)), gs::DragLaw{}, true);
  bed.set_inflow_zone({0.2, 0.5, 0.75});
  const double e = 1e-6;
  int checked = 0;
  for (const double x : {0.1, 0.3, 0.45, 0.8})
    for (double z = 0.0; z < 0.12; z += 0.0037) {
      const auto g = bed.porosity_gradient(x, z);
      const double gx = (bed.porosity(x + e, z) - bed.porosity(x - e, z)) / (2 * e);
      const double gz = (bed.porosity(x, z + e) - bed.porosity(x, z - e)) / (2 * e);
      EXPECT_NEAR(g[0], gx, 1e-6) << "x = " << x << ", z = " << z;
      EXPECT_NEAR(g[1], gz, 1e-6 * std::max(1.0, std::abs(gz))) << "x = " << x << ", z = " << z;
      checked += std::abs(gz) > 1.0;  // inside the roughness layer
    }
  EXPECT_GT(checked, 10);
  const auto uniform = gs::PorousMedium::uniform(0.25, gs::DragLaw{}).porosity_gradient(0.1, 0.05);
  EXPECT_EQ(uniform[0], 0.0);
  EXPECT_EQ(uniform[1], 0.0);
}

TEST(Drag, ErgunInTheBed) {
  const gs::DragLaw d{150.0, 1.75, 0.9, 0.02, 1e-6};
  const auto k = d.coefficients(0.22, false);
  EXPECT_NEAR(k.kv, 150.0 * 0.78 * 0.78 / (0.22 * 0.22) * 1e-6 / 4e-4, 1e-12);
  EXPECT_NEAR(k.kd, 1.75 * 0.78 / (0.22 * 0.02), 1e-12);
}

TEST(Drag, FormDragOnlyInTheRoughnessLayer) {
  const gs::DragLaw d{150.0, 1.75, 0.9, 0.02, 1e-6};
  const auto k = d.coefficients(0.6, true);
  EXPECT_EQ(k.kv, 0.0);
  EXPECT_NEAR(k.kd, 0.9 * 0.4 / 0.02, 1e-12);  // Eq. (5): C_d (1 - phi) / d_s
}

TEST(Drag, NoneInClearWater) {
  const gs::DragLaw d{150.0, 1.75, 0.9, 0.02, 1e-6};
  const auto k = d.coefficients(1.0, false);
  EXPECT_EQ(k.kv, 0.0);
  EXPECT_EQ(k.kd, 0.0);
}

// The semi-implicit update relaxes to the drag balance g S0 = (kv + kd |u|) u at a step far beyond the
// explicit limit 2 / (kv + 2 kd |u|), without overshoot.
TEST(Drag, SemiImplicitUpdateIsStableAtLargeSteps) {
  const gs::DragLaw d{150.0, 1.75, 0.9, 0.02, 1e-6};
  const auto k = d.coefficients(0.22, false);
  const double a = 9.81 * 0.0027, dt = 10.0 / k.kv;
  double u = 0.0;
  for (int n = 0; n < 200; ++n) {
    const double u_new = (u + dt * a) / gs::drag_divisor(k, std::abs(u), dt);
    EXPECT_GE(u_new, 0.0);
    u = u_new;
  }
  EXPECT_NEAR((k.kv + k.kd * u) * u, a, 1e-9 * a);
}

TEST(MixingLength, MatchesTable2ByHand) {
  // B1-Q90: l_mb = 2 mm, Delta z_0 = 20 mm, kappa_r = 0.27, kappa_f = 0.22, H_c = 217 - 87.6 mm.
  const gs::MixingLength lm{0.002, 0.020, 0.27, 0.22, 0.0366, 0.0876, 0.217 - 0.0876};
  EXPECT_DOUBLE_EQ(lm(0.0), 0.002);
  EXPECT_DOUBLE_EQ(lm(0.0566), 0.002);                                                   // z_0 = z_t + 20 mm
  EXPECT_NEAR(lm(0.0766), 0.002 + 0.27 * 0.020, 1e-15);                                  // 7.4 mm
  EXPECT_NEAR(lm(0.0876), 0.002 + 0.27 * 0.031, 1e-15);                                  // 10.37 mm at the crest
  EXPECT_NEAR(lm(0.1376), 0.01037 + 0.22 * 0.05 * std::sqrt(1 - 0.05 / 0.1294), 1e-12);  // 18.99 mm
  EXPECT_NEAR(lm(0.217), 0.01037, 1e-12);  // back to the crest value at z_ws
  EXPECT_NEAR(lm(0.3), 0.01037, 1e-12);    // above the surface
  // B2: Delta z_0 = 0, kappa_r = 0.15.
  const gs::MixingLength b2{0.002, 0.0, 0.15, 0.22, -0.0055, 0.0715, 0.2 - 0.0715};
  EXPECT_NEAR(b2(0.0715), 0.002 + 0.15 * 0.077, 1e-15);
}

// Simple shear u = gamma z: |S| = gamma, nu_t = l^2 gamma, and in the paper's sign tau_xz = -rho nu_t gamma.
TEST(Turbulence, ShearStressOfSimpleShearInThePapersSign) {
  gs::TurbulenceClosure c;
  c.model = gs::TurbulenceModel::MixingLength;
  c.mixing = {0.002, 0.020, 0.27, 0.22, 0.0366, 0.0876, 0.217 - 0.0876};
  const double gamma = 4.0, z = 0.15, l = c.mixing(z);
  const gs::VelocityGradient g{0.0, gamma, 0.0, 0.0};
  EXPECT_NEAR(gs::TurbulenceClosure::strain_rate(g), gamma, 1e-12);
  EXPECT_NEAR(c.eddy_viscosity(g, z), l * l * gamma, 1e-15);
  const auto tau = c.stress(1000.0, g, z);
  EXPECT_NEAR(tau.xz, -1000.0 * l * l * gamma * gamma, 1e-12);
  EXPECT_EQ(tau.xx, 0.0);
  EXPECT_EQ(tau.zz, 0.0);
}

TEST(Turbulence, SmagorinskyLengthIsConstant) {
  gs::TurbulenceClosure c;
  c.model = gs::TurbulenceModel::Smagorinsky;
  c.smagorinsky_length = 0.15 * 0.005;
  EXPECT_DOUBLE_EQ(c.length(0.0), 0.00075);
  EXPECT_DOUBLE_EQ(c.length(1.0), 0.00075);
  c.model = gs::TurbulenceModel::None;
  EXPECT_EQ(c.eddy_viscosity({1.0, 2.0, 3.0, 4.0}, 0.1), 0.0);
}
