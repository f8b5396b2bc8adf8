#pragma once
// Writes a run's fracture and release analysis into run.h5 under /analysis
// (docs/file-format.md), replacing what an earlier analysis left there.
#include <hdf5.h>

#include "analysis/run_analysis.hpp"

namespace capsim {

void write_analysis(hid_t file, const RunAnalysis& a);

}  // namespace capsim
