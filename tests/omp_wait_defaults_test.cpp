// capsim's OpenMP wait default (app/omp_wait_defaults.hpp): the process runs with GOMP_SPINCOUNT set
// when the user set nothing, and a user's OMP_WAIT_POLICY or GOMP_SPINCOUNT wins. The bench's JSON
// reports the environment the process had; libgomp's own display of what it read at its start
// (OMP_DISPLAY_ENV=verbose) shows that the setting took effect, in one start of one program image.
#include "app/omp_wait_defaults.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The omp_wait of a one-step bench run under `env -u ... ASSIGNMENTS capsim bench`.
std::string wait_setting_with(const std::string& assignments) {
  const fs::path out = fs::path(testing::TempDir()) / "omp_wait.json";
  const std::string cmd = std::string("env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u CAPSIM_OMP_DEFAULTS ") +
                          assignments + " " + CAPSIM_BINARY +
                          " bench --defaults --set lattice.spacing=2e-6 --steps 1 --warmup 0 --repeats 1 --threads 1 "
                          "--json > " +
                          out.string();
  if (std::system(cmd.c_str()) != 0) return "bench failed: " + cmd;
  std::ifstream f(out);
  std::stringstream s;
  s << f.rdbuf();
  return nlohmann::json::parse(s.str())["omp_wait"].get<std::string>();
}

// What libgomp itself read at its start in `capsim --version` under `env ASSIGNMENTS`: the spin count
// of each OMP_DISPLAY_ENV block it printed (one block per start of the OpenMP runtime).
struct LibgompStart {
  std::vector<std::string> spin_counts;
  std::string wait_policy;  // of the last block
};

LibgompStart libgomp_start_with(const std::string& assignments) {
  const fs::path err = fs::path(testing::TempDir()) / "omp_display_env.txt";
  const std::string cmd = std::string("env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u CAPSIM_OMP_DEFAULTS ") +
                          "OMP_DISPLAY_ENV=verbose " + assignments + " " + CAPSIM_BINARY + " --version >/dev/null 2>" +
                          err.string();
  LibgompStart start;
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "failed: " << cmd;
    return start;
  }
  std::ifstream f(err);
  const std::regex spin(R"(^\s*(\[host\] )?GOMP_SPINCOUNT = '(\d+)')"), policy(R"(OMP_WAIT_POLICY = '(\w+)')");
  std::string line;
  std::smatch m;
  while (std::getline(f, line)) {
    if (std::regex_search(line, m, spin)) start.spin_counts.push_back(m[2]);
    if (std::regex_search(line, m, policy)) start.wait_policy = m[1];
  }
  return start;
}

}  // namespace

// libgomp starts once, with capsim's spin count: the default is in place before libgomp's constructor
// reads the environment, and no second image (a re-execution would start libgomp twice, first with
// its own 300000) is needed.
TEST(OmpWaitDefaults, LibgompStartsOnceWithCapsimsSpinCount) {
  const LibgompStart start = libgomp_start_with("");
  EXPECT_EQ(start.spin_counts, std::vector<std::string>{capsim::kDefaultSpinCount});
}

TEST(OmpWaitDefaults, LibgompReadsTheUsersChoice) {
  const LibgompStart passive = libgomp_start_with("OMP_WAIT_POLICY=passive");
  EXPECT_EQ(passive.spin_counts, std::vector<std::string>{"0"});
  EXPECT_EQ(passive.wait_policy, "PASSIVE");
  EXPECT_EQ(libgomp_start_with("OMP_WAIT_POLICY=active").spin_counts, std::vector<std::string>{"30000000000"});
  EXPECT_EQ(libgomp_start_with("GOMP_SPINCOUNT=123").spin_counts, std::vector<std::string>{"123"});
  // The guard keeps libgomp's own default (its 300000 when no policy is set).
  EXPECT_EQ(libgomp_start_with("CAPSIM_OMP_DEFAULTS=off").spin_counts, std::vector<std::string>{"300000"});
}

TEST(OmpWaitDefaults, UnsetEnvironmentGetsCapsimsSpinCount) {
  EXPECT_EQ(wait_setting_with(""), std::string("GOMP_SPINCOUNT=") + capsim::kDefaultSpinCount + " (capsim's default)");
}

TEST(OmpWaitDefaults, TheUsersChoiceWins) {
  EXPECT_EQ(wait_setting_with("OMP_WAIT_POLICY=passive"), "OMP_WAIT_POLICY=passive (set by the user)");
  EXPECT_EQ(wait_setting_with("GOMP_SPINCOUNT=123"), "GOMP_SPINCOUNT=123 (set by the user)");
  EXPECT_EQ(wait_setting_with("OMP_WAIT_POLICY=active GOMP_SPINCOUNT=7"),
            "OMP_WAIT_POLICY=active GOMP_SPINCOUNT=7 (set by the user)");
}

TEST(OmpWaitDefaults, TheGuardKeepsLibgompsDefault) {
  EXPECT_EQ(wait_setting_with("CAPSIM_OMP_DEFAULTS=off"), "libgomp's default");
}
