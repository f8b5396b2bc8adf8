// Tait EOS (sph/tait_eos.hpp) and the artificial viscosity's sign.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/artificial_viscosity.hpp"
#include "sph/tait_eos.hpp"

TEST(TaitEOS, ValuesOfTheLammpsForm) {
  const capsim::TaitEOS eos(900.0, 1.1);
  EXPECT_DOUBLE_EQ(eos.B(), 1.1 * 1.1 * 900.0 / 7.0);
  EXPECT_EQ(eos.pressure(900.0), 0.0);
  EXPECT_NEAR(eos.pressure(909.0), eos.B() * (std::pow(1.01, 7) - 1.0), 1e-12);
  EXPECT_NEAR(eos.pressure(891.0), eos.B() * (std::pow(0.99, 7) - 1.0), 1e-12);
  EXPECT_LT(eos.pressure(800.0), 0.0);
}

TEST(TaitEOS, SlopeAtRestIsSoundSpeedSquared) {
  const capsim::TaitEOS eos(1000.0, 30.0);
  const double e = 1e-4;
  const double slope = (eos.pressure(1000.0 + e) - eos.pressure(1000.0 - e)) / (2 * e);
  EXPECT_NEAR(slope, 900.0, 1e-5);
}

TEST(ArtificialViscosity, OnlyApproachingPairsAndPositive) {
  const capsim::ArtificialViscosity v{7.0, 1e-6, 0.01};
  EXPECT_EQ(v.pi(+1e-9, 1e-12, 2.2, 1800.0), 0.0);  // separating
  EXPECT_GT(v.pi(-1e-9, 1e-12, 2.2, 1800.0), 0.0);  // approaching: extra repulsion
  // mu = h vdr / (r^2 + b h^2), Pi = -alpha c_sum mu / rho_sum
  const double mu = 1e-6 * -1e-9 / (1e-12 + 0.01 * 1e-12);
  EXPECT_NEAR(v.pi(-1e-9, 1e-12, 2.2, 1800.0), -7.0 * 2.2 * mu / 1800.0, 1e-18);
}
