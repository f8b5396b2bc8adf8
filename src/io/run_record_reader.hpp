#pragma once
// Reads the RunRecord of the fracture and release analyses from an open
// run.h5 (the writer's own handle at the end of a run, or a file opened by
// `capsim analyze`). Files written before /fluid_exit existed get their exit
// points from the frames instead (the first frame at which each fluid
// particle counts as released), coarser in time; exit_source says which.
#include <hdf5.h>

#include "analysis/run_record.hpp"

namespace capsim {

inline constexpr const char* kExitsFromObservations = "observations (every output.observable_interval)";
inline constexpr const char* kExitsFromFrames = "frames (every output.frame_interval; run without /fluid_exit)";

RunRecord read_run_record(hid_t file);

// The stored /fluid_exit record (a restarted run continues it with
// FluidExitTracker(read_fluid_exits(file))). Throws if the file has none.
FluidExits read_fluid_exits(hid_t file);

}  // namespace capsim
