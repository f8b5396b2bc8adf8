#include "run/default_threads.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace capsim {

int default_threads(int cores, std::optional<double> load) {
  cores = std::max(cores, 1);
  const double busy = load && std::isfinite(*load) ? std::max(*load, 0.0) : 0.0;
  const double free_cores = std::round(double(cores) - std::min(busy, double(cores)));
  return std::clamp(static_cast<int>(free_cores), 1, cores);
}

std::optional<double> load_average() {
  std::ifstream f("/proc/loadavg");
  double one_minute = 0;
  if (f >> one_minute) return one_minute;
  return std::nullopt;
}

std::string default_threads_message(int threads, int cores, std::optional<double> load) {
  char line[160];
  if (load)
    std::snprintf(line, sizeof line, "capsim: %d thread%s (%d core%s, load %.2f; --threads to choose)", threads,
                  threads == 1 ? "" : "s", cores, cores == 1 ? "" : "s", *load);
  else
    std::snprintf(line, sizeof line, "capsim: %d thread%s (%d core%s, load unknown; --threads to choose)", threads,
                  threads == 1 ? "" : "s", cores, cores == 1 ? "" : "s");
  return line;
}

}  // namespace capsim
