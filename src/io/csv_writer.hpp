#pragma once
// OUTDIR/observables.csv: one row per observable interval, a header naming
// each column with its unit, flushed per row so a crash loses nothing.
#include <cstdint>
#include <cstdio>
#include <string>

#include "simulation/observables.hpp"

namespace capsim {

// Restart: keeps the header and the complete rows with step <= last_step
// (a run killed mid-row leaves a partial last line), atomically.
void truncate_observables_csv(const std::string& path, std::int64_t last_step);

class ObservablesCsv {
 public:
  // A new file with its header; with `append`, rows go after those already there (restart).
  explicit ObservablesCsv(const std::string& path, bool append = false);
  ~ObservablesCsv();
  ObservablesCsv(const ObservablesCsv&) = delete;
  ObservablesCsv& operator=(const ObservablesCsv&) = delete;
  void write(const Observables& o);

 private:
  void flush();
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace capsim
