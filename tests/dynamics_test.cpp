// Whole-system checks: rest state, energy conservation, determinism,
// momentum balance (mass accounting when fluid leaves: hard_cases_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

TEST(Dynamics, FilledCapsuleAtRestStaysAtRest) {
  // Plate held 5 um away; 3000 adaptive steps (~9 us). Bounds: the boundary
  // fluid's 2 % density deficit relaxes with speeds far below c0 = 1.1 m/s.
  Simulation sim(test::config_with(test::coarse({"plates.clearance=5e-6", "plates.speed=1e-6", "run.max_time=10"})),
                 test::kThreads);
  double v_max = 0, dev_max = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    if (k % 100 == 0) {
      const Observables o = sim.observe();
      v_max = std::max(v_max, o.max_speed);
      dev_max = std::max(dev_max, o.max_density_deviation);
    }
  }
  EXPECT_LT(v_max, 0.01);  // m/s
  EXPECT_LT(dev_max, 0.03);
  EXPECT_EQ(sim.bonds().broken_count(), 0u);
  EXPECT_EQ(sim.loads().upper, 0.0);
}

namespace {

// An empty coarse shell with no contact, fixed dt = 5e-11 s (omega dt ~ 0.02),
// and random shell velocities (0.02 m/s rms per component).
SceneConfig free_shell(const std::string& extra) {
  return test::config_with(
      test::coarse({"fluid.enabled=false", "plates.model=wall", "plates.clearance=1e-5", "plates.speed=1e-6",
                    "run.max_time=20", "integrator.timestep=fixed", "integrator.dt=5e-11", extra}));
}

void shake_shell(Simulation& sim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 0.02);
  ParticleSystem& p = sim.particles();
  for (auto i = p.shell.begin; i < p.shell.end; ++i) p.velocity[i] = Vec3(g(rng), g(rng), g(rng));
}

}  // namespace

TEST(Dynamics, UndampedSpringNetworkConservesEnergy) {
  // Velocity Verlet on the undamped network: total energy within 1e-3 of its start.
  Simulation sim(free_shell("shell.break_ratio=10"), test::kThreads);
  shake_shell(sim, 1);
  const double e0 = sim.kinetic_energy() + sim.potential_energy();
  double worst = 0;
  for (int k = 1; k <= 4000; ++k) {
    sim.step();
    if (k % 200 == 0) worst = std::max(worst, std::abs(sim.kinetic_energy() + sim.potential_energy() - e0));
  }
  EXPECT_GT(sim.potential_energy(), 0.1 * e0);  // energy really moved into the springs
  EXPECT_LT(worst, 1e-3 * e0);
}

TEST(Dynamics, SameInputAndThreadsGiveIdenticalResults) {
  auto run = [] {
    Simulation sim(test::config_with(test::coarse({"plates.speed=2", "shell.break_ratio=1.03"})), test::kThreads);
    for (int k = 0; k < 1500; ++k) sim.step();
    return std::make_pair(sim.particles().position, sim.bonds().broken_count());
  };
  const auto a = run(), b = run();
  EXPECT_GT(a.second, 0u);  // the case is not trivial: bonds broke
  EXPECT_EQ(a.second, b.second);
  ASSERT_EQ(a.first.size(), b.first.size());
  for (std::size_t i = 0; i < a.first.size(); ++i) ASSERT_EQ(a.first[i], b.first[i]) << "particle " << i;
}

TEST(Dynamics, InternalForcesBalanceThePlates) {
  // Newton's third law for the whole system: the forces on all particles,
  // plate particles included, sum to zero (gravity off).
  Simulation sim(test::config_with(test::coarse({"plates.speed=1"})), test::kThreads);
  for (int k = 0; k < 2500; ++k) sim.step();
  ASSERT_GT(sim.loads().upper, 0.0);
  Vec3 total = Vec3::Zero();
  for (const auto& f : sim.particles().force) total += f;
  EXPECT_LT(total.norm(), 1e-9 * sim.loads().upper);
}

TEST(Dynamics, BondDashpotDissipatesAndConservesMomentum) {
  Simulation sim(free_shell("shell.damping_ratio=0.2"), test::kThreads);
  shake_shell(sim, 4);
  const ParticleSystem& p = sim.particles();
  auto momentum = [&] {
    Vec3 m = Vec3::Zero();
    for (auto i = p.shell.begin; i < p.shell.end; ++i) m += p.mass[i] * p.velocity[i];
    return m;
  };
  const Vec3 m0 = momentum();
  double previous = sim.kinetic_energy() + sim.potential_energy();
  const double e0 = previous;
  for (int block = 0; block < 10; ++block) {
    for (int k = 0; k < 200; ++k) sim.step();
    const double e = sim.kinetic_energy() + sim.potential_energy();
    EXPECT_LT(e, previous) << "block " << block;
    previous = e;
  }
  EXPECT_LT(previous, 0.8 * e0);
  // The lower plate touches the shell and may push along z only.
  double scale = 0;
  for (auto i = p.shell.begin; i < p.shell.end; ++i) scale += p.mass[i] * 0.02;
  const Vec3 dm = momentum() - m0;
  EXPECT_LT(std::hypot(dm.x(), dm.y()), 1e-10 * scale);
}
