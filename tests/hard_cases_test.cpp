// The hard cases (paper/DEVIATIONS.md D31), coarse and short enough for CI; the same scene
// files (tests/hard_cases/, paper/scenes/) run in full with `make stability`.
// Each case either completes with bounded energy and no NaN, or stops with a
// blow-up report naming particle, term and step, or (overlap) is refused.
//
// Bounded energy: the plate is the only source of work (gravity off, the
// lower plate fixed), and every potential energy is >= 0 (springs, Eq. 12
// inside sigma, the fluid's internal energy sum m u(rho) about rho0), so at
// every step
//   KE(t) <= W(t) + PE(0),   W = work of the upper plate on the capsule,
// with W summed per step by the trapezoid rule over the plate's travel and
// PE(0) including the internal energy of the boundary fluid's initial density
// deficit. A blow-up creates kinetic energy from nothing and breaks the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "analysis/run_summary.hpp"
#include "common/error.hpp"
#include "energy_support.hpp"
#include "scene/scene.hpp"
#include "simulation/simulation.hpp"
#include "sph/tait_eos.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

std::string scene_path(const std::string& name) {
  return std::string(CAPSIM_SOURCE_DIR) + "/tests/hard_cases/" + name + ".ini";
}

struct Outcome {
  std::int64_t steps = 0;
  bool completed = false;
  std::optional<BlowUpReport> blow_up;
  bool finite = true;
  double max_kinetic = 0;        // J
  double work = 0;               // J, plate work at the end
  double worst_excess = -1e300;  // J, max over t of KE(t) - W(t) - PE(0)
  double pe0 = 0;                // J
};

Outcome run_case(Simulation& sim, std::int64_t max_steps) {
  Outcome o;
  o.pe0 = sim.potential_energy() + test::fluid_internal_energy(sim);
  try {
    while (sim.stop_reason().empty() && o.steps < max_steps) {
      const double z0 = sim.upper_plate().z(), f0 = sim.loads().upper;
      sim.step();
      ++o.steps;
      o.work -= 0.5 * (f0 + sim.loads().upper) * (sim.upper_plate().z() - z0);
      const double ke = sim.kinetic_energy();
      o.finite = o.finite && std::isfinite(ke) && std::isfinite(o.work);
      o.max_kinetic = std::max(o.max_kinetic, ke);
      o.worst_excess = std::max(o.worst_excess, ke - o.work - o.pe0);
    }
    o.completed = !sim.stop_reason().empty();
  } catch (const BlowUpError& e) {
    o.blow_up = e.report();
  }
  return o;
}

void expect_completed_and_bounded(const Outcome& o) {
  ASSERT_FALSE(o.blow_up) << o.blow_up->message;
  EXPECT_TRUE(o.finite);
  EXPECT_GT(o.work, 0.0);
  EXPECT_LE(o.worst_excess, 0.0) << "kinetic energy above the plate's work: max KE " << o.max_kinetic << " J, W "
                                 << o.work << " J, PE(0) " << o.pe0 << " J";
}

}  // namespace

TEST(HardCases, StiffestMostBrittleShellBreaksWithoutBlowingUp) {
  // kb = 14 N/m, r_max = 1.03 r0 (the grid's corner), coarse, 2 m/s to 50 %.
  Simulation sim(load_scene_file(std::string(CAPSIM_SOURCE_DIR) + "/paper/scenes/grid-kb14-rmax1.03.ini",
                                 test::coarse({"plates.speed=2", "run.end_displacement=0.5"})),
                 test::kThreads);
  const Outcome o = run_case(sim, 100000);
  expect_completed_and_bounded(o);
  EXPECT_TRUE(o.completed);
  EXPECT_GT(sim.bonds().broken_count(), 0u);
}

TEST(HardCases, PlateAtTenMetresPerSecond) {
  Simulation sim(load_scene_file(scene_path("plate-10ms"), test::coarse()), test::kThreads);
  const Outcome o = run_case(sim, 100000);
  expect_completed_and_bounded(o);
  EXPECT_TRUE(o.completed);
  EXPECT_GE(sim.displacement(), 0.7);
}

