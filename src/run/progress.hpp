#pragma once
// Progress of a long run on stderr: a rewritten line on a terminal, plain
// lines at a slower pace otherwise (logs, CI).
#include <chrono>

#include "simulation/observables.hpp"

namespace capsim {

class Progress {
 public:
  Progress(double end_displacement, double max_time, bool quiet);
  void update(const Observables& o);
  void finish();

 private:
  double end_displacement_, max_time_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace capsim
