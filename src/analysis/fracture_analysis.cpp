#include "analysis/fracture_analysis.hpp"

#include "analysis/series_interpolation.hpp"
#include "common/error.hpp"

namespace capsim {
namespace {

// Bonds crossing one dL x dL face of a lattice plane: 1 nearest + 4 next-nearest.
constexpr double kBondsPerFaceWithDiagonals = 5.0;

CrackRule rule_for(const RunRecord& run, double factor) {
  if (!(factor > 0)) throw Error("minimum crack area factor " + std::to_string(factor) + ": expected > 0");
  return {factor * run.shell_thickness * run.shell_thickness,
          area_per_broken_bond(run.spacing, run.next_nearest_bonds)};
}

Vec3 reference_shell_centroid(const RunRecord& run) {
  Vec3 c = Vec3::Zero();
  for (auto i = run.shell_begin; i < run.shell_end; ++i) c += run.reference[i];
  return run.shell_end > run.shell_begin ? Vec3(c / double(run.shell_end - run.shell_begin)) : c;
}

double displacement_at(const RunRecord& run, double time) {
  return interpolate_series(run.observables.time, run.observables.displacement, time);
}

}  // namespace

const char* fracture_mode_name(std::size_t crack_count) {
  return crack_count == 0 ? "intact" : crack_count == 1 ? "single_crack" : "multiple_cracks";
}

double area_per_broken_bond(double spacing, bool next_nearest_bonds) {
  return spacing * spacing / (next_nearest_bonds ? kBondsPerFaceWithDiagonals : 1.0);
}

FractureAnalysis analyze_fracture(const RunRecord& run, const FractureOptions& options) {
  FractureAnalysis a;
  a.rule = rule_for(run, options.min_area_factor);
  const CrackSet set = find_cracks(run.bonds, run.reference.size(), a.rule);
  a.centre = reference_shell_centroid(run);
  a.mode = fracture_mode_name(set.cracks.size());
  a.bond_crack = set.bond_crack;
  a.broken = set.broken;
  a.regions_final = set.regions_final;
  for (const Crack& c : set.cracks) {
    CrackReport r;
    r.crack = c;
    r.geometry = crack_geometry(c.bonds, run.bonds, run.reference, a.centre);
    r.area = double(c.bonds.size()) * a.rule.area_per_bond;
    r.open_displacement = displacement_at(run, c.open_time);
    r.born_displacement = displacement_at(run, c.born_time);
    if (c.merged_into >= 0) r.merged_displacement = displacement_at(run, c.merged_time);
    a.in_cracks += c.bonds.size();
    a.cracks.push_back(std::move(r));
  }
  for (const double f : options.sensitivity_factors) {
    const CrackRule rule = rule_for(run, f * options.min_area_factor);
    const std::size_t n = find_cracks(run.bonds, run.reference.size(), rule).cracks.size();
    a.sensitivity.push_back({f * options.min_area_factor, rule.min_area, n, fracture_mode_name(n)});
  }
  return a;
}

}  // namespace capsim
