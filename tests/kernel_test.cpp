// The force kernels (kernels/lucy_kernel.hpp, kernels/wendland_c2_kernel.hpp):
// normalisation, support, derivative, lattice sums; each kernel the same tests.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel_support.hpp"
#include "kernels/lucy_kernel.hpp"
#include "kernels/wendland_c2_kernel.hpp"
#include "scene/scene.hpp"

using capsim::LucyKernel;
using capsim::WendlandC2Kernel;

template <typename Kernel>
class ForceKernelTest : public ::testing::Test {};
using ForceKernels = ::testing::Types<LucyKernel, WendlandC2Kernel>;
TYPED_TEST_SUITE(ForceKernelTest, ForceKernels);

TYPED_TEST(ForceKernelTest, IntegratesToOne) {
  const double h = 2.3e-6;
  EXPECT_NEAR(capsim::test::kernel_integral(TypeParam(h), h), 1.0, 1e-8);
}

TYPED_TEST(ForceKernelTest, VanishesAtAndBeyondSupport) {
  const TypeParam w(1.0);
  EXPECT_EQ(w.value(1.0), 0.0);
  EXPECT_EQ(w.value(1.5), 0.0);
  EXPECT_EQ(w.gradient_over_r(1.0), 0.0);
  EXPECT_GT(w.value(0.999), 0.0);
}

TYPED_TEST(ForceKernelTest, DerivativeMatchesFiniteDifference) {
  const TypeParam w(1.7);
  for (double r : {0.05, 0.3, 0.8, 1.2, 1.6}) {
    const double e = 1e-6;
    const double fd = (w.value(r + e) - w.value(r - e)) / (2 * e);
    EXPECT_NEAR(w.derivative(r), fd, 1e-7 * std::abs(fd) + 1e-12) << "r = " << r;
  }
}

// Closed forms at two points: W(0) and W(h/2) of each kernel's header formula.
TEST(WendlandC2Kernel, ValuesOfTheClosedForm) {
  const double h = 1.3;
  const WendlandC2Kernel w(h);
  EXPECT_NEAR(w.value(0.0), 21.0 / (2 * M_PI * h * h * h), 1e-15);
  EXPECT_NEAR(w.value(0.5 * h), 21.0 / (2 * M_PI * h * h * h) * std::pow(0.5, 4) * 3.0, 1e-15);
  EXPECT_NEAR(w.derivative(0.5 * h), -210.0 / (M_PI * std::pow(h, 4)) * 0.5 * std::pow(0.5, 3), 1e-15);
}

TEST(WendlandC2Kernel, LatticeSumApproachesNumberDensity) {
  const double dl = 1e-6;
  const double sum = capsim::lattice_kernel_sum(dl, 4.0 * dl, capsim::SphKernel::WendlandC2);
  EXPECT_NEAR(sum * dl * dl * dl, 1.0, 2e-3);
}

TEST(LucyKernel, LatticeSumApproachesNumberDensity) {
  // With many neighbours (h = 4 dL) sum_j W ~ 1/dL^3 on a cubic lattice.
  const double dl = 1e-6;
  const double sum = capsim::lattice_kernel_sum(dl, 4.0 * dl);
  EXPECT_NEAR(sum * dl * dl * dl, 1.0, 2e-3);
}

TEST(LucyKernel, GradientSumsToZeroOnSymmetricLattice) {
  const double dl = 1.0, h = 2.5;
  const LucyKernel w(h);
  capsim::Vec3 g = capsim::Vec3::Zero();
  double magnitude = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) {
        const capsim::Vec3 d(-i * dl, -j * dl, -k * dl);  // x_0 - x_j
        const double r = d.norm();
        if (r == 0) continue;
        g += w.gradient_over_r(r) * d;
        magnitude += std::abs(w.derivative(r));
      }
  EXPECT_LT(g.norm(), 1e-12 * magnitude);
  EXPECT_GT(magnitude, 0.0);
}
