#pragma once
// The shell parameters a design may vary (--free), their bounds (--bounds)
// and the scene keys that set them in a run (--set).
//
//   E      Young's modulus, Pa    kb = 6 E t0 / (3 n sqrt 3) (Eq. 13, t0 and n from the scene)
//   kb     spring constant, N/m   the same parameter without Eq. 13
//   r_max  breaking stretch ratio shell.break_ratio (a bond breaks beyond r_max x r0)
//
// E and kb are written to whichever of shell.youngs_modulus and
// shell.spring_constant the scene itself uses (a scene may set only one), so
// any scene works. Searches run in log E (log kb) and log(r_max - 1): both
// stay in range by construction, and the breaking force is close to a power
// law in them.
#include <string>
#include <vector>

#include "config/scene_config.hpp"

namespace capsim::design {

enum class ParameterKind { YoungsModulus, SpringConstant, BreakRatio };

struct FreeParameter {
  ParameterKind kind;
  std::string name;  // as on the command line: E, kb, r_max
  std::string unit;
  double lo = 0, hi = 0;      // natural units
  bool bounds_given = false;  // false: defaults around the scene value, which the search may widen

  double to_search(double value) const;
  double from_search(double x) const;
};

// "E,r_max" -> the parameters in that order; throws Error naming a bad or repeated name.
std::vector<FreeParameter> parse_free_list(const std::string& list);

// Sets every parameter's bounds: those in "E=lo:hi,r_max=lo:hi" as given (checked:
// numbers, lo < hi, in range), the others around the scene's value.
void set_bounds(std::vector<FreeParameter>& params, const std::string& spec, const SceneConfig& scene);

// The parameter's value in a loaded scene (E from kb by Eq. 13 when the scene gives kb).
double scene_value(const FreeParameter& p, const SceneConfig& scene);

// The --set assignments that give a run of `scene` this value of the parameter.
std::vector<std::string> overrides_for(const FreeParameter& p, double value, const SceneConfig& scene);

// Scene keys a parameter writes; a user --set of one of them would contradict the design.
std::vector<std::string> keys_written(const FreeParameter& p);

// E <-> kb by Eq. 13 with the scene's shell thickness and layer count.
double modulus_of(double spring_constant, const SceneConfig& scene);

}  // namespace capsim::design
