#pragma once
// The fracture of a run: its cracks (crack_clusters.hpp), where each lies
// (crack_geometry.hpp), when it opened, and the fracture mode.
//
// Area: a broken bond stands for dL^2 / 5 of fracture surface with
// next-nearest bonds (a crack along a lattice plane cuts 1 nearest and 4
// next-nearest bonds per dL^2 of its face; a diagonal plane cuts up to 13 %
// more), dL^2 with nearest bonds only.
// Minimum crack: a fracture area of t^2 (t = shell thickness): a cut through
// the whole shell as long as the shell is thick (28 broken bonds at the
// paper's dL = 1.07 um, 13 at the QUICK 1.6 um). Fixed before looking at
// the results (paper/DEVIATIONS.md D20); the mode is also reported at 0.5
// and 2 x this area so its sensitivity is visible.
// Mode: "intact" (no crack; isolated broken bonds may exist), "single_crack"
// (one), "multiple_cracks" (two or more).
#include <string>
#include <vector>

#include "analysis/crack_clusters.hpp"
#include "analysis/crack_geometry.hpp"
#include "analysis/run_record.hpp"

namespace capsim {

struct FractureOptions {
  double min_area_factor = 1.0;                       // -, minimum crack area in units of t^2
  std::vector<double> sensitivity_factors{0.5, 2.0};  // -, further factors the mode is reported at
};

struct CrackReport {
  Crack crack;
  CrackGeometry geometry;
  double area = 0;                  // m^2
  double open_displacement = 0;     // -, fraction of H0 when its first bond broke
  double born_displacement = 0;     // -, when it reached the minimum size
  double merged_displacement = -1;  // -, when it joined an older crack (-1 never)
};

struct FractureSensitivity {
  double factor = 0;    // -, x t^2
  double min_area = 0;  // m^2
  std::size_t crack_count = 0;
  std::string mode;
};

struct FractureAnalysis {
  CrackRule rule;
  std::string mode;
  std::vector<CrackReport> cracks;
  std::vector<std::int32_t> bond_crack;  // per bond, -1 intact or in no crack
  std::size_t broken = 0, in_cracks = 0, regions_final = 0;
  Vec3 centre = Vec3::Zero();  // m, reference shell centroid
  std::vector<FractureSensitivity> sensitivity;
};

const char* fracture_mode_name(std::size_t crack_count);
// Area of fracture surface per broken bond (see above), m^2.
double area_per_broken_bond(double spacing, bool next_nearest_bonds);
FractureAnalysis analyze_fracture(const RunRecord& run, const FractureOptions& options = {});

}  // namespace capsim
