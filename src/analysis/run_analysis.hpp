#pragma once
// The fracture and release analysis of one run, and the keys it adds to
// summary.json (docs/file-format.md lists them).
#include <nlohmann/json.hpp>

#include "analysis/fracture_analysis.hpp"
#include "analysis/release_analysis.hpp"
#include "analysis/run_record.hpp"

namespace capsim {

struct AnalysisOptions {
  FractureOptions fracture;
  ReleaseOptions release;
};

struct RunAnalysis {
  FractureAnalysis fracture;
  ReleaseAnalysis release;
  bool has_fluid = false;
};

RunAnalysis analyze_run(const RunRecord& run, const AnalysisOptions& options = {});
nlohmann::json analysis_summary(const RunAnalysis& a);

}  // namespace capsim
