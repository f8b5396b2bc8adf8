// Direction statistics of the released fluid (analysis/direction_distribution,
// spherical_angles) on synthetic direction sets with analytic expectations.
#include "analysis/direction_distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/spherical_angles.hpp"

using namespace capsim;

namespace {

// n isotropic unit vectors (normalised Gaussian triples), fixed seed.
std::vector<Vec3> isotropic(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vec3> v(n);
  for (auto& d : v) d = Vec3(g(rng), g(rng), g(rng)).normalized();
  return v;
}

// n directions uniform over the cap theta <= a about +z: cos(theta) uniform in [cos a, 1].
std::vector<Vec3> cap(std::size_t n, double a, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> v(n);
  for (auto& d : v) {
    const double c = 1 - u(rng) * (1 - std::cos(a)), s = std::sqrt(1 - c * c), p = 2 * M_PI * u(rng);
    d = Vec3(s * std::cos(p), s * std::sin(p), c);
  }
  return v;
}

constexpr std::size_t kN = 20000;

}  // namespace

TEST(DirectionDistribution, IsotropicDirectionsAreUniform) {
  // R sqrt(3 n) follows a chi distribution with 3 degrees of freedom:
  // E[R] = 1.596 / sqrt(3 n) = 0.0065, sd 0.673 / sqrt(3 n) = 0.0027 at n = 20000.
  const DirectionDistribution d = direction_distribution(isotropic(kN, 7), SphereBins{});
  EXPECT_EQ(d.samples, kN);
  EXPECT_LT(d.resultant_length, 0.0065 + 4 * 0.0027);
  EXPECT_GT(d.uniformity_index, 1 - (0.0065 + 4 * 0.0027));
  // Entropy of 72 equal-area bins: below 1 by about (B - 1) / (2 n ln B) = 4e-4.
  EXPECT_GT(d.entropy_index, 1 - 5 * 4e-4);
  // Equal areas: every bin holds n / 72 = 278 within 5 binomial sd (5 x 16.6).
  for (const auto c : d.counts) EXPECT_NEAR(double(c), kN / 72.0, 5 * 16.6);
}

TEST(DirectionDistribution, OneDirectionIsNotUniformAtAll) {
  const std::vector<Vec3> same(500, Vec3(0.3, -0.2, 0.9));
  const DirectionDistribution d = direction_distribution(same, SphereBins{});
  EXPECT_NEAR(d.resultant_length, 1.0, 1e-12);
  EXPECT_NEAR(d.uniformity_index, 0.0, 1e-12);
  EXPECT_NEAR(d.entropy_index, 0.0, 1e-12);
  EXPECT_NEAR((d.mean_direction - Vec3(0.3, -0.2, 0.9).normalized()).norm(), 0.0, 1e-12);
}

TEST(DirectionDistribution, CapsGiveTheAnalyticResultant) {
  // Uniform cap of half-angle a: R = (1 + cos a) / 2; the mean of n values of
  // cos(theta) has sd (1 - cos a) / sqrt(12 n).
  for (const double a : {M_PI / 2, M_PI / 6}) {
    const DirectionDistribution d = direction_distribution(cap(kN, a, 11), SphereBins{});
    const double sd = (1 - std::cos(a)) / std::sqrt(12.0 * kN);
    EXPECT_NEAR(d.resultant_length, 0.5 * (1 + std::cos(a)), 5 * sd + 1e-3) << a;
    EXPECT_NEAR(d.mean_direction.z(), 1.0, 1e-3) << a;
  }
  // The hemisphere fills exactly the upper 3 of the 6 cos(theta) rows: 36 of 72 bins.
  const DirectionDistribution h = direction_distribution(cap(kN, M_PI / 2, 13), SphereBins{});
  EXPECT_NEAR(h.uniformity_index, 0.5, 0.01);
  EXPECT_NEAR(h.entropy_index, std::log(36.0) / std::log(72.0), 0.005);
}

TEST(DirectionDistribution, TwoOppositeJetsAreBalancedButConcentrated) {
  // The documented blind spot of 1 - R: two opposite jets cancel; the entropy sees two bins.
  std::vector<Vec3> jets(400, Vec3(1, 0.1, 0.1));
  jets.resize(800, Vec3(-1, -0.1, -0.1));
  const DirectionDistribution d = direction_distribution(jets, SphereBins{});
  EXPECT_NEAR(d.uniformity_index, 1.0, 1e-12);
  EXPECT_NEAR(d.entropy_index, std::log(2.0) / std::log(72.0), 1e-12);
}

TEST(DirectionDistribution, NoDirectionMeansUndefined) {
  const DirectionDistribution d = direction_distribution({Vec3::Zero()}, SphereBins{});
  EXPECT_EQ(d.samples, 0u);
  EXPECT_TRUE(std::isnan(d.uniformity_index));
  EXPECT_TRUE(std::isnan(d.entropy_index));
}

TEST(SphericalAngles, AzimuthalExtentAcrossTheCut) {
  const double deg = M_PI / 180;
  EXPECT_NEAR(azimuthal_extent({170 * deg, -170 * deg}), 20 * deg, 1e-12);
  EXPECT_NEAR(azimuthal_extent({0, 90 * deg, 180 * deg, -90 * deg}), 270 * deg, 1e-12);
  EXPECT_EQ(azimuthal_extent({1.0}), 0.0);
  EXPECT_NEAR(polar_angle(Vec3(0, 0, 2)), 0.0, 1e-12);
  EXPECT_NEAR(polar_angle(Vec3(0, 0, -2)), M_PI, 1e-12);
  EXPECT_STREQ(latitude_band(10 * deg), "pole");
  EXPECT_STREQ(latitude_band(170 * deg), "pole");
  EXPECT_STREQ(latitude_band(45 * deg), "mid-latitude");
  EXPECT_STREQ(latitude_band(100 * deg), "equator");
}
