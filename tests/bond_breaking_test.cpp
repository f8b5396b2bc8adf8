// Bond breakage (particles/bond_network.hpp): exactly past the threshold, for good.
#include <gtest/gtest.h>

#include "forces/bond_loop.hpp"
#include "lsm/harmonic_bond.hpp"
#include "particles/bond_network.hpp"
#include "test_support.hpp"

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
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, ratio, 1, 1e-9, test::kThreads), 0u);
  EXPECT_TRUE(s.bonds.intact(0));
  s.p.position[1].x() = ratio * r0 * (1 + 1e-12);
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, ratio, 2, 2e-9, test::kThreads), 1u);
  EXPECT_FALSE(s.bonds.intact(0));
  EXPECT_EQ(s.bonds.broken_step()[0], 2);
  EXPECT_DOUBLE_EQ(s.bonds.broken_time()[0], 2e-9);
}

TEST(BondBreaking, NeverHeals) {
  const double r0 = 1e-6;
  TwoParticles s(r0);
  s.p.position[1].x() = 2 * r0;
  s.bonds.break_overstretched(s.p.position, 1.2, 5, 5e-9, test::kThreads);
  s.p.position[1].x() = r0;  // back at rest length
  EXPECT_EQ(s.bonds.break_overstretched(s.p.position, 1.2, 6, 6e-9, test::kThreads), 0u);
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
  b.add(0, 1, 1e-6);                   // stretched 25 %
  b.add(0, 2, std::sqrt(2.0) * 1e-6);  // length 1.6e-6: stretched 13 %
  b.finalize(p.shell);
  EXPECT_EQ(b.break_overstretched(p.position, 1.2, 1, 0.0, test::kThreads), 1u);
  EXPECT_FALSE(b.intact(0));
  EXPECT_TRUE(b.intact(1));
}

// The step breaks bonds inside the force pass (forces/bond_loop.hpp with
// ForceContext::breaking); the separate break_overstretched + the pass without
// breaking is its reference.
TEST(BondBreaking, FusedPassMatchesBreakThenForces) {
  const auto build = [](ParticleSystem& p, BondNetwork& b) {
    // A chain of 40 particles, its bonds compressed or stretched by up to 25 %.
    for (int k = 0; k < 40; ++k) p.add(Kind::Shell, Vec3(1e-6 * k + 0.25e-6 * (k % 4), 0.05e-6 * (k % 3), 0), 1e-15);
    p.finish();
    for (std::uint32_t k = 0; k + 1 < 40; ++k) b.add(k, k + 1, 1e-6);
    for (std::uint32_t k = 0; k + 2 < 40; k += 3) b.add(k, k + 2, 2e-6);
    b.finalize(p.shell);
  };
  const HarmonicBond bond{4.67};
  const BondBreakRule rule{1.2, 7, 7e-9};
  ParticleSystem p_ref, p_fused;
  BondNetwork b_ref, b_fused;
  build(p_ref, b_ref);
  build(p_fused, b_fused);
  const std::vector<Vec3> v(p_ref.size(), Vec3::Zero());
  NeighborLists none;
  const auto forces = [&](ParticleSystem& p, BondNetwork& b, bool fused) {
    std::vector<double> stiff(p.size(), 0.0);
    ForceAccumulator acc;
    acc.bind(test::kThreads, p, stiff);
    const ForceContext ctx{p, v, none, b, 0, 0, fused ? &rule : nullptr};
    std::size_t broke = 0;
    if (fused)
      broke = add_bond_forces(ctx, bond, BondDashpot{}, acc);
    else {
      broke = b.break_overstretched(p.position, rule.ratio, rule.step, rule.time, test::kThreads);
      EXPECT_EQ(add_bond_forces(ctx, bond, BondDashpot{}, acc), 0u);
    }
    acc.reduce(p);
    return broke;
  };
  const std::size_t broke_ref = forces(p_ref, b_ref, false);
  EXPECT_GT(broke_ref, 0u);
  EXPECT_LT(broke_ref, b_ref.size());
  EXPECT_EQ(forces(p_fused, b_fused, true), broke_ref);
  EXPECT_EQ(b_fused.broken_count(), b_ref.broken_count());
  EXPECT_EQ(b_fused.broken_step(), b_ref.broken_step());
  EXPECT_EQ(b_fused.broken_time(), b_ref.broken_time());
  for (std::size_t i = 0; i < p_ref.size(); ++i) EXPECT_EQ(p_fused.force[i], p_ref.force[i]) << "particle " << i;
}
