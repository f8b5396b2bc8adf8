// Run outputs (io/): run.h5 layout and units, xdmf, csv, summary.json, and a
// readable file after SIGINT.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "file_support.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"
#include "io/run_file_writer.hpp"
#include "run/run_scene.hpp"

using namespace capsim;
using test::fresh_dir;
using test::slurp;
namespace fs = std::filesystem;

TEST(RunOutput, WritesAllFilesWithUnitsAndResolvedConfig) {
  const fs::path dir = fresh_dir("capsim_out");
  RunOptions o;
  o.overrides = {"lattice.spacing=1.6e-6", "plates.speed=1", "run.end_displacement=0.05", "output.frame_interval=2e-7",
                 "output.observable_interval=1e-7"};
  o.output_dir = dir.string();
  o.threads = 2;
  o.quiet = true;
  setenv("CAPSIM_AUTHOR", "A. Tester", 1);
  ASSERT_EQ(run_scene(o), 0);
  unsetenv("CAPSIM_AUTHOR");

  h5::Handle f = h5::open_file_readonly((dir / "run.h5").string());
  h5::Handle pos = h5::open_dataset(f.id(), std::string(layout::kPosition) + "/value");
  const auto shape = h5::shape(pos.id());
  ASSERT_EQ(shape.size(), 3u);
  EXPECT_GE(shape[0], 3u);
  EXPECT_EQ(shape[2], 3u);
  EXPECT_EQ(h5::read_string_attribute(pos.id(), "unit"), "m");
  for (const char* el : {layout::kVelocity, layout::kSpecies, layout::kDensity, layout::kPressure, layout::kIntactBonds,
                         layout::kActive}) {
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

  // H5MD 1.1: box/boundary one fixed-length string per dimension, particles_group an object
  // reference to the particles group, the author from the environment, the units module declared.
  {
    h5::Handle box = h5::open_group(f.id(), std::string(layout::kParticles) + "/box");
    hid_t a = H5Aopen(box.id(), "boundary", H5P_DEFAULT);
    ASSERT_GE(a, 0);
    hid_t space = H5Aget_space(a), type = H5Aget_type(a);
    hsize_t n = 0;
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), 1);
    H5Sget_simple_extent_dims(space, &n, nullptr);
    EXPECT_EQ(n, 3u);
    EXPECT_EQ(H5Tget_class(type), H5T_STRING);
    EXPECT_EQ(H5Tis_variable_str(type), 0);
    std::string text(H5Tget_size(type) * n, '\0');
    H5Aread(a, type, text.data());
    EXPECT_EQ(text.substr(0, 4), "none");
    H5Tclose(type);
    H5Sclose(space);
    H5Aclose(a);

    h5::Handle bonds = h5::open_dataset(f.id(), layout::kBonds);
    a = H5Aopen(bonds.id(), "particles_group", H5P_DEFAULT);
    ASSERT_GE(a, 0);
    type = H5Aget_type(a);
    EXPECT_EQ(H5Tget_class(type), H5T_REFERENCE);
    hobj_ref_t ref;
    ASSERT_GE(H5Aread(a, H5T_STD_REF_OBJ, &ref), 0);
    hid_t target = H5Rdereference2(bonds.id(), H5P_DEFAULT, H5R_OBJECT, &ref);
    ASSERT_GE(target, 0);
    char name[64] = {};
    H5Iget_name(target, name, sizeof name);
    EXPECT_STREQ(name, layout::kParticles);
    H5Oclose(target);
    H5Tclose(type);
    H5Aclose(a);

    h5::Handle author = h5::open_group(f.id(), "/h5md/author");
    EXPECT_EQ(h5::read_string_attribute(author.id(), "name"), "A. Tester");
    h5::Handle units = h5::open_group(f.id(), "/h5md/modules/units");
    EXPECT_EQ(h5::read_string_attribute(units.id(), "system"), "SI");
    EXPECT_TRUE(h5::has_attribute(units.id(), "version"));
  }

  const std::string xdmf = slurp(dir / "run.xdmf");
  EXPECT_NE(xdmf.find("run.h5:/particles/capsule/position/value"), std::string::npos);
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  const std::string csv = slurp(dir / "observables.csv");
  EXPECT_EQ(csv.rfind("step,time_s,dt_s,plate_gap_m,displacement_percent,plate_force_N", 0), 0u);

  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key :
       {"peak_force_N", "displacement_at_peak", "first_break_displacement", "bonds_broken", "fluid_released_fraction",
        "particles", "steps", "dt_min_s", "dt_max_s", "wall_seconds", "threads", "capsim_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["peak_force_N"].get<double>(), 0.0);
  EXPECT_GE(j["final_displacement"].get<double>(), 0.05);
  EXPECT_EQ(j["threads"].get<int>(), 2);
}

TEST(RunOutput, InterruptedRunLeavesAReadableFileAndSaysWhy) {
  const fs::path dir = fresh_dir("capsim_sigint");
  const std::string cmd = std::string("timeout --preserve-status -s INT 3 ") + CAPSIM_BINARY + " run " +
                          CAPSIM_SOURCE_DIR + "/paper/scenes/validation.ini -o " + dir.string() +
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
  const std::string cmd =
      std::string(CAPSIM_BINARY) + " run " + scene.string() + " -o " + dir.string() + " 2>" + (dir.string() + ".err");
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
                          "--repeats 1 --threads 1 --json > " +
                          out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto j = nlohmann::json::parse(slurp(out));
  for (const char* key : {"particles", "steps", "ms_per_step", "particle_steps_per_second", "stage_ms_per_step",
                          "peak_rss_bytes", "build_flags"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"].get<long>(), 5);
  EXPECT_GT(j["particles"].get<long>(), 1000);
  EXPECT_GT(j["particle_steps_per_second"].get<double>(), 0.0);
}
