#pragma once
// `capsim run SCENE [--set k=v]... -o OUTDIR [--threads N]`: one compression
// run from scene file to run.h5, run.xdmf, observables.csv, summary.json and
// checkpoint.h5; `capsim run --restart OUTDIR` continues it from the checkpoint.
#include <cstdint>
#include <string>
#include <vector>

namespace capsim {

struct RunOptions {
  std::string scene;  // empty: built-in defaults (the validation scene)
  std::vector<std::string> overrides;
  std::string output_dir = "out";
  int threads = 0;  // 0: OMP_NUM_THREADS or the free cores (run/default_threads.hpp) for a new run, the checkpoint's
                    // count for a restart
  bool quiet = false;
  bool overwrite = false;               // --overwrite: replace the run OUTDIR already holds
  std::string restart_dir;              // --restart OUTDIR: continue that run from its checkpoint
  std::int64_t crash_after_steps = -1;  // test hook: _exit() after this step, as kill -9 would
};

// Exit status (common/exit_status.hpp): 0 completed, 1 numerical failure, 3 I/O failure,
// 4 out of memory, 128 + signal if interrupted; bad input throws capsim::Error.
int run_scene(const RunOptions& options);

}  // namespace capsim
