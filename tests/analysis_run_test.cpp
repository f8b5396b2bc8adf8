// The fracture and release analysis end to end: a small brittle capsule run
// through `capsim run`, its summary.json, run.h5 /analysis and /fluid_exit,
// observables.csv, and `capsim analyze` reproducing the same result.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "file_support.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"
#include "run/run_scene.hpp"

using namespace capsim;
using test::fresh_dir;
using test::slurp;
namespace fs = std::filesystem;

namespace {

// Per process: ctest runs each test in its own process, possibly in parallel.
fs::path temp(const std::string& name) {
  return fs::path(testing::TempDir()) / (name + "_" + std::to_string(getpid()));
}

struct RemoveTempDirs : testing::Environment {
  void TearDown() override {
    for (const char* n : {"capsim_analysis_run", "capsim_analysis_out", "capsim_analysis_old"}) fs::remove_all(temp(n));
  }
};
[[maybe_unused]] testing::Environment* const kCleanup = testing::AddGlobalTestEnvironment(new RemoveTempDirs);

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

int capsim_cli(const std::string& args) {
  const int status = std::system((std::string(CAPSIM_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A 16 um capsule (81 fluid, 344 shell particles) with brittle bonds, crushed
// between analytic walls at 1 m/s to 85 %: it cracks and releases fluid in a
// few seconds on one thread.
const fs::path& small_run() {
  static const fs::path dir = [] {
    const fs::path d = temp("capsim_analysis_run");
    fs::remove_all(d);
    RunOptions o;
    o.overrides = {"capsule.outer_diameter=16e-6",
                   "capsule.inner_diameter=11e-6",
                   "lattice.spacing=1.6e-6",
                   "plates.model=wall",
                   "plates.speed=1",
                   "shell.break_ratio=1.03",
                   "run.end_displacement=0.85",
                   "run.domain_factor=1.3",
                   "output.frame_interval=2e-6",
                   "output.observable_interval=1e-7"};
    o.output_dir = d.string();
    o.threads = 1;
    o.quiet = true;
    if (run_scene(o) != 0) ADD_FAILURE() << "the small run failed";
    return d;
  }();
  return dir;
}

template <typename T>
std::vector<T> read_dataset(hid_t f, const std::string& path, hid_t type) {
  h5::Handle d = h5::open_dataset(f, path);
  const auto dims = h5::shape(d.id());
  std::size_t n = 1;
  for (auto x : dims) n *= x;
  std::vector<T> v(n);
  if (n) h5::read_rows(d.id(), type, 0, dims[0], v.data());
  return v;
}

}  // namespace

TEST(AnalysisRun, SummaryHasTheFractureModeAndReleaseMetrics) {
  const auto j = summary(small_run());
  ASSERT_FALSE(j.contains("analysis_error")) << j["analysis_error"];
  const std::string mode = j["fracture_mode"];
  const std::size_t n = j["crack_count"];
  EXPECT_EQ(j["cracks"].size(), n);
  EXPECT_EQ(mode, n == 0 ? "intact" : n == 1 ? "single_crack" : "multiple_cracks");
  EXPECT_GT(n, 0u) << "the brittle capsule was crushed to 85 %: it must have cracked";
  // t^2 / (dL^2 / 5) = 6.25 / 2.56 * 5 = 12.2 -> 13 bonds (fracture_analysis.hpp).
  EXPECT_EQ(j["fracture_analysis"]["min_crack_bonds"].get<int>(), 13);
  std::size_t in_cracks = 0;
  for (const auto& c : j["cracks"]) {
    EXPECT_GE(c["bonds"].get<int>(), 13);
    EXPECT_GE(c["polar_angle_rad"].get<double>(), 0.0);
    EXPECT_LE(c["polar_angle_rad"].get<double>(), M_PI);
    EXPECT_LE(c["open_time_s"].get<double>(), c["born_time_s"].get<double>());
    in_cracks += c["bonds"].get<std::size_t>();
  }
  EXPECT_EQ(j["fracture_analysis"]["broken_bonds_in_cracks"].get<std::size_t>(), in_cracks);
  EXPECT_LE(in_cracks, j["bonds_broken"].get<std::size_t>());

  const long fluid = j["particles"]["fluid"];
  const long released = std::lround(j["fluid_released_fraction"].get<double>() * double(fluid));
  ASSERT_GT(released, fluid / 100) << "no fluid left the capsule: the release path is not exercised";
  EXPECT_EQ(j["release_exits"].get<long>(), released);
  const double u = j["release_uniformity_index"], r = j["release_resultant_length"];
  EXPECT_NEAR(u + r, 1.0, 1e-12);
  EXPECT_GE(u, 0.0);
  EXPECT_LE(u, 1.0);
  long hist = 0;
  for (const auto& row : j["release_analysis"]["histogram"]["counts"])
    for (const auto& c : row) hist += c.get<long>();
  EXPECT_EQ(hist, released);
  EXPECT_TRUE(j["release_rate_per_displacement"].is_number());
}

TEST(AnalysisRun, RunFileHoldsTheCracksTheExitsAndTheSeries) {
  const fs::path dir = small_run();
  const auto j = summary(dir);
  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  const auto ids = read_dataset<std::int32_t>(f.id(), layout::kBondCrackId, H5T_NATIVE_INT32);
  const auto broken = read_dataset<std::int64_t>(f.id(), layout::kBondBreakStep, H5T_NATIVE_INT64);
  ASSERT_EQ(ids.size(), broken.size());
  std::size_t assigned = 0;
  for (std::size_t b = 0; b < ids.size(); ++b) {
    if (ids[b] >= 0) {
      EXPECT_GE(broken[b], 0) << "an intact bond in a crack: " << b;
    }
    assigned += ids[b] >= 0;
  }
  EXPECT_EQ(assigned, j["fracture_analysis"]["broken_bonds_in_cracks"].get<std::size_t>());
  h5::Handle cracks = h5::open_group(f.id(), layout::kCracks);
  EXPECT_EQ(h5::read_string_attribute(cracks.id(), "fracture_mode"), j["fracture_mode"].get<std::string>());
  for (const auto& [name, unit] : std::vector<std::pair<std::string, std::string>>{
           {"area", "m+2"}, {"open_time", "s"}, {"polar_angle", "rad"}, {"azimuth_extent", "rad"}, {"bonds", "1"}}) {
    h5::Handle d = h5::open_dataset(cracks.id(), name);
    EXPECT_EQ(h5::shape(d.id())[0], j["crack_count"].get<std::size_t>()) << name;
    EXPECT_EQ(h5::read_string_attribute(d.id(), "unit"), unit) << name;
  }
  const auto exits = read_dataset<std::int64_t>(f.id(), layout::kFluidExitStep, H5T_NATIVE_INT64);
  long exited = 0;
  for (const auto s : exits) exited += s >= 0;
  EXPECT_EQ(exited, j["release_exits"].get<long>());
  const auto series = read_dataset<double>(
      f.id(), std::string(layout::kObservables) + "/release_resultant_length/value", H5T_NATIVE_DOUBLE);
  ASSERT_FALSE(series.empty());
  EXPECT_TRUE(std::isnan(series.front()));  // nothing released at t = 0
  EXPECT_NEAR(series.back(), j["release_resultant_length"].get<double>(), 1e-12);
  const std::string csv = slurp(dir / "observables.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",release_resultant_length"), std::string::npos);
}

TEST(AnalysisRun, AnalyzeReproducesTheRunAndFallsBackToFrames) {
  const fs::path dir = small_run();
  const auto j = summary(dir);
  const fs::path out = temp("capsim_analysis_out");
  fs::remove_all(out);
  ASSERT_EQ(capsim_cli("analyze " + dir.string() + " -o " + out.string()), 0);
  const auto k = summary(out);
  for (const char* key : {"fracture_mode", "crack_count", "cracks", "release_exits", "release_uniformity_index",
                          "release_rate_per_displacement", "peak_force_N"})
    EXPECT_EQ(k[key], j[key]) << key;
  EXPECT_TRUE(fs::exists(out / "analysis.h5"));

  // A run file without /fluid_exit (written before it existed): exits from the frames.
  const fs::path old = temp("capsim_analysis_old");
  fs::remove_all(old);
  fs::create_directories(old);
  fs::copy_file(dir / "run.h5", old / "run.h5");
  fs::copy_file(dir / "summary.json", old / "summary.json");
  {
    h5::Handle f = h5::open_file_readwrite((old / "run.h5").string());
    h5::remove_if_exists(f.id(), layout::kFluidExit);
  }
  ASSERT_EQ(capsim_cli("analyze " + old.string()), 0);
  const auto m = summary(old);
  EXPECT_EQ(m["fracture_mode"], j["fracture_mode"]);
  // The last frame is the final state, so the same fluid counts as released.
  EXPECT_EQ(m["release_exits"], j["release_exits"]);
  EXPECT_NE(m["release_analysis"]["exit_source"].get<std::string>().find("frames"), std::string::npos);

  EXPECT_EQ(capsim_cli("analyze " + temp("no_such_run").string()), 2);
  EXPECT_EQ(capsim_cli("analyze " + dir.string() + " -o " + out.string() + " --min-crack-area-factor 0"), 2);
}
