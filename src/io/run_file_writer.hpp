#pragma once
// Writes OUTDIR/run.h5: particle frames, the bond record, observables and the
// resolved configuration. Every frame is flushed so that an interrupted run
// leaves a readable file up to its last frame.
#include <string>
#include <vector>

#include "analysis/observables.hpp"
#include "analysis/release_exits.hpp"
#include "io/hdf5_file.hpp"
#include "simulation/simulation.hpp"

namespace capsim {

struct RunMetadata {
  std::string scene_file;
  int threads = 1;
};

class RunFileWriter {
 public:
  RunFileWriter(const std::string& path, const Simulation& sim, const RunMetadata& meta);
  void write_frame(const Simulation& sim);
  void write_observables(const Observables& o);
  // The fluid exit record (/fluid_exit), rewritten whole like the bond record.
  void write_fluid_exits(const FluidExits& exits);
  // The run's end: status ("completed: ...", "interrupted: SIGINT", "failed: ...").
  void set_status(const std::string& status);
  // Restart: copies the frames and observable rows up to `last_step` from the
  // interrupted run's file (later ones are dropped); returns the frame times.
  std::vector<double> copy_history(const std::string& old_path, std::int64_t last_step);
  void note_restart(std::int64_t from_step, std::int64_t restarts);
  // A failed run: the last frame is the last good state, not the failing one.
  void mark_last_good(std::int64_t step, double time);
  void flush();
  long frames() const { return frames_; }
  hid_t file_id() const { return file_.id(); }

  // An H5MD time-dependent element: group with step, time and value datasets.
  struct Element {
    h5::Handle group, step, time, value;
    hid_t type = -1;  // of value
  };

 private:
  Element& particle_element(const std::string& name);
  void write_bond_record(const Simulation& sim);
  void create_fluid_exits(hid_t file, hsize_t n);

  h5::Handle file_;
  std::vector<std::pair<std::string, Element>> particle_elements_;
  std::vector<std::pair<std::string, Element>> observables_;
  h5::Handle break_step_, break_time_, parameters_;
  h5::Handle exit_step_, exit_time_, exit_offset_;
  long frames_ = 0;
};

}  // namespace capsim
