#pragma once
// One free parameter, one target: bracket the target between two probes
// whose responses lie on either side of it, then shrink the bracket by
// regula falsi on the log of the response (Illinois variant, so one end
// cannot stick), bisection when an end has no measured value.
//
// Rounds hold `probes_per_round` points. Beyond the interpolated point, the
// extra probes sit one tolerance width apart around it (the width is the
// coordinate change that moves the response by the tolerance, from the
// bracket's secant slope): when the interpolation is good, one round both
// meets the tolerance and brackets the target tightly.
//
// Assumes the response is monotone over the bracket; a sign change found
// between two probes is trusted, and non-monotonicity is left for the
// caller to detect on the full sample list.
#include <vector>

#include "design/search.hpp"

namespace capsim::design {

struct BracketSettings {
  double lo = 0, hi = 1;     // search coordinate bounds, lo < hi
  bool expandable = false;   // default bounds: may grow when the target is outside
  int max_expansions = 3;    // each doubles the width of the range on one side
  double target = 1;         // > 0
  double tolerance = 0.02;   // relative, on the response
  int probes_per_round = 1;  // >= 1
  int max_evaluations = 16;  // >= 2
  double min_width = 1e-9;   // a bracket narrower than this (coordinate units) has stalled
};

class BracketSearch : public Search {
 public:
  explicit BracketSearch(const BracketSettings& settings);
  std::vector<Probe> next_round() override;
  void tell(const Point& x, const std::vector<Outcome>& outcomes) override;
  SearchReport report() const override;

 private:
  struct Sample {
    double x;
    Outcome outcome;
    int side;         // +1 above the target, -1 below, 0 unusable
    double residual;  // log(value / target); NaN without a positive measured value
  };
  enum class Phase { Start, Bracketing, Refining, Done };

  std::vector<Probe> finish(SearchStatus s);
  std::vector<Probe> budgeted(std::vector<Probe> probes);
  bool converged() const;
  bool find_bracket(double lo, double hi, int& a, int& b) const;
  std::vector<Probe> initial_probes() const;
  std::vector<Probe> expand_or_finish();
  void update_bracket();
  std::vector<Probe> refine_probes() const;
  double free_spot(double x) const;
  int trend() const;

  BracketSettings s_;
  std::vector<Sample> samples_;
  Phase phase_ = Phase::Start;
  SearchStatus status_ = SearchStatus::Running;
  double lo_, hi_;
  int expansions_ = 0;
  int a_ = -1, b_ = -1;     // bracket ends (sample indices), x[a_] < x[b_]
  double fa_ = 0, fb_ = 0;  // their residuals as used by the interpolation (Illinois-scaled)
  int last_kept_ = 0;       // end kept by the last update: -1 lower, +1 upper, 0 neither
  int unreachable_side_ = 0;
};

}  // namespace capsim::design
