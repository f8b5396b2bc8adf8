#pragma once
// The reference oracle (the OpenMM pattern; ARCHITECTURE.md): every force
// term of capsim written as the plainest O(N^2) serial loop over all particle
// pairs (or all bonds), with no neighbour list, cell grid, thread, buffer or
// fusion, and the formulas written out again from the evaluator headers
// (kernels/lucy_kernel.hpp, kernels/quadric_kernel.hpp, sph/tait_eos.hpp,
// sph/artificial_viscosity.hpp, sph/morris_viscosity.hpp, sph/sph_fluid.hpp, lsm/harmonic_bond.hpp,
// repulsion/repulsive_pair.hpp, repulsion/repulsive_wall.hpp,
// repulsion/wall_repulsion.hpp, coupling/fluid_solid_coupling.hpp, the dt
// bounds of forces/dt_limits.hpp and the terms' add_dt_limits), not calling them: the oracle checks the
// evaluators as well as the loops.
//
// Pair criteria are written r^2 < c^2, with r^2 = |x_i - x_j|^2 as Eigen
// computes it: the same condition as r < c, with the same tie-break when a
// pair sits exactly at the cutoff to the last bit (the scene builder puts the
// plates at exactly sigma from the poles, so such pairs exist).
//
// Each term returns the force on every particle, the stiffness sums the
// adaptive dt reads (N/m, sum over the particle's pairs of |d2U/dr2|), the
// energy the fast path tallies, and the scales the comparison tolerances are
// relative to (see oracle_test.cpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "config/scene_config.hpp"
#include "particles/bond_network.hpp"
#include "particles/particle_system.hpp"

namespace capsim::oracle {

// Everything a force evaluation reads, and nothing derived by the fast path.
struct State {
  const SceneConfig& config;
  const ParticleSystem& particles;    // positions, kinds, masses, active flags
  const std::vector<Vec3>& velocity;  // m/s, the velocity estimate the viscous terms read
  const BondNetwork& bonds;           // bond list with its break record
  double lower_plate_z = 0;           // m, contact planes (analytic walls)
  double upper_plate_z = 0;           // m
};

struct Term {
  std::vector<Vec3> force;        // N
  std::vector<double> stiffness;  // N/m
  double energy = 0;              // J
  // Tolerance scales: per particle, the sum over its pairs of the magnitudes
  // of the parts each pair force (N) and stiffness (N/m) is computed from;
  // the same for the energy (J). A value that is a difference of larger
  // numbers can only be as exact as those numbers.
  std::vector<double> force_scale, stiffness_scale;
  double energy_scale = 0;
  // Analytic walls: z force of the particles on each plate, and the upper plate's contact stiffness.
  double on_upper = 0, on_lower = 0, upper_stiffness = 0;
  double on_upper_scale = 0, on_lower_scale = 0, upper_stiffness_scale = 0;

  explicit Term(std::size_t n)
      : force(n, Vec3::Zero()), stiffness(n, 0.0), force_scale(n, 0.0), stiffness_scale(n, 0.0) {}
  void add(const Term& o);
};

// rho_i of every active fluid particle (self term, fluid neighbours, solids as
// virtual particles of the fluid mass when coupling.virtual_particles); 0 for
// the rest. scale_i = sum of the |terms| (all positive: rho_i itself).
std::vector<double> density(const State& s);
// Tait pressure of each density.
double pressure(const SceneConfig& c, double rho);
// sum m u(rho_i) over the active fluid, J (the internal energy of sph/tait_eos.hpp).
double fluid_internal_energy(const State& s, const std::vector<double>& rho);

Term sph_fluid(const State& s, const std::vector<double>& rho);  // kTermSph (no energy, no stiffness)
// The coupling's two parts (coupling/fluid_solid_coupling.hpp): the Eq. 12 contact (fast class) and
// the virtual particles (slow class), apart under integrator.respa > 1.
enum class CouplingPart { Both, Contact, Virtual };
Term coupling(const State& s, const std::vector<double>& rho,
              CouplingPart part = CouplingPart::Both);  // kTermCoupling
Term bonds(const State& s);                             // kTermBonds, intact bonds
Term shell_plate(const State& s);                       // kTermShellPlate
Term walls(const State& s);                             // kTermWalls
Term gravity(const State& s);                           // kTermGravity
// Every term of the scene, as Simulation::compute_forces(kAllTerms) selects them.
Term all_terms(const State& s, const std::vector<double>& rho);
// The parts of one time class (forces/dt_limits.hpp), as integrator.respa > 1 evaluates them apart:
// fast, the bonds, the coupling's contact, the shell-plate and wall repulsion; slow, the SPH fluid,
// the coupling's virtual particles and gravity.
Term fast_class(const State& s, const std::vector<double>& rho);
Term slow_class(const State& s, const std::vector<double>& rho);

// Bonds that are intact and longer than their breaking length at these positions (break_ratio x r0, or
// x the mean r0 of their type with shell.break_length = bond_type; never for next-nearest bonds with
// shell.breakable_bonds = nearest), worked out again from the config.
std::vector<std::size_t> bonds_to_break(const State& s);

// The bounds on the adaptive dt that each term states (forces/dt_limits.hpp),
// from the oracle's forces, stiffness and densities; `plate_stiffness` is the
// upper plate's contact stiffness (N/m, force drive only). 1e300: no bound.
struct Limits {
  // Slow class, the SPH fluid-fluid term's: h / (c + v_max) and h^2 / (8 nu) (nu of the viscosity law).
  double acoustic = 1e300, viscous = 1e300;  // s
  // Fast class: 2 / omega, omega^2 the largest of the Gershgorin bound of the stiff terms'
  // summed stiffness (bonds, repulsion, coupling contact, walls) and the force-driven plate's 2 K / M.
  double stiffness = 1e300;  // s
  double force = 1e300;      // s, the integrator's own: sqrt(L / a_max)
  double slow() const { return std::min(acoustic, viscous); }
  double fast() const { return stiffness; }
};
Limits stability_limits(const State& s, const Term& all, const std::vector<double>& rho, double plate_stiffness);

}  // namespace capsim::oracle
