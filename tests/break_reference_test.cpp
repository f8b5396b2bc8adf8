// The breaking rules of the shell (scene/break_reference.hpp): the default keeps each bond's own r0,
// bond_type breaks every bond of a type at one length, nearest leaves next-nearest bonds unbreakable.
#include "scene/break_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace capsim;

namespace {

constexpr double kDl = 1e-6, kRatio = 1.2;

// Particle 0 at the origin, bonded to one particle per rest length, each along its own axis; bonds
// longer than 1.2 dL are laid as next-nearest ones.
struct Star {
  ParticleSystem p;
  BondNetwork bonds;
  explicit Star(const std::vector<double>& r0) {
    p.add(Kind::Shell, Vec3::Zero(), 1e-15);
    for (std::size_t k = 0; k < r0.size(); ++k) {
      Vec3 x = Vec3::Zero();
      x[static_cast<int>(k % 3)] = (k < 3 ? 1.0 : -1.0) * r0[k];
      p.add(Kind::Shell, x, 1e-15);
    }
    p.finish();
    for (std::size_t k = 0; k < r0.size(); ++k)
      bonds.add(0, static_cast<std::uint32_t>(k + 1), r0[k],
                r0[k] > 1.2 * kDl ? BondType::NextNearest : BondType::Nearest);
    bonds.finalize(p.shell);
  }
  // Stretches bond k to `length`.
  void stretch(std::size_t k, double length) {
    const Vec3 x = p.position[k + 1];
    p.position[k + 1] = length * x.normalized();
  }
};

ShellParams rule(BreakLength length, BreakableBonds breakable) {
  ShellParams s;
  s.break_ratio = kRatio;
  s.break_length = length;
  s.breakable_bonds = breakable;
  return s;
}

}  // namespace

TEST(BreakReference, DefaultKeepsTheBondsOwnRestLength) {
  Star s({0.98 * kDl, 1.02 * kDl});
  apply_break_rule(s.bonds, rule(BreakLength::OwnLength, BreakableBonds::All));
  // No copy: the loop reads the very r0 array, so the default trajectory is unchanged bit for bit.
  EXPECT_EQ(s.bonds.break_reference(), s.bonds.arrays().r0);
  s.stretch(0, kRatio * 0.98 * kDl * (1 + 1e-9));
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, kRatio, 1, 1e-9, test::kThreads), 1u);
}

TEST(BreakReference, BondTypeBreaksAtTheTypesMeanLength) {
  // Two nearest bonds (0.98 and 1.02 dL: mean 1.0 dL) and two next-nearest (1.40 and 1.44 dL: mean 1.42).
  Star s({0.98 * kDl, 1.02 * kDl, 1.40 * kDl, 1.44 * kDl});
  apply_break_rule(s.bonds, rule(BreakLength::BondType, BreakableBonds::All));
  const double* ref = s.bonds.break_reference();
  EXPECT_NEAR(ref[0], 1.0 * kDl, 1e-12 * kDl);
  EXPECT_NEAR(ref[1], 1.0 * kDl, 1e-12 * kDl);
  EXPECT_NEAR(ref[2], 1.42 * kDl, 1e-12 * kDl);
  EXPECT_NEAR(ref[3], 1.42 * kDl, 1e-12 * kDl);
  // Bond 0 at 1.19 dL is past its own 1.2 x 0.98 = 1.176 dL but short of the type's 1.2 dL: intact.
  s.stretch(0, 1.19 * kDl);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, kRatio, 1, 1e-9, test::kThreads), 0u);
  s.stretch(0, 1.21 * kDl);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, kRatio, 2, 2e-9, test::kThreads), 1u);
  EXPECT_FALSE(s.bonds.intact(0));
}

TEST(BreakReference, NearestOnlyNeverBreaksNextNearestBonds) {
  Star s({kDl, std::sqrt(2.0) * kDl});
  apply_break_rule(s.bonds, rule(BreakLength::OwnLength, BreakableBonds::Nearest));
  EXPECT_TRUE(std::isinf(s.bonds.break_reference()[1]));
  s.stretch(1, 10 * kDl);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, kRatio, 1, 1e-9, test::kThreads), 0u);
  EXPECT_TRUE(s.bonds.intact(1));
  s.stretch(0, 1.3 * kDl);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, kRatio, 2, 2e-9, test::kThreads), 1u);
  EXPECT_FALSE(s.bonds.intact(0));
}

// The type is the builder's: a short next-nearest bond (a quad diagonal at a cube corner of the sphere
// mesh, 0.76 dL) is still next-nearest, and a long nearest one still nearest.
TEST(BreakReference, TypeComesFromTheBuilderNotTheLength) {
  ParticleSystem p;
  p.add(Kind::Shell, Vec3::Zero(), 1e-15);
  p.add(Kind::Shell, Vec3(0.76 * kDl, 0, 0), 1e-15);
  p.add(Kind::Shell, Vec3(0, 1.3 * kDl, 0), 1e-15);
  p.finish();
  BondNetwork b;
  b.add(0, 1, 0.76 * kDl, BondType::NextNearest);
  b.add(0, 2, 1.3 * kDl, BondType::Nearest);
  b.finalize(p.shell);
  apply_break_rule(b, rule(BreakLength::OwnLength, BreakableBonds::Nearest));
  EXPECT_TRUE(std::isinf(b.break_reference()[0]));
  EXPECT_EQ(b.break_reference()[1], 1.3 * kDl);
}
