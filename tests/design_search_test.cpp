// The design searches on analytic responses, independent of the solver:
// they must meet the target within the tolerance, stay within their budget,
// report unreachable targets, and survive failed or censored evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "design/bracket_search.hpp"
#include "design/monotonicity.hpp"
#include "design/newton_search.hpp"
#include "design/response_fit.hpp"

using namespace capsim::design;

namespace {

struct Trace {
  std::vector<Point> points;
  std::vector<std::string> purposes;
  int rounds = 0;
};

// Drives a search to its end with `f` as the evaluation.
Trace drive(Search& s, const std::function<std::vector<Outcome>(const Point&)>& f) {
  Trace t;
  for (auto round = s.next_round(); !round.empty(); round = s.next_round()) {
    ++t.rounds;
    for (const Probe& p : round) {
      t.points.push_back(p.x);
      t.purposes.push_back(p.purpose);
      s.tell(p.x, f(p.x));
    }
  }
  return t;
}

BracketSettings bracket(double lo, double hi, double target, int jobs = 2) {
  BracketSettings b;
  b.lo = lo;
  b.hi = hi;
  b.target = target;
  b.tolerance = 0.02;
  b.probes_per_round = jobs;
  b.max_evaluations = 30;
  return b;
}

double achieved(const Search& s, const Trace& t, const std::function<double(double)>& y) {
  return y(t.points[s.report().best][0]);
}

}  // namespace

// An exact power law is linear in the log coordinates: regula falsi lands on
// the root from the two bounds, so two rounds suffice.
TEST(BracketSearch, PowerLawConvergesInTwoRounds) {
  const auto y = [](double x) { return 3e-6 * std::exp(1.3 * x); };  // F = c E^1.3, x = log E
  BracketSearch s(bracket(std::log(1e6), std::log(1e7), 3e-6 * std::pow(4.2e6, 1.3)));
  const Trace t = drive(s, [&](const Point& x) { return std::vector<Outcome>{Outcome::measured(y(x[0]))}; });
  EXPECT_EQ(s.report().status, SearchStatus::Converged);
  EXPECT_EQ(t.rounds, 2);
  EXPECT_NEAR(std::exp(t.points[s.report().best][0]), 4.2e6, 4.2e6 * 0.02 / 1.3);
}

// Strongly curved responses, on which plain regula falsi keeps one end for
// many steps: the Illinois scaling and the interior margin must still meet a
// tight tolerance within a bounded number of evaluations, for any round size.
TEST(BracketSearch, CurvedResponseMeetsTightTolerance) {
  const std::vector<std::function<double(double)>> responses{[](double x) { return 1.0 + std::pow(x, 5); },
                                                             [](double x) { return std::exp(std::exp(3.0 * x)); }};
  const std::vector<double> roots{std::pow(49.0, 0.2), 0.3};
  for (std::size_t k = 0; k < responses.size(); ++k) {
    for (int jobs : {1, 2, 3}) {
      const auto& y = responses[k];
      BracketSettings b = bracket(0.0, 3.0, y(roots[k]), jobs);
      b.tolerance = 1e-9;
      BracketSearch s(b);
      const Trace t = drive(s, [&](const Point& x) { return std::vector<Outcome>{Outcome::measured(y(x[0]))}; });
      ASSERT_EQ(s.report().status, SearchStatus::Converged) << "response " << k << ", jobs " << jobs;
      EXPECT_LE(std::abs(achieved(s, t, y) / y(roots[k]) - 1.0), 1e-9);
      EXPECT_LE(int(t.points.size()), 25) << "response " << k << ", jobs " << jobs;
    }
  }
}

TEST(BracketSearch, DecreasingResponseIsBracketedToo) {
  const auto y = [](double x) { return std::exp(-2.0 * x); };
  BracketSearch s(bracket(0.0, 2.0, std::exp(-1.5)));
  const Trace t = drive(s, [&](const Point& x) { return std::vector<Outcome>{Outcome::measured(y(x[0]))}; });
  ASSERT_EQ(s.report().status, SearchStatus::Converged);
  EXPECT_NEAR(t.points[s.report().best][0], 0.75, 0.02 / 2.0);
}

