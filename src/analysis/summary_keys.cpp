#include "analysis/summary_keys.hpp"

#include "common/error.hpp"

namespace capsim {

namespace {

using P = SummaryKeyPresence;

const std::vector<SummaryKey> kSummaryKeys = {
    {"capsim_version", "string", "", P::Always, "version of the capsim that wrote the file"},
    {"provenance", "object", "", P::Always,
     "the binary that wrote the file: {`commit` (git, at build time), `dirty` (the tree differed from it), "
     "`fingerprint` (of everything that decides a trajectory's bits: `capsim --version`), `build_id` (GNU "
     "build id of the executable)}"},
    {"scene", "string", "", P::Always, "the scene: its file's path as given, or `built-in defaults`"},
    {"status", "string", "", P::Always,
     "how the run ended: `completed: REASON`, `interrupted: SIGINT|SIGTERM|SIGHUP` or `failed: ...` (as run.h5)"},
    {"peak_force_N", "number", "N", P::Always, "largest plate_force of any observable row"},
    {"displacement_at_peak", "number", "1", P::Always, "plate travel at that row, fraction of H0"},
    {"first_break_displacement", "number or null", "1", P::Always,
     "plate travel when the first bond broke, fraction of H0; null when no bond broke"},
    {"first_break_step", "integer", "1", P::Always, "step of the first broken bond, -1 when none broke"},
    {"rupture_displacement", "number or null", "1", P::Always,
     "plate travel at the first row with more than 1 % of the fluid outside the shell (for an empty shell, "
     "more than 1 % of the bonds broken), fraction of H0; null if never"},
    {"rupture_force_N", "number or null", "N", P::Always, "plate_force at that row; null if never"},
    {"rupture_criterion", "string", "", P::Always, "which of the two rupture rules applies"},
    {"bonds_broken", "integer", "1", P::Always, "bonds broken at the end"},
    {"bonds_total", "integer", "1", P::Always, "bonds of the shell"},
    {"fluid_released_fraction", "number", "1", P::Always, "fluid_released_fraction of the last row"},
    {"final_displacement", "number", "1", P::Always, "plate travel at the end, fraction of H0"},
    {"particles", "object", "1", P::Always, "particle counts {`fluid`, `shell`, `plate`}"},
    {"paper_particles", "object", "1", P::Always, "the paper's Table 1 counts {`fluid`, `shell`}"},
    {"particles_vs_paper", "object", "1", P::Always,
     "{`fluid_relative_difference`, `shell_relative_difference`}: count / paper's - 1 (-1 without fluid)"},
    {"steps", "integer", "1", P::Always, "time steps taken"},
    {"simulated_time_s", "number", "s", P::Always, "simulated time at the end"},
    {"dt_min_s", "number", "s", P::Always, "smallest time step used"},
    {"dt_max_s", "number", "s", P::Always, "largest time step used"},
    {"wall_seconds", "number", "s", P::Always,
     "wall-clock time: every session of a restarted run up to its last checkpoint, plus the last session"},
    {"threads", "integer", "1", P::Always, "OpenMP threads of the (last) session"},
    {"particle_steps_per_second", "number", "s-1", P::Always, "particles x steps / wall_seconds"},
    {"neighbor_builds", "integer", "1", P::Always, "neighbour-list builds"},
    {"stage_seconds", "object", "s", P::Always,
     "wall time per stage {`neighbor`, `density`, `sph`, `bonds`, `repulsion`, `integrate`, `output`}"},
    {"fluid_particle_mass_kg", "number", "kg", P::Always, "mass of an SPH particle"},
    {"spring_constant_N_per_m", "number", "N m-1", P::Always, "resolved bond spring constant kb"},
    {"capsule_height_m", "number", "m", P::Always, "H0, the height of the capsule (or fluid box) between the plates"},
    {"restarts", "integer", "1", P::Always, "how many times the run was continued with `--restart`"},
    {"failure", "object", "", P::BlowUp,
     "{`step`, `time_s`, `particle` (index in run.h5; -1 for the upper plate), `kind`, `position_m`, "
     "`velocity_m_per_s`, `cause`, `term` (the force term with the largest force on the particle, or the one "
     "that cannot evaluate its state, e.g. `wall repulsion` for a particle beyond a wall, with `term_force_N` 0), "
     "`term_force_N`, `last_good_step`, `last_good_time_s`}; the other numbers then describe the last good state"},
    {"final_frame", "string", "", P::BlowUp, "`last good state before the failure`"},
    {"fracture_mode", "string", "", P::Analysis, "`intact`, `single_crack` or `multiple_cracks`"},
    {"crack_count", "integer", "1", P::Analysis, "number of cracks (crack origins)"},
    {"cracks", "list", "", P::Analysis,
     "per crack: `id`, `bonds`, `area_m2`, `open_step`, `open_time_s`, `open_displacement`, `born_step`, "
     "`born_time_s`, `born_displacement`, `merged_into`, `merged_time_s`, `merged_displacement` (null if never "
     "merged), `polar_angle_rad`, `azimuth_rad`, `polar_min_rad`, `polar_max_rad`, `azimuth_extent_rad`, "
     "`centroid_offset` (abs(centroid) / mean midpoint radius: near 1 compact, small for a ring round the axis), "
     "`latitude_band`"},
    {"fracture_analysis", "object", "", P::Analysis,
     "`rule`, `positions`, `min_crack_area_m2`, `min_crack_bonds`, `area_per_broken_bond_m2`, `broken_bonds`, "
     "`broken_bonds_in_cracks`, `crack_regions_final`, `capsule_centre_m`, `sensitivity` (list of "
     "{`min_area_factor`, `min_crack_area_m2`, `crack_count`, `fracture_mode`} at 0.5 and 2 x the minimum area)"},
    {"release_exits", "integer or null", "1", P::Analysis,
     "fluid particles released at the end (with an exit point); null without fluid"},
    {"release_uniformity_index", "number or null", "1", P::Analysis,
     "1 - R of the exit directions, in [0, 1]; null unless more than 1 % of the fluid is out at the end"},
    {"release_resultant_length", "number or null", "1", P::Analysis, "R = abs(mean unit exit direction)"},
    {"release_direction_entropy", "number or null", "1", P::Analysis, "H / ln 72 of the direction histogram"},
    {"release_rate_per_displacement", "number or null", "1", P::Analysis,
     "release rate after the first break, per unit fraction of H0; null when no bond broke"},
    {"release_rate_per_second", "number or null", "s-1", P::Analysis,
     "release rate after the first break, per second; null when no bond broke"},
    {"release_analysis", "object or null", "", P::Analysis,
     "`exit_source`, `direction_rule`, `mean_direction`, `mean_direction_polar_angle_rad`, `histogram` "
     "{`cos_theta_bins`, `azimuth_bins`, `counts` [6][12]}, `rate_after_first_break` and `rate_after_onset` "
     "(null when undefined; else `window`, `start_time_s`, `end_time_s`, `start_displacement`, "
     "`end_displacement`, `start_released_fraction`, `end_released_fraction`, `per_displacement`, "
     "`per_second_1_per_s`); null without fluid"},
    {"analysis_error", "string", "", P::AnalysisFailed,
     "why the analysis failed (the run's other keys are still written)"},
};

}  // namespace

const std::vector<SummaryKey>& summary_keys() { return kSummaryKeys; }

const SummaryKey* find_summary_key(const std::string& name) {
  for (const SummaryKey& k : kSummaryKeys)
    if (name == k.name) return &k;
  return nullptr;
}

const char* presence_text(SummaryKeyPresence p) {
  switch (p) {
    case P::Always:
      return "always";
    case P::Analysis:
      return "analysis done";
    case P::AnalysisFailed:
      return "analysis failed";
    case P::BlowUp:
      return "after a blow-up";
  }
  return "?";
}

void put_summary_key(nlohmann::json& j, const std::string& name, nlohmann::json value) {
  if (!find_summary_key(name))
    throw Error("internal: summary.json key \"" + name + "\" is not declared in analysis/summary_keys.cpp");
  j[name] = std::move(value);
}

}  // namespace capsim
