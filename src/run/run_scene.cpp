#include "app/run_command.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "analysis/release_exits.hpp"
#include "analysis/run_summary.hpp"
#include "app/progress.hpp"
#include "app/stop_signal.hpp"
#include "capsim/version.hpp"
#include "common/error.hpp"
#include "common/exit_status.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_folder.hpp"
#include "io/run_analysis_io.hpp"
#include "io/run_file_layout.hpp"
#include "io/run_file_writer.hpp"
#include "io/xdmf_writer.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Exit status of --crash-after-steps, as a shell reports a SIGKILLed process.
constexpr int kCrashExitCode = 128 + SIGKILL;

double next_multiple(double t, double interval) { return (std::floor(t / interval) + 1) * interval; }

// Output side of a run: every file in OUTDIR and when each is written.
class RunOutputs {
 public:
  RunOutputs(const fs::path& dir, const Simulation& sim, const RunMetadata& meta)
      : dir_(dir),
        meta_(meta),
        h5_(dir / "run.h5", sim, meta),
        csv_((dir / "observables.csv").string()),
        summary_(sim.bonds().size(), sim.particles().fluid.size() > 0),
        exits_(sim.particles().size()),
        frame_interval_(sim.config().output.frame_interval),
        observable_interval_(sim.config().output.observable_interval),
        checkpoint_interval_(sim.config().output.checkpoint_every()) {
    h5_.start_appending();
  }

  // Restart: run.h5 and observables.csv keep what was written up to the
  // checkpoint; the schedule and the summary go on from where it stood.
  RunOutputs(const fs::path& dir, const Simulation& sim, const RunMetadata& meta, const Checkpoint& from)
      : dir_(dir),
        meta_(meta),
        h5_(dir / "run.h5.restart", sim, meta),
        csv_(prepared_csv(dir / "observables.csv", from.state.step), true),
        summary_(sim.bonds().size(), sim.particles().fluid.size() > 0),
        exits_(from.progress.exits),
        frame_interval_(sim.config().output.frame_interval),
        observable_interval_(sim.config().output.observable_interval),
        checkpoint_interval_(sim.config().output.checkpoint_every()) {
    frame_times_ = h5_.copy_history((dir / "run.h5").string(), from.state.step);
    const RunProgress& g = from.progress;
    next_observable_ = g.next_observable;
    next_frame_ = g.next_frame;
    next_checkpoint_ = g.next_checkpoint;
    last_observed_step_ = g.last_observed_step;
    summary_.restore(g.summary);
    wall_before_ = g.wall_seconds;
    restarts_ = g.restarts + 1;
    h5_.note_restart(from.state.step, restarts_);
    h5_.start_appending();
    h5_.move_to((dir / "run.h5").string());  // the old run.h5 stays whole until this rename
    write_xdmf((dir_ / "run.xdmf").string(), "run.h5", sim.particles().size(), frame_times_);
    sim.save_state(last_good_);
  }

