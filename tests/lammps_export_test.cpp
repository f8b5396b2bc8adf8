// export-lammps states what of capsim's physics a scene uses that LAMMPS will
// not run (src/lammps/lammps_export.hpp), in in.capsule's header and as warnings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lammps/lammps_export.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

std::string header_of(const LammpsExport& e) {
  std::ifstream in(e.input_file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str().substr(0, s.str().find("units si"));
}

}  // namespace

TEST(LammpsExport, FilledSceneNamesTheCouplingAndDensityKernelItDrops) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-dropped";
  const LammpsExport e = export_lammps(test::config_with(test::coarse()), dir.string());
  ASSERT_EQ(e.warnings.size(), 3u);
  const std::string h = header_of(e);
  EXPECT_NE(h.find("Dropped: capsim's virtual particles"), std::string::npos) << h;
  EXPECT_NE(h.find("Dropped: the Lucy density sum"), std::string::npos) << h;
  EXPECT_NE(h.find("Dropped: the adaptive timestep"), std::string::npos) << h;
  std::filesystem::remove_all(dir);
}

TEST(LammpsExport, SceneWithLammpsPhysicsDropsNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-same";
  const LammpsExport e = export_lammps(
      test::config_with(test::coarse({"coupling.virtual_particles=false", "fluid.density_kernel=quadric",
                                      "integrator.timestep=fixed"})),
      dir.string());
  EXPECT_TRUE(e.warnings.empty());
  EXPECT_NE(header_of(e).find("Dropped: nothing this scene uses."), std::string::npos);
  std::filesystem::remove_all(dir);
}
