// Checkpoint/restart: a run that dies (as under kill -9) and is continued
// with `capsim run --restart` ends in the very same state, bit for bit, as
// the run that was never interrupted (same thread count); and restart
// refuses what it cannot continue.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "file_support.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"
#include "lockstep.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;
using test::fresh_dir;
using test::slurp;
namespace fs = std::filesystem;

namespace {

// Exit status of a capsim command line (stderr to `err`).
int run_capsim(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string(CAPSIM_BINARY) + " " + args + " --quiet 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A coarse capsule crushed at 4 m/s with brittle bonds: bonds break, the
// lists are rebuilt and the adaptive dt varies within the 300 steps.
const std::string kScene =
    "--defaults --set lattice.spacing=1.6e-6 --set plates.speed=4 --set shell.break_ratio=1.03 --set run.max_steps=300 "
    "--set output.frame_interval=1e-7 --set output.observable_interval=2.5e-8 --threads 2";

// Every value of a dataset, as raw bytes.
std::vector<char> raw(const fs::path& file, const std::string& path) {
  h5::Handle f = h5::open_file_readonly(file.string());
  h5::Handle d = h5::open_dataset(f.id(), path);
  h5::Handle type(H5Dget_type(d.id()), H5Tclose);
  std::size_t bytes = H5Tget_size(type.id());
  for (hsize_t n : h5::shape(d.id())) bytes *= n;
  std::vector<char> out(bytes);
  if (bytes) {
    EXPECT_GE(H5Dread(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
  }
  return out;
}

// The last row of a frame series, as raw bytes.
std::vector<char> last_frame(const fs::path& file, const std::string& element) {
  const std::vector<char> all = raw(file, element + "/value");
  h5::Handle f = h5::open_file_readonly(file.string());
  const auto shape = h5::shape(h5::open_dataset(f.id(), element + "/value").id());
  const std::size_t row = all.size() / shape[0];
  return {all.end() - static_cast<std::ptrdiff_t>(row), all.end()};
}

void expect_same_bits(const std::vector<char>& a, const std::vector<char>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size()), 0) << what << " differs";
}

// Runs SCENE once whole (REF) and once killed after step 200 then restarted from its last checkpoint
// (CUT); returns that checkpoint.
Checkpoint crash_and_restart(const std::string& scene, const fs::path& ref, const fs::path& cut, const fs::path& err) {
  EXPECT_EQ(run_capsim("run " + scene + " -o " + ref.string(), err), 0) << slurp(err);
  // Dies after step 200 without closing anything; the last checkpoint is older.
  EXPECT_EQ(run_capsim("run " + scene + " -o " + cut.string() + " --crash-after-steps 200", err), 137);
  Checkpoint ckpt = read_checkpoint(cut / kCheckpointFile);
  EXPECT_GT(ckpt.state.step, 1);
  EXPECT_LT(ckpt.state.step, 200);
  EXPECT_EQ(run_capsim("run --restart " + cut.string(), err), 0) << slurp(err);
  return ckpt;
}

// The restarted run's record is the uninterrupted one's bit for bit: the final state, the broken
// bonds, every frame and observable row (those before the checkpoint kept once, those after it
// written again) and observables.csv; and bonds broke, so the window is not trivial.
void expect_same_record(const fs::path& ref, const fs::path& cut) {
  const fs::path a = ref / "run.h5", b = cut / "run.h5";
  for (const char* el : {layout::kPosition, layout::kVelocity, layout::kDensity, layout::kActive})
    expect_same_bits(last_frame(a, el), last_frame(b, el), std::string("final ") + el);
  expect_same_bits(raw(a, layout::kBondBreakStep), raw(b, layout::kBondBreakStep), "bond break steps");
  expect_same_bits(raw(a, layout::kBondBreakTime), raw(b, layout::kBondBreakTime), "bond break times");
  expect_same_bits(raw(a, std::string(layout::kPosition) + "/step"), raw(b, std::string(layout::kPosition) + "/step"),
                   "frame steps");
  expect_same_bits(raw(a, std::string(layout::kPosition) + "/value"), raw(b, std::string(layout::kPosition) + "/value"),
                   "all frames");
  expect_same_bits(raw(a, std::string(layout::kObservables) + "/plate_force/value"),
                   raw(b, std::string(layout::kObservables) + "/plate_force/value"), "plate force rows");
  EXPECT_EQ(slurp(ref / "observables.csv"), slurp(cut / "observables.csv"));
  EXPECT_GT(nlohmann::json::parse(slurp(ref / "summary.json"))["bonds_broken"].get<long>(), 0);
}

}  // namespace

TEST(Restart, AfterACrashReachesTheUninterruptedStateBitForBit) {
  const fs::path ref = fresh_dir("capsim_restart_ref"), cut = fresh_dir("capsim_restart_cut");
  const fs::path err = fs::path(testing::TempDir()) / "capsim_restart.err";
  const Checkpoint ckpt = crash_and_restart(kScene, ref, cut, err);
  expect_same_record(ref, cut);

  const auto ja = nlohmann::json::parse(slurp(ref / "summary.json"));
  const auto jb = nlohmann::json::parse(slurp(cut / "summary.json"));
  for (const char* key : {"status", "steps", "peak_force_N", "displacement_at_peak", "first_break_step", "bonds_broken",
                          "fluid_released_fraction", "final_displacement", "dt_min_s", "dt_max_s", "neighbor_builds",
                          "rupture_displacement"})
    EXPECT_EQ(ja[key], jb[key]) << key;
  EXPECT_EQ(ja["restarts"].get<int>(), 0);
  EXPECT_EQ(jb["restarts"].get<int>(), 1);
  h5::Handle f = h5::open_file_readonly((cut / "run.h5").string());
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  EXPECT_EQ(h5::read_int_attribute(params.id(), "last_restart_step"), ckpt.state.step);
}

TEST(Restart, UnderRespaAfterACrashReachesTheUninterruptedStateBitForBit) {
  // integrator.respa = 3: checkpoints are written between outer steps and hold the slow class's
  // force apart (simulation/respa_step.cpp); the crash comes at the first outer step past step 200.
  const fs::path ref = fresh_dir("capsim_restart_respa_ref"), cut = fresh_dir("capsim_restart_respa_cut");
  const fs::path err = fs::path(testing::TempDir()) / "capsim_restart_respa.err";
  const Checkpoint ckpt = crash_and_restart(kScene + " --set integrator.respa=3", ref, cut, err);
  EXPECT_EQ(ckpt.state.step % 3, 0) << "a checkpoint inside an outer step";
  EXPECT_EQ(ckpt.state.slow_force.size(), ckpt.state.force.size());
  expect_same_record(ref, cut);
}

TEST(Restart, SaveAndRestoreInMemoryContinueIdentically) {
  // The same property without files: a second Simulation restored from the
  // first one's state after 150 steps goes on in lockstep with it.
  const SceneConfig c = test::config_with(test::coarse({"plates.speed=4", "shell.break_ratio=1.03"}));
  Simulation a(c, test::kThreads);
  for (int k = 0; k < 150; ++k) a.step();
  Simulation b(c, test::kThreads);
  b.restore(a.save_state());
  for (int k = 0; k < 150; ++k) {
    a.step();
    b.step();
  }
  ASSERT_GT(a.bonds().broken_count(), 0u);
  test::expect_lockstep(a, b);
  EXPECT_EQ(a.neighbors().builds(), b.neighbors().builds());
}

TEST(Restart, RefusesADirectoryWithoutACheckpoint) {
  const fs::path dir = fresh_dir("capsim_restart_none");
  const fs::path err = fs::path(testing::TempDir()) / "capsim_restart_none.err";
  fs::create_directories(dir);
  EXPECT_EQ(run_capsim("run --restart " + dir.string(), err), 2);
  EXPECT_NE(slurp(err).find(dir.string() + ": no checkpoint.h5 to restart from"), std::string::npos) << slurp(err);
  // A run made with checkpoints off has its files but still no checkpoint.
  ASSERT_EQ(
      run_capsim(
          "run --defaults --set lattice.spacing=1.6e-6 --set run.max_steps=5 --set output.checkpoint_interval=0 -o " +
              dir.string(),
          err),
      0)
      << slurp(err);
  EXPECT_TRUE(fs::exists(dir / "run.h5"));
  EXPECT_EQ(run_capsim("run --restart " + dir.string(), err), 2);
  EXPECT_NE(slurp(err).find("no checkpoint.h5 to restart from"), std::string::npos) << slurp(err);
}

TEST(Restart, RefusesACompletedRunAndSceneArguments) {
  const fs::path dir = fresh_dir("capsim_restart_done");
  const fs::path err = fs::path(testing::TempDir()) / "capsim_restart_done.err";
  ASSERT_EQ(run_capsim("run --defaults --set lattice.spacing=1.6e-6 --set run.max_steps=5 -o " + dir.string(), err), 0);
  EXPECT_EQ(run_capsim("run --restart " + dir.string(), err), 2);
  EXPECT_NE(slurp(err).find("the run has completed: reached run.max_steps; there is nothing to restart"),
            std::string::npos)
      << slurp(err);
  EXPECT_EQ(run_capsim("run --restart " + dir.string() + " --set plates.speed=1", err), 2);
  EXPECT_NE(slurp(err).find("give no scene file and no --set"), std::string::npos) << slurp(err);
}
