#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <utility>
#include <vector>

#include "common/error.hpp"
#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;

// Scalars stored as attributes of the root group, by name. One table serves
// writing and reading, so the two cannot drift apart.
template <typename C, typename D, typename I>
void scalar_fields(C& c, D&& on_double, I&& on_int) {
  auto& s = c.state;
  auto& g = c.progress;
  on_double("time_s", s.time);
  on_double("dt_s", s.dt);
  on_double("dt_min_used_s", s.dt_min_used);
  on_double("dt_max_used_s", s.dt_max_used);
  on_double("contact_gap_m", s.contact_gap);
  on_double("first_break_displacement", s.first_break_displacement);
  on_double("plate_z_m", s.plate_z);
  on_double("plate_velocity_m_per_s", s.plate_velocity);
  on_double("load_upper_N", s.load_upper);
  on_double("load_lower_N", s.load_lower);
  on_double("load_upper_stiffness_N_per_m", s.load_upper_stiffness);
  on_double("stage_neighbor_s", s.times.neighbor);
  on_double("stage_density_s", s.times.density);
  on_double("stage_sph_s", s.times.sph);
  on_double("stage_bonds_s", s.times.bonds);
  on_double("stage_repulsion_s", s.times.repulsion);
  on_double("stage_integrate_s", s.times.integrate);
  on_double("stage_output_s", s.times.output);
  on_double("next_observable_s", g.next_observable);
  on_double("next_frame_s", g.next_frame);
  on_double("next_checkpoint_s", g.next_checkpoint);
  on_double("summary_peak_force_N", g.summary.peak_force);
  on_double("summary_displacement_at_peak", g.summary.displacement_at_peak);
  on_double("summary_released", g.summary.released);
  on_double("summary_rupture_displacement", g.summary.rupture_displacement);
  on_double("summary_rupture_force_N", g.summary.rupture_force);
  on_double("wall_seconds", g.wall_seconds);
  on_int("step", s.step);
  on_int("first_break_step", s.first_break_step);
  on_int("last_observed_step", g.last_observed_step);
  on_int("summary_rows", g.summary.rows);
  on_int("restarts", g.restarts);
  on_int("threads", c.threads);
}

const char* kPosition = "/particles/position";
const char* kVelocity = "/particles/velocity";
const char* kForce = "/particles/force";
// integrator.respa > 1 only: the slow class's force, and its loads on the plates (attributes).
const char* kSlowForce = "/particles/slow_force";
const char* kSlowLoadUpper = "slow_load_upper_N";
const char* kSlowLoadLower = "slow_load_lower_N";
const char* kReference = "/particles/neighbor_reference";
const char* kDensity = "/particles/density";
const char* kPressure = "/particles/pressure";
const char* kActive = "/particles/active";
const char* kBreakStep = "/bonds/break_step";
const char* kBreakTime = "/bonds/break_time";
const char* kExitStep = "/fluid_exit/step";
const char* kExitTime = "/fluid_exit/time";
const char* kExitOffset = "/fluid_exit/offset";

void write_vectors(hid_t f, const char* name, const std::vector<Vec3>& v, const char* unit) {
  h5::Handle d = h5::create_fixed(f, name, H5T_NATIVE_DOUBLE, {v.size(), 3}, v.data());
  h5::set_attribute(d.id(), "unit", std::string(unit));
}

template <typename T>
void write_array(hid_t f, const char* name, hid_t type, const std::vector<T>& v, const char* unit) {
  h5::Handle d = h5::create_fixed(f, name, type, {v.size()}, v.data());
  h5::set_attribute(d.id(), "unit", std::string(unit));
}

// Reads a dataset of `rows` x `width` values into out (resized).
template <typename T>
void read_array(hid_t f, const fs::path& path, const char* name, hid_t type, std::size_t rows, std::size_t width,
                std::vector<T>& out) {
  if (!h5::exists(f, name)) throw Error(path.string() + ": not a capsim checkpoint (no " + name + ")");
  h5::Handle d = h5::open_dataset(f, name);
  const auto shape = h5::shape(d.id());
  if (shape.empty() || shape[0] != rows || (width > 1 && (shape.size() != 2 || shape[1] != width)))
    throw Error(path.string() + ": " + name + " has the wrong shape for " + std::to_string(rows) + " entries");
  out.resize(rows);
  if (rows > 0) h5::read_rows(d.id(), type, 0, rows, out.data());
}