  void observe(const Simulation& sim, Progress& progress) {
    if (sim.step_count() == last_observed_step_) return;
    last_observed_step_ = sim.step_count();
    Observables o = sim.observe();
    exits_.update(sim.particles(), sim.config().lattice.spacing, o.step, o.time);
    o.release_resultant_length = exits_.resultant_length();
    h5_.write_observables(o);
    csv_.write(o);
    summary_.record(o);
    progress.update(o);
  }
  void frame(const Simulation& sim) {
    h5_.write_frame(sim);
    h5_.write_fluid_exits(exits_.exits());
    frame_times_.push_back(sim.time());
    write_xdmf((dir_ / "run.xdmf").string(), "run.h5", sim.particles().size(), frame_times_);
  }
  // Writes what is due after a step; the state written is kept as the last good one.
  void after_step(const Simulation& sim, Progress& progress) {
    const double t = sim.time();
    bool wrote = false;
    if (t >= next_observable_) {
      observe(sim, progress);
      next_observable_ = next_multiple(t, observable_interval_);
      wrote = true;
    }
    if (t >= next_frame_) {
      frame(sim);
      next_frame_ = next_multiple(t, frame_interval_);
      wrote = true;
    }
    if (wrote) sim.save_state(last_good_);
    if (checkpoint_interval_ > 0 && t >= next_checkpoint_) {
      next_checkpoint_ = next_multiple(t, checkpoint_interval_);
      checkpoint(sim);
    }
  }
  // The start of a new run: its first rows, frame and checkpoint.
  void start(const Simulation& sim, Progress& progress) {
    observe(sim, progress);
    frame(sim);
    sim.save_state(last_good_);
    if (checkpoint_interval_ > 0) checkpoint(sim);
  }
  // An interrupted run (SIGINT, SIGTERM): a checkpoint of the state it stopped
  // in, so that --restart goes on from there and no step is lost.
  void checkpoint_at_stop(const Simulation& sim) {
    if (checkpoint_interval_ > 0) checkpoint(sim);
  }
  // A blow-up: the state on disk at the end is the last good one, marked as such.
  void write_last_good(Simulation& sim) {
    if (last_good_.position.empty()) return;
    sim.restore(last_good_);
    if (sim.time() != last_frame_time()) frame(sim);
    h5_.mark_last_good(sim.step_count(), sim.time());
  }
  void finish(const Simulation& sim, const std::string& status, const std::optional<BlowUpReport>& failure,
              int threads) {
    h5_.write_fluid_exits(exits_.exits());
    auto j = summary_.to_json(sim, wall_seconds(), threads, restarts_, status);
    if (failure) add_blow_up(j, *failure, sim);
    // The fracture and release analysis from run.h5, written into it with the
    // status; summary.json is in place before run.h5 says how the run ended.
    h5_.finish(
        status, [](hid_t file) { return analyze_open_run_file(file); },
        [&](const nlohmann::json& analysis) {
          j.update(analysis);
          write_file_durably(dir_ / "summary.json", j.dump(2) + "\n");
        });
  }
  double last_frame_time() const { return frame_times_.empty() ? -1 : frame_times_.back(); }
  double wall_seconds() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - session_start_).count();
  }

 private:
  static std::string prepared_csv(const fs::path& path, std::int64_t last_step) {
    truncate_observables_csv(path.string(), last_step);
    return path.string();
  }
  void checkpoint(const Simulation& sim) {
    // run.h5 and observables.csv on the disk hold everything the checkpoint
    // counts as written, power loss included.
    h5_.flush();
    sync_path(dir_ / "run.h5");
    sync_path(dir_ / "observables.csv");
    Checkpoint c;
    sim.save_state(c.state);
    c.progress = {next_observable_, next_frame_,    next_checkpoint_, last_observed_step_,
                  summary_.state(), wall_seconds(), restarts_,        exits_.exits()};
    c.config = sim.config().resolved_ini;
    c.scene_name = sim.config().name;
    c.scene_file = meta_.scene_file;
    c.threads = meta_.threads;
    c.capsim_version = kVersion;
    write_checkpoint(dir_ / kCheckpointFile, c);
  }

  fs::path dir_;
  RunMetadata meta_;
  RunFileWriter h5_;
  ObservablesCsv csv_;
  RunSummary summary_;
  FluidExitTracker exits_;
  std::vector<double> frame_times_;
  double frame_interval_, observable_interval_, checkpoint_interval_;
  double next_observable_ = 0, next_frame_ = 0, next_checkpoint_ = 0;
  std::int64_t last_observed_step_ = -1;
  SimulationState last_good_;
  Clock::time_point session_start_ = Clock::now();
  double wall_before_ = 0;
  std::int64_t restarts_ = 0;
};

std::string signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : std::to_string(sig); }

void use_threads(int threads) {
  omp_set_dynamic(0);
  omp_set_num_threads(threads);
}

// The step loop and the end of a run, new or restarted.
int drive(Simulation& sim, RunOutputs& out, Progress& progress, const RunOptions& options, int threads,
          const fs::path& dir) {
  std::string status;
  std::optional<BlowUpReport> failure;
  int exit_code = 0;
  bool interrupted = false;
  try {
    while (true) {
      if (const int sig = stop_signal_received()) {
        status = "interrupted: " + signal_name(sig);
        exit_code = 128 + sig;
        interrupted = true;
        break;
      }
      const std::string reason = sim.stop_reason();
      if (!reason.empty()) {
        status = "completed: " + reason;
        break;
      }
      sim.step();
      const double t0 = omp_get_wtime();
      out.after_step(sim, progress);
      sim.times().output += omp_get_wtime() - t0;
      // Test hook: die as kill -9 would, with nothing flushed or closed.
      if (options.crash_after_steps >= 0 && sim.step_count() >= options.crash_after_steps) ::_exit(kCrashExitCode);
    }
    if (out.last_frame_time() < sim.time()) {
      out.observe(sim, progress);
      out.frame(sim);
    }
    if (interrupted) out.checkpoint_at_stop(sim);
  } catch (const BlowUpError& e) {
    // The failing state is not written: the last good one becomes the final frame.
    status = std::string("failed: ") + e.what();
    failure = e.report();
    exit_code = exit_status::kNumericalFailure;
    out.write_last_good(sim);
  } catch (const IoError& e) {
    status = std::string("failed: I/O: ") + e.what();
    exit_code = exit_status::kIoFailure;
  } catch (const std::bad_alloc&) {
    status = "failed: out of memory";
    exit_code = exit_status::kOutOfMemory;
  } catch (const Error& e) {
    status = std::string("failed: ") + e.what();
    exit_code = exit_status::kNumericalFailure;
  }
  progress.finish();
  try {
    out.finish(sim, status, failure, threads);
  } catch (const IoError& e) {
    // The end could not be written (e.g. the disk is full): exit 3 whatever
    // the run itself did; the status line below says how it ended.
    std::fprintf(stderr, "capsim: error: %s\n", e.what());
    exit_code = exit_status::kIoFailure;
  }
  std::fprintf(stderr, "capsim: %s (%lld steps, %.1f s wall) -> %s\n", status.c_str(),
               static_cast<long long>(failure ? failure->step : sim.step_count()), out.wall_seconds(),
               dir.string().c_str());
  return exit_code;
}