TEST(HardCases, SoundSpeed1100AtItsStabilityLimit) {
  // c0 = 1100 m/s, adaptive dt at safety 1; coarse, 2 m/s to 30 %.
  Simulation sim(load_scene_file(scene_path("c0-1100"), test::coarse({"plates.speed=2", "run.end_displacement=0.3"})),
                 test::kThreads);
  const Outcome o = run_case(sim, 100000);
  expect_completed_and_bounded(o);
  EXPECT_TRUE(o.completed);
  // The acoustic limit h / c0 = 1.6 ns is the one the step follows.
  EXPECT_LT(sim.dt_max_used(), 1.1 * sim.config().support_radius() / 1100.0);
}

TEST(HardCases, ThreeTimesThePaperParticleCountStartsStably) {
  // The full 3x resolution (35k capsule particles), its first 150 steps at 2 m/s:
  // the start-up transient and the first contact, no more (CI time).
  const SceneConfig c = load_scene_file(scene_path("fine-3x"), {"plates.speed=2", "run.max_steps=150"});
  Simulation sim(c, test::kThreads);
  const auto& p = sim.particles();
  EXPECT_NEAR(double(p.fluid.size() + p.shell.size()) / double(kPaperFluidParticles + kPaperShellParticles), 3.0, 0.3);
  const Outcome o = run_case(sim, 150);
  ASSERT_FALSE(o.blow_up) << o.blow_up->message;
  EXPECT_TRUE(o.finite);
  EXPECT_LE(o.worst_excess, 0.0);
  EXPECT_EQ(o.steps, 150);
}

TEST(HardCases, FluidJettingOutLeavesTheDomainAsReleased) {
  // Coarse, 2 m/s. No particle is lost from the books, each one that left
  // counts as released, and the run never stops for it. The domain is
  // 1.15 R_out here (1.3 in the scene): with the energy-consistent coupling
  // (D8) no coarse fluid particle got past 1.3 R_out by 80 %.
  Simulation sim(load_scene_file(scene_path("jet-escape"), test::coarse({"plates.speed=2", "run.domain_factor=1.15"})),
                 test::kThreads);
  double mass0 = 0;
  for (auto i = sim.particles().fluid.begin; i < sim.particles().fluid.end; ++i) mass0 += sim.particles().mass[i];
  const Outcome o = run_case(sim, 200000);
  expect_completed_and_bounded(o);
  EXPECT_TRUE(o.completed);
  const ParticleSystem& p = sim.particles();
  std::size_t gone = 0;
  double mass = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) {
    gone += !p.active[i];
    mass += p.mass[i];
    if (!p.active[i]) {
      EXPECT_EQ(p.velocity[i], Vec3::Zero()) << "particle " << i;
    }
  }
  EXPECT_GT(gone, 0u);
  EXPECT_EQ(mass, mass0);
  const Observables obs = sim.observe();
  EXPECT_GE(obs.fluid_released_fraction * double(p.fluid.size()), double(gone));
  EXPECT_LE(obs.fluid_released_fraction, 1.0);
  // A shell particle that left took its bonds with it.
  for (std::size_t b = 0; b < sim.bonds().size(); ++b)
    if (!p.active[sim.bonds().i(b)] || !p.active[sim.bonds().j(b)]) {
      EXPECT_FALSE(sim.bonds().intact(b)) << "bond " << b;
    }
}

TEST(HardCases, AbsurdFixedStepStopsWithADiagnostic) {
  Simulation sim(load_scene_file(scene_path("absurd-dt"), test::coarse()), test::kThreads);
  const Outcome o = run_case(sim, 1000);
  ASSERT_TRUE(o.blow_up);
  EXPECT_GE(o.blow_up->particle, 0);
  EXPECT_FALSE(o.blow_up->term.empty());
  EXPECT_EQ(o.blow_up->step, o.steps + 1);
  EXPECT_NE(o.blow_up->message.find("step " + std::to_string(o.blow_up->step)), std::string::npos);
}

TEST(HardCases, OverlappingInitialParticlesAreRefused) {
  try {
    build_scene(load_scene_file(scene_path("overlap"), test::coarse()));
    FAIL() << "the overlap scene was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overlapping initial particles"), std::string::npos) << e.what();
  }
}
