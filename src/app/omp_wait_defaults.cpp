#include "app/omp_wait_defaults.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace capsim {
namespace {

constexpr const char* kGuard = "CAPSIM_OMP_DEFAULTS";

bool is_set(const char* name) { return std::getenv(name) != nullptr; }

// valgrind preloads its vgpreload_*.so; after an exec it would run the new image untraced.
bool under_valgrind() {
  const char* preload = std::getenv("LD_PRELOAD");
  return preload != nullptr && std::strstr(preload, "vgpreload") != nullptr;
}

}  // namespace

void apply_omp_wait_defaults(char** argv) {
  if (is_set("OMP_WAIT_POLICY") || is_set("GOMP_SPINCOUNT") || is_set(kGuard) || under_valgrind()) return;
  setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1);
  setenv(kGuard, "applied", 1);
  execv("/proc/self/exe", argv);
  // No /proc, or exec refused: go on with libgomp's default, and leave the environment as it was for
  // the processes this one starts (they would fail the same way).
  unsetenv("GOMP_SPINCOUNT");
  unsetenv(kGuard);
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
