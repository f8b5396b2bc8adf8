// Bad scene files are rejected with file:line, key, value and what was expected.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "config/scene_config.hpp"

using namespace capsim;

namespace {

// Each test writes into a folder of its own: ctest runs these tests in parallel processes, and a file
// shared by all of them could be rewritten by one test while another reads it.
std::string write_scene(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) /
      (std::string("config_errors_") + testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// The message of the error that loading `text` raises ("" if none).
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string path = write_scene("scene.ini", text);
  try {
    load_scene_file(path, sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigErrors, UnknownKeyNamesFileLineAndKey) {
  const std::string msg = error_of("[fluid]\nsound_speed = 2\n\n[shell]\nbreak_ration = 1.2\n");
  EXPECT_NE(msg.find("scene.ini:5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'shell.break_ration'"), std::string::npos) << msg;
}

TEST(ConfigErrors, WrongTypeNamesValueAndExpectation) {
  const std::string msg = error_of("[fluid]\nsound_speed = fast\n");
  EXPECT_NE(msg.find("scene.ini:2: fluid.sound_speed = 'fast': expected a number > 0 [m/s]"), std::string::npos) << msg;
}

TEST(ConfigErrors, OutOfRangeIsRejectedNotClamped) {
  EXPECT_NE(error_of("[shell]\nbreak_ratio = 1.0\n").find("expected a number > 1"), std::string::npos);
  EXPECT_NE(error_of("[shell]\nbreak_ratio = 0.9\n").find("shell.break_ratio = '0.9'"), std::string::npos);
  EXPECT_NE(error_of("[integrator]\nsafety = 1.5\n").find("expected a number in (0, 1]"), std::string::npos);
  EXPECT_NE(error_of("[shell]\nlayers = 2.5\n").find("expected a whole number"), std::string::npos);
  EXPECT_NE(error_of("[plates]\nmodel = plastic\n").find("expected one of: particles | wall"), std::string::npos);
  EXPECT_NE(error_of("[fluid]\nenabled = yes\n").find("expected true or false"), std::string::npos);
}

TEST(ConfigErrors, InconsistentValuesNameBothKeys) {
  const std::string msg = error_of("[capsule]\nouter_diameter = 20e-6\ninner_diameter = 26e-6\n");
  EXPECT_NE(msg.find("scene.ini:3: capsule.inner_diameter"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.ini:2: capsule.outer_diameter"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inner_diameter < outer_diameter"), std::string::npos) << msg;
  EXPECT_NE(error_of("[repulsion]\nexponent_a = 6\nexponent_b = 12\n").find("exponent_a > exponent_b"),
            std::string::npos);
  EXPECT_NE(error_of("[shell]\nspring_constant = 4\nyoungs_modulus = 4e6\n").find("only one of the two"),
            std::string::npos);
}

TEST(ConfigErrors, KeysOutsideSectionsAndDuplicatesAreErrors) {
  EXPECT_NE(error_of("speed = 1\n").find("outside any [section]"), std::string::npos);
  EXPECT_NE(error_of("[plates]\nspeed = 1\nspeed = 2\n").find("given twice"), std::string::npos);
}

TEST(ConfigErrors, CommandLineOverridesAreCheckedToo) {
  const std::string msg = error_of("[fluid]\nsound_speed = 2\n", {"fluid.sound_speed=-1"});
  EXPECT_NE(msg.find("--set fluid.sound_speed: fluid.sound_speed = '-1'"), std::string::npos) << msg;
  EXPECT_NE(error_of("[fluid]\n", {"fluid.colour=blue"}).find("unknown key 'fluid.colour'"), std::string::npos);
  EXPECT_NE(error_of("[fluid]\n", {"nonsense"}).find("expected section.key=value"), std::string::npos);
}

TEST(ConfigErrors, MissingFileIsAClearError) {
  try {
    load_scene_file("/nonexistent/scene.ini", {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.ini: cannot open scene file"), std::string::npos);
  }
}

TEST(Config, OverridesWinAndEq13GivesTheSpringConstant) {
  const std::string path = write_scene("ok.ini", "[fluid]\nsound_speed = 2\n[shell]\nyoungs_modulus = 4.85e6\n");
  const SceneConfig c = load_scene_file(path, {"fluid.sound_speed=100"});
  EXPECT_EQ(c.fluid.sound_speed, 100.0);
  // docs/model.md: Eq. 13 with E = 4.85 MPa, t0 = 2.5 um, n = 3 gives 4.667 N/m.
  EXPECT_NEAR(c.shell.kb(), 4.667, 5e-4);
  EXPECT_NE(c.resolved_ini.find("sound_speed = 100"), std::string::npos);
}

TEST(Config, ReferenceDocumentIsUpToDate) {
  std::ifstream in(std::string(CAPSIM_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md missing: run `capsim config-doc > docs/config.md`";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc, config_reference_markdown()) << "regenerate with `capsim config-doc > docs/config.md`";
}
