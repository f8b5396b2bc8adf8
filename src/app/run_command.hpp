#pragma once
// `capsim run SCENE [--set k=v]... -o OUTDIR [--threads N]`: one compression
// run from scene file to run.h5, run.xdmf, observables.csv and summary.json.
#include <string>
#include <vector>

namespace capsim {

struct RunOptions {
  std::string scene;  // empty: built-in defaults (the validation scene)
  std::vector<std::string> overrides;
  std::string output_dir = "out";
  int threads = 1;
  bool quiet = false;
};

// Exit status: 0 completed, 1 the run failed (blow-up, I/O), 128 + signal if interrupted.
int run_scene(const RunOptions& options);

}  // namespace capsim
