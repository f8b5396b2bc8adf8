#include "run/run_scene.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "capsim/version.hpp"
#include "common/error.hpp"
#include "common/exit_status.hpp"
#include "common/provenance.hpp"
#include "common/stop_signal.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_folder.hpp"
#include "io/run_analysis_io.hpp"
#include "io/run_file_layout.hpp"
#include "io/run_file_writer.hpp"
#include "io/xdmf_writer.hpp"
#include "run/default_threads.hpp"
#include "run/progress.hpp"
#include "run/run_outputs.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Exit status of --crash-after-steps, as a shell reports a SIGKILLed process.
constexpr int kCrashExitCode = 128 + SIGKILL;

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return std::to_string(sig);
  }
}

// A new run's thread count: --threads, else OMP_NUM_THREADS (read once here, as libgomp parsed it),
// else what the load leaves free (run/default_threads.hpp), said on stderr since it is not the
// user's choice. The count goes to the Simulation, whose every parallel region asks for it.
int new_run_threads(const RunOptions& options) {
  if (options.threads > 0) return options.threads;
  const char* env = std::getenv("OMP_NUM_THREADS");
  if (env != nullptr && *env != '\0') return omp_get_max_threads();
  const int cores = omp_get_num_procs();
  const std::optional<double> load = load_average();
  const int threads = default_threads(cores, load);
  if (!options.quiet) std::fprintf(stderr, "%s\n", default_threads_message(threads, cores, load).c_str());
  return threads;
}

// Teams of exactly the size a region asks for (OMP_DYNAMIC=true would let libgomp give fewer,
// and the sums of a run then depend on the load).
void fixed_team_sizes() { omp_set_dynamic(0); }

// The step loop and the end of a run, new or restarted.
// A new run (fresh) writes its first rows, frame and checkpoint here, so that a failure
// among them (a full disk) ends the run as any other does: with its status.
int drive(Simulation& sim, RunOutputs& out, Progress& progress, const RunOptions& options, int threads,
          const fs::path& dir, bool fresh) {
  std::string status;
  std::optional<BlowUpReport> failure;
  int exit_code = 0;
  bool interrupted = false;
  try {
    if (fresh) out.start(sim, progress);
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
  if (exit_code == exit_status::kIoFailure && fs::exists(dir / kCheckpointFile))
    std::fprintf(stderr,
                 "capsim: the last checkpoint is intact: free space (or fix the fault), then `capsim run "
                 "--restart %s` continues from it\n",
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
  const std::string fingerprint = build_provenance().fingerprint;
  if (ckpt.physics_fingerprint != fingerprint)
    std::fprintf(stderr,
                 "capsim: warning: restarting with a binary of physics fingerprint %s; the checkpoint was "
                 "written by %s, so the result will not be bit-identical to an uninterrupted run of either\n",
                 fingerprint.c_str(), ckpt.physics_fingerprint.c_str());
  fixed_team_sizes();
  Simulation sim(config, threads);
  sim.restore(ckpt.state);
  RunOutputs out(dir, sim, {ckpt.scene_file, threads, stored.author}, ckpt);
  Progress progress(config.run.end_displacement, config.run.max_time, options.quiet);
  if (!options.quiet)
    std::fprintf(stderr, "capsim: restarting %s from step %lld (t = %.6g s)\n", dir.string().c_str(),
                 static_cast<long long>(ckpt.state.step), ckpt.state.time);
  return drive(sim, out, progress, options, threads, dir, false);
}

}  // namespace

int run_scene(const RunOptions& options) {
  // Before any file is written: a SIGINT while the run starts is a clean stop too.
  install_stop_handlers();
  if (!options.restart_dir.empty()) return restart_run(options);
  const SceneConfig config = load_scene_file(options.scene, options.overrides);
  const int threads = new_run_threads(options);
  fixed_team_sizes();
  const fs::path dir(options.output_dir);
  const OutputFolder folder(dir, options.overwrite ? FolderUse::kOverwrite : FolderUse::kNewRun);

  Simulation sim(config, threads);
  RunOutputs out(dir, sim, {options.scene, threads});
  Progress progress(config.run.end_displacement, config.run.max_time, options.quiet);
  return drive(sim, out, progress, options, threads, dir, true);
}

}  // namespace capsim
