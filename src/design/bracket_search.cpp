#include "design/bracket_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace capsim::design {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Probes stay this fraction of the bracket width inside it, so a flat or
// noisy end cannot pin every probe onto an already evaluated point.
constexpr double kInteriorMargin = 0.02;
// Two probes closer than this fraction of the bracket width are one probe.
constexpr double kSamePoint = 1e-6;

}  // namespace

const char* status_name(SearchStatus s) {
  switch (s) {
    case SearchStatus::Running:
      return "running";
    case SearchStatus::Converged:
      return "converged";
    case SearchStatus::Unreachable:
      return "unreachable";
    case SearchStatus::MaxRuns:
      return "max_runs";
    case SearchStatus::Stalled:
      return "stalled";
    case SearchStatus::NoData:
      return "no_data";
  }
  return "?";
}

BracketSearch::BracketSearch(const BracketSettings& settings) : s_(settings), lo_(settings.lo), hi_(settings.hi) {
  if (!(s_.lo < s_.hi)) throw Error("bracket search: lower bound must be below the upper bound");
  if (!(s_.target > 0)) throw Error("bracket search: target must be > 0");
  if (!(s_.tolerance > 0)) throw Error("bracket search: tolerance must be > 0");
  if (s_.probes_per_round < 1) throw Error("bracket search: at least one probe per round");
  if (s_.max_evaluations < 2) throw Error("bracket search: at least two evaluations (the two bounds)");
}

void BracketSearch::tell(const Point& x, const std::vector<Outcome>& outcomes) {
  if (x.size() != 1 || outcomes.size() != 1) throw Error("bracket search: one coordinate and one outcome per probe");
  const Outcome& o = outcomes[0];
  const double r = (o.is_value() && o.value > 0) ? std::log(o.value / s_.target) : kNaN;
  samples_.push_back({x[0], o, side_of(o, s_.target), r});
}

std::vector<Probe> BracketSearch::finish(SearchStatus s) {
  status_ = s;
  phase_ = Phase::Done;
  return {};
}

std::vector<Probe> BracketSearch::budgeted(std::vector<Probe> probes) {
  const int left = s_.max_evaluations - int(samples_.size());
  if (left <= 0) return finish(SearchStatus::MaxRuns);
  if (int(probes.size()) > left) probes.resize(left);
  return probes;
}

bool BracketSearch::converged() const {
  for (const Sample& p : samples_)
    if (std::abs(relative_error(p.outcome, s_.target)) <= s_.tolerance) return true;
  return false;
}

std::vector<Probe> BracketSearch::next_round() {
  switch (phase_) {
    case Phase::Done:
      return {};
    case Phase::Start:
      phase_ = Phase::Bracketing;
      return budgeted(initial_probes());
    case Phase::Bracketing:
      if (converged()) return finish(SearchStatus::Converged);
      if (!find_bracket(lo_, hi_, a_, b_)) return expand_or_finish();
      phase_ = Phase::Refining;
      fa_ = samples_[a_].residual;
      fb_ = samples_[b_].residual;
      break;
    case Phase::Refining:
      if (converged()) return finish(SearchStatus::Converged);
      update_bracket();
      break;
  }
  if (samples_[b_].x - samples_[a_].x < s_.min_width) return finish(SearchStatus::Stalled);
  return budgeted(refine_probes());
}

std::vector<Probe> BracketSearch::initial_probes() const {
  std::vector<Probe> p{{{s_.lo}, "bound"}, {{s_.hi}, "bound"}};
  const int interior = s_.probes_per_round - 2;
  for (int i = 1; i <= interior; ++i) p.push_back({{s_.lo + (s_.hi - s_.lo) * i / (interior + 1)}, "initial"});
  return p;
}

// The adjacent pair of usable samples in [lo, hi] whose sides differ (the
// first one from below); false when there is none.
bool BracketSearch::find_bracket(double lo, double hi, int& a, int& b) const {
  std::vector<int> usable;
  for (int i = 0; i < int(samples_.size()); ++i)
    if (samples_[i].side != 0 && samples_[i].x >= lo && samples_[i].x <= hi) usable.push_back(i);
  std::sort(usable.begin(), usable.end(), [&](int i, int j) { return samples_[i].x < samples_[j].x; });
  for (std::size_t k = 1; k < usable.size(); ++k) {
    if (samples_[usable[k - 1]].side != samples_[usable[k]].side) {
      a = usable[k - 1];
      b = usable[k];
      return true;
    }
  }
  return false;
}

// +1 when the measured response rises with the coordinate over the range,
// -1 when it falls, 0 when the measured values cannot tell.
int BracketSearch::trend() const {
  int lo = -1, hi = -1;
  for (int i = 0; i < int(samples_.size()); ++i) {
    if (!samples_[i].outcome.is_value()) continue;
    if (lo < 0 || samples_[i].x < samples_[lo].x) lo = i;
    if (hi < 0 || samples_[i].x > samples_[hi].x) hi = i;
  }
  if (lo < 0 || lo == hi) return 0;
  const double ylo = samples_[lo].outcome.value, yhi = samples_[hi].outcome.value;
  return yhi > ylo ? 1 : (yhi < ylo ? -1 : 0);
}