// Fixed bounds: a target above the reachable range ends after the bound runs, saying on which side.
TEST(BracketSearch, TargetAboveFixedBoundsIsUnreachable) {
  BracketSearch s(bracket(0.0, 1.0, 100.0));
  const Trace t = drive(s, [](const Point& x) { return std::vector<Outcome>{Outcome::measured(1.0 + x[0])}; });
  EXPECT_EQ(s.report().status, SearchStatus::Unreachable);
  EXPECT_EQ(s.report().unreachable_side, 1);
  EXPECT_EQ(t.points.size(), 2u);
}

// Default bounds may widen, toward the target only, a bounded number of times.
TEST(BracketSearch, DefaultBoundsWidenTowardTheTarget) {
  const auto y = [](double x) { return std::exp(x); };
  BracketSettings b = bracket(0.0, 1.0, std::exp(2.5));
  b.expandable = true;
  BracketSearch s(b);
  const Trace t = drive(s, [&](const Point& x) { return std::vector<Outcome>{Outcome::measured(y(x[0]))}; });
  ASSERT_EQ(s.report().status, SearchStatus::Converged);
  EXPECT_NEAR(t.points[s.report().best][0], 2.5, 0.02);
  int expansions = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (t.purposes[i] == "expand") {
      ++expansions;
      EXPECT_GT(t.points[i][0], 1.0);  // never toward the wrong side
    }
  EXPECT_EQ(expansions, 2);  // [0,1] -> [0,2] -> [0,4]

  BracketSettings far = b;
  far.target = std::exp(1000.0);
  BracketSearch s2(far);
  drive(s2, [&](const Point& x) { return std::vector<Outcome>{Outcome::measured(y(x[0]))}; });
  EXPECT_EQ(s2.report().status, SearchStatus::Unreachable);
}

// A run that never ruptured held its peak force: if that already exceeds the
// target it closes the bracket from above (bisection on that side).
TEST(BracketSearch, CensoredRunsAboveTheTargetStillBracket) {
  const auto y = [](double x) { return std::exp(x); };
  BracketSearch s(bracket(0.0, 3.0, std::exp(1.2)));
  const Trace t = drive(s, [&](const Point& x) {
    if (x[0] > 2.0) return std::vector<Outcome>{Outcome::at_least(y(2.0))};  // no rupture: held at least y(2)
    return std::vector<Outcome>{Outcome::measured(y(x[0]))};
  });
  ASSERT_EQ(s.report().status, SearchStatus::Converged);
  EXPECT_NEAR(t.points[s.report().best][0], 1.2, 0.02);
}

// A failed interior run is not retried (the solver is deterministic) and the
// search still converges around it.
TEST(BracketSearch, FailedRunsAreAvoided) {
  const auto y = [](double x) { return std::exp(x); };
  BracketSearch s(bracket(0.0, 2.0, std::exp(1.0), 1));
  std::vector<double> failed;
  const Trace t = drive(s, [&](const Point& x) {
    if (std::abs(x[0] - 1.0) < 0.05) {  // everything near the root fails
      failed.push_back(x[0]);
      return std::vector<Outcome>{Outcome::none()};
    }
    return std::vector<Outcome>{Outcome::measured(y(x[0]))};
  });
  ASSERT_FALSE(failed.empty());
  for (std::size_t i = 0; i < failed.size(); ++i)
    for (std::size_t j = i + 1; j < failed.size(); ++j) EXPECT_NE(failed[i], failed[j]);
  EXPECT_NE(s.report().status, SearchStatus::Running);
  EXPECT_LE(int(t.points.size()), 30);
}

TEST(BracketSearch, FailedBoundsGiveNoData) {
  BracketSearch s(bracket(0.0, 1.0, 2.0));
  drive(s, [](const Point&) { return std::vector<Outcome>{Outcome::none()}; });
  EXPECT_EQ(s.report().status, SearchStatus::NoData);
}

TEST(BracketSearch, BudgetIsNeverExceeded) {
  BracketSettings b = bracket(0.1, 3.0, 50.0, 3);
  b.tolerance = 1e-12;
  b.max_evaluations = 7;
  BracketSearch s(b);
  const Trace t =
      drive(s, [](const Point& x) { return std::vector<Outcome>{Outcome::measured(1.0 + std::pow(x[0], 5))}; });
  EXPECT_EQ(s.report().status, SearchStatus::MaxRuns);
  EXPECT_EQ(t.points.size(), 7u);
}

