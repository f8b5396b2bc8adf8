#include "app/run_command.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/release_exits.hpp"
#include "analysis/run_summary.hpp"
#include "app/progress.hpp"
#include "app/stop_signal.hpp"
#include "common/error.hpp"
#include "io/csv_writer.hpp"
#include "io/run_analysis_io.hpp"
#include "io/run_file_writer.hpp"
#include "io/xdmf_writer.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;

// Output side of a run: every file in OUTDIR and when each is written.
class RunOutputs {
 public:
  RunOutputs(const fs::path& dir, const Simulation& sim, const RunOptions& o)
      : dir_(dir), h5_(dir / "run.h5", sim, {o.scene, o.threads}), csv_((dir / "observables.csv").string()),
        summary_(sim.bonds().size(), sim.particles().fluid.size() > 0), exits_(sim.particles().size()),
        frame_interval_(sim.config().output.frame_interval),
        observable_interval_(sim.config().output.observable_interval) {}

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
  // Writes what is due after a step; true when something was written.
  void after_step(const Simulation& sim, Progress& progress) {
    const double t = sim.time();
    if (t >= next_observable_) {
      observe(sim, progress);
      next_observable_ = (std::floor(t / observable_interval_) + 1) * observable_interval_;
    }
    if (t >= next_frame_) {
      frame(sim);
      next_frame_ = (std::floor(t / frame_interval_) + 1) * frame_interval_;
    }
  }
  void finish(const Simulation& sim, const std::string& status, double wall, int threads) {
    h5_.set_status(status);
    h5_.write_fluid_exits(exits_.exits());
    auto j = summary_.to_json(sim, wall, threads, status);
    j.update(analyze_open_run_file(h5_.file_id()));  // fracture and release analysis from run.h5
    std::ofstream(dir_ / "summary.json") << j.dump(2) << "\n";
  }
  double last_frame_time() const { return frame_times_.empty() ? -1 : frame_times_.back(); }

 private:
  fs::path dir_;
  RunFileWriter h5_;
  ObservablesCsv csv_;
  RunSummary summary_;
  FluidExitTracker exits_;
  std::vector<double> frame_times_;
  double frame_interval_, observable_interval_;
  double next_observable_ = 0, next_frame_ = 0;
  std::int64_t last_observed_step_ = -1;
};

void prepare_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error(dir.string() + ": cannot create output directory (" + ec.message() + ")");
}

std::string signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : std::to_string(sig); }

}  // namespace

int run_scene(const RunOptions& options) {
  const SceneConfig config = load_scene_file(options.scene, options.overrides);
  omp_set_dynamic(0);
  omp_set_num_threads(options.threads);
  const fs::path dir(options.output_dir);
  prepare_output_dir(dir);

  const auto start = std::chrono::steady_clock::now();
  Simulation sim(config);
  RunOutputs out(dir, sim, options);
  Progress progress(config.run.end_displacement, config.run.max_time, options.quiet);
  install_stop_handlers();
  out.observe(sim, progress);
  out.frame(sim);

  std::string status;
  int exit_code = 0;
  try {
    while (true) {
      if (const int sig = stop_signal_received()) {
        status = "interrupted: " + signal_name(sig);
        exit_code = 128 + sig;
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
    }
    if (out.last_frame_time() < sim.time()) {
      out.observe(sim, progress);
      out.frame(sim);
    }
  } catch (const Error& e) {
    // The state that failed is not written: the last frame on disk is the last good one.
    status = std::string("failed: ") + e.what();
    exit_code = 1;
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.finish(sim, status, wall, options.threads);
  std::fprintf(stderr, "capsim: %s (%lld steps, %.1f s wall) -> %s\n", status.c_str(),
               static_cast<long long>(sim.step_count()), wall, dir.string().c_str());
  return exit_code;
}

}  // namespace capsim