Checkpoint read_checkpoint_file(const fs::path& path) {
  h5::Handle file = h5::open_file_readonly(path.string());
  const hid_t f = file.id();
  h5::Handle root = h5::open_group(f, "/");
  const hid_t r = root.id();
  if (!h5::has_attribute(r, "format") || h5::read_string_attribute(r, "format") != kCheckpointFormat)
    throw Error(path.string() + ": not a capsim checkpoint (expected format '" + kCheckpointFormat + "')");
  Checkpoint c;
  c.capsim_version = h5::read_string_attribute(r, "capsim_version");
  c.physics_fingerprint =
      h5::has_attribute(r, "physics_fingerprint") ? h5::read_string_attribute(r, "physics_fingerprint") : "unknown";
  c.config = h5::read_string_attribute(r, "config");
  c.scene_name = h5::read_string_attribute(r, "scene_name");
  c.scene_file = h5::read_string_attribute(r, "scene_file");
  SimulationState& s = c.state;
  s.compressing = h5::read_int_attribute(r, "compressing") != 0;
  s.neighbor_builds = static_cast<long>(h5::read_int_attribute(r, "neighbor_builds"));
  scalar_fields(
      c, [&](const char* name, double& v) { v = h5::read_double_attribute(r, name); },
      [&](const char* name, std::int64_t& v) { v = h5::read_int_attribute(r, name); });
  if (!h5::exists(f, kPosition)) throw Error(path.string() + ": not a capsim checkpoint (no " + kPosition + ")");
  const std::size_t n = h5::shape(h5::open_dataset(f, kPosition).id())[0];
  const std::size_t nb = h5::exists(f, kBreakStep) ? h5::shape(h5::open_dataset(f, kBreakStep).id())[0] : 0;
  read_array(f, path, kPosition, H5T_NATIVE_DOUBLE, n, 3, s.position);
  read_array(f, path, kVelocity, H5T_NATIVE_DOUBLE, n, 3, s.velocity);
  read_array(f, path, kForce, H5T_NATIVE_DOUBLE, n, 3, s.force);
  if (h5::exists(f, kSlowForce)) {
    read_array(f, path, kSlowForce, H5T_NATIVE_DOUBLE, n, 3, s.slow_force);
    s.slow_load_upper = h5::read_double_attribute(r, kSlowLoadUpper);
    s.slow_load_lower = h5::read_double_attribute(r, kSlowLoadLower);
  }
  read_array(f, path, kReference, H5T_NATIVE_DOUBLE, n, 3, s.neighbor_reference);
  read_array(f, path, kDensity, H5T_NATIVE_DOUBLE, n, 1, s.density);
  read_array(f, path, kPressure, H5T_NATIVE_DOUBLE, n, 1, s.pressure);
  read_array(f, path, kActive, H5T_NATIVE_UINT8, n, 1, s.active);
  read_array(f, path, kBreakStep, H5T_NATIVE_INT64, nb, 1, s.bond_break_step);
  read_array(f, path, kBreakTime, H5T_NATIVE_DOUBLE, nb, 1, s.bond_break_time);
  FluidExits& e = c.progress.exits;
  read_array(f, path, kExitStep, H5T_NATIVE_INT64, n, 1, e.step);
  read_array(f, path, kExitTime, H5T_NATIVE_DOUBLE, n, 1, e.time);
  read_array(f, path, kExitOffset, H5T_NATIVE_DOUBLE, n, 3, e.offset);
  return c;
}

// Everything a checkpoint holds, written into the open file f.
void write_checkpoint_content(hid_t f, const Checkpoint& c) {
  const SimulationState& s = c.state;
  h5::create_group(f, "/particles");
  h5::create_group(f, "/bonds");
  write_vectors(f, kPosition, s.position, "m");
  write_vectors(f, kVelocity, s.velocity, "m s-1");
  write_vectors(f, kForce, s.force, "N");
  if (!s.slow_force.empty()) write_vectors(f, kSlowForce, s.slow_force, "N");
  write_vectors(f, kReference, s.neighbor_reference, "m");
  write_array(f, kDensity, H5T_NATIVE_DOUBLE, s.density, "kg m-3");
  write_array(f, kPressure, H5T_NATIVE_DOUBLE, s.pressure, "Pa");
  write_array(f, kActive, H5T_NATIVE_UINT8, s.active, "1");
  write_array(f, kBreakStep, H5T_NATIVE_INT64, s.bond_break_step, "1");
  write_array(f, kBreakTime, H5T_NATIVE_DOUBLE, s.bond_break_time, "s");
  h5::create_group(f, "/fluid_exit");
  write_array(f, kExitStep, H5T_NATIVE_INT64, c.progress.exits.step, "1");
  write_array(f, kExitTime, H5T_NATIVE_DOUBLE, c.progress.exits.time, "s");
  write_vectors(f, kExitOffset, c.progress.exits.offset, "m");
  h5::Handle root = h5::open_group(f, "/");
  const hid_t r = root.id();
  h5::set_attribute(r, "format", std::string(kCheckpointFormat));
  h5::set_attribute(r, "capsim_version", c.capsim_version);
  h5::set_attribute(r, "physics_fingerprint", c.physics_fingerprint);
  h5::set_attribute(r, "config", c.config);
  h5::set_attribute(r, "scene_name", c.scene_name);
  h5::set_attribute(r, "scene_file", c.scene_file);
  h5::set_attribute(r, "compressing", std::int64_t(s.compressing));
  h5::set_attribute(r, "neighbor_builds", std::int64_t(s.neighbor_builds));
  if (!s.slow_force.empty()) {
    h5::set_attribute(r, kSlowLoadUpper, s.slow_load_upper);
    h5::set_attribute(r, kSlowLoadLower, s.slow_load_lower);
  }
  scalar_fields(
      c, [&](const char* name, double v) { h5::set_attribute(r, name, v); },
      [&](const char* name, std::int64_t v) { h5::set_attribute(r, name, v); });
}

}  // namespace

void write_checkpoint(const fs::path& path, const Checkpoint& c) {
  const fs::path tmp = path.string() + ".tmp";
  // checkpoint.h5 is replaced only by a file whose every write, its close
  // included, succeeded: a full disk leaves the last checkpoint as it was.
  try {
    h5::Handle file = h5::create_file(tmp.string());
    write_checkpoint_content(file.id(), c);
    h5::flush(file.id());
    h5::close_file(file, tmp.string());
    sync_path(tmp);
    rename_durably(tmp, path);
  } catch (const IoError&) {
    ::unlink(tmp.c_str());
    throw;
  }
}

Checkpoint read_checkpoint(const fs::path& path) {
  if (!fs::exists(path)) throw Error(path.string() + ": no checkpoint");
  try {
    return read_checkpoint_file(path);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path.string(), 0) == 0) throw;
    throw Error(path.string() + ": " + what);
  }
}

}  // namespace capsim
