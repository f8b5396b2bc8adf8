// Run outputs (io/): run.h5 layout and units, xdmf, csv, summary.json, and a
// readable file after SIGINT.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/run_command.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"

using namespace capsim;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(RunOutput, WritesAllFilesWithUnitsAndResolvedConfig) {
  const fs::path dir = fresh_dir("capsim_out");
  RunOptions o;
  o.overrides = {"lattice.spacing=1.6e-6", "plates.speed=1", "run.end_displacement=0.05",
                 "output.frame_interval=2e-7", "output.observable_interval=1e-7"};
  o.output_dir = dir.string();
  o.threads = 2;
  o.quiet = true;
  ASSERT_EQ(run_scene(o), 0);

  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  h5::Handle pos = h5::open_dataset(f.id(), std::string(layout::kPosition) + "/value");
  const auto shape = h5::shape(pos.id());
  ASSERT_EQ(shape.size(), 3u);
  EXPECT_GE(shape[0], 3u);
  EXPECT_EQ(shape[2], 3u);
  EXPECT_EQ(h5::read_string_attribute(pos.id(), "unit"), "m");
  for (const char* el : {layout::kVelocity, layout::kSpecies, layout::kDensity, layout::kPressure,
                         layout::kIntactBonds, layout::kActive}) {
    h5::Handle d = h5::open_dataset(f.id(), std::string(el) + "/value");
    EXPECT_EQ(h5::shape(d.id())[0], shape[0]) << el;
    EXPECT_EQ(h5::shape(d.id())[1], shape[1]) << el;
  }
  h5::Handle force = h5::open_dataset(f.id(), std::string(layout::kObservables) + "/plate_force/value");
  EXPECT_EQ(h5::read_string_attribute(force.id(), "unit"), "N");
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  EXPECT_EQ(h5::read_string_attribute(params.id(), "status"), "completed: reached run.end_displacement");
  EXPECT_NE(h5::read_string_attribute(params.id(), "config").find("speed = 1\n"), std::string::npos);
  EXPECT_TRUE(h5::exists(f.id(), layout::kBondBreakStep));

  const std::string xdmf = slurp(dir / "run.xdmf");
  EXPECT_NE(xdmf.find("run.h5:/particles/capsule/position/value"), std::string::npos);
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  const std::string csv = slurp(dir / "observables.csv");
  EXPECT_EQ(csv.rfind("step,time_s,dt_s,plate_gap_m,displacement_percent,plate_force_N", 0), 0u);

  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"peak_force_N", "displacement_at_peak", "first_break_displacement", "bonds_broken",
                          "fluid_released_fraction", "particles", "steps", "dt_min_s", "dt_max_s", "wall_seconds",
                          "threads", "capsim_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["peak_force_N"].get<double>(), 0.0);
  EXPECT_GE(j["final_displacement"].get<double>(), 0.05);
  EXPECT_EQ(j["threads"].get<int>(), 2);
}

TEST(RunOutput, InterruptedRunLeavesAReadableFileAndSaysWhy) {
  const fs::path dir = fresh_dir("capsim_sigint");
  const std::string cmd = std::string("timeout --preserve-status -s INT 3 ") + CAPSIM_BINARY + " run " + CAPSIM_SOURCE_DIR +
                          "/paper/scenes/validation.ini -o " + dir.string() +
                          " --set output.frame_interval=1e-7 --set output.observable_interval=1e-7 --quiet 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  EXPECT_EQ(h5::read_string_attribute(params.id(), "status"), "interrupted: SIGINT");
  h5::Handle pos = h5::open_dataset(f.id(), std::string(layout::kPosition) + "/value");
  EXPECT_GE(h5::shape(pos.id())[0], 2u);
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(j["status"].get<std::string>(), "interrupted: SIGINT");
}

TEST(RunOutput, BadSceneFileExitsWithAMessageAndNoRun) {
  const fs::path dir = fresh_dir("capsim_bad");
  const fs::path scene = fs::path(testing::TempDir()) / "bad.ini";
  std::ofstream(scene) << "[shell]\nbreak_ratio = 0.5\n";
  const std::string cmd = std::string(CAPSIM_BINARY) + " run " + scene.string() + " -o " + dir.string() + " 2>" +
                          (dir.string() + ".err");
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(slurp(dir.string() + ".err").find("bad.ini:2: shell.break_ratio = '0.5': expected a number > 1"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
}

TEST(BenchCommand, PrintsOneJsonObjectWithTheAgreedKeys) {
  const fs::path out = fs::path(testing::TempDir()) / "bench.json";
  const std::string cmd = std::string(CAPSIM_BINARY) + " bench " + CAPSIM_SOURCE_DIR +
                          "/paper/scenes/validation.ini --set lattice.spacing=1.6e-6 --steps 5 --warmup 1 "
                          "--repeats 1 --threads 1 --json > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto j = nlohmann::json::parse(slurp(out));
  for (const char* key : {"particles", "steps", "ms_per_step", "particle_steps_per_second", "stage_ms_per_step",
                          "peak_rss_bytes", "build_flags"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"].get<long>(), 5);
  EXPECT_GT(j["particles"].get<long>(), 1000);
  EXPECT_GT(j["particle_steps_per_second"].get<double>(), 0.0);
}
