#pragma once
// What the fracture and release analyses read from a run: the reference
// configuration, the bond break record, the observable rows and the fluid
// exit record. Filled from run.h5 by read_run_record() (io/), so a finished
// run and `capsim analyze` of an old run go through the same code.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/crack_clusters.hpp"
#include "analysis/release_exits.hpp"
#include "common/vec3.hpp"

namespace capsim {

struct ObservableSeries {
  std::vector<std::int64_t> step;
  std::vector<double> time;          // s
  std::vector<double> displacement;  // -, fraction of H0
  std::vector<double> released;      // -, fluid_released_fraction
};

struct RunRecord {
  double spacing = 0;              // m, dL
  double shell_thickness = 0;      // m, (outer - inner diameter) / 2
  bool next_nearest_bonds = true;  // the bond network's families (area per broken bond)
  std::size_t fluid_particles = 0;
  std::vector<Vec3> reference;                   // m, every particle at the first frame (t = 0)
  std::uint32_t shell_begin = 0, shell_end = 0;  // index range of the shell block
  BondBreaks bonds;
  ObservableSeries observables;
  FluidExits exits;         // per particle
  std::string exit_source;  // how exits were recorded (observations or frames)
};

}  // namespace capsim
