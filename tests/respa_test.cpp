// Multiple time stepping (integrator.respa = K, simulation/respa_step.cpp): the
// split machinery against velocity Verlet where the two must agree bit for bit,
// the second order of the outer step on a closed system's energy, the slow
// class's bound on the outer step, and save/restore between outer steps. The
// split force evaluation against the oracle: tests/oracle_test.cpp
// (Oracle.RespaClassSplit*); a crash and `capsim run --restart`: restart_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "common/error.hpp"
#include "energy_support.hpp"
#include "lockstep.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

using test::same_bits;

void shake(Simulation& sim, IndexRange block, double rms, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, rms);
  ParticleSystem& p = sim.particles();
  for (auto i = block.begin; i < block.end; ++i) p.velocity[i] = Vec3(g(rng), g(rng), g(rng));
}

}  // namespace

TEST(Respa, WithoutSlowTermsItIsVelocityVerletBitForBit) {
  // An empty shell between analytic walls has no slow term: the slow kicks add exact zeros, so
  // K = 4 after n outer steps must be K = 1 after 4 n steps, bit for bit (fixed dt; bonds stretched
  // by the shaking, the dashpot on so that the fast pass's velocity estimate matters too).
  const std::vector<std::string> base{"fluid.enabled=false",    "plates.model=wall",         "plates.speed=2",
                                      "plates.clearance=0",     "integrator.timestep=fixed", "integrator.dt=5e-11",
                                      "shell.damping_ratio=0.2"};
  auto with = [&](const std::string& k) {
    std::vector<std::string> o = base;
    o.push_back("integrator.respa=" + k);
    return test::config_with(test::coarse(o));
  };
  Simulation one(with("1"), test::kThreads), four(with("4"), test::kThreads);
  shake(one, one.particles().shell, 0.05, 3);
  shake(four, four.particles().shell, 0.05, 3);
  for (int k = 0; k < 400; ++k) one.step();
  for (int k = 0; k < 100; ++k) four.step();
  EXPECT_EQ(one.step_count(), four.step_count());
  EXPECT_EQ(one.time(), four.time());
  EXPECT_TRUE(same_bits(one.particles().position, four.particles().position));
  EXPECT_TRUE(same_bits(one.particles().velocity, four.particles().velocity));
  EXPECT_EQ(one.loads().upper, four.loads().upper);
  EXPECT_GT(one.loads().upper, 0.0);  // the walls pushed: the fast pass's loads are compared too
}

TEST(Respa, SlowTermsChangeTheTrajectory) {
  // The counterpart of the test above: with fluid, K = 2 is not velocity Verlet (the slow
  // forces really are held over two fast steps), yet stays close to it over a short window.
  auto with = [](const std::string& k) {
    return test::config_with(
        test::coarse({"plates.speed=2", "integrator.timestep=fixed", "integrator.dt=5e-10", "integrator.respa=" + k}));
  };
  Simulation one(with("1"), test::kThreads), two(with("2"), test::kThreads);
  for (int k = 0; k < 200; ++k) one.step();
  for (int k = 0; k < 100; ++k) two.step();
  ASSERT_EQ(one.step_count(), two.step_count());
  EXPECT_FALSE(same_bits(one.particles().position, two.particles().position));
  double worst = 0;
  for (std::size_t i = 0; i < one.particles().size(); ++i)
    worst = std::max(worst, (one.particles().position[i] - two.particles().position[i]).norm());
  EXPECT_LT(worst, 1e-3 * one.config().lattice.spacing);
}

TEST(Respa, SlowBoundsBoundTheOuterStep) {
  // The adaptive dt under K: every slow bound enters divided by K (it bounds K dt), the fast ones
  // as they are. At c0 = 110 m/s the fluid's acoustic bound lies between the fast bound and 8 x
  // it: velocity Verlet is set by the fast class, K = 8 by the fluid, named as the outer step's.
  const auto with = [](const std::string& k) {
    return test::config_with(test::coarse({"fluid.sound_speed=110", "integrator.respa=" + k}));
  };
  Simulation k1(with("1"), test::kThreads), k8(with("8"), test::kThreads);
  const DtLimits l1 = k1.stability_limits(), l8 = k8.stability_limits();
  const double slow = l1.tightest(TimeClass::Slow), fast = l1.tightest(TimeClass::Fast);
  ASSERT_LT(fast, slow);
  ASSERT_LT(slow / 8, fast);
  EXPECT_DOUBLE_EQ(l8.tightest(TimeClass::Slow), slow / 8);
  EXPECT_DOUBLE_EQ(l8.tightest(TimeClass::Fast), fast);
  EXPECT_EQ(l8.tightest(), slow / 8);
  EXPECT_EQ(l1.limiting_term().find("outer step"), std::string::npos) << l1.limiting_term();
  EXPECT_NE(l8.limiting_term().find("on the outer step of integrator.respa = 8"), std::string::npos)
      << l8.limiting_term();
  // In the run: the outer step 8 dt stays within safety x the slow bound of the state it was chosen at.
  for (int k = 0; k < 5; ++k) {
    k8.step();
    const double slow_now = k8.stability_limits().tightest(TimeClass::Slow) * 8;
    EXPECT_LE(8 * k8.dt(), k8.config().integrator.safety * slow_now * (1 + 1e-12)) << "outer step " << k;
  }
}