// A response that jumps across the target cannot meet it: the bracket shrinks to the minimum width and stops.
TEST(BracketSearch, JumpAcrossTheTargetStalls) {
  BracketSettings b = bracket(0.0, 1.0, 2.0, 2);
  b.max_evaluations = 200;
  b.min_width = 1e-6;
  BracketSearch s(b);
  drive(s, [](const Point& x) { return std::vector<Outcome>{Outcome::measured(x[0] < 0.3 ? 1.0 : 3.0)}; });
  EXPECT_EQ(s.report().status, SearchStatus::Stalled);
  EXPECT_LT(s.report().bracket_lo, 0.3);
  EXPECT_GE(s.report().bracket_hi, 0.3);
  EXPECT_LT(s.report().bracket_hi - s.report().bracket_lo, 1e-6);
}

// Two targets, two parameters: y1 = E^1.1 s^0.4, y2 = E^0.1 s^1 (s = r_max - 1), in log coordinates.
TEST(NewtonSearch, RecoversTwoParametersOfACoupledPowerLaw) {
  const auto f = [](const Point& x) {
    return std::vector<Outcome>{Outcome::measured(std::exp(1.1 * x[0] + 0.4 * x[1] + 0.05 * x[0] * x[1])),
                                Outcome::measured(std::exp(0.1 * x[0] + 1.0 * x[1]))};
  };
  const Point truth{0.7, -1.6};
  const auto y = f(truth);
  for (int jobs : {1, 3}) {
    NewtonSettings n;
    n.lo = {0.0, -2.5};
    n.hi = {1.5, -0.5};
    n.start = {0.2, -1.0};
    n.targets = {y[0].value, y[1].value};
    n.tolerance = 1e-3;
    n.probes_per_round = jobs;
    n.max_evaluations = 40;
    NewtonSearch s(n);
    const Trace t = drive(s, f);
    ASSERT_EQ(s.report().status, SearchStatus::Converged) << "jobs " << jobs;
    const Point& best = t.points[s.report().best];
    // |dx| <= |J^-1| tol: J is about [[1.1, 0.4], [0.1, 1]], |J^-1| < 1.5
    EXPECT_NEAR(best[0], truth[0], 1.5 * 1e-3 * 2);
    EXPECT_NEAR(best[1], truth[1], 1.5 * 1e-3 * 2);
  }
}

TEST(NewtonSearch, TargetsOutsideTheBoxAreUnreachable) {
  NewtonSettings n;
  n.lo = {0.0, 0.0};
  n.hi = {1.0, 1.0};
  n.start = {0.5, 0.5};
  n.targets = {std::exp(3.0), std::exp(0.5)};  // y1 = e^x1 would need x1 = 3
  n.max_evaluations = 40;
  NewtonSearch s(n);
  drive(s, [](const Point& x) {
    return std::vector<Outcome>{Outcome::measured(std::exp(x[0])), Outcome::measured(std::exp(x[1]))};
  });
  EXPECT_EQ(s.report().status, SearchStatus::Unreachable);
}

TEST(ResponseFit, PowerLawSlopeAndResidual) {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0};
  std::vector<double> y;
  for (double u : x) y.push_back(2.0 * std::exp(0.8 * u));
  PowerLawFit f = fit_power_law(x, y);
  EXPECT_NEAR(f.slope, 0.8, 1e-12);
  EXPECT_NEAR(f.max_residual, 0.0, 1e-12);
  y[1] *= std::exp(0.04);  // one run 4 % high: residual = 0.04 * (1 - 1/n_eff) spread over the fit
  f = fit_power_law(x, y);
  EXPECT_GT(f.max_residual, 0.02);
  EXPECT_LT(f.max_residual, 0.04);
}

TEST(Monotonicity, DropsBeyondTheUncertaintyAreViolations) {
  std::vector<MonotonePoint> p{{0, 1.0, 0.01, 1}, {1, 2.0, 0.01, 2}, {2, 1.95, 0.01, 3}, {3, 1.5, 0.01, 4}};
  MonotonicityCheck m = check_monotone(p, 1);
  ASSERT_EQ(m.violations.size(), 2u);  // 2.0 -> 1.95 exceeds 0.02; 1.95 -> 1.5 too
  EXPECT_EQ(m.violations[0].lower_run, 2);
  EXPECT_FALSE(m.holds());
  p[2].uncertainty = 0.05;
  p[3].y = 3.0;
  m = check_monotone(p, 1);
  EXPECT_TRUE(m.holds());
}
