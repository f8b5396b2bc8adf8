#include "run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace capsim {

Progress::Progress(double end_displacement, double max_time, bool quiet)
    : end_displacement_(end_displacement),
      max_time_(max_time),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(const Observables& o) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.5 : 10.0)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  // Progress is whichever stop condition is nearer.
  const double done = std::clamp(std::max(o.displacement / end_displacement_, o.time / max_time_), 1e-9, 1.0);
  const double eta = wall * (1.0 - done) / done;
  std::fprintf(stderr, "%sstep %lld  t = %.4e s  displacement %5.1f %%  force %.4e N  broken %lld  ETA %.0f s%s",
               tty_ ? "\r" : "", static_cast<long long>(o.step), o.time, 100.0 * o.displacement, o.plate_force,
               static_cast<long long>(o.broken_bonds), eta, tty_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (printed_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace capsim
