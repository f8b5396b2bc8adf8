#pragma once
// One force term of the model, as the step sees it. Simulation holds the
// scene's terms in evaluation order (terms/term_registry.hpp builds them) and
// runs them in turn; it names none of them. A term:
//   - asks for the neighbour lists it reads (plan_neighbors),
//   - adds its forces, and when asked its stiffness (N/m, for the adaptive dt)
//     and energy (J), to the accumulator (add_forces),
//   - names itself in blow-up reports and charges its time to a stage,
//   - reports what else the pass produced (bonds broken, loads on analytic plates),
//   - states its time class (fast or slow) and its own bounds on the adaptive dt
//     (forces/dt_limits.hpp): both are pure virtual, so a new term must say them,
//     even when it has no bound (gravity).
// Terms hold parameters only: the state they act on (positions, densities,
// the bond record) lives in the ParticleSystem and BondNetwork, which
// simulation/simulation_state.* checkpoints, so a term has nothing to save.
// A term writes its own part of a LAMMPS export (add_lammps, forces/lammps_script.hpp)
// or refuses; refusal is the default, so a new term is never exported as another.
#include <cstdint>

#include "forces/dt_limits.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "forces/lammps_script.hpp"
#include "neighbor/neighbor_lists.hpp"

namespace capsim {

// The bit of each term, so a pass can evaluate a subset (blow-up diagnostics, per-term tests).
enum TermBit : std::uint32_t {
  kTermSph = 1u << 0,         // fluid-fluid pressure and viscosity
  kTermCoupling = 1u << 1,    // fluid-solid virtual particles and repulsion
  kTermBonds = 1u << 2,       // shell springs
  kTermShellPlate = 1u << 3,  // shell-plate repulsion (particle plates)
  kTermWalls = 1u << 4,       // analytic plates
  kTermGravity = 1u << 5,
  kAllTerms = 0xffffffffu,
};

// The bucket of StageTimes a term's wall time goes to.
enum class Stage { Sph, Bonds, Repulsion };

// Force on the plates, N (+z up), and the upper plate's contact stiffness, N/m.
struct PlateLoads {
  double upper = 0;
  double lower = 0;
  double upper_stiffness = 0;
};

// What a pass produced besides forces.
struct TermReport {
  std::size_t bonds_broken = 0;  // in this pass (ForceContext::breaking)
  bool has_wall_loads = false;   // analytic plates: the loads come from the term, not from plate particles
  PlateLoads wall_loads;
};

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  virtual const char* name() const = 0;  // in blow-up reports, e.g. "shell bonds"
  virtual TermBit bit() const = 0;
  virtual Stage stage() const = 0;
  // Adds the lists (and their cutoffs) this term reads to the plan.
  virtual void plan_neighbors(NeighborPlan&) const {}
  // True when the term reads the fluid density of this pass (sph/sph_fluid.hpp sums it first).
  virtual bool reads_density() const { return false; }
  // True for body forces, added to the reduced sums (after ForceAccumulator::reduce).
  virtual bool after_reduction() const { return false; }
  virtual void add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport& report) = 0;

  // Fast (stiff springs and contacts) or slow (the fluid's pressure and viscosity, body forces).
  virtual TimeClass time_class() const = 0;
  // Whether the term has a part in class c (integrator.respa > 1 evaluates the classes apart: a pass of
  // one class runs the terms with a part in it, ForceContext::parts). A term is in its own class; a term
  // with parts in both (the coupling: contact fast, virtual particles slow) says so and evaluates only
  // the parts of ctx.parts.
  virtual bool has_part(TimeClass c) const { return c == time_class(); }
  // Adds this term's bounds on dt at the state the closing pass measured: a stiff term its
  // frequency (DtLimits::add_frequency with scan.omega_sq_max, the stiffness it sums into), a term
  // with a closed-form limit that limit (DtLimits::add); a term with no bound adds nothing.
  virtual void add_dt_limits(const LimitScan& scan, DtLimits& limits) const = 0;
  // When dt collapses below integrator.dt_min: how much free particle i drives this term's bound
  // `id` (the largest names the particle in the report). Default: its Gershgorin share S_i / m_i.
  virtual double limit_measure(int /*id*/, const ParticleSystem& p, const std::vector<double>& stiffness,
                               std::uint32_t i) const {
    return stiffness[i] / p.mass[i];
  }
  // Writes this term's part of a LAMMPS export into `out`, or says why it cannot (LammpsScript::refuse).
  // Default: refused; the export names the term.
  virtual void add_lammps(const LammpsContext& /*ctx*/, LammpsScript& out) const {
    out.refuse("this term has no LAMMPS export");
  }
};

}  // namespace capsim
