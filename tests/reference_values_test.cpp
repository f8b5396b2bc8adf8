// One driver for the reference values in tests/reference/analytic_values.tsv
// (value, tolerance and source per line, in the style of LAMMPS's unit tests).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "config/scene_config.hpp"
#include "kernels/lucy_kernel.hpp"
#include "repulsion/repulsive_pair.hpp"
#include "sph/tait_eos.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

const std::map<std::string, std::function<double()>>& computations() {
  static const std::map<std::string, std::function<double()>> table = {
      {"eq13_spring_constant_N_per_m", [] { return spring_constant_from_modulus(4.85e6, 2.5e-6, 3); }},
      {"eq13_soft_spring_constant_N_per_m", [] { return spring_constant_from_modulus(4.85e6 / 3, 2.5e-6, 3); }},
      {"eq13_stiff_spring_constant_N_per_m", [] { return spring_constant_from_modulus(3 * 4.85e6, 2.5e-6, 3); }},
      {"tait_B_Pa", [] { return TaitEOS(900, 1.1).B(); }},
      {"alpha_eq5", [] { return test::config_with({}).alpha(); }},
      {"lucy_w0_times_h3", [] { return LucyKernel(2.0).value(0.0) * 8.0; }},
      {"repulsion_jump_at_sigma_over_eps_per_sigma", [] { return RepulsivePair(1.0, 1.0, 12, 6).force(1.0 - 1e-15); }},
  };
  return table;
}

}  // namespace

TEST(ReferenceValues, EveryCaseInTheDataFileMatches) {
  std::ifstream in(std::string(CAPSIM_SOURCE_DIR) + "/tests/reference/analytic_values.tsv");
  ASSERT_TRUE(in);
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, source;
    double expected = 0, tolerance = 0;
    fields >> name >> expected >> tolerance;
    std::getline(fields, source);
    const auto it = computations().find(name);
    ASSERT_NE(it, computations().end()) << "no computation for case " << name;
    EXPECT_NEAR(it->second(), expected, tolerance * std::abs(expected)) << name << ":" << source;
    ++cases;
  }
  EXPECT_EQ(cases, int(computations().size()));
}
