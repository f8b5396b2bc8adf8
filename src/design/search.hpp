#pragma once
// The ask/tell interface every design search implements, so that the
// searches know nothing about solver runs: the caller asks for a round of
// probes (points in the search coordinates, evaluated independently, in
// parallel), evaluates them however it likes and tells the outcomes back.
#include <string>
#include <vector>

#include "design/outcome.hpp"

namespace capsim::design {

using Point = std::vector<double>;  // one coordinate per free parameter (search coordinates)

struct Probe {
  Point x;
  std::string purpose;  // why this point: "bound", "interpolate", "bisect", "spread", "expand", "newton", ...
};

enum class SearchStatus {
  Running,
  Converged,    // a probe met every target within the tolerance
  Unreachable,  // the target lies outside what the bounds can reach
  MaxRuns,      // the evaluation budget ran out first
  Stalled,      // the bracket or step shrank to nothing without meeting the tolerance
  NoData,       // the runs that decide the bracket gave no usable result
};

const char* status_name(SearchStatus s);

struct SearchReport {
  SearchStatus status = SearchStatus::Running;
  int best = -1;  // index (in tell order) of the sample closest to the targets, -1 if none
  // d log(response_i) / d x_j where it could be estimated (empty otherwise).
  std::vector<std::vector<double>> sensitivity;
  // 1-D only: the final bracket in search coordinates (lo == hi when none).
  double bracket_lo = 0, bracket_hi = 0;
  // Unreachable: +1 the targets lie above what was reached, -1 below (first target).
  int unreachable_side = 0;
};

class Search {
 public:
  virtual ~Search() = default;
  // The next round of probes; empty when the search has finished.
  virtual std::vector<Probe> next_round() = 0;
  // The outcome (one per target) of a probe of the current round.
  virtual void tell(const Point& x, const std::vector<Outcome>& outcomes) = 0;
  virtual SearchReport report() const = 0;
};

}  // namespace capsim::design
