// Lucy kernel (sph/lucy_kernel.hpp): normalisation, derivative, lattice sums.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel_support.hpp"
#include "scene/scene.hpp"
#include "sph/lucy_kernel.hpp"

using capsim::LucyKernel;

TEST(LucyKernel, IntegratesToOne) {
  const double h = 2.3e-6;
  // Radial midpoint rule, 4 pi r^2 W(r) dr over [0, h]; exact answer 1.
  EXPECT_NEAR(capsim::test::kernel_integral(LucyKernel(h), h), 1.0, 1e-8);
}

TEST(LucyKernel, VanishesAtAndBeyondSupport) {
  const LucyKernel w(1.0);
  EXPECT_EQ(w.value(1.0), 0.0);
  EXPECT_EQ(w.value(1.5), 0.0);
  EXPECT_EQ(w.gradient_over_r(1.0), 0.0);
  EXPECT_GT(w.value(0.999), 0.0);
}

TEST(LucyKernel, DerivativeMatchesFiniteDifference) {
  const LucyKernel w(1.7);
  for (double r : {0.05, 0.3, 0.8, 1.2, 1.6}) {
    const double e = 1e-6;
    const double fd = (w.value(r + e) - w.value(r - e)) / (2 * e);
    EXPECT_NEAR(w.derivative(r), fd, 1e-7 * std::abs(fd) + 1e-12) << "r = " << r;
  }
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
