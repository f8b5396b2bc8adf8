// Bond breakage (lsm/bond_network.hpp): exactly past the threshold, for good.
#include <gtest/gtest.h>

#include "lsm/bond_network.hpp"

using namespace capsim;

namespace {
struct TwoParticles {
  ParticleSystem p;
  BondNetwork bonds;
  TwoParticles(double r0) {
    p.add(Kind::Shell, Vec3::Zero(), 1e-15);
    p.add(Kind::Shell, Vec3(r0, 0, 0), 1e-15);
    p.finish();
    bonds.add(0, 1, r0);
    bonds.finalize(p.shell);
  }
};
}  // namespace

TEST(BondBreaking, ExactlyPastItsOwnThreshold) {
  const double r0 = 1.07e-6, ratio = 1.2;
  TwoParticles s(r0);
  s.p.position[1].x() = ratio * r0 * (1 - 1e-12);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, ratio, 1, 1e-9), 0u);
  EXPECT_TRUE(s.bonds.intact(0));
  s.p.position[1].x() = ratio * r0 * (1 + 1e-12);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, ratio, 2, 2e-9), 1u);
  EXPECT_FALSE(s.bonds.intact(0));
  EXPECT_EQ(s.bonds.broken_step()[0], 2);
  EXPECT_DOUBLE_EQ(s.bonds.broken_time()[0], 2e-9);
}

TEST(BondBreaking, NeverHeals) {
  const double r0 = 1e-6;
  TwoParticles s(r0);
  s.p.position[1].x() = 2 * r0;
  s.bonds.break_overstretched(s.p.position, 1.2, 5, 5e-9);
  s.p.position[1].x() = r0;  // back at rest length
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, 1.2, 6, 6e-9), 0u);
  EXPECT_FALSE(s.bonds.intact(0));
  EXPECT_EQ(s.bonds.broken_step()[0], 5);  // the record keeps the first break
  EXPECT_EQ(s.bonds.broken_count(), 1u);
}

TEST(BondBreaking, ThresholdIsRelativeToEachBondsRestLength) {
  // A diagonal bond (sqrt 2 r0) survives a stretch that breaks a nearest one.
  ParticleSystem p;
  p.add(Kind::Shell, Vec3::Zero(), 1e-15);
  p.add(Kind::Shell, Vec3(1.25e-6, 0, 0), 1e-15);
  p.add(Kind::Shell, Vec3(1.25e-6, 1e-6, 0), 1e-15);
  p.finish();
  BondNetwork b;
  b.add(0, 1, 1e-6);             // stretched 25 %
  b.add(0, 2, std::sqrt(2.0) * 1e-6);  // length 1.6e-6: stretched 13 %
  b.finalize(p.shell);
  EXPECT_EQ(b.break_overstretched(p.position, 1.2, 1, 0.0), 1u);
  EXPECT_FALSE(b.intact(0));
  EXPECT_TRUE(b.intact(1));
}
