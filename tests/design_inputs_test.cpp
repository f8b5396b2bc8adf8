// What the design reads: --free and --bounds (with their errors), the scene
// keys a parameter value becomes, and the responses of a run directory.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "design/free_parameter.hpp"
#include "design/run_response.hpp"

using namespace capsim;
using namespace capsim::design;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

SceneConfig scene(const std::vector<std::string>& sets) {
  ConfigSource src = ConfigSource::empty("test");
  for (const auto& s : sets) src.apply_override(s);
  return load_scene_config(src);
}

// A scene file holding `file_keys` ("section.key=value"), with `sets` given as --set on top.
SceneConfig scene_file_with(const std::vector<std::string>& file_keys, const std::vector<std::string>& sets) {
  std::string ini = "[shell]\n";
  for (const auto& kv : file_keys) {
    const auto dot = kv.find('.'), eq = kv.find('=');
    ini += "[" + kv.substr(0, dot) + "]\n" + kv.substr(dot + 1, eq - dot - 1) + " = " + kv.substr(eq + 1) + "\n";
  }
  ConfigSource src = ConfigSource::from_text(ini, "test.ini");
  for (const auto& s : sets) src.apply_override(s);
  return load_scene_config(src);
}

// A run directory with the given summary and plate-force rows (displacement fraction, force).
std::filesystem::path fake_run(const std::string& name, const nlohmann::json& summary,
                               const std::vector<std::pair<double, double>>& rows) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << summary.dump(2);
  std::ofstream csv(dir / "observables.csv");
  csv << "step,time_s,displacement_percent,plate_force_N,broken_bonds\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "%zu,%.9e,%.6f,%.9e,0\n", i, 1e-6 * i, 100 * rows[i].first, rows[i].second);
    csv << line;
  }
  return dir;
}

}  // namespace

TEST(DesignInputs, FreeListNamesAndErrors) {
  const auto p = parse_free_list("E,r_max");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind, ParameterKind::YoungsModulus);
  EXPECT_EQ(p[1].kind, ParameterKind::BreakRatio);
  EXPECT_NE(error_of([] { parse_free_list("G"); }).find("--free 'G': unknown parameter; expected one of E (Pa), kb"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_free_list("E,E"); }).find("given twice"), std::string::npos);
  EXPECT_NE(error_of([] { parse_free_list("E,kb"); }).find("same parameter"), std::string::npos);
  EXPECT_NE(error_of([] { parse_free_list(""); }).find("expected at least one"), std::string::npos);
}

