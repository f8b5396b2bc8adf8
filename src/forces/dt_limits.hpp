#pragma once
// The stability limits of the adaptive dt, as the force terms state them
// (ForceTerm::add_dt_limits). Each term reports its own bounds from what the
// closing pass measured (LimitScan), in its time class:
//   Fast  stiff springs and contacts (bonds, Eq. 12 repulsion, the coupling's
//         contact, walls, the force-driven plate): short oscillation periods;
//   Slow  the SPH fluid's pressure and viscosity, body forces.
// Velocity Verlet (integrator.respa = 1) bounds its one dt by both classes and by
// the integrator's own bound (force/acceleration, sqrt(L / a_max)). Multiple time
// stepping (integrator.respa = K > 1) steps the slow class every K fast steps: a
// slow bound then bounds K dt, and enters the fast dt divided by K (set_respa).
//
// Two kinds of bound:
//   closed form  a dt in s (SPH: acoustic h / (c + v_max), viscous h^2 / (8 nu));
//   frequency    omega^2 in 1/s^2 of what the term's stiffness makes oscillate,
//                bound 2 / omega. A stiff term adds its stiffness (N/m per particle)
//                to the accumulator in add_forces; the closing pass bounds the highest
//                frequency of the summed stiffness by Gershgorin, omega^2 <= max_i 2 S_i / m_i
//                (LimitScan::omega_sq_max), and each stiff term reports that bound. A sum and
//                not a minimum of per-term bounds: a particle held by a spring and a
//                contact vibrates faster than by either alone.
// A class's frequency bound is the largest omega^2 its terms report (in term order,
// std::max), then 2 / omega: the operations of the former single stiffness limit, so
// the adaptive dt is the same to the last bit.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace capsim {

class ForceTerm;

enum class TimeClass { Fast, Slow };
const char* time_class_name(TimeClass c);  // "fast", "slow"

// What the closing pass measured over the active fluid and shell particles.
struct LimitScan {
  double speed_sq_max = 0;           // m^2/s^2
  double fluid_density_max = 0;      // kg/m^3
  double omega_sq_max = 0;           // 1/s^2, Gershgorin bound 2 S_i / m_i of the summed stiffness
  double upper_plate_stiffness = 0;  // N/m, contact stiffness on the upper plate (PlateLoads)
};

constexpr double kNoDtLimit = 1e300;  // s, "nothing bounds dt"

// One bound on dt.
struct DtBound {
  double dt = kNoDtLimit;   // s
  const char* what = "";    // "acoustic CFL", "viscous diffusion", "stiffness", "force/acceleration"
  std::string source;       // the term(s) that set it, or "integrator"
  bool integrator = false;  // the integrator's own bound, in neither class
  TimeClass time_class = TimeClass::Fast;
  const ForceTerm* term = nullptr;  // closed form: the term whose limit_measure ranks the particle behind it
  int id = 0;                       // closed form: which of the term's bounds
  int respa = 1;                    // a slow bound under integrator.respa = K > 1: dt is the bound / K
};

class DtLimits {
 public:
  void clear();
  // A closed-form bound of `term`, s; `id` tells the term's bounds apart (ForceTerm::limit_measure).
  void add(TimeClass c, double dt, const char* what, const ForceTerm& term, int id = 0);
  // A frequency bound, omega^2 in 1/s^2: part of the class's "stiffness" bound 2 / omega (none unless > 0).
  void add_frequency(TimeClass c, double omega_sq, const char* source);
  // The integrator's own bound, s (in neither class).
  void add_integrator(double dt, const char* what);

  // integrator.respa = k: the slow class acts every k fast steps, so its bounds bound k dt and
  // every bound below is on the fast dt (a slow one divided by k). Default 1; clear() keeps it.
  void set_respa(int k) { respa_ = k; }

  // Every bound: the closed forms in the order given, then each class's stiffness bound, then the integrator's.
  std::vector<DtBound> bounds() const;
  // s: the smallest bound on the fast dt (kNoDtLimit for none); of one class (the integrator's bounds
  // not included; a slow one as the bound on the fast dt, divided by the respa ratio).
  double tightest() const;
  double tightest(TimeClass c) const;
  // The bound that sets tightest() (the first of equal ones); dt = kNoDtLimit when there is none.
  DtBound limiting() const;
  // "acoustic CFL (SPH fluid-fluid, slow)": what sets tightest() and whose it is.
  std::string limiting_term() const;
  // s, the smallest bound named `what` (kNoDtLimit for none).
  double of(const std::string& what) const;

 private:
  double tightest_stiffness(TimeClass c) const;  // s, 2 / omega of the class, kNoDtLimit for none
  struct Frequency {
    bool set = false;
    double omega_sq = 0;               // 1/s^2
    std::vector<const char*> sources;  // the terms that reported, once each
  };
  std::vector<DtBound> closed_;
  std::array<Frequency, 2> frequency_;  // by TimeClass (std::array: a C array's implicit copy names a reserved __i0)
  std::vector<DtBound> integrator_;
  int respa_ = 1;
};

}  // namespace capsim
