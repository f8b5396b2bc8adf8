#pragma once
// OUTDIR/run.xdmf: an XDMF 3 temporal collection over the frames of run.h5,
// so that ParaView opens the particles (with their fields) directly.
#include <string>
#include <vector>

namespace capsim {

// Rewrites the whole file (it is small); `h5_name` is relative to the xdmf.
void write_xdmf(const std::string& path, const std::string& h5_name, std::size_t n,
                const std::vector<double>& frame_times);

}  // namespace capsim
