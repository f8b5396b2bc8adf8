#pragma once
// Two free parameters, two targets: Newton's method on the log residuals
// r_i = log(y_i / target_i) in the search coordinates, inside a box.
// The Jacobian comes from forward differences at the start (and at every
// accepted point when a round has room for them, probes_per_round >= 3),
// otherwise from Broyden's rank-one update. A step that does not reduce
// |r| is rejected and the trust radius halved; the step is cut to the box.
#include <Eigen/Dense>
#include <vector>

#include "design/search.hpp"

namespace capsim::design {

struct NewtonSettings {
  Eigen::Vector2d lo{0, 0}, hi{1, 1};  // search coordinate box, lo < hi
  Eigen::Vector2d start{0.5, 0.5};     // inside the box
  Eigen::Vector2d targets{1, 1};       // > 0
  double tolerance = 0.02;             // relative, on each response
  double fd_fraction = 0.05;           // finite-difference step / box width
  int probes_per_round = 1;
  int max_evaluations = 24;           // >= 3
  double min_radius_fraction = 1e-4;  // trust radius / box width below which the search has stalled
};

class NewtonSearch : public Search {
 public:
  explicit NewtonSearch(const NewtonSettings& settings);
  std::vector<Probe> next_round() override;
  void tell(const Point& x, const std::vector<Outcome>& outcomes) override;
  SearchReport report() const override;

 private:
  struct Sample {
    Eigen::Vector2d x;
    std::vector<Outcome> outcomes;
    bool usable;        // both responses measured and positive
    Eigen::Vector2d r;  // log residuals when usable
  };
  enum class Phase { Start, Stepping, Done };

  std::vector<Probe> finish(SearchStatus s);
  std::vector<Probe> budgeted(std::vector<Probe> probes);
  bool converged(const Sample& p) const;
  std::vector<Probe> around(const Eigen::Vector2d& x, const std::string& purpose) const;
  Eigen::Vector2d fd_step(const Eigen::Vector2d& x, int j) const;
  bool jacobian_from_round(int centre, int first, int count);
  void absorb_round(int first, int count);
  std::vector<Probe> step_probes();

  NewtonSettings s_;
  std::vector<Sample> samples_;
  Phase phase_ = Phase::Start;
  SearchStatus status_ = SearchStatus::Running;
  int centre_ = -1;      // accepted point (sample index)
  int round_start_ = 0;  // first sample of the round just evaluated
  Eigen::Matrix2d jac_ = Eigen::Matrix2d::Zero();
  bool has_jac_ = false;
  double radius_;  // trust radius, in units of the box width (max norm)
  Eigen::Vector2d last_step_ = Eigen::Vector2d::Zero();
  int unreachable_side_ = 0;
};

}  // namespace capsim::design
