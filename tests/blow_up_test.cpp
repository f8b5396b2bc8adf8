// The blow-up guard: NaN/Inf, a speed above integrator.max_speed, a step
// that moves a particle too far, and a collapsing adaptive dt each stop the
// run at that step with a report naming the particle and the force term;
// `capsim run` then ends with the last good state as its final frame, the
// diagnostic in summary.json and on stderr, and exit status 1.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "file_support.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;
using test::fresh_dir;
using test::slurp;
namespace fs = std::filesystem;

namespace {

// Steps until the guard fires; the report, or a failure if it never does.
BlowUpReport step_until_blow_up(Simulation& sim, int max_steps) {
  for (int k = 0; k < max_steps; ++k) {
    try {
      sim.step();
    } catch (const BlowUpError& e) {
      return e.report();
    }
  }
  ADD_FAILURE() << "no blow-up within " << max_steps << " steps";
  return {};
}

}  // namespace

TEST(BlowUpGuard, NanVelocityStopsAtOnceNamingTheParticle) {
  Simulation sim(test::config_with(test::coarse()), test::kThreads);
  for (int k = 0; k < 10; ++k) sim.step();
  const std::uint32_t i = sim.particles().fluid.begin;  // lowest index: flagged first
  sim.particles().velocity[i].x() = std::numeric_limits<double>::quiet_NaN();
  const BlowUpReport r = step_until_blow_up(sim, 1);
  EXPECT_EQ(r.particle, i);
  EXPECT_EQ(r.step, 11);
  EXPECT_EQ(r.kind, "fluid");
  EXPECT_NE(r.cause.find("non-finite velocity"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("fluid particle " + std::to_string(i)), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step 11"), std::string::npos) << r.message;
}

TEST(BlowUpGuard, SpeedAboveTheBoundNamesParticleAndTerm) {
  Simulation sim(test::config_with(test::coarse({"integrator.max_speed=50"})), test::kThreads);
  sim.step();
  const std::uint32_t i = sim.particles().shell.begin + 7;
  sim.particles().velocity[i] = Vec3(60.0, 0.0, 0.0);  // 60 m/s x ~2 ns: far below half a spacing
  const BlowUpReport r = step_until_blow_up(sim, 1);
  EXPECT_EQ(r.particle, i);
  EXPECT_EQ(r.kind, "shell");
  EXPECT_NE(r.cause.find("above integrator.max_speed = 50 m/s"), std::string::npos) << r.message;
  EXPECT_EQ(r.term, "shell bonds");  // a free shell particle is held by its bonds only
  EXPECT_GT(r.term_force, 0.0) << r.message;
}

TEST(BlowUpGuard, AStepThatOutrunsTheLatticeIsABlowUp) {
  // Fixed dt = 3e-8 s, some 20 x the stiffness limit: the shell explodes in a
  // few steps, before any particle reaches max_speed.
  Simulation sim(test::config_with(test::coarse({"plates.speed=2", "integrator.timestep=fixed", "integrator.dt=3e-8"})),
                 test::kThreads);
  const BlowUpReport r = step_until_blow_up(sim, 50);
  ASSERT_GE(r.particle, 0);
  EXPECT_NE(r.cause.find("lattice spacings in one step"), std::string::npos) << r.message;
  EXPECT_LT(r.velocity.norm(), 100.0);  // below max_speed: the travel criterion fired
  EXPECT_GT(r.velocity.norm() * 3e-8, 0.5 * 1.6e-6);
}

TEST(BlowUpGuard, CollapsingAdaptiveStepNamesTheParticleBehindIt) {
  // The central fluid particle at 1 km/s (speed and travel bounds lifted)
  // makes the acoustic limit 0.5 h / (c0 + v) ~ 8.8e-10 s, below dt_min = 1e-9 s.
  Simulation sim(test::config_with(test::coarse(
                     {"integrator.max_speed=1e5", "integrator.max_step_travel=1e3", "integrator.dt_min=1e-9"})),
                 test::kThreads);
  const ParticleSystem& p = sim.particles();
  std::uint32_t i = p.fluid.begin;
  for (auto k = p.fluid.begin; k < p.fluid.end; ++k)
    if (p.position[k].norm() < p.position[i].norm()) i = k;
  sim.particles().velocity[i] = Vec3(0.0, 0.0, 1000.0);
  const BlowUpReport r = step_until_blow_up(sim, 1);
  EXPECT_EQ(r.particle, i);
  EXPECT_NE(r.cause.find("fell below integrator.dt_min"), std::string::npos) << r.message;
  EXPECT_NE(r.cause.find("acoustic CFL"), std::string::npos) << r.message;
}

TEST(BlowUpGuard, RunEndsWithTheLastGoodFrameAndTheDiagnostic) {
  const fs::path dir = fs::path(testing::TempDir()) / "capsim_blowup";
  fs::remove_all(dir);
  const fs::path err = dir.string() + ".err";
  const std::string cmd =
      std::string(CAPSIM_BINARY) +
      " run --defaults --set lattice.spacing=1.6e-6 --set plates.speed=2 --set integrator.timestep=fixed "
      "--set integrator.dt=3e-8 --set output.frame_interval=1e-6 "
      "--set output.observable_interval=2e-7 --threads 2 --quiet -o " +
      dir.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);

  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  const std::string st = j["status"].get<std::string>();
  EXPECT_EQ(st.rfind("failed: blow-up at step ", 0), 0u) << st;
  ASSERT_TRUE(j.contains("failure"));
  const auto& fail = j["failure"];
  const long particle = fail["particle"].get<long>();
  const long step = fail["step"].get<long>();
  const long good = fail["last_good_step"].get<long>();
  EXPECT_GE(particle, 0);
  EXPECT_FALSE(fail["term"].get<std::string>().empty());
  EXPECT_LT(good, step);
  EXPECT_EQ(j["final_frame"], "last good state before the failure");
  // stderr names particle, term and step too.
  const std::string e = slurp(err);
  EXPECT_NE(e.find("particle " + std::to_string(particle)), std::string::npos) << e;
  EXPECT_NE(e.find("step " + std::to_string(step)), std::string::npos) << e;
  EXPECT_NE(e.find("largest: " + fail["term"].get<std::string>()), std::string::npos) << e;

  // The final frame of run.h5 is the last good state: finite, slower than the bounds.
  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  EXPECT_EQ(h5::read_int_attribute(params.id(), "last_good_step"), good);
  EXPECT_EQ(h5::read_string_attribute(params.id(), "status"), st);
  h5::Handle steps = h5::open_dataset(f.id(), std::string(layout::kVelocity) + "/step");
  h5::Handle vel = h5::open_dataset(f.id(), std::string(layout::kVelocity) + "/value");
  const auto shape = h5::shape(vel.id());
  std::int64_t last_step = -1;
  h5::read_rows(steps.id(), H5T_NATIVE_INT64, shape[0] - 1, 1, &last_step);
  EXPECT_EQ(last_step, good);
  std::vector<Vec3> v(shape[1]);
  h5::read_rows(vel.id(), H5T_NATIVE_DOUBLE, shape[0] - 1, 1, v.data());
  double v_max = 0;
  for (const Vec3& x : v) v_max = std::max(v_max, x.norm());
  EXPECT_TRUE(std::isfinite(v_max));
  EXPECT_LT(v_max * 3e-8, 0.5 * 1.6e-6);
}

namespace {

// `capsim run --defaults` at the QUICK spacing with `sets` (each "--set k=v"), into a fresh folder:
// the exit status, summary.json and run.h5's recorded last good step.
struct FailedRun {
  int exit_status = -1;
  nlohmann::json summary;
  std::int64_t run_file_last_good = -1;
};

FailedRun run_to_failure(const std::string& name, const std::string& sets) {
  const fs::path dir = fresh_dir(name);
  const std::string cmd = std::string(CAPSIM_BINARY) + " run --defaults --set lattice.spacing=1.6e-6 " + sets +
                          " --set output.observable_interval=2e-9 --threads 2 --quiet -o " + dir.string() + " 2>" +
                          dir.string() + ".err";
  FailedRun r;
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status)) {
    ADD_FAILURE() << "no exit status: " << cmd;
    return r;
  }
  r.exit_status = WEXITSTATUS(status);
  r.summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  if (h5::has_attribute(params.id(), "last_good_step"))
    r.run_file_last_good = h5::read_int_attribute(params.id(), "last_good_step");
  return r;
}

