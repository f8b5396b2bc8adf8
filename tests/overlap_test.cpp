// Coincident or overlapping initial particles are refused before a run
// starts, naming both particles, where they are, how far apart, and what
// separation was expected (scene/overlap_check.hpp: 0.5 lattice spacings).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/error.hpp"
#include "scene/overlap_check.hpp"
#include "scene/scene.hpp"
#include "test_support.hpp"

using namespace capsim;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

ParticleSystem three_particles(const Vec3& third) {
  ParticleSystem p;
  p.add(Kind::Fluid, Vec3(0, 0, 0), 1.0);
  p.add(Kind::Fluid, Vec3(1e-6, 0, 0), 1.0);
  p.add(Kind::Shell, third, 1.0);
  p.finish();
  return p;
}

}  // namespace

TEST(InitialOverlap, CoincidentParticlesAreNamedWithTheirDistance) {
  const ParticleSystem p = three_particles(Vec3(1e-6, 0, 0));  // on top of particle 1
  const std::string e = error_of([&] { check_initial_separation(p, 1e-6); });
  EXPECT_NE(e.find("fluid particle 1 at (1e-06, 0, 0) m and shell particle 2 at (1e-06, 0, 0) m are 0 m apart "
                   "(coincident)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("expected every pair at least 0.5 x lattice.spacing = 5e-07 m apart (1 pairs are closer)"),
            std::string::npos)
      << e;
}

TEST(InitialOverlap, ThresholdIsHalfALatticeSpacing) {
  // Lattice neighbours (1 dL) and pairs exactly 0.5 dL apart pass; closer ones do not.
  EXPECT_EQ(error_of([] { check_initial_separation(three_particles(Vec3(0, 1e-6, 0)), 1e-6); }), "");
  EXPECT_EQ(error_of([] { check_initial_separation(three_particles(Vec3(0, 0.5e-6, 0)), 1e-6); }), "");
  const std::string e = error_of([] { check_initial_separation(three_particles(Vec3(0, 0.49e-6, 0)), 1e-6); });
  EXPECT_NE(e.find("fluid particle 0 at (0, 0, 0) m and shell particle 2 at (0, 4.9e-07, 0) m are 4.9e-07 m apart"),
            std::string::npos)
      << e;
}

TEST(InitialOverlap, EveryPresetSceneIsFree) {
  for (const char* name : {"validation", "empty-shell", "grid-kb14-rmax1.03", "grid-kb1.56-rmax1.27"}) {
    const std::string path = std::string(CAPSIM_SOURCE_DIR) + "/paper/scenes/" + name + ".ini";
    EXPECT_EQ(error_of([&] { build_scene(load_scene_file(path, {"lattice.spacing=1.6e-6"})); }), "") << name;
  }
}

TEST(InitialOverlap, PlatesInsideTheShellStopTheRunBeforeItStarts) {
  // The plates start sigma = sigma_ratio x dL from the shell's outermost
  // sites: sigma_ratio = 0.3 puts the plate particles 0.3 dL from them.
  const fs::path dir = fs::path(testing::TempDir()) / "capsim_overlap";
  fs::remove_all(dir);
  const fs::path scene = fs::path(testing::TempDir()) / "overlap.ini";
  std::ofstream(scene) << "[lattice]\nspacing = 1.6e-6\n[repulsion]\nsigma_ratio = 0.3\n";
  const fs::path err = dir.string() + ".err";
  const std::string cmd =
      std::string(CAPSIM_BINARY) + " run " + scene.string() + " -o " + dir.string() + " --quiet 2>" + err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string e((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(e.find("capsim: error: scene: overlapping initial particles: shell particle "), std::string::npos) << e;
  EXPECT_NE(e.find("plate particle "), std::string::npos) << e;
  EXPECT_NE(e.find("are 4.8e-07 m apart; expected every pair at least 0.5 x lattice.spacing = 8e-07 m apart"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("repulsion.sigma_ratio"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
}
