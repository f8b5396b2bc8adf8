#pragma once
// The typed parameters of one scene, all in SI units. load_scene_config() is
// the only place that maps scene keys to these fields; docs/config.md is
// generated from the same reads (capsim config-doc). Each initialiser below is
// its key's default, stated nowhere else: the reads pass the field's initial
// value to the KeyReader, which records it for docs/config.md.
#include <optional>
#include <string>
#include <vector>

#include "config/config_source.hpp"
#include "config/key_reader.hpp"

namespace capsim {

struct CapsuleParams {
  double outer_diameter = 31e-6;                                                // m
  double inner_diameter = 26e-6;                                                // m
  double thickness() const { return 0.5 * (outer_diameter - inner_diameter); }  // m
};

// What the lattice is cut into: the paper's capsule, or a cube of fluid
// between the plates (the SPH scaling benchmark; no shell).
enum class Geometry { Capsule, FluidBox };

struct GeometryParams {
  Geometry kind = Geometry::Capsule;
  double box_side = 20e-6;  // m, edge of the fluid cube (fluid_box)
};

struct LatticeParams {
  double spacing = 1.07e-6;  // m, dL: simple-cubic lattice of shell and fluid sites
};

// Where the shell's particles sit (scene/): cut from the simple-cubic lattice of the fluid, or on
// shell.layers concentric cube-sphere quad meshes (scene/sphere_quad_shell.hpp).
enum class ShellLattice { Cubic, SphereQuad };

// SPH smoothing kernels (src/kernels/): Lucy and Wendland C2 for forces and
// density; the quadric kernel of LAMMPS's sph/rhosum for the density only.
enum class SphKernel { Lucy, WendlandC2, Quadric };

// Viscosity law of the fluid (src/sph/viscosity_law.hpp): Monaghan's artificial viscosity
// (paper Eqs. 4-5, alpha from the dynamic viscosity), or Morris's laminar viscosity with the
// dynamic viscosity itself.
enum class ViscosityLaw { Artificial, Morris };

// Force law of a shell bond (src/lsm/): harmonic (paper Eq. 8), or harmonic up
// to soften_ratio x r0 and then softening linearly to zero force at break_ratio x r0.
enum class BondLaw { Harmonic, Bilinear };

// What a bond's breaking length is measured against (shell.break_length): its own r0 (capsim's default),
// or one length per bond type, r_max x the mean r0 of the type (BondType), as LAMMPS's
// fix bond/break takes one absolute Rmax per bond type.
enum class BreakLength { OwnLength, BondType };
// Which bonds can break (shell.breakable_bonds): all, or the nearest-neighbour ones only (next-nearest
// bonds then hold for good).
enum class BreakableBonds { All, Nearest };

struct FluidParams {
  bool enabled = true;
  double rest_density = 900.0;                            // kg/m^3, rho0
  double sound_speed = 1.1;                               // m/s, c0
  double dynamic_viscosity = 1e-3;                        // Pa s, mu (kinematic nu = mu / rho0)
  double support_ratio = 1.1;                             // h / dL, h = kernel support radius
  double viscosity_b = 0.01;                              // -, b of Eq. 4
  std::optional<double> alpha;                            // -, artificial viscosity; default 8 nu / (h c0) (Eq. 5)
  std::optional<double> particle_mass;                    // kg; default: the mass that gives rho0 in the bulk lattice
  SphKernel kernel = SphKernel::Lucy;                     // kernel of the forces (and by default the density)
  SphKernel density_kernel = SphKernel::Lucy;             // kernel of the density sum
  ViscosityLaw viscosity_law = ViscosityLaw::Artificial;  // -, how dynamic_viscosity acts
};

struct ShellParams {
  int layers = 3;                                        // -, n of Eq. 13
  std::optional<double> spring_constant;                 // N/m, kb of Eq. 8 (U = kb (r - r0)^2)
  std::optional<double> youngs_modulus;                  // Pa, E; kb from Eq. 13 when given
  double break_ratio = 1.2;                              // -, a bond breaks when r > break_ratio * r0
  double particle_mass = 2.7e-15;                        // kg
  bool next_nearest_bonds = true;                        // -, bond sqrt(2) dL neighbours too
  double damping_ratio = 0.0;                            // -, bond dashpot as a fraction of critical (not in the paper)
  BondLaw bond_law = BondLaw::Harmonic;                  // -, force law of a bond
  std::optional<double> soften_ratio;                    // -, bilinear law: softening starts at soften_ratio * r0
  BreakLength break_length = BreakLength::OwnLength;     // -, what break_ratio multiplies
  BreakableBonds breakable_bonds = BreakableBonds::All;  // -, which bonds break at all
  double kb() const;                                     // N/m, resolved spring constant
  // N/m, kb without spring_constant or youngs_modulus: the paper's validation value (Eq. 13, E = 4.85 MPa)
  static constexpr double kValidationSpringConstant = 4.67;

