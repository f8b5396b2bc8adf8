#pragma once
// OUTDIR/observables.csv: one row per observable interval, a header naming
// each column with its unit, flushed per row so a crash loses nothing.
#include <cstdio>
#include <string>

#include "analysis/observables.hpp"

namespace capsim {

class ObservablesCsv {
 public:
  explicit ObservablesCsv(const std::string& path);
  ~ObservablesCsv();
  ObservablesCsv(const ObservablesCsv&) = delete;
  ObservablesCsv& operator=(const ObservablesCsv&) = delete;
  void write(const Observables& o);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace capsim
