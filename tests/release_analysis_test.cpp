// Fluid release analysis (analysis/release_exits, release_analysis) on
// hand-built particle sets and synthetic observable rows.
#include "analysis/release_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/release_exits.hpp"

using namespace capsim;

namespace {

constexpr double kR = 1.5e-5, kSpacing = 1e-6;  // m

// A closed shell of n Fibonacci-sphere sites of radius kR and one fluid
// particle per entry of `fluid` (positions).
ParticleSystem shell_with_fluid(const std::vector<Vec3>& fluid, int n = 2000) {
  ParticleSystem p;
  for (const Vec3& x : fluid) p.add(Kind::Fluid, x, 1.0);
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n, s = std::sqrt(1 - z * z);
    p.add(Kind::Shell, kR * Vec3(s * std::cos(golden * k), s * std::sin(golden * k), z), 1.0);
  }
  p.finish();
  return p;
}

}  // namespace

TEST(FluidExits, RecordTheExitPointAndForgetFluidThatReturns) {
  ParticleSystem p = shell_with_fluid({Vec3::Zero(), Vec3(0, 0, 0.5 * kR), Vec3(0.5 * kR, 0, 0)});
  FluidExitTracker t(p.size());
  t.update(p, kSpacing, 10, 1e-6);
  EXPECT_EQ(t.exits().count(), 0u);
  EXPECT_TRUE(std::isnan(t.resultant_length()));

  p.position[1] = Vec3(0, 0, 2 * kR);  // out through the upper pole
  t.update(p, kSpacing, 20, 2e-6);
  ASSERT_EQ(t.exits().step[1], 20);
  EXPECT_NEAR((t.exits().offset[1].normalized() - Vec3(0, 0, 1)).norm(), 0.0, 1e-2);
  p.position[1] = Vec3(0, 0, 5 * kR);  // flies on: the exit point stays the first one
  t.update(p, kSpacing, 30, 3e-6);
  EXPECT_EQ(t.exits().step[1], 20);
  EXPECT_NEAR(t.exits().offset[1].z(), 2 * kR, 0.05 * kR);
  EXPECT_NEAR(t.resultant_length(), 1.0, 1e-12);

  p.position[2] = Vec3(-2 * kR, 0, 0);  // a second exit opposite in x: R = |(0,0,1) + (-1,0,0)| / 2
  t.update(p, kSpacing, 40, 4e-6);
  EXPECT_NEAR(t.resultant_length(), std::sqrt(2.0) / 2, 1e-2);

  p.position[1] = Vec3(0, 0, 0.5 * kR);  // back inside: no longer released, record dropped
  t.update(p, kSpacing, 50, 5e-6);
  EXPECT_EQ(t.exits().step[1], -1);
  EXPECT_EQ(t.exits().count(), 1u);
  EXPECT_NEAR(t.resultant_length(), 1.0, 1e-12);
}

TEST(FluidExits, AStoredRecordContinues) {
  ParticleSystem p = shell_with_fluid({Vec3(0, 0, 2 * kR), Vec3::Zero()});
  FluidExitTracker a(p.size());
  a.update(p, kSpacing, 1, 1e-7);
  const FluidExitTracker b(a.exits());
  EXPECT_EQ(b.exits().count(), 1u);
  EXPECT_DOUBLE_EQ(b.resultant_length(), a.resultant_length());
}

namespace {

// Rows every 1e-6 s at a plate speed of 0.1 m/s on H0 = 31 um: displacement
// d = t * 0.1 / 31e-6. Released fraction 0 until d = 0.3, then 2 (d - 0.3),
// up to d = 0.6. First broken bond at t_break.
RunRecord linear_release(double t_break) {
  RunRecord r;
  r.fluid_particles = 100;
  for (int k = 0; k <= 186; ++k) {
    const double t = k * 1e-6, d = t * 0.1 / 31e-6;
    r.observables.step.push_back(k * 100);
    r.observables.time.push_back(t);
    r.observables.displacement.push_back(d);
    r.observables.released.push_back(d > 0.3 ? 2 * (d - 0.3) : 0.0);
  }
  r.bonds.i = {0};
  r.bonds.j = {1};
  r.bonds.step = {123};
  r.bonds.time = {t_break};
  return r;
}

}  // namespace

TEST(ReleaseAnalysis, RatesOverTheStatedWindows) {
  const RunRecord r = linear_release(50.5e-6);
  const ReleaseAnalysis a = analyze_release(r);
  // After first break: from the row at 51e-6 s (d = 0.1645, f = 0) to the last (d = 0.6, f = 0.6).
  ASSERT_TRUE(a.after_first_break.defined);
  EXPECT_DOUBLE_EQ(a.after_first_break.start_time, 51e-6);
  const double d0 = 51e-6 * 0.1 / 31e-6, d1 = 186e-6 * 0.1 / 31e-6, f1 = 2 * (d1 - 0.3);
  EXPECT_NEAR(a.after_first_break.per_displacement, f1 / (d1 - d0), 1e-9);
  EXPECT_NEAR(a.after_first_break.per_second, f1 / (186e-6 - 51e-6), 1e-6);
  // After onset: f > 1 % from d = 0.305 on, over 10 % of H0: slope 2 per unit
  // displacement, 2 * 0.1 / 31e-6 = 6452 per second.
  ASSERT_TRUE(a.after_onset.defined);
  EXPECT_GT(a.after_onset.start_fraction, 0.01);
  EXPECT_LE(a.after_onset.end_displacement - a.after_onset.start_displacement, 0.1 + 1e-12);
  EXPECT_GT(a.after_onset.end_displacement - a.after_onset.start_displacement, 0.1 - 0.0033);
  EXPECT_NEAR(a.after_onset.per_displacement, 2.0, 1e-9);
  EXPECT_NEAR(a.after_onset.per_second, 2 * 0.1 / 31e-6, 1e-6 * 6452);
}

TEST(ReleaseAnalysis, DirectionsNeedMoreThanOnePercentOut) {
  // One particle out of 100 at the end (1 %, not more): the index is not
  // defined; two (2 %) define it, here two opposite exits: 1 - R = 1.
  RunRecord r = linear_release(50.5e-6);
  r.observables.released.back() = 0.01;
  r.exits.step.assign(100, -1);
  r.exits.time.assign(100, -1);
  r.exits.offset.assign(100, Vec3::Zero());
  r.exits.step[3] = 7;
  r.exits.offset[3] = Vec3(0, 0, 1e-5);
  EXPECT_FALSE(analyze_release(r).directions_defined);
  r.observables.released.back() = 0.02;
  r.exits.step[4] = 8;
  r.exits.offset[4] = Vec3(0, 0, -1e-5);
  const ReleaseAnalysis a = analyze_release(r);
  ASSERT_TRUE(a.directions_defined);
  EXPECT_NEAR(a.directions.uniformity_index, 1.0, 1e-12);
}

TEST(ReleaseAnalysis, NoBreakNoRate) {
  RunRecord r = linear_release(-1);
  r.bonds.step = {-1};
  for (double& f : r.observables.released) f = 0;
  const ReleaseAnalysis a = analyze_release(r);
  EXPECT_FALSE(a.after_first_break.defined);
  EXPECT_FALSE(a.after_onset.defined);
  EXPECT_EQ(a.exits, 0u);
  EXPECT_FALSE(a.directions_defined);
  EXPECT_TRUE(std::isnan(a.directions.uniformity_index));
}