// What a restart needs from the interrupted run's run.h5.
struct StoredRun {
  std::string config, scene_file, status, author;
};

StoredRun read_stored_run(const fs::path& run_file) {
  if (!fs::exists(run_file)) throw Error(run_file.string() + ": missing; --restart needs the run's own run.h5");
  h5::Handle f = h5::open_file_readonly(run_file.string());
  if (!h5::exists(f.id(), layout::kParameters))
    throw Error(run_file.string() + ": not a capsim run file (no " + layout::kParameters + ")");
  h5::Handle params = h5::open_group(f.id(), layout::kParameters);
  StoredRun stored{h5::read_string_attribute(params.id(), "config"),
                   h5::read_string_attribute(params.id(), "scene_file"),
                   h5::read_string_attribute(params.id(), "status"), author_from_environment()};
  // A restart keeps the run's author (files written before it was recorded have none).
  if (h5::exists(f.id(), "/h5md/author")) {
    h5::Handle author = h5::open_group(f.id(), "/h5md/author");
    if (h5::has_attribute(author.id(), "name")) stored.author = h5::read_string_attribute(author.id(), "name");
  }
  return stored;
}

int restart_run(const RunOptions& options) {
  const fs::path dir(options.restart_dir);
  if (!options.scene.empty() || !options.overrides.empty())
    throw Error(
        "--restart continues a run with the configuration stored in its run.h5: give no scene file and "
        "no --set");
  if (!fs::is_directory(dir)) throw Error(dir.string() + ": no such run directory to restart");
  const OutputFolder folder(dir, FolderUse::kRestart);
  const fs::path ckpt_path = dir / kCheckpointFile;
  if (!fs::exists(ckpt_path))
    throw Error(dir.string() + ": no " + kCheckpointFile +
                " to restart from (not a capsim run directory, or the "
                "run had output.checkpoint_interval = 0)");
  const StoredRun stored = read_stored_run(dir / "run.h5");
  if (stored.status.rfind("completed", 0) == 0)
    throw Error((dir / "run.h5").string() + ": the run has " + stored.status + "; there is nothing to restart");
  const Checkpoint ckpt = read_checkpoint(ckpt_path);
  if (ckpt.config != stored.config)
    throw Error(ckpt_path.string() + " and run.h5 hold different configurations: they are not from the same run");
  ConfigSource source =
      ConfigSource::from_text(stored.config, (dir / "run.h5").string() + " [/parameters/capsim config]");
  SceneConfig config = load_scene_config(source);
  config.name = ckpt.scene_name;
  if (config.resolved_ini != stored.config)
    throw Error((dir / "run.h5").string() + ": the stored configuration does not read back identically");

  const int threads = options.threads > 0 ? options.threads : static_cast<int>(ckpt.threads);
  if (threads != ckpt.threads)
    std::fprintf(stderr,
                 "capsim: warning: restarting with %d threads; the checkpoint was written with %lld, so "
                 "the result will not be bit-identical to an uninterrupted run\n",
                 threads, static_cast<long long>(ckpt.threads));
  use_threads(threads);
  Simulation sim(config);
  sim.restore(ckpt.state);
  RunOutputs out(dir, sim, {ckpt.scene_file, threads, stored.author}, ckpt);
  Progress progress(config.run.end_displacement, config.run.max_time, options.quiet);
  if (!options.quiet)
    std::fprintf(stderr, "capsim: restarting %s from step %lld (t = %.6g s)\n", dir.string().c_str(),
                 static_cast<long long>(ckpt.state.step), ckpt.state.time);
  return drive(sim, out, progress, options, threads, dir);
}

}  // namespace

int run_scene(const RunOptions& options) {
  // Before any file is written: a SIGINT while the run starts is a clean stop too.
  install_stop_handlers();
  if (!options.restart_dir.empty()) return restart_run(options);
  const SceneConfig config = load_scene_file(options.scene, options.overrides);
  const int threads = options.threads > 0 ? options.threads : 1;
  use_threads(threads);
  const fs::path dir(options.output_dir);
  const OutputFolder folder(dir, options.overwrite ? FolderUse::kOverwrite : FolderUse::kNewRun);

  Simulation sim(config);
  RunOutputs out(dir, sim, {options.scene, threads});
  Progress progress(config.run.end_displacement, config.run.max_time, options.quiet);
  out.start(sim, progress);
  return drive(sim, out, progress, options, threads, dir);
}

}  // namespace capsim
