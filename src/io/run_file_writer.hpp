#pragma once
// Writes OUTDIR/run.h5: particle frames, the bond record, observables and the
// resolved configuration. Crash-consistent: after start_appending() the file
// only grows, in HDF5's single-writer/multiple-reader mode, so a SIGKILL or a
// power loss at any instant leaves a file that reads back (as a SWMR reader)
// up to its last flush; the end of the run (status, analysis) is written on a
// copy that then replaces run.h5 in one rename.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/release_exits.hpp"
#include "io/hdf5_file.hpp"
#include "io/observable_columns.hpp"
#include "simulation/observables.hpp"
#include "simulation/simulation.hpp"

namespace capsim {

// $CAPSIM_AUTHOR, else $USER, else "unknown" (H5MD's /h5md/author/name).
std::string author_from_environment();

struct RunMetadata {
  std::string scene_file;
  int threads = 1;
  // /h5md/author/name: the person responsible for the run.
  std::string author = author_from_environment();
};

class RunFileWriter {
 public:
  RunFileWriter(const std::string& path, const Simulation& sim, const RunMetadata& meta);
  // From here on the file is only appended to (see the header comment).
  void start_appending();
  // Moves the file (a restart builds run.h5.restart, then renames it).
  void move_to(const std::string& path);
  void write_frame(const Simulation& sim);
  void write_observables(const Observables& o);
  // The fluid exit record (/fluid_exit), rewritten whole like the bond record.
  void write_fluid_exits(const FluidExits& exits);
  // The run's end: closes the appending file; on a copy sets the status
  // ("completed: ...", "interrupted: SIGINT", "failed: ...") and the
  // last-good marks and calls add_analysis on the open copy; then calls
  // before_commit with add_analysis's result (the summary is written there,
  // so that a kill before the rename leaves a run.h5 that still says
  // "running" and restarts) and renames the copy over run.h5. Nothing may be
  // written after.
  void finish(const std::string& status, const std::function<nlohmann::json(hid_t)>& add_analysis,
              const std::function<void(const nlohmann::json&)>& before_commit);
  // Restart: copies the frames and observable rows up to `last_step` from the
  // interrupted run's file (later ones are dropped); returns the frame times.
  std::vector<double> copy_history(const std::string& old_path, std::int64_t last_step);
  void note_restart(std::int64_t from_step, std::int64_t restarts);
  // A failed run: the last frame is the last good state, not the failing one
  // (marked in /parameters/capsim by finish()).
  void mark_last_good(std::int64_t step, double time);
  void flush();
  long frames() const { return frames_; }

  // An H5MD time-dependent element: group with step, time and value datasets.
  struct Element {
    h5::Handle group, step, time, value;
    hid_t type = -1;  // of value
  };

 private:
  Element& particle_element(const std::string& name);
  void write_bond_record(const Simulation& sim);
  void create_fluid_exits(hid_t file, hsize_t n);
  void close();

  std::filesystem::path path_;
  struct LastGood {
    std::int64_t step;
    double time;
  };
  std::vector<LastGood> last_good_;  // at most one
  h5::Handle file_;
  std::vector<std::pair<std::string, Element>> particle_elements_;
  std::vector<std::pair<const ObservableColumn*, Element>> observables_;  // the columns of run.h5
  h5::Handle break_step_, break_time_, parameters_;
  h5::Handle exit_step_, exit_time_, exit_offset_;
  long frames_ = 0;
};

}  // namespace capsim
