#include "forces/dt_limits.hpp"

#include <algorithm>
#include <cmath>

#include "forces/force_term.hpp"

namespace capsim {
namespace {

int index(TimeClass c) { return c == TimeClass::Fast ? 0 : 1; }
constexpr TimeClass kClasses[] = {TimeClass::Fast, TimeClass::Slow};

}  // namespace

const char* time_class_name(TimeClass c) { return c == TimeClass::Fast ? "fast" : "slow"; }

void DtLimits::clear() {
  closed_.clear();
  for (Frequency& f : frequency_) {
    f.set = false;
    f.omega_sq = 0;
    f.sources.clear();
  }
  integrator_.clear();
}

void DtLimits::add(TimeClass c, double dt, const char* what, const ForceTerm& term, int id) {
  DtBound b;
  b.dt = dt;
  // A division by 1 would keep the bits, but velocity Verlet's path should not even look different.
  if (c == TimeClass::Slow && respa_ > 1) {
    b.dt = dt / respa_;
    b.respa = respa_;
  }
  b.what = what;
  b.source = term.name();
  b.time_class = c;
  b.term = &term;
  b.id = id;
  closed_.push_back(std::move(b));
}

void DtLimits::add_frequency(TimeClass c, double omega_sq, const char* source) {
  Frequency& f = frequency_[index(c)];
  // The first report starts the maximum (a NaN stays, as std::max keeps its first argument).
  f.omega_sq = f.set ? std::max(f.omega_sq, omega_sq) : omega_sq;
  f.set = true;
  if (std::find(f.sources.begin(), f.sources.end(), source) == f.sources.end()) f.sources.push_back(source);
}

void DtLimits::add_integrator(double dt, const char* what) {
  DtBound b;
  b.dt = dt;
  b.what = what;
  b.source = "integrator";
  b.integrator = true;
  integrator_.push_back(std::move(b));
}

std::vector<DtBound> DtLimits::bounds() const {
  std::vector<DtBound> out = closed_;
  for (TimeClass c : kClasses) {
    const Frequency& f = frequency_[index(c)];
    if (!(f.set && f.omega_sq > 0)) continue;
    DtBound b;
    b.dt = 2.0 / std::sqrt(f.omega_sq);
    b.what = "stiffness";
    for (const char* s : f.sources) b.source += (b.source.empty() ? "" : ", ") + std::string(s);
    b.time_class = c;
    if (c == TimeClass::Slow && respa_ > 1) {
      b.dt /= respa_;
      b.respa = respa_;
    }
    out.push_back(std::move(b));
  }
  out.insert(out.end(), integrator_.begin(), integrator_.end());
  return out;
}

// The same fold as std::min over the bounds in the order of bounds(): a later bound wins only when smaller.
double DtLimits::tightest() const {
  double t = kNoDtLimit;
  for (const DtBound& b : closed_) t = std::min(t, b.dt);
  for (TimeClass c : kClasses) t = std::min(t, tightest_stiffness(c));
  for (const DtBound& b : integrator_) t = std::min(t, b.dt);
  return t;
}

double DtLimits::tightest(TimeClass c) const {
  double t = kNoDtLimit;
  for (const DtBound& b : closed_)
    if (b.time_class == c) t = std::min(t, b.dt);
  return std::min(t, tightest_stiffness(c));
}

double DtLimits::tightest_stiffness(TimeClass c) const {
  const Frequency& f = frequency_[index(c)];
  if (!(f.set && f.omega_sq > 0)) return kNoDtLimit;
  const double dt = 2.0 / std::sqrt(f.omega_sq);
  return c == TimeClass::Slow && respa_ > 1 ? dt / respa_ : dt;
}

DtBound DtLimits::limiting() const {
  DtBound best;
  for (const DtBound& b : bounds())
    if (b.dt < best.dt) best = b;
  return best;
}

std::string DtLimits::limiting_term() const {
  const DtBound b = limiting();
  if (b.dt >= kNoDtLimit) return "nothing (dt_max)";
  const std::string per_outer =
      b.respa > 1 ? ", on the outer step of integrator.respa = " + std::to_string(b.respa) + " fast steps" : "";
  return std::string(b.what) + " (" + b.source +
         (b.integrator ? "" : std::string(", ") + time_class_name(b.time_class)) + per_outer + ")";
}

double DtLimits::of(const std::string& what) const {
  double t = kNoDtLimit;
  for (const DtBound& b : bounds())
    if (what == b.what) t = std::min(t, b.dt);
  return t;
}

}  // namespace capsim