std::vector<Probe> BracketSearch::expand_or_finish() {
  int side = 0;
  for (const Sample& p : samples_)
    if (p.side != 0) side = p.side;
  if (side == 0) return finish(SearchStatus::NoData);
  unreachable_side_ = -side;  // every response is on `side`: the target is on the other
  if (!s_.expandable || expansions_ >= s_.max_expansions) return finish(SearchStatus::Unreachable);
  ++expansions_;
  // Move toward the target: up the trend if responses are below it.
  const int t = trend();
  const double width = hi_ - lo_;
  std::vector<Probe> p;
  if (t * -side >= 0) {
    hi_ += width;
    p.push_back({{hi_}, "expand"});
  }
  if (t * -side <= 0) {
    lo_ -= width;
    p.push_back({{lo_}, "expand"});
  }
  return budgeted(p);
}

void BracketSearch::update_bracket() {
  const double xa = samples_[a_].x, xb = samples_[b_].x;
  int a = a_, b = b_;
  find_bracket(xa, xb, a, b);  // the old ends still differ, so a pair exists
  const bool lower_kept = a == a_, upper_kept = b == b_;
  if (lower_kept && !upper_kept) {
    fa_ = last_kept_ == -1 ? 0.5 * fa_ : samples_[a].residual;
    fb_ = samples_[b].residual;
    last_kept_ = -1;
  } else if (upper_kept && !lower_kept) {
    fb_ = last_kept_ == 1 ? 0.5 * fb_ : samples_[b].residual;
    fa_ = samples_[a].residual;
    last_kept_ = 1;
  } else {
    fa_ = samples_[a].residual;
    fb_ = samples_[b].residual;
    last_kept_ = 0;
  }
  a_ = a;
  b_ = b;
}

// x itself, or, when x repeats an evaluated point (a failed run would fail
// again: the solver is deterministic), the middle of the widest gap between
// evaluated points inside the bracket.
double BracketSearch::free_spot(double x) const {
  const double xa = samples_[a_].x, xb = samples_[b_].x;
  std::vector<double> xs{xa, xb};
  bool taken = false;
  for (const Sample& p : samples_) {
    if (p.x > xa && p.x < xb) xs.push_back(p.x);
    if (std::abs(p.x - x) <= kSamePoint * (xb - xa)) taken = true;
  }
  if (!taken) return x;
  std::sort(xs.begin(), xs.end());
  double best_gap = -1, spot = 0.5 * (xa + xb);
  for (std::size_t k = 1; k < xs.size(); ++k) {
    if (xs[k] - xs[k - 1] > best_gap) {
      best_gap = xs[k] - xs[k - 1];
      spot = 0.5 * (xs[k] + xs[k - 1]);
    }
  }
  return spot;
}

std::vector<Probe> BracketSearch::refine_probes() const {
  const double xa = samples_[a_].x, xb = samples_[b_].x, w = xb - xa;
  const bool measured = std::isfinite(fa_) && std::isfinite(fb_) && fa_ != fb_;
  const int n = s_.probes_per_round;
  std::vector<std::pair<double, std::string>> raw;
  if (measured) {
    const double centre = xa - fa_ * w / (fb_ - fa_);
    const double ra = samples_[a_].residual, rb = samples_[b_].residual;
    const double slope = std::abs(rb - ra) / w;  // true secant, not the Illinois-scaled one
    const double step = slope > 0 ? std::log1p(s_.tolerance) / slope : 0.0;
    for (int i = 0; i < n; ++i) {
      const double offset = (i - 0.5 * (n - 1)) * step;
      raw.emplace_back(centre + offset, offset == 0 ? "interpolate" : "spread");
    }
  } else {
    for (int i = 1; i <= n; ++i) raw.emplace_back(xa + w * i / (n + 1), "bisect");
  }
  std::vector<Probe> probes;
  for (auto& [x, why] : raw) {
    const double inside = std::clamp(x, xa + kInteriorMargin * w, xb - kInteriorMargin * w);
    const double spot = free_spot(inside);
    const bool duplicate = std::any_of(probes.begin(), probes.end(),
                                       [&](const Probe& p) { return std::abs(p.x[0] - spot) <= kSamePoint * w; });
    if (!duplicate) probes.push_back({{spot}, spot == x ? why : why + " (moved inside)"});
  }
  return probes;
}

SearchReport BracketSearch::report() const {
  SearchReport r;
  r.status = status_;
  double best_err = INFINITY;
  for (int i = 0; i < int(samples_.size()); ++i) {
    const double e = std::abs(relative_error(samples_[i].outcome, s_.target));
    if (e < best_err) {
      best_err = e;
      r.best = i;
    }
  }
  if (a_ >= 0 && b_ >= 0) {
    r.bracket_lo = samples_[a_].x;
    r.bracket_hi = samples_[b_].x;
    const double ra = samples_[a_].residual, rb = samples_[b_].residual;
    if (std::isfinite(ra) && std::isfinite(rb)) r.sensitivity = {{(rb - ra) / (r.bracket_hi - r.bracket_lo)}};
  }
  r.unreachable_side = status_ == SearchStatus::Unreachable ? unreachable_side_ : 0;
  return r;
}

}  // namespace capsim::design