TEST(DesignInputs, BoundsAreCheckedNotClamped) {
  const SceneConfig c = scene({});
  const auto bad = [&](const std::string& free, const std::string& spec) {
    return error_of([&] {
      auto p = parse_free_list(free);
      set_bounds(p, spec, c);
    });
  };
  EXPECT_NE(bad("E", "E=8e6:2e6").find("expected LO < HI"), std::string::npos);
  EXPECT_NE(bad("r_max", "r_max=0.9:1.2").find("r_max must be > 1"), std::string::npos);
  EXPECT_NE(bad("E", "E=-1:2e6").find("E must be > 0 [Pa]"), std::string::npos);
  EXPECT_NE(bad("E", "E=abc:2e6").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(bad("E", "r_max=1.1:1.3").find("'r_max' is not a free parameter"), std::string::npos);
  EXPECT_NE(bad("E", "E=2e6").find("expected NAME=LO:HI"), std::string::npos);
  EXPECT_NE(bad("E", "E=1e6:2e6,E=1e6:3e6").find("given twice"), std::string::npos);

  auto p = parse_free_list("E,r_max");
  set_bounds(p, "E=2e6:8e6", c);
  EXPECT_TRUE(p[0].bounds_given);
  EXPECT_EQ(p[0].lo, 2e6);
  EXPECT_EQ(p[0].hi, 8e6);
  // r_max by default: its excess over 1 halved and doubled around the scene's 1.2.
  EXPECT_FALSE(p[1].bounds_given);
  EXPECT_NEAR(p[1].lo, 1.1, 1e-12);
  EXPECT_NEAR(p[1].hi, 1.4, 1e-12);
}

// E reaches the run through whichever key the scene uses, and Eq. 13 is the
// same one the scene loader applies.
TEST(DesignInputs, YoungsModulusBecomesTheScenesKey) {
  const FreeParameter e = parse_free_list("E")[0];
  const double E = 5.5e6;
  for (const auto& base : {std::vector<std::string>{}, {"shell.spring_constant=14"}, {"shell.youngs_modulus=3e6"}}) {
    const SceneConfig c = scene(base);
    // The design's --set on top of the scene file's own key: must not contradict it.
    const SceneConfig run = scene_file_with(base, overrides_for(e, E, c));
    EXPECT_NEAR(run.shell.kb(), spring_constant_from_modulus(E, run.capsule.thickness(), run.shell.layers), 1e-12);
    EXPECT_NEAR(scene_value(e, run), E, 1e-6);
  }
  const SceneConfig c = scene({});
  EXPECT_NEAR(modulus_of(spring_constant_from_modulus(E, c.capsule.thickness(), c.shell.layers), c), E, 1e-6);
  const FreeParameter r = parse_free_list("r_max")[0];
  EXPECT_EQ(overrides_for(r, 1.25, c), std::vector<std::string>{"shell.break_ratio=1.25"});
  EXPECT_NEAR(r.from_search(r.to_search(1.03)), 1.03, 1e-14);
}

// The breaking force is the largest force up to the rupture row: not the
// force at the rupture row (after the drop), not the later maximum.
TEST(DesignInputs, BreakingForceIsThePeakBeforeRupture) {
  const nlohmann::json s = {{"status", "completed: reached run.end_displacement"},
                            {"rupture_displacement", 0.04},
                            {"rupture_force_N", 0.5e-6},
                            {"peak_force_N", 5e-6},
                            {"final_displacement", 0.06},
                            {"bonds_broken", 12}};
  const auto dir =
      fake_run("ruptured", s, {{0, 0}, {0.01, 1e-6}, {0.02, 3e-6}, {0.03, 2e-6}, {0.04, 0.5e-6}, {0.05, 5e-6}});
  const RunResponse r = read_run_response(dir);
  ASSERT_TRUE(r.ruptured);
  EXPECT_DOUBLE_EQ(*r.breaking_force, 3e-6);
  EXPECT_DOUBLE_EQ(r.force_row_step, 2e-6);
  EXPECT_NEAR(r.displacement_row_step, 0.01, 1e-9);
  const Outcome f = outcome_of(r, kBreakingForceKey);
  EXPECT_TRUE(f.is_value());
  EXPECT_DOUBLE_EQ(f.value, 3e-6);
  EXPECT_DOUBLE_EQ(outcome_of(r, kRuptureDisplacementKey).value, 0.04);
  EXPECT_DOUBLE_EQ(outcome_of(r, "bonds_broken").value, 12);
  EXPECT_NE(error_of([&] { outcome_of(r, "fracture_mode_count"); }).find("no key 'fracture_mode_count'"),
            std::string::npos);
}

// A run that never ruptured held its peak force; a failed one says nothing.
TEST(DesignInputs, UnrupturedAndFailedRuns) {
  nlohmann::json s = {{"status", "completed: reached run.end_displacement"},
                      {"rupture_displacement", nullptr},
                      {"rupture_force_N", nullptr},
                      {"peak_force_N", 4e-6},
                      {"final_displacement", 0.7}};
  RunResponse r = read_run_response(fake_run("intact", s, {{0, 0}, {0.7, 4e-6}}));
  EXPECT_FALSE(r.ruptured);
  Outcome o = outcome_of(r, kBreakingForceKey);
  EXPECT_EQ(o.kind, Outcome::Kind::AtLeast);
  EXPECT_DOUBLE_EQ(o.value, 4e-6);
  EXPECT_EQ(outcome_of(r, kRuptureDisplacementKey).kind, Outcome::Kind::AtLeast);
  EXPECT_EQ(outcome_of(r, "rupture_force_N").kind, Outcome::Kind::None);

  s["status"] = "failed: particle 12 faster than integrator.max_speed";
  r = read_run_response(fake_run("blown-up", s, {{0, 0}, {0.3, 4e-6}}));
  EXPECT_EQ(outcome_of(r, kBreakingForceKey).kind, Outcome::Kind::None);

  r = read_run_response(std::filesystem::path(testing::TempDir()) / "never-started");
  EXPECT_FALSE(r.has_summary);
  EXPECT_EQ(outcome_of(r, kBreakingForceKey).kind, Outcome::Kind::None);
}
