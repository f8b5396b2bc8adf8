// The bond dashpot (lsm/harmonic_bond.hpp, shell.damping_ratio): its force
// against the formula, its coefficient against the critical damping of one
// bond, and a damped two-particle bond against the analytical oscillator.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/bond_loop.hpp"
#include "integrate/velocity_verlet.hpp"
#include "lsm/harmonic_bond.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

constexpr double kKb = 4.67, kMass = 2.7e-15, kR0 = 1e-6;

struct Dimer {
  ParticleSystem p;
  BondNetwork bonds;
  NeighborLists none;
  std::vector<Vec3> vest;
  std::vector<double> stiffness;
  ForceAccumulator acc;
  Dimer(const Vec3& x1, double r0) {
    p.add(Kind::Shell, Vec3::Zero(), kMass);
    p.add(Kind::Shell, x1, kMass);
    p.finish();
    bonds.add(0, 1, r0);
    bonds.finalize(p.shell);
    vest.assign(2, Vec3::Zero());
    stiffness.assign(2, 0.0);
    acc.bind(test::kThreads, p, stiffness);
    acc.track_stiffness = acc.track_energy = true;
  }
  void forces(const BondDashpot& dashpot) {
    std::fill(p.force.begin(), p.force.end(), Vec3::Zero());
    std::fill(stiffness.begin(), stiffness.end(), 0.0);
    acc.potential_energy = 0;
    const ForceContext ctx{p, vest, none, bonds, 0, 0};
    add_bond_forces(ctx, HarmonicBond{kKb}, dashpot, acc);
    acc.reduce(p);
  }
};

}  // namespace

// Critical damping of one bond: relative coordinate with reduced mass m/2 and
// stiffness 2 kb, so gamma_c = 2 sqrt(2 kb m/2) = 2 sqrt(kb m) = 2.2458e-7 N s/m here.
TEST(BondDashpot, CoefficientIsTheRatioTimesCriticalDamping) {
  const double critical = 2.0 * std::sqrt(kKb * kMass);
  EXPECT_NEAR(critical, 2.2458e-7, 1e-11);
  EXPECT_NEAR(BondDashpot::gamma_for(1.0, kKb, kMass), critical, 1e-15 * critical);
  EXPECT_NEAR(BondDashpot::gamma_for(0.3, kKb, kMass), 0.3 * critical, 1e-15 * critical);
  EXPECT_EQ(BondDashpot::gamma_for(0.0, kKb, kMass), 0.0);
}

// At the rest length only the dashpot acts: F_0 = -gamma ((v_0 - v_1) . e) e, F_1 = -F_0;
// relative motion across the bond is not damped; stiffness and energy are the spring's.
TEST(BondDashpot, ForceAlongTheBondFromTheRelativeVelocity) {
  const Vec3 e_10 = Vec3(1, 2, 2) / 3.0;  // from particle 0 to particle 1
  Dimer s(kR0 * e_10, kR0);
  s.bonds = BondNetwork{};
  s.bonds.add(0, 1, (s.p.position[0] - s.p.position[1]).norm());  // exactly at rest
  s.bonds.finalize(s.p.shell);
  const BondDashpot bond{BondDashpot::gamma_for(0.3, kKb, kMass)};
  s.vest[0] = Vec3(0.1, -0.2, 0.05);
  s.vest[1] = Vec3(-0.3, 0.1, 0.2);
  s.forces(bond);
  const Vec3 e = -e_10;  // (x_0 - x_1) / r
  const Vec3 expected = -bond.gamma * (s.vest[0] - s.vest[1]).dot(e) * e;
  EXPECT_LT((s.p.force[0] - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT((s.p.force[1] + expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT(s.p.force[0].dot(s.vest[0] - s.vest[1]), 0.0);  // dissipative
  EXPECT_DOUBLE_EQ(s.stiffness[0], 2 * kKb);
  EXPECT_EQ(s.acc.potential_energy, 0.0);
  // Relative velocity perpendicular to the bond: no force.
  s.vest[0] = Vec3(2, -1, 0) / std::sqrt(5.0) * 0.2;
  s.vest[1] = Vec3::Zero();
  s.forces(bond);
  EXPECT_LT(s.p.force[0].norm(), 1e-12 * bond.gamma * 0.2);
  // Off: no force at all.
  s.vest[0] = Vec3(0.1, 0.1, 0.1);
  s.forces(BondDashpot{0.0});
  EXPECT_EQ(s.p.force[0], Vec3::Zero());
}

// A stretched bond released at rest, integrated by the production velocity Verlet
// (the dashpot reads the predicted velocity): the stretch u(t) of the damped oscillator
// u'' + 2 zeta w u' + w^2 u = 0, w^2 = 2 kb / (m/2), u(0) = u0, u'(0) = 0:
//   zeta < 1: u = u0 e^(-zeta w t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t), wd = w sqrt(1 - zeta^2)
//   zeta = 1: u = u0 (1 + w t) e^(-w t)
// dt = 0.01 / w: the scheme's error is O((w dt)^2) ~ 1e-4 of u0.
TEST(BondDashpot, DampedDimerFollowsTheAnalyticalOscillator) {
  const double w = std::sqrt(2 * kKb / (0.5 * kMass)), dt = 0.01 / w, u0 = 0.05 * kR0;
  for (double zeta : {0.2, 1.0}) {
    Dimer s(Vec3(kR0 + u0, 0, 0), kR0);
    const BondDashpot bond{BondDashpot::gamma_for(zeta, kKb, kMass)};
    s.forces(bond);
    double worst = 0;
    bool crossed = false;
    for (int n = 1; n <= 800; ++n) {
      opening_kick_drift(test::kThreads, s.p, 0.5 * dt, dt, s.vest);
      s.forces(bond);
      closing_kick(test::kThreads, s.p, 0.5 * dt, s.stiffness, 1e300);
      const double t = n * dt, u = (s.p.position[1] - s.p.position[0]).norm() - kR0;
      double exact;
      if (zeta < 1) {
        const double wd = w * std::sqrt(1 - zeta * zeta);
        exact =
            u0 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
      } else {
        exact = u0 * (1 + w * t) * std::exp(-w * t);
      }
      worst = std::max(worst, std::abs(u - exact));
      crossed = crossed || u < 0;
    }
    EXPECT_LT(worst, 1e-3 * u0) << "zeta " << zeta;
    EXPECT_EQ(crossed, zeta < 1) << "zeta " << zeta << ": critical damping must not overshoot";
    // Momentum: the dashpot is a central pair force.
    EXPECT_LT((s.p.velocity[0] + s.p.velocity[1]).norm(), 1e-12 * w * u0);
  }
}
