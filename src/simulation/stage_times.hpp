#pragma once
// Wall time spent per stage of the step, s (for capsim bench and the summary).
namespace capsim {

struct StageTimes {
  double neighbor = 0, density = 0, sph = 0, bonds = 0, repulsion = 0, integrate = 0, output = 0;
  double total() const { return neighbor + density + sph + bonds + repulsion + integrate + output; }
};

}  // namespace capsim