  // -, how the shell particles are laid; sphere_quad also takes its layer count from `layers`
  ShellLattice lattice = ShellLattice::Cubic;
};

struct RepulsionParams {
  double epsilon = 5e-15;    // J, Eq. 12
  double sigma_ratio = 1.1;  // sigma / dL; zero force for r >= sigma
  double exponent_a = 12;    // -, repulsive exponent
  double exponent_b = 6;     // -, attractive exponent (a > b)
  bool shift_force = false;  // -, subtract F(sigma): no force jump at sigma (not the paper; D6)
};

struct CouplingParams {
  bool virtual_particles = true;  // -, solids near the fluid act as virtual fluid particles (density, pressure)
  bool no_slip = true;            // -, ... and carry the artificial viscosity with the solid's velocity
};

enum class PlateModel { Particles, Wall };
enum class PlateDrive { Displacement, Force };

struct PlateParams {
  PlateModel model = PlateModel::Particles;
  PlateDrive drive = PlateDrive::Displacement;
  double speed = 0.1;               // m/s, upper plate speed (displacement drive)
  double mass = 1e-12;              // kg, upper plate mass (force drive)
  double force_rate = 10.0;         // N/s, applied force ramp dF/dt (force drive)
  std::optional<double> max_force;  // N, the ramp holds at this force (force drive); unset: no cap
  double damping_time = 0.0;        // s, velocity relaxation time of the force-driven plate (0: none)
  double width = 50e-6;             // m, side of the square particle plates
  int layers = 1;                   // -, particle layers per plate
  double clearance = 0.0;           // m, initial gap between upper plate and contact distance
};

struct SettleParams {
  double gravity = 0.0;   // m/s^2, acceleration along -z during settling and compression
  double duration = 0.0;  // s, settling before the upper plate moves
};

enum class TimestepMode { Fixed, Adaptive };

struct IntegratorParams {
  TimestepMode mode = TimestepMode::Adaptive;
  double dt = 1e-10;             // s, fixed step
  double safety = 0.5;           // -, fraction of the tightest stability limit (adaptive)
  double dt_max = 1e-8;          // s, upper bound of the adaptive step
  double dt_min = 1e-14;         // s, a step limit below this is reported as a blow-up
  double skin_ratio = 0.3;       // skin / dL of the Verlet lists
  double max_speed = 100.0;      // m/s, any particle faster than this stops the run (blow-up guard)
  double max_step_travel = 0.5;  // -, ratio to lattice.spacing: a particle moving more in one step stops the run
  // -, fast steps per slow step (r-RESPA, simulation/respa_step.cpp): the slow terms (the density pass, the
  // SPH pressure and viscosity, the coupling's virtual particles, gravity) act every `respa` fast steps; 1 is
  // plain velocity Verlet.
  int respa = 1;
};

struct RunParams {
  double end_displacement = 0.7;  // -, stop when the plate travel reaches this fraction of H0
  double max_time = 1e-2;         // s, simulated time limit
  long max_steps = 0;             // -, 0: no step limit
  double domain_factor = 3.0;     // -, particles farther than this x R_out from the centre leave
};

struct OutputParams {
  double frame_interval = 2e-5;               // s, simulated time between particle frames
  double observable_interval = 1e-6;          // s, simulated time between observable rows
  std::optional<double> checkpoint_interval;  // s, between checkpoints; unset: frame_interval; 0: none
  double checkpoint_every() const { return checkpoint_interval ? *checkpoint_interval : frame_interval; }  // s
};

// A key the scene's source set (file line or --set), as given.
struct GivenKey {
  std::string key;
  std::string value;
  std::string origin;  // "scene.ini:12" or "--set section.key"
  bool from_set() const { return origin.rfind("--set", 0) == 0; }
};

// A given key that this scene's physics does not read, and the setting that makes it idle.
struct IdleKey {
  GivenKey given;
  std::string why;  // e.g. "plates.drive = displacement"
};

struct SceneConfig {
  std::string name;
  GeometryParams geometry;
  CapsuleParams capsule;
  LatticeParams lattice;
  FluidParams fluid;
  ShellParams shell;
  RepulsionParams repulsion;
  CouplingParams coupling;
  PlateParams plates;
  SettleParams settle;
  IntegratorParams integrator;
  RunParams run;
  OutputParams output;
  std::string resolved_ini;     // every key with its resolved value
  std::vector<GivenKey> given;  // the keys the source set, in key order (all of them for a run file's config)

  double support_radius() const { return fluid.support_ratio * lattice.spacing; }              // m, h
  double sigma() const { return repulsion.sigma_ratio * lattice.spacing; }                     // m
  double kinematic_viscosity() const { return fluid.dynamic_viscosity / fluid.rest_density; }  // m^2/s
  double alpha() const;                                                                        // -, Eq. 5 unless set
  // m, height of the body between the plates: the capsule's outer diameter or the box side.
  double body_extent() const {
    return geometry.kind == Geometry::FluidBox ? geometry.box_side : capsule.outer_diameter;
  }
};

// Reads every key (so the reader also documents them) and validates.
SceneConfig load_scene_config(ConfigSource& source);
SceneConfig load_scene_file(const std::string& path, const std::vector<std::string>& overrides);
// The given keys that this scene's physics does not read (a mode that leaves them out: no fluid,
// the other plate drive or timestep, ...), in key order. Every other key is read by the run.
std::vector<IdleKey> idle_keys(const SceneConfig& config);
// Markdown reference of every key: unit, default, allowed values, meaning.
std::string config_reference_markdown();

// Eq. 13: kb = 6 E t0 / (3 n sqrt(3)), N/m.
double spring_constant_from_modulus(double youngs_modulus, double thickness, int layers);

}  // namespace capsim
