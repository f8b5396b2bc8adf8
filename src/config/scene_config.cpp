#include "config/scene_config.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "common/error.hpp"

namespace capsim {

double spring_constant_from_modulus(double youngs_modulus, double thickness, int layers) {
  return 6.0 * youngs_modulus * thickness / (3.0 * layers * std::sqrt(3.0));
}

double ShellParams::kb() const { return spring_constant ? *spring_constant : kValidationSpringConstant; }

double SceneConfig::alpha() const {
  if (fluid.alpha) return *fluid.alpha;
  return 8.0 * kinematic_viscosity() / (support_radius() * fluid.sound_speed);
}

namespace {

void read_geometry(KeyReader& r, SceneConfig& c) {
  c.geometry.kind =
      r.choice("scene.geometry", c.geometry.kind, {{"capsule", Geometry::Capsule}, {"fluid_box", Geometry::FluidBox}},
               "capsule: the paper's liquid-filled shell; fluid_box: a cube of SPH fluid between the "
               "plates, no shell (the benchmark of the fluid alone).");
  c.geometry.box_side = r.number("fluid_box.side", c.geometry.box_side, "m", Range::positive(),
                                 "Edge of the fluid cube (scene.geometry = fluid_box); (side / dL + 1)^3 particles.");
  c.capsule.outer_diameter = r.number("capsule.outer_diameter", c.capsule.outer_diameter, "m", Range::positive(),
                                      "Outer diameter of the shell (paper: 31 um).");
  c.capsule.inner_diameter = r.number("capsule.inner_diameter", c.capsule.inner_diameter, "m", Range::positive(),
                                      "Inner diameter of the shell = diameter of the liquid core (paper: 26 um).");
  c.lattice.spacing = r.number("lattice.spacing", c.lattice.spacing, "m", Range::positive(),
                               "Simple-cubic lattice spacing dL of shell and fluid sites (shell.lattice = "
                               "sphere_quad: of the fluid, and the shell meshes' mean edge). The default puts the "
                               "shell and fluid counts within 6 % of the paper's 5604 and 5731 (paper/DEVIATIONS.md).");
}

void read_fluid(KeyReader& r, SceneConfig& c) {
  auto& f = c.fluid;
  f.enabled = r.boolean("fluid.enabled", f.enabled,
                        "Fill the core with SPH fluid; false gives the empty shell "
                        "(no SPH work at all).");
  f.rest_density =
      r.number("fluid.rest_density", f.rest_density, "kg/m^3", Range::positive(), "Reference density rho0.");
  f.sound_speed = r.number("fluid.sound_speed", f.sound_speed, "m/s", Range::positive(),
                           "Reference speed of sound c0 of the Tait EOS (B = c0^2 rho0 / 7).");
  f.dynamic_viscosity = r.number("fluid.dynamic_viscosity", f.dynamic_viscosity, "Pa s", Range::non_negative(),
                                 "Dynamic viscosity mu (not kinematic); the kinematic viscosity is nu = mu / rho0.");
  f.viscosity_law = r.choice<ViscosityLaw>(
      "fluid.viscosity_law", f.viscosity_law,
      {{"artificial", ViscosityLaw::Artificial}, {"morris", ViscosityLaw::Morris}},
      "How the viscosity acts between fluid particles and, with coupling.no_slip, between the fluid and the "
      "virtual particles: artificial, Monaghan's viscosity of Eq. 4 (approaching pairs only, alpha = 8 nu / (h c0) "
      "by Eq. 5 unless fluid.alpha is set); morris, Morris et al.'s (1997) laminar viscosity with "
      "fluid.dynamic_viscosity, a force along the relative velocity of every pair, guard fluid.viscosity_b h^2 "
      "(paper/DEVIATIONS.md D69).");
  f.support_ratio = r.number("fluid.support_ratio", f.support_ratio, "1 (ratio to lattice.spacing)", Range::positive(),
                             "Kernel support radius h / dL (LAMMPS semantics: W = 0 for r >= h).");
  f.viscosity_b =
      r.number("fluid.viscosity_b", f.viscosity_b, "1", Range::positive(), "b of Eq. 4 (singularity guard).");
  f.alpha = r.optional_number("fluid.alpha", "1", Range::non_negative(), "8 nu / (h c0) (Eq. 5)",
                              "Artificial viscosity alpha of Eq. 4.");
  f.particle_mass =
      r.optional_number("fluid.particle_mass", "kg", Range::positive(), "the mass that gives rho0 in the bulk lattice",
                        "Mass of an SPH particle. A larger mass (the paper's Table 1 gives "
                        "2.7e-15 kg) starts the core compressed (DEVIATIONS.md D2).");
  f.kernel =
      r.choice<SphKernel>("fluid.kernel", f.kernel, {{"lucy", SphKernel::Lucy}, {"wendland_c2", SphKernel::WendlandC2}},
                          "Smoothing kernel of the SPH forces and the virtual particles: Lucy (the paper's, "
                          "as LAMMPS), or Wendland C2 (no pairing instability; for a wider support, "
                          "fluid.support_ratio > 1.1).");
  f.density_kernel = r.choice<SphKernel>(
      "fluid.density_kernel", f.kernel,
      {{"lucy", SphKernel::Lucy}, {"wendland_c2", SphKernel::WendlandC2}, {"quadric", SphKernel::Quadric}},
      "Kernel of the density sum; unset: fluid.kernel. quadric is the kernel of LAMMPS's sph/rhosum (for runs "
      "compared with LAMMPS; the forces keep fluid.kernel).");
}

void read_shell(KeyReader& r, SceneConfig& c) {
  auto& s = c.shell;
  s.lattice = r.choice<ShellLattice>(
      "shell.lattice", s.lattice, {{"cubic", ShellLattice::Cubic}, {"sphere_quad", ShellLattice::SphereQuad}},
      "cubic: shell sites cut from the simple-cubic lattice (R_in <= |x| <= R_out), bonded to nearest and "
      "next-nearest lattice neighbours; sphere_quad: shell.layers concentric spheres evenly spaced from R_in to "
      "R_out, each a cube-sphere quad mesh (equal-angle, its edge about lattice.spacing), bonded along quad edges "
      "and diagonals and to the same node and its edge neighbours on the adjacent layers, each bond's r0 its "
      "initial length (paper/DEVIATIONS.md D63; the fluid stays cubic).");
  s.layers = static_cast<int>(r.integer("shell.layers", s.layers, 1, 100, "1",
                                        "Number of shell layers n used in Eq. 13; with shell.lattice = sphere_quad "
                                        "also the number of particle layers across the shell."));
  s.spring_constant =
      r.optional_number("shell.spring_constant", "N/m", Range::positive(),
                        format_number(ShellParams::kValidationSpringConstant) + " unless youngs_modulus is set",
                        "Spring constant kb of U = kb (r - r0)^2 (force 2 kb (r - r0)).");
  s.youngs_modulus = r.optional_number("shell.youngs_modulus", "Pa", Range::positive(), "unset",
                                       "Young's modulus E; kb = 6 E t0 / (3 n sqrt 3) (Eq. 13).");
  s.break_ratio = r.number("shell.break_ratio", s.break_ratio, "1", Range::above(1.0),
                           "A bond breaks for good when its length exceeds break_ratio x its own r0.");
  s.particle_mass =
      r.number("shell.particle_mass", s.particle_mass, "kg", Range::positive(), "Mass of a shell particle.");
  s.damping_ratio = r.number("shell.damping_ratio", s.damping_ratio, "1", Range::non_negative(),
                             "Dashpot along each bond as a fraction of one bond's critical damping "
                             "(not in the paper; 0 = undamped as the paper).");
  s.next_nearest_bonds = r.boolean("shell.next_nearest_bonds", s.next_nearest_bonds,
                                   "Bond next-nearest (sqrt 2 dL) shell neighbours as well as nearest ones.");
  s.bond_law = r.choice<BondLaw>(
      "shell.bond_law", s.bond_law, {{"harmonic", BondLaw::Harmonic}, {"bilinear", BondLaw::Bilinear}},
      "Force law of a bond: harmonic (Eq. 8), or bilinear: harmonic up to soften_ratio x r0, "
      "then a tension falling linearly to zero at break_ratio x r0 (a softening, tougher "
      "shell; no force jump when the bond breaks).");
  s.soften_ratio = r.optional_number("shell.soften_ratio", "1", Range::above(1.0), "unset (needed by bilinear)",
                                     "Bilinear law: the stretch r / r0 at which a bond starts to soften; "
                                     "1 < soften_ratio < break_ratio.");
  if (s.bond_law == BondLaw::Bilinear && !s.soften_ratio)
    r.inconsistent("shell.soften_ratio", "shell.bond_law", "a value when shell.bond_law = bilinear");
  if (s.bond_law == BondLaw::Bilinear && !(*s.soften_ratio < s.break_ratio))
    r.inconsistent("shell.soften_ratio", "shell.break_ratio", "soften_ratio < break_ratio");
  s.break_length = r.choice<BreakLength>(
      "shell.break_length", s.break_length, {{"own_r0", BreakLength::OwnLength}, {"bond_type", BreakLength::BondType}},
      "What shell.break_ratio multiplies: own_r0, each bond's own rest length; bond_type, one length per "
      "bond type (nearest: lattice axis neighbours, quad edges and radial pairs; next-nearest: face and "
      "quad diagonals, cross pairs between layers), break_ratio x the mean r0 of the type, as LAMMPS's "
      "fix bond/break takes one absolute breaking length per bond type.");
  s.breakable_bonds = r.choice<BreakableBonds>(
      "shell.breakable_bonds", s.breakable_bonds, {{"all", BreakableBonds::All}, {"nearest", BreakableBonds::Nearest}},
      "Which bonds can break: all, or nearest only (the next-nearest bonds never break).");
  const bool own_breaking = s.break_length == BreakLength::OwnLength && s.breakable_bonds == BreakableBonds::All;
  if (s.bond_law == BondLaw::Bilinear && !own_breaking)
    r.inconsistent("shell.bond_law", "shell.break_length",
                   "shell.break_length = own_r0 and shell.breakable_bonds = all: the bilinear law reaches zero "
                   "force at break_ratio x the bond's own r0");
  if (s.bond_law == BondLaw::Harmonic && s.soften_ratio)
    r.inconsistent("shell.soften_ratio", "shell.bond_law", "no value: only shell.bond_law = bilinear uses it");
}

void read_repulsion(KeyReader& r, SceneConfig& c) {
  auto& p = c.repulsion;
  p.epsilon = r.number("repulsion.epsilon", p.epsilon, "J", Range::positive(),
                       "epsilon of Eq. 12. 0 is refused: the repulsion is the only contact of the plates with the "
                       "capsule, which they would pass through.");
  p.sigma_ratio = r.number("repulsion.sigma_ratio", p.sigma_ratio, "1 (ratio to lattice.spacing)", Range::positive(),
                           "Repulsion radius sigma / dL; the force is zero for r >= sigma.");
  p.exponent_a = r.number("repulsion.exponent_a", p.exponent_a, "1", Range::positive(), "Exponent a of Eq. 12.");
  p.exponent_b =
      r.number("repulsion.exponent_b", p.exponent_b, "1", Range::non_negative(), "Exponent b of Eq. 12 (a > b).");
  p.shift_force = r.boolean("repulsion.shift_force", p.shift_force,
                            "Not the paper: subtract the force at sigma, eps (a - b) / sigma [N], from Eq. 12's "
                            "force (energy E + (r - sigma) F(sigma)), so that force and energy are continuous at "
                            "sigma; false: Eq. 12 as printed, whose force jumps by eps (a - b) / sigma there "
                            "(DEVIATIONS.md D6).");
  c.coupling.virtual_particles =
      r.boolean("coupling.virtual_particles", c.coupling.virtual_particles,
                "Shell and plate particles within h of a fluid particle act as virtual fluid particles: they count in "
                "its density and take the pressure force P_i/rho_i^2 (energy-consistent, DEVIATIONS.md D8); false: "
                "the fluid meets the solid through Eq. 12 alone, as a LAMMPS export runs it.");
  c.coupling.no_slip = r.boolean("coupling.no_slip", c.coupling.no_slip,
                                 "The virtual particles also carry the artificial viscosity with the solid's "
                                 "velocity (no slip); false: free slip. No effect without virtual particles.");
}

void read_plates(KeyReader& r, SceneConfig& c) {
  auto& p = c.plates;
  p.model =
      r.choice<PlateModel>("plates.model", p.model, {{"particles", PlateModel::Particles}, {"wall", PlateModel::Wall}},
                           "Plates as particle layers (as the paper) or as analytic walls (Eq. 12 at "
                           "the normal distance; no plate particles, cheaper; the work on the capsule "
                           "agrees within 15 %, tests/plates_test.cpp).");
  p.drive = r.choice<PlateDrive>("plates.drive", p.drive,
                                 {{"displacement", PlateDrive::Displacement}, {"force", PlateDrive::Force}},
                                 "Upper plate at constant speed, or a rigid body under a force ramp.");
  p.speed = r.number("plates.speed", p.speed, "m/s", Range::positive(), "Upper plate speed (displacement drive).");
  p.mass = r.number("plates.mass", p.mass, "kg", Range::positive(), "Upper plate mass (force drive).");
  p.force_rate = r.number("plates.force_rate", p.force_rate, "N/s", Range::positive(),
                          "Applied downward force on the upper plate grows as force_rate x t (force drive).");
  p.max_force = r.optional_number("plates.max_force", "N", Range::positive(), "unset (no cap)",
                                  "Force drive: the applied force stops growing at this value.");
  p.damping_time = r.number("plates.damping_time", p.damping_time, "s", Range::non_negative(),
                            "Force drive: plate velocity relaxes to zero with this time (0: undamped).");
  p.width = r.number("plates.width", p.width, "m", Range::positive(), "Side of the square particle plates.");
  p.layers = static_cast<int>(r.integer("plates.layers", p.layers, 1, 10, "1", "Particle layers per plate."));
  p.clearance = r.number("plates.clearance", p.clearance, "m", Range::non_negative(),
                         "Initial gap between the upper plate and contact with the shell.");
  c.settle.gravity = r.number("settle.gravity", c.settle.gravity, "m/s^2", Range::non_negative(),
                              "Gravity along -z (settling and compression).");
  c.settle.duration = r.number("settle.duration", c.settle.duration, "s", Range::non_negative(),
                               "Settling time before the upper plate starts to move.");
}

void read_integrator(KeyReader& r, SceneConfig& c) {
  auto& i = c.integrator;
  i.mode = r.choice<TimestepMode>("integrator.timestep", i.mode,
                                  {{"fixed", TimestepMode::Fixed}, {"adaptive", TimestepMode::Adaptive}},
                                  "Fixed dt, or dt = safety x the tightest stability limit of the active terms.");
  i.dt = r.number("integrator.dt", i.dt, "s", Range::positive(), "Fixed timestep (paper: 1e-10 s).");
  i.safety = r.number("integrator.safety", i.safety, "1", Range::half_open(0.0, 1.0),
                      "Adaptive dt as a fraction of the stability limit.");
  i.dt_max = r.number("integrator.dt_max", i.dt_max, "s", Range::positive(), "Upper bound of the adaptive dt.");
  i.dt_min = r.number("integrator.dt_min", i.dt_min, "s", Range::positive(),
                      "An adaptive dt below this stops the run as a blow-up.");
  i.skin_ratio = r.number("integrator.skin_ratio", i.skin_ratio, "1 (ratio to lattice.spacing)", Range::positive(),
                          "Verlet-list skin / dL; lists are rebuilt when a particle has moved half of it.");
  i.max_speed = r.number("integrator.max_speed", i.max_speed, "m/s", Range::positive(),
                         "Blow-up guard: a particle faster than this stops the run with a diagnostic.");
  i.max_step_travel =
      r.number("integrator.max_step_travel", i.max_step_travel, "1 (ratio to lattice.spacing)", Range::positive(),
               "Blow-up guard: a particle that moves more than this x lattice.spacing in one step "
               "stops the run with a diagnostic (the step no longer resolves its motion).");
  i.respa = static_cast<int>(r.integer(
      "integrator.respa", i.respa, 1, 1000, "1 (fast steps per slow step)",
      "Multiple time stepping (r-RESPA): the slow forces (density, SPH pressure and viscosity, the coupling's "
      "virtual particles, gravity) are evaluated every this many fast steps and applied as half kicks of this x dt; "
      "the fast ones (bonds, repulsion, the coupling's contact, plates) every step. Adaptive dt: the fast class "
      "bounds dt, the slow class bounds this x dt. 1: velocity Verlet, every force every step."));
}

void read_run_output(KeyReader& r, SceneConfig& c) {
  c.run.end_displacement = r.number("run.end_displacement", c.run.end_displacement, "1", Range::half_open(0.0, 1.0),
                                    "Stop when the plate travel since contact reaches this fraction of H0.");
  c.run.max_time = r.number("run.max_time", c.run.max_time, "s", Range::positive(), "Simulated time limit.");
  c.run.max_steps = r.integer("run.max_steps", c.run.max_steps, 0, 1000000000000L, "1", "Step limit (0: none).");
  c.run.domain_factor = r.number("run.domain_factor", c.run.domain_factor, "1", Range::above(1.0),
                                 "Particles farther than domain_factor x R_out from the capsule centre "
                                 "(laterally) leave the simulation and count as released.");
  c.output.frame_interval = r.number("output.frame_interval", c.output.frame_interval, "s", Range::positive(),
                                     "Simulated time between particle frames in run.h5.");
  c.output.observable_interval = r.number("output.observable_interval", c.output.observable_interval, "s",
                                          Range::positive(), "Simulated time between rows of observables.");
  c.output.checkpoint_interval = r.optional_number(
      "output.checkpoint_interval", "s", Range::non_negative(), "output.frame_interval (one per frame)",
      "Simulated time between checkpoints (OUTDIR/checkpoint.h5, which `capsim run --restart OUTDIR` "
      "continues from); 0: none.");
}

void check_consistency(const KeyReader& r, const SceneConfig& c) {
  if (c.capsule.inner_diameter >= c.capsule.outer_diameter)
    r.inconsistent("capsule.inner_diameter", "capsule.outer_diameter", "inner_diameter < outer_diameter");
  if (c.lattice.spacing > c.capsule.thickness())
    r.inconsistent("lattice.spacing", "capsule.inner_diameter",
                   "a spacing no larger than the shell thickness (outer - inner) / 2");
  if (c.repulsion.exponent_a <= c.repulsion.exponent_b)
    r.inconsistent("repulsion.exponent_a", "repulsion.exponent_b", "exponent_a > exponent_b (Eq. 12 repulsive)");
  if (c.shell.spring_constant && c.shell.youngs_modulus)
    r.inconsistent("shell.spring_constant", "shell.youngs_modulus", "only one of the two");
  const bool box = c.geometry.kind == Geometry::FluidBox;
  if (c.plates.model == PlateModel::Particles && c.plates.width < c.body_extent())
    r.inconsistent("plates.width", box ? "fluid_box.side" : "capsule.outer_diameter",
                   "plates at least as wide as the capsule or box");
  if (box && !c.fluid.enabled) r.inconsistent("scene.geometry", "fluid.enabled", "fluid.enabled = true for fluid_box");
  if (c.output.observable_interval > c.output.frame_interval)
    r.inconsistent("output.observable_interval", "output.frame_interval", "observable_interval <= frame_interval");
  if (c.integrator.mode == TimestepMode::Adaptive && c.integrator.dt_min >= c.integrator.dt_max)
    r.inconsistent("integrator.dt_min", "integrator.dt_max", "dt_min < dt_max");
  if (c.plates.drive == PlateDrive::Displacement &&
      !(c.settle.duration + c.plates.clearance / c.plates.speed < c.run.max_time))
    r.inconsistent("plates.clearance", "run.max_time",
                   "a plate that reaches the capsule within the run: settle.duration + clearance / plates.speed "
                   "< run.max_time");
  if (c.run.domain_factor * c.body_extent() < c.plates.width && c.plates.model == PlateModel::Particles)
    r.inconsistent("run.domain_factor", "plates.width",
                   "a domain (domain_factor x outer diameter) wider than the plates");
}

SceneConfig read_all(KeyReader& r, const std::string& name) {
  SceneConfig c;
  c.name = name;
  read_geometry(r, c);
  read_fluid(r, c);
  read_shell(r, c);
  read_repulsion(r, c);
  read_plates(r, c);
  read_integrator(r, c);
  read_run_output(r, c);
  return c;
}

// The sections of the keys a scene accepts, in the order of docs/config.md.
const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> sections = [] {
    ConfigSource empty = ConfigSource::empty();
    KeyReader r(empty);
    read_all(r, "");
    std::vector<std::string> out;
    for (const auto& spec : r.specs()) {
      const std::string sec = spec.key.substr(0, spec.key.find('.'));
      if (std::find(out.begin(), out.end(), sec) == out.end()) out.push_back(sec);
    }
    return out;
  }();
  return sections;
}

// A text (a scene file) must be a capsim scene: each [section] known, and at
// least one of them, so that a file of something else never runs as the defaults.
void check_sections(const ConfigSource& source) {
  if (!source.has_text()) return;
  const auto& known = known_sections();
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "[" : ", [") + k + "]";
  for (const auto& sec : source.sections())
    if (std::find(known.begin(), known.end(), sec.name) == known.end())
      throw Error(source.name() + ":" + std::to_string(sec.line) + ": unknown section [" + sec.name +
                  "]; a scene has " + list + " (docs/config.md)");
  if (source.sections().empty())
    throw Error(source.name() + ": not a capsim scene file: no [section] (expected " + list +
                "; docs/config.md); for the built-in defaults give --defaults instead of a file");
}

}  // namespace

