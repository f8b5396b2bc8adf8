#pragma once
// How the liquid left the capsule: the direction distribution of the exit
// points (release_exits.hpp, direction_distribution.hpp) and two release
// rates from the observable rows of fluid_released_fraction f:
//   after first break: from the first row at or after the first broken bond
//     to the last row of the run;
//   after onset: from the first row with f > 1 % (the rupture of
//     summary.json) over the next 10 % of H0 of plate travel (the last row
//     within it; shorter if the run ends first).
// Each rate is delta f / delta displacement (per unit fraction of H0) and
// delta f / delta t (1/s); NaN when the window is empty, undefined when the
// run never broke (or never released 1 %).
// The direction indices are defined only when more than 1 % of the fluid is
// out at the end (the rupture criterion): below that the few particles out
// are as likely the envelope's noise (DEVIATIONS.md D24) as a release, and
// one particle would read as a perfectly one-sided release.
#include <string>

#include "analysis/direction_distribution.hpp"
#include "analysis/run_record.hpp"

namespace capsim {

struct ReleaseOptions {
  SphereBins bins;               // direction histogram, equal-area bins
  double onset_fraction = 0.01;  // -, f above which release has started (RunSummary::kRuptureFraction)
  double onset_window = 0.10;    // -, plate travel in fractions of H0 after the onset
};

struct ReleaseRate {
  bool defined = false;
  std::size_t start_row = 0, end_row = 0;
  double start_time = 0, end_time = 0;                  // s
  double start_displacement = 0, end_displacement = 0;  // -, fractions of H0
  double start_fraction = 0, end_fraction = 0;          // -, released fraction
  double per_displacement = 0;                          // 1 per unit fraction of H0
  double per_second = 0;                                // 1/s
};

struct ReleaseAnalysis {
  DirectionDistribution directions;
  bool directions_defined = false;  // final fraction > onset_fraction and at least one exit
  ReleaseRate after_first_break, after_onset;
  std::size_t exits = 0;      // fluid particles with an exit record
  double final_fraction = 0;  // -, last row's fluid_released_fraction
  std::string exit_source;
};

ReleaseAnalysis analyze_release(const RunRecord& run, const ReleaseOptions& options = {});

}  // namespace capsim
