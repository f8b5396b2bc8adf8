#include "analysis/run_analysis.hpp"

#include <cmath>

#include "analysis/summary_keys.hpp"

namespace capsim {
namespace {

using nlohmann::json;

// NaN and "never" (-1) become null: JSON has no NaN.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json crack_json(const CrackReport& r) {
  const Crack& c = r.crack;
  const CrackGeometry& g = r.geometry;
  const bool merged = c.merged_into >= 0;
  return {{"id", c.id},
          {"bonds", c.bonds.size()},
          {"area_m2", r.area},
          {"open_step", c.open_step},
          {"open_time_s", c.open_time},
          {"open_displacement", r.open_displacement},
          {"born_step", c.born_step},
          {"born_time_s", c.born_time},
          {"born_displacement", r.born_displacement},
          {"merged_into", merged ? json(c.merged_into) : json(nullptr)},
          {"merged_time_s", merged ? json(c.merged_time) : json(nullptr)},
          {"merged_displacement", merged ? json(r.merged_displacement) : json(nullptr)},
          {"polar_angle_rad", g.polar},
          {"azimuth_rad", g.azimuth},
          {"polar_min_rad", g.polar_min},
          {"polar_max_rad", g.polar_max},
          {"azimuth_extent_rad", g.azimuth_extent},
          {"centroid_offset", g.centroid_offset},
          {"latitude_band", g.band}};
}

json fracture_details(const FractureAnalysis& f) {
  json sens = json::array();
  for (const auto& s : f.sensitivity)
    sens.push_back({{"min_area_factor", s.factor},
                    {"min_crack_area_m2", s.min_area},
                    {"crack_count", s.crack_count},
                    {"fracture_mode", s.mode}});
  return {{"rule",
           "broken bonds sharing a particle form a cluster, replayed in break order; a cluster becomes a crack "
           "when its area (broken bonds x area_per_broken_bond_m2) reaches min_crack_area_m2 (t^2) while it "
           "holds no crack; cracks that meet later stay separate cracks"},
          {"positions", "bond midpoints at the first frame (t = 0) about the reference shell centroid"},
          {"min_crack_area_m2", f.rule.min_area},
          {"min_crack_bonds", f.rule.min_bonds()},
          {"area_per_broken_bond_m2", f.rule.area_per_bond},
          {"broken_bonds", f.broken},
          {"broken_bonds_in_cracks", f.in_cracks},
          {"crack_regions_final", f.regions_final},
          {"capsule_centre_m", {f.centre.x(), f.centre.y(), f.centre.z()}},
          {"sensitivity", sens}};
}

json rate_json(const ReleaseRate& r, const char* window) {
  if (!r.defined) return nullptr;
  return {{"window", window},
          {"start_time_s", r.start_time},
          {"end_time_s", r.end_time},
          {"start_displacement", r.start_displacement},
          {"end_displacement", r.end_displacement},
          {"start_released_fraction", r.start_fraction},
          {"end_released_fraction", r.end_fraction},
          {"per_displacement", number_or_null(r.per_displacement)},
          {"per_second_1_per_s", number_or_null(r.per_second)}};
}

json histogram_json(const DirectionDistribution& d) {
  json rows = json::array();
  for (int r = 0; r < d.bins.cos_theta; ++r) {
    json row = json::array();
    for (int c = 0; c < d.bins.azimuth; ++c) row.push_back(d.counts[r * d.bins.azimuth + c]);
    rows.push_back(row);
  }
  return {{"cos_theta_bins", d.bins.cos_theta}, {"azimuth_bins", d.bins.azimuth}, {"counts", rows}};
}

json release_details(const ReleaseAnalysis& r) {
  const DirectionDistribution& d = r.directions;
  const bool has_mean = r.directions_defined && d.mean_direction.norm() > 0;
  return {{"exit_source", r.exit_source},
          {"direction_rule",
           "exit point of each released fluid particle about the shell centroid at its first "
           "release; uniformity index = 1 - |mean unit direction|; defined when more than "
           "1 % of the fluid is out at the end"},
          {"mean_direction",
           has_mean ? json({d.mean_direction.x(), d.mean_direction.y(), d.mean_direction.z()}) : json(nullptr)},
          {"mean_direction_polar_angle_rad",
           has_mean ? json(std::acos(std::max(-1.0, std::min(1.0, d.mean_direction.z())))) : json(nullptr)},
          {"histogram", histogram_json(d)},
          {"rate_after_first_break", rate_json(r.after_first_break,
                                               "first row at or after the first broken bond "
                                               "to the last row")},
          {"rate_after_onset", rate_json(r.after_onset,
                                         "first row with more than 1 % released, then 10 % of H0 "
                                         "of plate travel (or to the end of the run)")}};
}

}  // namespace

RunAnalysis analyze_run(const RunRecord& run, const AnalysisOptions& options) {
  RunAnalysis a;
  a.has_fluid = run.fluid_particles > 0;
  a.fracture = analyze_fracture(run, options.fracture);
  a.release = analyze_release(run, options.release);
  return a;
}

json analysis_summary(const RunAnalysis& a) {
  json j;
  put_summary_key(j, "fracture_mode", a.fracture.mode);
  put_summary_key(j, "crack_count", a.fracture.cracks.size());
  json cracks = json::array();
  for (const auto& c : a.fracture.cracks) cracks.push_back(crack_json(c));
  put_summary_key(j, "cracks", cracks);
  put_summary_key(j, "fracture_analysis", fracture_details(a.fracture));
  const ReleaseAnalysis& r = a.release;
  const bool fluid = a.has_fluid;
  put_summary_key(j, "release_exits", fluid ? json(r.exits) : json(nullptr));
  const bool dirs = fluid && r.directions_defined;
  put_summary_key(j, "release_uniformity_index", dirs ? number_or_null(r.directions.uniformity_index) : json(nullptr));
  put_summary_key(j, "release_resultant_length", dirs ? number_or_null(r.directions.resultant_length) : json(nullptr));
  put_summary_key(j, "release_direction_entropy", dirs ? number_or_null(r.directions.entropy_index) : json(nullptr));
  const bool rate = fluid && r.after_first_break.defined;
  put_summary_key(j, "release_rate_per_displacement",
                  rate ? number_or_null(r.after_first_break.per_displacement) : json(nullptr));
  put_summary_key(j, "release_rate_per_second", rate ? number_or_null(r.after_first_break.per_second) : json(nullptr));
  put_summary_key(j, "release_analysis", fluid ? release_details(r) : json(nullptr));
  return j;
}

}  // namespace capsim