SceneConfig load_scene_config(ConfigSource& source) {
  check_sections(source);
  KeyReader r(source);
  SceneConfig c = read_all(r, source.name());
  r.reject_unknown_keys();
  check_consistency(r, c);
  if (c.shell.youngs_modulus)
    c.shell.spring_constant =
        spring_constant_from_modulus(*c.shell.youngs_modulus, c.capsule.thickness(), c.shell.layers);
  c.resolved_ini = r.resolved_ini();
  for (const auto& [key, e] : source.entries()) c.given.push_back({key, e.value, e.origin});
  return c;
}

std::vector<IdleKey> idle_keys(const SceneConfig& c) {
  // key (or "section." for a whole section) -> why it is idle; the first rule that names a key wins.
  std::vector<std::pair<std::string, std::string>> rules;
  auto idle = [&](bool when, std::initializer_list<const char*> keys, const std::string& why) {
    if (when)
      for (const char* k : keys) rules.emplace_back(k, why);
  };
  const bool fluid = c.fluid.enabled;
  idle(!fluid,
       {"fluid.rest_density", "fluid.sound_speed", "fluid.dynamic_viscosity", "fluid.support_ratio",
        "fluid.viscosity_b", "fluid.alpha", "fluid.particle_mass", "fluid.kernel", "fluid.density_kernel",
        "fluid.viscosity_law", "coupling.virtual_particles", "coupling.no_slip"},
       "fluid.enabled = false");
  idle(fluid && !c.coupling.virtual_particles, {"coupling.no_slip"}, "coupling.virtual_particles = false");
  const bool morris = c.fluid.viscosity_law == ViscosityLaw::Morris;
  idle(fluid && morris, {"fluid.alpha"}, "fluid.viscosity_law = morris: no artificial viscosity");
  idle(fluid && !morris && c.fluid.alpha.has_value(), {"fluid.dynamic_viscosity"},
       "fluid.alpha is set: the viscosity enters through alpha only");
  idle(c.geometry.kind == Geometry::Capsule, {"fluid_box.side"}, "scene.geometry = capsule");
  idle(!c.shell.youngs_modulus && c.shell.lattice == ShellLattice::Cubic, {"shell.layers"},
       "shell.youngs_modulus unset and shell.lattice = cubic: the layers enter Eq. 13 only");
  idle(c.plates.drive == PlateDrive::Displacement,
       {"plates.mass", "plates.force_rate", "plates.max_force", "plates.damping_time"}, "plates.drive = displacement");
  idle(c.plates.drive == PlateDrive::Force, {"plates.speed"}, "plates.drive = force");
  idle(c.plates.model == PlateModel::Wall, {"plates.width"}, "plates.model = wall: no plate particles");
  idle(c.integrator.mode == TimestepMode::Fixed, {"integrator.safety", "integrator.dt_max", "integrator.dt_min"},
       "integrator.timestep = fixed");
  idle(c.integrator.mode == TimestepMode::Adaptive, {"integrator.dt"}, "integrator.timestep = adaptive");
  std::vector<IdleKey> out;
  for (const GivenKey& g : c.given)
    for (const auto& [key, why] : rules)
      if (g.key == key) {
        out.push_back({g, why});
        break;
      }
  return out;
}

