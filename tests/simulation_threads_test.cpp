// Each Simulation runs on the thread count it was built with (every parallel region asks for it),
// not on OpenMP's process-wide setting: two simulations of different counts stepped in turn in
// one process give, bit for bit, what each gives alone at its count.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

// Contact, breakage and the fluid within a few hundred steps: every kind of pass and reduction.
SceneConfig scene() { return test::config_with(test::coarse({"plates.speed=2", "shell.break_ratio=1.01"})); }
constexpr int kSteps = 300;

struct Trajectory {
  std::vector<Vec3> position, velocity;
  std::vector<double> density;
  double plate_force = 0, dt = 0;
  std::size_t broken = 0;
};

Trajectory state_of(const Simulation& sim) {
  const ParticleSystem& p = sim.particles();
  return {p.position, p.velocity, p.density, sim.loads().upper, sim.dt(), sim.bonds().broken_count()};
}

Trajectory alone(int threads) {
  Simulation sim(scene(), threads);
  for (int k = 0; k < kSteps; ++k) sim.step();
  return state_of(sim);
}

void expect_same(const Trajectory& a, const Trajectory& b, const char* what) {
  EXPECT_EQ(a.position, b.position) << what;
  EXPECT_EQ(a.velocity, b.velocity) << what;
  EXPECT_EQ(a.density, b.density) << what;
  EXPECT_EQ(a.plate_force, b.plate_force) << what;
  EXPECT_EQ(a.dt, b.dt) << what;
  EXPECT_EQ(a.broken, b.broken) << what;
}

}  // namespace

TEST(SimulationThreads, TwoCountsInOneProcessAreEachTheirOwnRun) {
  const Trajectory one = alone(1), two = alone(2);
  // The counts must make a difference, or the comparison below could not tell them apart:
  // two threads add the per-thread force buffers in another order.
  ASSERT_NE(one.position, two.position) << "1 and 2 threads gave the same bits: the test would show nothing";

  // Process-wide settings that a Simulation must not read: a third count, and dynamic teams off.
  const int saved = omp_get_max_threads();
  omp_set_num_threads(3);
  Simulation a(scene(), 1), b(scene(), 2);
  EXPECT_EQ(a.threads(), 1);
  EXPECT_EQ(b.threads(), 2);
  for (int k = 0; k < kSteps; ++k) {
    a.step();
    b.step();
  }
  omp_set_num_threads(saved);
  expect_same(state_of(a), one, "1 thread beside a 2-thread simulation");
  expect_same(state_of(b), two, "2 threads beside a 1-thread simulation");
  EXPECT_GT(one.broken, 0u) << "no bond broke: the breakage pass was not exercised";
}

TEST(SimulationThreads, ACountOutsideTheSupportedRangeIsRefused) {
  EXPECT_THROW(Simulation(scene(), 0), Error);
  EXPECT_THROW(Simulation(scene(), OrderedSum::kMaxThreads + 1), Error);
}
