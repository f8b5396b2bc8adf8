#pragma once
// One force term of the model, as the step sees it. Simulation holds the
// scene's terms in evaluation order (terms/term_registry.hpp builds them) and
// runs them in turn; it names none of them. A term:
//   - asks for the neighbour lists it reads (plan_neighbors),
//   - adds its forces, and when asked its stiffness (N/m, for the adaptive dt)
//     and energy (J), to the accumulator (add_forces),
//   - names itself in blow-up reports and charges its time to a stage,
//   - reports what else the pass produced (bonds broken, loads on analytic plates).
// Terms hold parameters only: the state they act on (positions, densities,
// the bond record) lives in the ParticleSystem and BondNetwork, which
// simulation/simulation_state.* checkpoints, so a term has nothing to save.
// Whether a term has a LAMMPS equivalent is stated by its registry entry.
#include <cstdint>

#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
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
};

}  // namespace capsim
