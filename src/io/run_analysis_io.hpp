#pragma once
// The fracture and release analysis of a run file: read the record, analyse,
// write /analysis, return the summary.json keys.
#include <hdf5.h>

#include <nlohmann/json.hpp>

#include "analysis/run_analysis.hpp"

namespace capsim {

// Throws capsim::Error on a file it cannot read.
RunAnalysis analyze_and_write(hid_t file, const AnalysisOptions& options = {});

// At the end of a run: never throws, so the run's summary is always written;
// a failure is reported as "analysis_error" in the returned keys.
nlohmann::json analyze_open_run_file(hid_t file);

}  // namespace capsim