SceneConfig load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigSource source = path.empty() ? ConfigSource::empty() : ConfigSource::from_file(path);
  for (const auto& o : overrides) source.apply_override(o);
  return load_scene_config(source);
}

namespace {
// A Markdown table cell: a literal '|' (the choices "a | b") would end the cell.
std::string table_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}
}  // namespace

std::string config_reference_markdown() {
  ConfigSource empty = ConfigSource::empty();
  KeyReader r(empty);
  read_all(r, "");
  std::ostringstream out;
  out << "# Scene file reference\n\n"
      << "Generated by `capsim config-doc` from the code that reads the keys; do not edit by hand.\n"
      << "A scene file is INI: `[section]` headers, `key = value` lines, `#` comments. Any key can be\n"
      << "overridden on the command line with `--set section.key=value`. Unknown keys, values of the\n"
      << "wrong type or out of range, and inconsistent combinations are errors naming file, line,\n"
      << "value and what was expected; nothing is clamped. All units are SI.\n\n"
      << "What is not a scene, and other input decisions:\n\n"
      << "- A scene argument must be a text file with at least one known `[section]`: a directory, an empty\n"
      << "  file, binary content (a NUL or other control byte, invalid UTF-8), an unknown `[section]` or a line\n"
      << "  that is neither `[section]` nor `key = value` is an error naming the file (and line). The\n"
      << "  built-in defaults are used only when asked for: `--defaults` instead of a scene file.\n"
      << "- A scene file is a regular file of at most 16 MiB (a symbolic link to one is followed): a device\n"
      << "  (`/dev/null`, `/dev/zero`), a FIFO or a larger file is refused at once, before it is read.\n"
      << "- A key given twice, in a file or as `--set` twice, is an error: a repeat is a slip, and \"the\n"
      << "  last one wins\" would silently run another experiment. `--set` overrides a key of the file.\n"
      << "- Numbers must be finite and normal: `nan`, `inf`, values that overflow (`1e400`) or underflow\n"
      << "  to a denormal or zero (`1e-320`, `1e-400`) are errors; `-0` is 0 (accepted where 0 is allowed).\n"
      << "- A displacement-driven plate that cannot reach the capsule within `run.max_time`\n"
      << "  (`settle.duration + plates.clearance / plates.speed >= run.max_time`) is an error: the run would\n"
      << "  end intact with zero force, a non-result that reads like a result.\n"
      << "- A `--set` of a key that the scene's physics does not use (e.g. `plates.mass` under\n"
      << "  `plates.drive = displacement`, a fluid key under `fluid.enabled = false`) is a warning, and an error\n"
      << "  with `--strict` (paper/DEVIATIONS.md D65); `capsim check` lists such keys of the scene file too.\n"
      << "- `repulsion.epsilon = 0` is an error, not a warning: Eq. 12 is the only contact of the plates\n"
      << "  with the capsule, so the plates would pass through it.\n"
      << "- Before anything is allocated, the scene's lattice sites, particles, bonds and memory are estimated\n"
      << "  (400 B per particle, 64 B per bond, 64 MB fixed; docs/performance.md measured 216-279 B per\n"
      << "  particle) and a scene that does not fit in the memory available (MemAvailable) is refused.\n\n"
      << "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& s : r.specs())
    out << "| `" << s.key << "` | " << table_cell(s.unit) << " | " << table_cell(s.default_text) << " | "
        << table_cell(s.expected) << " | " << table_cell(s.meaning) << " |\n";
  return out.str();
}

}  // namespace capsim
