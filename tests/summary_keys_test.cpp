// summary.json against its declaration (analysis/summary_keys.cpp): every key a
// run writes is declared, and every declared key is written by some run (a
// completed one, one stopped by the blow-up guard, one whose analysis failed).
#include "analysis/summary_keys.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "common/error.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_analysis_io.hpp"
#include "run/run_scene.hpp"

using namespace capsim;
namespace fs = std::filesystem;

namespace {

std::set<std::string> declared(SummaryKeyPresence p) {
  std::set<std::string> out;
  for (const SummaryKey& k : summary_keys())
    if (k.presence == p) out.insert(k.name);
  return out;
}

std::set<std::string> keys_of(const nlohmann::json& j) {
  std::set<std::string> out;
  for (const auto& [key, value] : j.items()) out.insert(key);
  return out;
}

std::set<std::string> united(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

// The summary.json of a coarse run with these extra overrides.
nlohmann::json summary_of_run(const std::string& name, const std::vector<std::string>& extra, int expected_exit) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::remove_all(dir);
  RunOptions o;
  o.overrides = {"lattice.spacing=1.6e-6", "plates.speed=1", "run.end_displacement=0.02", "output.frame_interval=2e-7",
                 "output.observable_interval=1e-7"};
  o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
  o.output_dir = dir.string();
  o.threads = 1;
  o.quiet = true;
  EXPECT_EQ(run_scene(o), expected_exit);
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(SummaryKeys, ACompletedRunWritesTheAlwaysAndAnalysisKeys) {
  const auto keys = keys_of(summary_of_run("capsim_summary_keys", {}, 0));
  EXPECT_EQ(keys, united(declared(SummaryKeyPresence::Always), declared(SummaryKeyPresence::Analysis)));
}

TEST(SummaryKeys, ABlowUpAddsTheBlowUpKeys) {
  // A speed limit far below the plate's 1 m/s stops the run at its first step.
  const auto keys = keys_of(summary_of_run("capsim_summary_keys_blowup", {"integrator.max_speed=1e-3"}, 1));
  EXPECT_EQ(keys, united(united(declared(SummaryKeyPresence::Always), declared(SummaryKeyPresence::Analysis)),
                         declared(SummaryKeyPresence::BlowUp)));
}

TEST(SummaryKeys, AFailedAnalysisWritesOnlyItsKey) {
  const fs::path path = fs::path(testing::TempDir()) / "capsim_not_a_run.h5";
  h5::Handle file = h5::create_file(path.string());
  EXPECT_EQ(keys_of(analyze_open_run_file(file.id())), declared(SummaryKeyPresence::AnalysisFailed));
}

TEST(SummaryKeys, EveryPresenceHasKeysAndNamesAreUnique) {
  std::set<std::string> names;
  for (const SummaryKey& k : summary_keys()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name << " declared twice";
    EXPECT_NE(std::string(k.meaning), "") << k.name;
  }
  for (auto p : {SummaryKeyPresence::Always, SummaryKeyPresence::Analysis, SummaryKeyPresence::AnalysisFailed,
                 SummaryKeyPresence::BlowUp})
    EXPECT_FALSE(declared(p).empty()) << presence_text(p);
}

TEST(SummaryKeys, PutRefusesAKeyThatIsNotDeclared) {
  nlohmann::json j;
  EXPECT_THROW(put_summary_key(j, "peak_force", 1.0), Error);
  put_summary_key(j, "peak_force_N", 1.0);
  EXPECT_EQ(j["peak_force_N"], 1.0);
}
