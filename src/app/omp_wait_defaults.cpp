#include "app/omp_wait_defaults.hpp"

#include <cstdlib>
#include <cstring>

namespace capsim {
namespace {

constexpr const char* kGuard = "CAPSIM_OMP_DEFAULTS";

bool is_set(const char* name) { return std::getenv(name) != nullptr; }

}  // namespace

void apply_omp_wait_defaults() {
  if (is_set("OMP_WAIT_POLICY") || is_set("GOMP_SPINCOUNT") || is_set(kGuard)) return;
  setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1);
  setenv(kGuard, "applied", 1);
}

std::string omp_wait_setting() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  const char* guard = std::getenv(kGuard);
  std::string s;
  if (policy != nullptr) s += std::string("OMP_WAIT_POLICY=") + policy;
  if (spin != nullptr) s += std::string(s.empty() ? "" : " ") + "GOMP_SPINCOUNT=" + spin;
  if (s.empty()) return "libgomp's default";
  const bool ours = guard != nullptr && std::strcmp(guard, "applied") == 0 && policy == nullptr;
  return s + (ours ? " (capsim's default)" : " (set by the user)");
}

}  // namespace capsim
