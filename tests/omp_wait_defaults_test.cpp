// capsim's OpenMP wait default (app/omp_wait_defaults.hpp): the re-executed process runs with
// GOMP_SPINCOUNT set when the user set nothing, and a user's OMP_WAIT_POLICY or GOMP_SPINCOUNT wins.
// The bench's JSON reports the environment the process (and so libgomp, which read it at load) had.
#include "app/omp_wait_defaults.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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

}  // namespace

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
