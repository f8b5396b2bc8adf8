#include "analysis/release_analysis.hpp"

#include <limits>

namespace capsim {
namespace {

ReleaseRate rate_between(const ObservableSeries& s, std::size_t a, std::size_t b) {
  ReleaseRate r;
  r.defined = true;
  r.start_row = a;
  r.end_row = b;
  r.start_time = s.time[a], r.end_time = s.time[b];
  r.start_displacement = s.displacement[a], r.end_displacement = s.displacement[b];
  r.start_fraction = s.released[a], r.end_fraction = s.released[b];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dd = r.end_displacement - r.start_displacement, dt = r.end_time - r.start_time;
  r.per_displacement = dd != 0 ? (r.end_fraction - r.start_fraction) / dd : nan;
  r.per_second = dt > 0 ? (r.end_fraction - r.start_fraction) / dt : nan;
  return r;
}

double first_break_time(const BondBreaks& b) {
  double t = -1;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.step[k] >= 0 && (t < 0 || b.time[k] < t)) t = b.time[k];
  return t;
}

ReleaseRate after_first_break(const RunRecord& run) {
  const ObservableSeries& s = run.observables;
  const double t = first_break_time(run.bonds);
  if (t < 0 || s.time.empty()) return {};
  for (std::size_t a = 0; a < s.time.size(); ++a)
    if (s.time[a] >= t) return rate_between(s, a, s.time.size() - 1);
  return {};
}

ReleaseRate after_onset(const RunRecord& run, const ReleaseOptions& o) {
  const ObservableSeries& s = run.observables;
  for (std::size_t a = 0; a < s.time.size(); ++a) {
    if (!(s.released[a] > o.onset_fraction)) continue;
    std::size_t b = a;
    while (b + 1 < s.time.size() && s.displacement[b + 1] <= s.displacement[a] + o.onset_window) ++b;
    return rate_between(s, a, b);
  }
  return {};
}

}  // namespace

ReleaseAnalysis analyze_release(const RunRecord& run, const ReleaseOptions& options) {
  ReleaseAnalysis a;
  a.exit_source = run.exit_source;
  const std::vector<Vec3> offsets = run.exits.offsets_of_exited();
  a.exits = offsets.size();
  a.directions = direction_distribution(offsets, options.bins);
  if (!run.observables.released.empty()) a.final_fraction = run.observables.released.back();
  a.directions_defined = a.final_fraction > options.onset_fraction && a.directions.samples > 0;
  if (run.fluid_particles == 0) return a;
  a.after_first_break = after_first_break(run);
  a.after_onset = after_onset(run, options);
  return a;
}

}  // namespace capsim
