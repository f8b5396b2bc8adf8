#pragma once
// Everything a design made and found, and its three renderings: the table
// printed on stdout, design.json and design.csv (one row per run).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design/free_parameter.hpp"
#include "design/monotonicity.hpp"
#include "design/process_pool.hpp"
#include "design/run_response.hpp"
#include "design/search.hpp"

namespace capsim::design {

struct DesignTarget {
  std::string key;  // breaking_force_N, rupture_displacement or a summary.json key
  double value = 0;
  std::string unit;
};

// What the design was asked to do (echoed into design.json).
struct DesignSetup {
  std::string scene;  // empty: built-in defaults
  std::vector<std::string> sets;
  std::vector<DesignTarget> targets;
  std::vector<FreeParameter> free;
  double tolerance = 0.02;
  int jobs = 2;
  int max_runs = 16;
  int noise_runs = 2;
  double noise_step = 1e-6;
  std::vector<std::string> report_keys;
  std::vector<std::string> command_line;
  // --launcher: the words put before each child's command (e.g. srun -n1 -c1 --exact); empty: none.
  std::vector<std::string> launcher;
};

// One start of a run's child process. A child lost to the launcher or the scheduler (killed by a
// signal, exit status 128 + n, could not be started, or ended without capsim writing summary.json)
// is started once more; each start is one attempt.
struct Attempt {
  CommandExit exit;
  std::string how;  // "new", "overwrite" (a fresh run over a lost one), "restart" (from its checkpoint)
  std::string log;  // the child's stdout and stderr
  bool lost = false;
};

struct RunRecord {
  int index = 0;  // 1-based; the run directory is run-NNN
  int round = 0;
  std::string purpose;
  Point x;                     // search coordinates
  std::vector<double> values;  // the free parameters, natural units
  double youngs_modulus = 0;   // Pa, the run's shell (E by Eq. 13 when the scene gives kb)
  double spring_constant = 0;  // N/m
  double break_ratio = 0;      // 1
  std::string dir;
  std::vector<std::string> argv;
  CommandExit exit;               // the last attempt's
  std::vector<Attempt> attempts;  // every start, in order (one unless a child was lost)
  RunResponse response;
  std::vector<Outcome> outcomes;                     // one per target
  nlohmann::json report = nlohmann::json::object();  // --report keys from summary.json

  // "ok", "no rupture", or "failed: why".
  std::string state() const;
  // Wall time of all attempts.
  double wall_seconds() const;
};

struct DesignResult {
  std::string status = "running";  // a SearchStatus name, or "interrupted"
  std::string message;
  int best = -1;                       // index into the run list
  std::vector<double> noise;           // per target, relative; NaN if not measured
  std::vector<double> scatter;         // per target, relative: largest run residual about the power-law fit (1-D)
  std::vector<double> row_resolution;  // per target, relative, at the best run
  // d log(target_i) / d coordinate_j: 1-D the power-law fit over the search runs, 2-D the search's Jacobian.
  std::vector<std::vector<double>> sensitivity;
  std::vector<double> parameter_uncertainty;    // per parameter, in its search coordinate (1-D only)
  std::vector<MonotonicityCheck> monotonicity;  // per target (1-D only)
  std::vector<std::string> warnings;
};

nlohmann::json design_json(const DesignSetup& setup, const std::vector<RunRecord>& runs, const DesignResult& result);
std::string design_csv(const DesignSetup& setup, const std::vector<RunRecord>& runs);
std::string design_table(const DesignSetup& setup, const std::vector<RunRecord>& runs);
std::string result_text(const DesignSetup& setup, const std::vector<RunRecord>& runs, const DesignResult& result);

}  // namespace capsim::design
