// The sub-particle-scale stress field follows its particles when the neighbour list reorders them: each
// keeps its stress, a particle new since the last sweep starts at zero, and a removed one is dropped.
#include <gtest/gtest.h>

#include <vector>

#include "closures/turbulent_stress_field.hpp"

namespace {

struct Probe {  // what a sweep's group sees of the field
  gs::Stress* tau = nullptr;
  gs::VelocityGradient* grad = nullptr;
};

TEST(TurbulentStressField, PermuteCarriesEachStressWithItsParticle) {
  gs::TurbulentStressField field;
  field.begin_sweep(4);
  Probe p;
  field.attach(p);
  for (int i = 0; i < 4; ++i) p.tau[i] = {1.0 + i, 10.0 + i, 100.0 + i};
  // New order: old 3, old 1, a particle added since the sweep (index 4), old 0; old 2 removed.
  std::vector<double> scratch{7.0};  // what a neighbour build leaves in its column
  field.permute({3, 1, 4, 0}, scratch);
  field.attach(p);
  const std::vector<gs::Stress> expected{{4, 13, 103}, {2, 11, 101}, {0, 0, 0}, {1, 10, 100}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(p.tau[i].xx, expected[i].xx) << i;
    EXPECT_EQ(p.tau[i].xz, expected[i].xz) << i;
    EXPECT_EQ(p.tau[i].zz, expected[i].zz) << i;
  }
  std::vector<gs::io::ScalarField> fields;
  field.add_snapshot_field(4, fields);
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].values[0], -13.0);  // rho nu_t (du/dz + dw/dx) = -tau_xz
  EXPECT_EQ(fields[0].values[3], -10.0);
}

}  // namespace
