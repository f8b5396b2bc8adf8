#include "design/free_parameter.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"

namespace capsim::design {
namespace {

// Default bounds: the scene value divided and multiplied by this factor
// (for r_max: its excess over 1), so the default range spans a factor 4.
constexpr double kDefaultBoundFactor = 2.0;

struct ParameterInfo {
  ParameterKind kind;
  const char* name;
  const char* unit;
};
constexpr ParameterInfo kParameters[] = {
    {ParameterKind::YoungsModulus, "E", "Pa"},
    {ParameterKind::SpringConstant, "kb", "N/m"},
    {ParameterKind::BreakRatio, "r_max", "1"},
};

std::string known_names() { return "E (Pa), kb (N/m), r_max (1)"; }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

double parse_number(const std::string& text, const std::string& context) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw Error("--bounds " + context + ": '" + text + "' is not a number");
  return v;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool in_range(const FreeParameter& p, double v) { return p.kind == ParameterKind::BreakRatio ? v > 1.0 : v > 0.0; }
const char* range_text(const FreeParameter& p) { return p.kind == ParameterKind::BreakRatio ? "> 1" : "> 0"; }

}  // namespace

double FreeParameter::to_search(double value) const {
  return kind == ParameterKind::BreakRatio ? std::log(value - 1.0) : std::log(value);
}

double FreeParameter::from_search(double x) const {
  return kind == ParameterKind::BreakRatio ? 1.0 + std::exp(x) : std::exp(x);
}

std::vector<FreeParameter> parse_free_list(const std::string& list) {
  std::vector<FreeParameter> out;
  for (const std::string& name : split(list, ',')) {
    const ParameterInfo* info = nullptr;
    for (const ParameterInfo& p : kParameters)
      if (name == p.name) info = &p;
    if (!info) throw Error("--free '" + name + "': unknown parameter; expected one of " + known_names());
    for (const FreeParameter& q : out)
      if (q.name == name) throw Error("--free: '" + name + "' given twice");
    out.push_back({info->kind, info->name, info->unit});
  }
  if (out.empty()) throw Error("--free: expected at least one of " + known_names());
  const auto is_stiffness = [](const FreeParameter& p) { return p.kind != ParameterKind::BreakRatio; };
  int stiffness = 0;
  for (const FreeParameter& p : out) stiffness += is_stiffness(p);
  if (stiffness > 1) throw Error("--free: E and kb are the same parameter (Eq. 13); free one of them");
  return out;
}

double modulus_of(double spring_constant, const SceneConfig& scene) {
  return spring_constant / spring_constant_from_modulus(1.0, scene.capsule.thickness(), scene.shell.layers);
}

double scene_value(const FreeParameter& p, const SceneConfig& scene) {
  switch (p.kind) {
    case ParameterKind::YoungsModulus:
      return scene.shell.youngs_modulus ? *scene.shell.youngs_modulus : modulus_of(scene.shell.kb(), scene);
    case ParameterKind::SpringConstant:
      return scene.shell.kb();
    case ParameterKind::BreakRatio:
      return scene.shell.break_ratio;
  }
  return 0;
}

void set_bounds(std::vector<FreeParameter>& params, const std::string& spec, const SceneConfig& scene) {
  for (FreeParameter& p : params) {
    const double v = scene_value(p, scene);
    p.lo = p.from_search(p.to_search(v) - std::log(kDefaultBoundFactor));
    p.hi = p.from_search(p.to_search(v) + std::log(kDefaultBoundFactor));
    p.bounds_given = false;
  }
  if (spec.empty()) return;
  for (const std::string& item : split(spec, ',')) {
    const auto eq = item.find('=');
    const auto colon = item.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw Error("--bounds '" + item + "': expected NAME=LO:HI, e.g. E=2e6:8e6");
    const std::string name = item.substr(0, eq);
    FreeParameter* p = nullptr;
    for (FreeParameter& q : params)
      if (q.name == name) p = &q;
    if (!p) throw Error("--bounds '" + item + "': '" + name + "' is not a free parameter (--free)");
    if (p->bounds_given) throw Error("--bounds: '" + name + "' given twice");
    const double lo = parse_number(item.substr(eq + 1, colon - eq - 1), item);
    const double hi = parse_number(item.substr(colon + 1), item);
    if (!in_range(*p, lo) || !in_range(*p, hi))
      throw Error("--bounds '" + item + "': " + name + " must be " + range_text(*p) + " [" + p->unit + "]");
    if (!(lo < hi)) throw Error("--bounds '" + item + "': expected LO < HI");
    p->lo = lo;
    p->hi = hi;
    p->bounds_given = true;
  }
}

std::vector<std::string> keys_written(const FreeParameter& p) {
  if (p.kind == ParameterKind::BreakRatio) return {"shell.break_ratio"};
  return {"shell.spring_constant", "shell.youngs_modulus"};
}

std::vector<std::string> overrides_for(const FreeParameter& p, double value, const SceneConfig& scene) {
  const bool scene_uses_modulus = scene.shell.youngs_modulus.has_value();
  switch (p.kind) {
    case ParameterKind::BreakRatio:
      return {"shell.break_ratio=" + number_text(value)};
    case ParameterKind::YoungsModulus:
      if (scene_uses_modulus) return {"shell.youngs_modulus=" + number_text(value)};
      return {"shell.spring_constant=" +
              number_text(spring_constant_from_modulus(value, scene.capsule.thickness(), scene.shell.layers))};
    case ParameterKind::SpringConstant:
      if (scene_uses_modulus) return {"shell.youngs_modulus=" + number_text(modulus_of(value, scene))};
      return {"shell.spring_constant=" + number_text(value)};
  }
  return {};
}

}  // namespace capsim::design
