#include "io/run_record_reader.hpp"

#include "common/error.hpp"
#include "config/scene_config.hpp"
#include "io/hdf5_file.hpp"
#include "io/observable_columns.hpp"
#include "io/run_file_layout.hpp"

namespace capsim {
namespace {

template <typename T>
std::vector<T> read_all(hid_t file, const std::string& path, hid_t type, std::size_t per_row = 1) {
  h5::Handle d = h5::open_dataset(file, path);
  const auto dims = h5::shape(d.id());
  std::vector<T> out(dims.empty() ? 0 : dims[0] * per_row);
  if (!out.empty()) h5::read_rows(d.id(), type, 0, dims[0], out.data());
  return out;
}

template <typename T>
std::vector<T> read_frame(hid_t file, const std::string& element, hid_t type, hsize_t frame, std::size_t n) {
  h5::Handle d = h5::open_dataset(file, element + "/value");
  std::vector<T> out(n);
  h5::read_rows(d.id(), type, frame, 1, out.data());
  return out;
}

std::vector<Vec3> as_vec3(const std::vector<double>& flat) {
  std::vector<Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

void read_parameters(hid_t file, RunRecord& r) {
  h5::Handle g = h5::open_group(file, layout::kParameters);
  ConfigSource src = ConfigSource::from_text(h5::read_string_attribute(g.id(), "config"), "run.h5 config");
  const SceneConfig c = load_scene_config(src);
  r.spacing = c.lattice.spacing;
  r.shell_thickness = c.capsule.thickness();
  r.next_nearest_bonds = c.shell.next_nearest_bonds;
  r.fluid_particles = std::size_t(h5::read_int_attribute(g.id(), "fluid_particles"));
}

// Particles of the first frame as a ParticleSystem (kinds, ranges), for classify_release.
ParticleSystem particles_of_first_frame(hid_t file, std::size_t n) {
  const auto species = read_frame<std::int8_t>(file, layout::kSpecies, H5T_NATIVE_INT8, 0, n);
  const auto x = as_vec3(read_frame<double>(file, layout::kPosition, H5T_NATIVE_DOUBLE, 0, 3 * n));
  ParticleSystem p;
  for (std::size_t i = 0; i < n; ++i) p.add(static_cast<Kind>(species[i]), x[i], 0.0);
  p.finish();
  return p;
}

FluidExits exits_from_frames(hid_t file, ParticleSystem p, double spacing) {
  const std::size_t n = p.size();
  const auto steps = read_all<std::int64_t>(file, std::string(layout::kPosition) + "/step", H5T_NATIVE_INT64);
  const auto times = read_all<double>(file, std::string(layout::kPosition) + "/time", H5T_NATIVE_DOUBLE);
  FluidExitTracker tracker(n);
  for (hsize_t f = 0; f < steps.size(); ++f) {
    p.position = as_vec3(read_frame<double>(file, layout::kPosition, H5T_NATIVE_DOUBLE, f, 3 * n));
    p.active = read_frame<std::uint8_t>(file, layout::kActive, H5T_NATIVE_UINT8, f, n);
    tracker.update(p, spacing, steps[f], times[f]);
  }
  return tracker.exits();
}

}  // namespace

FluidExits read_fluid_exits(hid_t file) {
  FluidExits e;
  e.step = read_all<std::int64_t>(file, layout::kFluidExitStep, H5T_NATIVE_INT64);
  e.time = read_all<double>(file, layout::kFluidExitTime, H5T_NATIVE_DOUBLE);
  e.offset = as_vec3(read_all<double>(file, layout::kFluidExitOffset, H5T_NATIVE_DOUBLE, 3));
  return e;
}

namespace {

void read_bonds(hid_t file, RunRecord& r) {
  const auto pairs = read_all<std::int32_t>(file, layout::kBonds, H5T_NATIVE_INT32, 2);
  for (std::size_t b = 0; 2 * b + 1 < pairs.size(); ++b) {
    r.bonds.i.push_back(std::uint32_t(pairs[2 * b]));
    r.bonds.j.push_back(std::uint32_t(pairs[2 * b + 1]));
  }
  r.bonds.step = read_all<std::int64_t>(file, layout::kBondBreakStep, H5T_NATIVE_INT64);
  r.bonds.time = read_all<double>(file, layout::kBondBreakTime, H5T_NATIVE_DOUBLE);
}

void read_observables(hid_t file, RunRecord& r) {
  const std::string displacement = run_file_observable_path(kDisplacementPercentColumn);
  ObservableSeries& s = r.observables;
  s.step = read_all<std::int64_t>(file, displacement + "/step", H5T_NATIVE_INT64);
  s.time = read_all<double>(file, displacement + "/time", H5T_NATIVE_DOUBLE);
  s.displacement = read_all<double>(file, displacement + "/value", H5T_NATIVE_DOUBLE);
  for (double& d : s.displacement) d /= 100.0;
  s.released =
      read_all<double>(file, run_file_observable_path(kFluidReleasedFractionColumn) + "/value", H5T_NATIVE_DOUBLE);
  if (s.released.size() != s.time.size()) throw Error("run.h5: observables of different lengths");
}

}  // namespace

RunRecord read_run_record(hid_t file) {
  RunRecord r;
  read_parameters(file, r);
  h5::Handle pos = h5::open_dataset(file, std::string(layout::kPosition) + "/value");
  const auto dims = h5::shape(pos.id());
  if (dims.size() != 3 || dims[0] == 0) throw Error("run.h5: no frame in " + std::string(layout::kPosition));
  ParticleSystem first = particles_of_first_frame(file, dims[1]);
  r.reference = first.position;
  r.shell_begin = first.shell.begin;
  r.shell_end = first.shell.end;
  read_bonds(file, r);
  read_observables(file, r);
  if (h5::exists(file, layout::kFluidExitStep)) {
    r.exits = read_fluid_exits(file);
    r.exit_source = kExitsFromObservations;
  } else {
    r.exits = exits_from_frames(file, std::move(first), r.spacing);
    r.exit_source = kExitsFromFrames;
  }
  return r;
}

}  // namespace capsim
