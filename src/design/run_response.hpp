#pragma once
// What a finished run directory says, as the design reads it: its
// summary.json and, from observables.csv, the breaking force.
//
// Breaking force (breaking_force_N): the largest plate force of the rows
// from contact up to and including the rupture row (summary.json's
// rupture_displacement). It is the load the capsule carried before it
// ruptured. Neither summary value is that: peak_force_N is the maximum of
// the whole run, which after rupture keeps rising as the plates close on
// the remains, and rupture_force_N is the force at the rupture row, after
// the collapse (often near zero). It is a maximum over sampled rows, so it
// can be low by up to the force change over one row
// (output.observable_interval); that change is kept as force_row_step_N.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "design/outcome.hpp"

namespace capsim::design {

inline constexpr const char* kBreakingForceKey = "breaking_force_N";
inline constexpr const char* kRuptureDisplacementKey = "rupture_displacement";

struct RunResponse {
  bool has_summary = false;
  nlohmann::json summary;  // null when absent
  std::string status;      // summary.json "status", or why there is none
  bool completed = false;  // status "completed: ..."
  bool ruptured = false;
  std::optional<double> breaking_force;  // N
  double force_row_step = 0;             // N, plate force change over the row before the breaking peak
  double displacement_row_step = 0;      // 1 (fraction of H0), plate travel over the row before rupture
};

RunResponse read_run_response(const std::filesystem::path& dir);

// The response named `key` as an outcome: breaking_force_N or
// rupture_displacement (a run that never ruptured gives at_least its peak
// force or final displacement), or any numeric summary.json key. Throws
// Error when the summary has no such key or it is not a number.
Outcome outcome_of(const RunResponse& run, const std::string& key);

// How finely the rows resolve the response `key` (same unit): the change
// over the last row before it was read; 0 for keys not read from rows.
double row_resolution(const RunResponse& run, const std::string& key);

}  // namespace capsim::design
