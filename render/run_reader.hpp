#pragma once
// Reads frames of a capsim run file (docs/file-format.md) through src/io's
// HDF5 wrapper. Knows only the file layout, not the solver. Every problem
// with the file becomes a capsim::Error that names the file.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "run_frame.hpp"

namespace capsim::render {

class RunReader {
 public:
  RunReader(const std::string& path, FrameNeeds needs);

  const RunInfo& info() const { return info_; }
  // Displacement (fraction of H0) of every frame; NaN where unknown.
  const std::vector<double>& displacements() const { return displacement_; }
  Frame read(std::size_t frame) const;

 private:
  struct Series {
    std::string path;  // e.g. /particles/capsule/position
    h5::Handle value;
  };
  Series open_series(const std::string& path, std::size_t tail_cols);
  void read_series(const Series& s, hid_t type, std::size_t frame, void* out) const;
  void read_metadata();
  void read_frame_times();
  void read_displacements();
  std::vector<double> broken_fraction(const std::vector<std::int32_t>& intact) const;

  std::string path_;
  FrameNeeds needs_;
  h5::Handle file_;
  RunInfo info_;
  Series position_, species_, active_, pressure_, velocity_, intact_;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_, displacement_;
  std::vector<std::int32_t> intact0_;  // bonds per particle at frame 0 = its full count
};

}  // namespace capsim::render