// What every blow-up of a run leaves: exit status 1, the report, the last good state as the final frame.
void expect_blow_up_ending(const FailedRun& r, const std::string& kind, const std::string& cause) {
  EXPECT_EQ(r.exit_status, 1);
  const std::string st = r.summary["status"].get<std::string>();
  EXPECT_EQ(st.rfind("failed: blow-up at step ", 0), 0u) << st;
  ASSERT_TRUE(r.summary.contains("failure")) << st;
  const auto& fail = r.summary["failure"];
  EXPECT_EQ(fail["kind"], kind) << st;
  EXPECT_NE(fail["cause"].get<std::string>().find(cause), std::string::npos) << fail["cause"];
  EXPECT_LT(fail["last_good_step"].get<long>(), fail["step"].get<long>());
  EXPECT_EQ(r.run_file_last_good, fail["last_good_step"].get<long>());
  EXPECT_EQ(r.summary["final_frame"], "last good state before the failure");
}

}  // namespace

TEST(BlowUpGuard, AParticleBeyondAWallIsABlowUpNamingIt) {
  Simulation sim(test::config_with(test::coarse({"plates.model=wall"})), test::kThreads);
  sim.step();
  // The lowest shell particle, past the wall (its bonds break in that step's pass: 1.8 um down).
  const ParticleSystem& p = sim.particles();
  std::uint32_t i = p.shell.begin;
  for (auto k = p.shell.begin; k < p.shell.end; ++k)
    if (p.position[k].z() < p.position[i].z()) i = k;
  sim.particles().position[i].z() = sim.scene().plates.lower_z - 1e-8;
  const BlowUpReport r = step_until_blow_up(sim, 1);
  EXPECT_EQ(r.particle, i);
  EXPECT_EQ(r.kind, "shell");
  EXPECT_EQ(r.step, 2);
  EXPECT_NE(r.cause.find("crossed the lower plate"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("wall repulsion cannot evaluate the state"), std::string::npos) << r.message;
  EXPECT_EQ(r.term, "wall repulsion");  // the term that found the failure
  EXPECT_EQ(r.term_force, 0.0);
  EXPECT_NE(r.message.find("failing: wall repulsion"), std::string::npos) << r.message;
  // The wall's passes stopped before their reductions (the last in the report's own evaluation): the
  // next pass must start from zeroed thread buffers, so that two passes give the same forces.
  sim.particles().position[i].z() = sim.scene().plates.lower_z + 1e-8;
  sim.compute_forces();
  const std::vector<Vec3> first = p.force;
  sim.compute_forces();
  EXPECT_EQ(p.force, first);
}

TEST(BlowUpGuard, AForceDrivenPlateFasterThanTheBoundsIsABlowUp) {
  // 1e9 N/s on the plate's 1e-12 kg: it would pass through the capsule and the lower plate in its
  // second step (the run then said "completed" at 135 % of H0). The speed bound fires first; lifted,
  // the travel bound.
  for (const char* max_speed : {"integrator.max_speed=100", "integrator.max_speed=1e6"}) {
    Simulation sim(test::config_with(test::coarse({"plates.drive=force", "plates.force_rate=1e9", max_speed})),
                   test::kThreads);
    const BlowUpReport r = step_until_blow_up(sim, 5);
    EXPECT_EQ(r.particle, -1);
    EXPECT_EQ(r.kind, "upper plate");
    const bool speed_bound = std::string(max_speed) == "integrator.max_speed=100";
    EXPECT_NE(r.cause.find(speed_bound ? "above integrator.max_speed = 100 m/s" : "lattice spacings in one step"),
              std::string::npos)
        << r.message;
    EXPECT_GT(sim.upper_plate().z(), sim.scene().plates.lower_z);
  }
}

TEST(BlowUpGuard, PlatesThatCrossedEachOtherAreABlowUp) {
  // The travel and speed bounds lifted: the plate jumps below the lower plate in one step.
  Simulation sim(test::config_with(test::coarse({"plates.drive=force", "plates.force_rate=1e9",
                                                 "integrator.max_speed=1e9", "integrator.max_step_travel=1e9"})),
                 test::kThreads);
  const BlowUpReport r = step_until_blow_up(sim, 5);
  EXPECT_EQ(r.kind, "upper plate");
  EXPECT_NE(r.cause.find("crossed the lower plate"), std::string::npos) << r.message;
}

TEST(BlowUpGuard, ARunWhoseParticleCrossesAWallEndsAsABlowUp) {
  // 20 x the stable dt with the speed and travel bounds lifted: the shell flies through the walls.
  const FailedRun r =
      run_to_failure("capsim_wall_crossing",
                     "--set plates.model=wall --set plates.speed=2 --set integrator.timestep=fixed --set "
                     "integrator.dt=3e-8 --set integrator.max_speed=1e6 --set integrator.max_step_travel=1e6");
  expect_blow_up_ending(r, "shell", "plate (z = ");
  EXPECT_EQ(r.summary["failure"]["term"], "wall repulsion");
}

TEST(BlowUpGuard, ARunWhoseForceDrivenPlateRunsAwayEndsAsABlowUp) {
  const FailedRun r = run_to_failure("capsim_plate_outrun", "--set plates.drive=force --set plates.force_rate=1e9");
  expect_blow_up_ending(r, "upper plate", "above integrator.max_speed");
}