TEST(Respa, SaveAndRestoreBetweenOuterStepsContinueIdentically) {
  // K = 3, adaptive dt, bonds breaking: a second Simulation restored from the first one's state
  // goes on in lockstep with it (the slow force and loads are in the state).
  const SceneConfig c =
      test::config_with(test::coarse({"plates.speed=4", "shell.break_ratio=1.03", "integrator.respa=3"}));
  Simulation a(c, test::kThreads);
  for (int k = 0; k < 50; ++k) a.step();
  const SimulationState saved = a.save_state();
  ASSERT_EQ(saved.slow_force.size(), a.particles().size());
  Simulation b(c, test::kThreads);
  b.restore(saved);
  EXPECT_TRUE(same_bits(a.particles().force, b.particles().force));
  EXPECT_EQ(a.loads().upper, b.loads().upper);
  for (int k = 0; k < 50; ++k) {
    a.step();
    b.step();
  }
  ASSERT_GT(a.bonds().broken_count(), 0u);
  test::expect_lockstep(a, b);
  EXPECT_TRUE(same_bits(a.particles().force, b.particles().force));
  // A state of velocity Verlet has no slow force: restoring it under K > 1 is refused by name.
  Simulation verlet(test::config_with(test::coarse({"plates.speed=4", "shell.break_ratio=1.03"})), test::kThreads);
  try {
    b.restore(verlet.save_state());
    ADD_FAILURE() << "a state without slow_force was restored under integrator.respa = 3";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slow_force"), std::string::npos) << e.what();
  }
}

namespace {

// A closed system: the small filled capsule between analytic walls that neither move during the
// run (settle.duration is longer) nor touch it, the fluid set moving at random; no viscosity
// (alpha = 0: every force is conservative), bonds that never break, fixed dt. Then
// E = KE + PE + sum m u(rho) is conserved by the dynamics, and its change is the integrator's error.
// Returns max |E(t) - E(0)| / KE(0) over `duration` of simulated time.
double energy_error(int k, double dt, double duration, double sound_speed) {
  char c0[64], step[64];
  std::snprintf(c0, sizeof c0, "fluid.sound_speed=%.17g", sound_speed);
  std::snprintf(step, sizeof step, "integrator.dt=%.17g", dt);
  Simulation sim(
      test::config_with({"lattice.spacing=1e-6", "capsule.outer_diameter=12e-6", "capsule.inner_diameter=8e-6",
                         "plates.width=16e-6", "plates.model=wall", "plates.clearance=2e-6", "settle.duration=1",
                         "run.max_time=10", "fluid.alpha=0", "shell.break_ratio=10", "repulsion.shift_force=true",
                         "integrator.timestep=fixed", step, c0, "integrator.respa=" + std::to_string(k)}),
      test::kThreads);
  shake(sim, sim.particles().fluid, 0.05 * sound_speed, 11);
  auto energy = [&] { return sim.kinetic_energy() + sim.potential_energy() + test::fluid_internal_energy(sim); };
  const double ke0 = sim.kinetic_energy(), e0 = energy();
  const auto outer_steps = static_cast<long>(std::llround(duration / (k * dt)));
  const long every = std::max(1L, outer_steps / 100);
  double worst = 0;
  for (long n = 1; n <= outer_steps; ++n) {
    sim.step();
    if (n % every == 0 || n == outer_steps) worst = std::max(worst, std::abs(energy() - e0));
  }
  EXPECT_EQ(sim.bonds().broken_count(), 0u);
  return worst / ke0;
}

}  // namespace

TEST(Respa, EnergyErrorIsSecondOrderInTheOuterStep) {
  // The reversible split is second order in the outer step K dt. Measured on this scene (c0 = 30
  // m/s, fluid at 1.5 m/s rms, 2e-7 s), max |dE| / KE(0): velocity Verlet 1.74e-6 at dt = 2e-10 s and
  // 4.36e-7 at 1e-10 s (4.0x); K dt = 1.6 ns: 1.115e-4 (K = 8, dt = 2e-10 s, and K = 16, dt =
  // 1e-10 s alike: the outer step sets the error, the fast dt does not); 3.2 ns: 4.469e-4 (4.01x);
  // 6.4 ns: 1.798e-3 (4.02x). The test asks: halving the outer step, by K at a fixed dt or by dt at a
  // fixed K, cuts the error by 3-5x (4 for second order; the bounds leave room for the fast part,
  // 1.5 % of the smallest error here, and for higher orders); the same outer step by two K and dt
  // gives the same error within 10 %; the split's error is the slow part's (over 10x velocity
  // Verlet's at the same dt); and it stays below 1e-3 of KE(0) at 1.6 ns (9x the measured).
  // repulsion.shift_force = true: Eq. 12's force jump at sigma makes a first-order error of its own
  // (7e-5 at 2e-10 s in velocity Verlet), which would hide the orders.
  const double verlet = energy_error(1, 2e-10, 2e-7, 30.0);
  const double k8 = energy_error(8, 2e-10, 2e-7, 30.0);         // K dt = 1.6 ns
  const double k16 = energy_error(16, 2e-10, 2e-7, 30.0);       // 3.2 ns
  const double k16_fine = energy_error(16, 1e-10, 2e-7, 30.0);  // 1.6 ns
  EXPECT_GT(k8, 10 * verlet) << "the split's error is not the slow part's";
  EXPECT_LT(k8, 1e-3);
  EXPECT_GE(k16 / k8, 3.0) << k16 << " against " << k8;
  EXPECT_LE(k16 / k8, 5.0) << k16 << " against " << k8;
  EXPECT_GE(k16 / k16_fine, 3.0) << k16 << " against " << k16_fine;
  EXPECT_LE(k16 / k16_fine, 5.0) << k16 << " against " << k16_fine;
  EXPECT_NEAR(k16_fine / k8, 1.0, 0.1);
}
