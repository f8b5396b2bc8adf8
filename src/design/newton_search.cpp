#include "design/newton_search.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace capsim::design {
namespace {

constexpr double kInitialRadius = 0.5;  // first step at most half the box (max norm)
constexpr double kMaxRadius = 1.0;
// A Jacobian whose determinant is this small against its entries cannot separate the two parameters.
constexpr double kSingular = 1e-10;

Point to_point(const Eigen::Vector2d& x) { return {x[0], x[1]}; }

}  // namespace

NewtonSearch::NewtonSearch(const NewtonSettings& settings) : s_(settings), radius_(kInitialRadius) {
  for (int j = 0; j < 2; ++j) {
    if (!(s_.lo[j] < s_.hi[j])) throw Error("newton search: lower bound must be below the upper bound");
    if (!(s_.start[j] >= s_.lo[j] && s_.start[j] <= s_.hi[j])) throw Error("newton search: start outside the box");
    if (!(s_.targets[j] > 0)) throw Error("newton search: targets must be > 0");
  }
  if (!(s_.tolerance > 0)) throw Error("newton search: tolerance must be > 0");
  if (s_.max_evaluations < 3) throw Error("newton search: at least three evaluations (a point and its Jacobian)");
}

void NewtonSearch::tell(const Point& x, const std::vector<Outcome>& outcomes) {
  if (x.size() != 2 || outcomes.size() != 2) throw Error("newton search: two coordinates and two outcomes per probe");
  Sample p{{x[0], x[1]}, outcomes, true, Eigen::Vector2d::Zero()};
  for (int i = 0; i < 2; ++i) {
    if (!outcomes[i].is_value() || outcomes[i].value <= 0) {
      p.usable = false;
      continue;
    }
    p.r[i] = std::log(outcomes[i].value / s_.targets[i]);
  }
  samples_.push_back(p);
}

std::vector<Probe> NewtonSearch::finish(SearchStatus s) {
  status_ = s;
  phase_ = Phase::Done;
  return {};
}

std::vector<Probe> NewtonSearch::budgeted(std::vector<Probe> probes) {
  const int left = s_.max_evaluations - int(samples_.size());
  if (left <= 0) return finish(SearchStatus::MaxRuns);
  if (int(probes.size()) > left) probes.resize(left);
  return probes;
}

bool NewtonSearch::converged(const Sample& p) const {
  for (int i = 0; i < 2; ++i)
    if (!(std::abs(relative_error(p.outcomes[i], s_.targets[i])) <= s_.tolerance)) return false;
  return true;
}

// Forward-difference offset along parameter j, pointing into the box.
Eigen::Vector2d NewtonSearch::fd_step(const Eigen::Vector2d& x, int j) const {
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  const double h = s_.fd_fraction * (s_.hi[j] - s_.lo[j]);
  d[j] = x[j] + h <= s_.hi[j] ? h : -h;
  return d;
}

std::vector<Probe> NewtonSearch::around(const Eigen::Vector2d& x, const std::string& purpose) const {
  return {{to_point(x), purpose}, {to_point(x + fd_step(x, 0)), "jacobian"}, {to_point(x + fd_step(x, 1)), "jacobian"}};
}

// Jacobian columns from the round's finite-difference probes; false if one has no value.
bool NewtonSearch::jacobian_from_round(int centre, int first, int count) {
  if (count < 3) return false;
  for (int k = 1; k <= 2; ++k) {
    const Sample& p = samples_[first + k];
    if (!p.usable) return false;
    const int j = k - 1;
    jac_.col(j) = (p.r - samples_[centre].r) / (p.x[j] - samples_[centre].x[j]);
  }
  has_jac_ = true;
  return true;
}

void NewtonSearch::absorb_round(int first, int count) {
  const Sample& main = samples_[first];
  if (centre_ < 0) {  // the start round
    if (!main.usable || !jacobian_from_round(first, first, count)) {
      finish(SearchStatus::NoData);
      return;
    }
    centre_ = first;
    return;
  }
  const Sample& c = samples_[centre_];
  if (main.usable) {  // Broyden: the secant through centre and main holds whether the step is kept or not
    const Eigen::Vector2d s = main.x - c.x, dr = main.r - c.r;
    if (s.squaredNorm() > 0) jac_ += (dr - jac_ * s) * s.transpose() / s.squaredNorm();
  }
  if (main.usable && main.r.norm() < c.r.norm()) {
    centre_ = first;
    jacobian_from_round(first, first, count);
    radius_ = std::min(2 * radius_, kMaxRadius);
  } else {
    const Eigen::Vector2d width = s_.hi - s_.lo;
    radius_ = 0.5 * last_step_.cwiseQuotient(width).cwiseAbs().maxCoeff();
  }
}

std::vector<Probe> NewtonSearch::step_probes() {
  const Sample& c = samples_[centre_];
  const double scale = jac_.cwiseAbs().maxCoeff();
  if (!(scale > 0) || std::abs(jac_.determinant()) <= kSingular * scale * scale) return finish(SearchStatus::Stalled);
  if (radius_ < s_.min_radius_fraction) return finish(SearchStatus::Stalled);
  const Eigen::Vector2d width = s_.hi - s_.lo;
  Eigen::Vector2d step = -jac_.inverse() * c.r;
  const double norm = step.cwiseQuotient(width).cwiseAbs().maxCoeff();
  if (norm > radius_) step *= radius_ / norm;
  const Eigen::Vector2d next = (c.x + step).cwiseMax(s_.lo).cwiseMin(s_.hi);
  last_step_ = next - c.x;
  if (last_step_.cwiseQuotient(width).cwiseAbs().maxCoeff() < s_.min_radius_fraction) {
    unreachable_side_ = 0;
    return finish(SearchStatus::Unreachable);  // the step points out of the box
  }
  round_start_ = int(samples_.size());
  std::vector<Probe> probes =
      s_.probes_per_round >= 3 ? around(next, "newton") : std::vector<Probe>{{to_point(next), "newton"}};
  return budgeted(probes);
}

std::vector<Probe> NewtonSearch::next_round() {
  if (phase_ == Phase::Done) return {};
  if (phase_ == Phase::Start) {
    phase_ = Phase::Stepping;
    round_start_ = 0;
    return budgeted(around(s_.start, "start"));
  }
  for (const Sample& p : samples_)
    if (converged(p)) return finish(SearchStatus::Converged);
  absorb_round(round_start_, int(samples_.size()) - round_start_);
  if (phase_ == Phase::Done) return {};
  return step_probes();
}

SearchReport NewtonSearch::report() const {
  SearchReport r;
  r.status = status_;
  double best_err = INFINITY;
  for (int i = 0; i < int(samples_.size()); ++i) {
    double e = 0;
    for (int k = 0; k < 2; ++k) e = std::max(e, std::abs(relative_error(samples_[i].outcomes[k], s_.targets[k])));
    if (e < best_err) {
      best_err = e;
      r.best = i;
    }
  }
  if (has_jac_) r.sensitivity = {{jac_(0, 0), jac_(0, 1)}, {jac_(1, 0), jac_(1, 1)}};
  r.unreachable_side = unreachable_side_;
  return r;
}

}  // namespace capsim::design
