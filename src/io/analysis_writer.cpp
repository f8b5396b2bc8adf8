#include "io/analysis_writer.hpp"

#include <functional>
#include <limits>
#include <string>

#include "io/hdf5_file.hpp"
#include "io/run_file_layout.hpp"

namespace capsim {
namespace {

// One value per crack as a [C] dataset with its unit.
template <typename T>
void crack_column(hid_t group, const char* name, hid_t type, const char* unit, const std::vector<CrackReport>& cracks,
                  const std::function<T(const CrackReport&)>& value) {
  std::vector<T> v;
  for (const auto& c : cracks) v.push_back(value(c));
  h5::Handle d = h5::create_fixed(group, name, type, {hsize_t(v.size())}, v.data());
  h5::set_variable_string_attribute(d.id(), "unit", unit);
}

void write_cracks(hid_t file, const FractureAnalysis& f) {
  h5::Handle g = h5::create_group(file, layout::kCracks);
  const hid_t id = g.id();
  h5::set_attribute(id, "fracture_mode", f.mode);
  h5::set_attribute(id, "crack_count", std::int64_t(f.cracks.size()));
  h5::set_attribute(id, "min_crack_area_m2", f.rule.min_area);
  h5::set_attribute(id, "min_crack_bonds", std::int64_t(f.rule.min_bonds()));
  h5::set_attribute(id, "area_per_broken_bond_m2", f.rule.area_per_bond);
  h5::set_attribute(id, "crack_regions_final", std::int64_t(f.regions_final));
  h5::set_attribute(id, "rule",
                    std::string("broken bonds sharing a particle, replayed in break order; a cluster "
                                "becomes a crack at min_crack_area_m2; see docs/file-format.md"));
  const auto& c = f.cracks;
  using R = const CrackReport&;
  crack_column<std::int64_t>(id, "bonds", H5T_NATIVE_INT64, "1", c, [](R r) { return r.crack.bonds.size(); });
  crack_column<double>(id, "area", H5T_NATIVE_DOUBLE, "m+2", c, [](R r) { return r.area; });
  crack_column<std::int64_t>(id, "open_step", H5T_NATIVE_INT64, "1", c, [](R r) { return r.crack.open_step; });
  crack_column<double>(id, "open_time", H5T_NATIVE_DOUBLE, "s", c, [](R r) { return r.crack.open_time; });
  crack_column<double>(id, "open_displacement", H5T_NATIVE_DOUBLE, "1", c, [](R r) { return r.open_displacement; });
  crack_column<double>(id, "born_time", H5T_NATIVE_DOUBLE, "s", c, [](R r) { return r.crack.born_time; });
  crack_column<std::int32_t>(id, "merged_into", H5T_NATIVE_INT32, "1", c, [](R r) { return r.crack.merged_into; });
  crack_column<double>(id, "merged_time", H5T_NATIVE_DOUBLE, "s", c, [](R r) { return r.crack.merged_time; });
  crack_column<double>(id, "polar_angle", H5T_NATIVE_DOUBLE, "rad", c, [](R r) { return r.geometry.polar; });
  crack_column<double>(id, "azimuth", H5T_NATIVE_DOUBLE, "rad", c, [](R r) { return r.geometry.azimuth; });
  crack_column<double>(id, "polar_min", H5T_NATIVE_DOUBLE, "rad", c, [](R r) { return r.geometry.polar_min; });
  crack_column<double>(id, "polar_max", H5T_NATIVE_DOUBLE, "rad", c, [](R r) { return r.geometry.polar_max; });
  crack_column<double>(id, "azimuth_extent", H5T_NATIVE_DOUBLE, "rad", c,
                       [](R r) { return r.geometry.azimuth_extent; });
  h5::Handle ids = h5::create_fixed(file, layout::kBondCrackId, H5T_NATIVE_INT32, {hsize_t(f.bond_crack.size())},
                                    f.bond_crack.data());
  h5::set_variable_string_attribute(ids.id(), "unit", "1");
}

void write_release(hid_t file, const ReleaseAnalysis& r) {
  h5::Handle g = h5::create_group(file, layout::kReleaseAnalysis);
  const hid_t id = g.id();
  const DirectionDistribution& d = r.directions;
  h5::Handle hist = h5::create_fixed(id, "direction_histogram", H5T_NATIVE_INT64,
                                     {hsize_t(d.bins.cos_theta), hsize_t(d.bins.azimuth)}, d.counts.data());
  h5::set_variable_string_attribute(hist.id(), "unit", "1");
  h5::set_attribute(hist.id(), "bins",
                    std::string("rows: cos(theta) in equal steps over [-1, 1]; columns: "
                                "azimuth in equal steps over [-pi, pi); equal areas"));
  const double mean[3] = {d.mean_direction.x(), d.mean_direction.y(), d.mean_direction.z()};
  h5::Handle m = h5::create_fixed(id, "mean_direction", H5T_NATIVE_DOUBLE, {3}, mean);
  h5::set_variable_string_attribute(m.id(), "unit", "1");
  h5::set_attribute(id, "exits", std::int64_t(r.exits));
  h5::set_attribute(id, "exit_source", r.exit_source);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool dirs = r.directions_defined;
  h5::set_attribute(id, "uniformity_index", dirs ? d.uniformity_index : nan);
  h5::set_attribute(id, "resultant_length", dirs ? d.resultant_length : nan);
  h5::set_attribute(id, "entropy_index", dirs ? d.entropy_index : nan);
  const auto rate = [&](const char* name, const ReleaseRate& x) {
    h5::set_attribute(id, std::string(name) + "_per_displacement", x.defined ? x.per_displacement : nan);
    h5::set_attribute(id, std::string(name) + "_per_second", x.defined ? x.per_second : nan);
  };
  rate("rate_after_first_break", r.after_first_break);
  rate("rate_after_onset", r.after_onset);
}

}  // namespace

void write_analysis(hid_t file, const RunAnalysis& a) {
  h5::remove_if_exists(file, layout::kAnalysis);
  h5::Handle g = h5::create_group(file, layout::kAnalysis);
  write_cracks(file, a.fracture);
  if (a.has_fluid) write_release(file, a.release);
  h5::flush(file);
}

}  // namespace capsim
