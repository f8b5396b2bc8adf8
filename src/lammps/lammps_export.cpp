#include "lammps/lammps_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <new>
#include <set>
#include <utility>

#include "common/error.hpp"
#include "io/durable_file.hpp"
#include "scene/scene.hpp"
#include "terms/term_registry.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;

// One bond type per distinct (rest length, break reference), in increasing r0; a type's r0 is its bonds' rest
// length bit for bit, and its breaking length break_ratio x their break reference (scene/break_reference.hpp:
// r0 itself unless a breaking rule replaced it; infinite for bonds that never break).
// The cubic lattice has two (1.6e-6 and 2.262741699796952e-6 at dL = 1.6 um: all its nearest bonds are the
// same double, and all its diagonals); the sphere_quad shell, whose bonds each have their own r0, has one
// per length its mesh symmetry leaves distinct (939 of its 38152 bonds at dL = 1.24 um). Grouping lengths
// that differ (by a key rounded to 1e-6, or their mean) will not do: it pre-stresses the LAMMPS shell at
// step 0, and the bottom shell particles, which sit exactly at sigma from the lower plate where Eq. 12
// jumps from 0 to eps (a - b) / sigma, then cross it a few steps in and take that force in LAMMPS but
// not in capsim.
using BondTypeKey = std::pair<double, double>;  // (r0, break reference), m

std::map<BondTypeKey, int> bond_types(const BondNetwork& bonds, std::vector<double>& r0_of_type,
                                      std::vector<double>& reference_of_type) {
  std::map<BondTypeKey, int> types;
  const double* reference = bonds.break_reference();
  for (std::size_t b = 0; b < bonds.size(); ++b) types.emplace(BondTypeKey{bonds.r0(b), reference[b]}, 0);
  int next = 1;
  for (auto& [key, type] : types) {
    type = next++;
    r0_of_type.push_back(key.first);
    reference_of_type.push_back(key.second);
  }
  return types;
}

// A FILE* into memory: the files are composed whole, then written durably together.
class MemoryFile {
 public:
  MemoryFile() : f_(open_memstream(&buf_, &size_)) {
    if (!f_) throw std::bad_alloc();
  }
  ~MemoryFile() {
    if (f_) std::fclose(f_);
    std::free(buf_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::FILE* get() const { return f_; }
  std::string text() {
    std::fflush(f_);
    return std::string(buf_, size_);
  }

 private:
  char* buf_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* f_;
};

std::string data_text(const Scene& s, const SceneConfig& c, const std::map<BondTypeKey, int>& types) {
  MemoryFile file;
  std::FILE* f = file.get();
  const ParticleSystem& p = s.particles;
  const double w = s.domain_half_width;
  std::fprintf(f,
               "LAMMPS data file written by capsim export-lammps (SI units)\n\n%zu atoms\n%zu bonds\n%d atom types\n"
               "%zu bond types\n\n%.16e %.16e xlo xhi\n%.16e %.16e ylo yhi\n%.16e %.16e zlo zhi\n\nMasses\n\n",
               p.size(), s.bonds.size(), p.fluid.size() > 0 ? 4 : 3, types.size(), -w, w, -w, w, s.domain_z_lo,
               s.domain_z_hi);
  std::fprintf(f, "1 %.16e\n2 %.16e\n3 %.16e\n", c.shell.particle_mass, c.shell.particle_mass, c.shell.particle_mass);
  if (p.fluid.size() > 0) std::fprintf(f, "4 %.16e\n", s.fluid_particle_mass);
  const bool sph = p.fluid.size() > 0;
  // atom_style bond: id mol type x y z; hybrid bond sph adds rho esph cv after the coordinates.
  std::fprintf(f, "\nAtoms # %s\n\n", sph ? "hybrid" : "bond");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if (sph)
      std::fprintf(f, "%zu %d %.16e %.16e %.16e 1 %.16e 0 1\n", i + 1, lammps_type(p.kind[i]), x.x(), x.y(), x.z(),
                   c.fluid.rest_density);
    else
      std::fprintf(f, "%zu 1 %d %.16e %.16e %.16e\n", i + 1, lammps_type(p.kind[i]), x.x(), x.y(), x.z());
  }
  std::fprintf(f, "\nBonds\n\n");
  for (std::size_t b = 0; b < s.bonds.size(); ++b)
    std::fprintf(f, "%zu %d %u %u\n", b + 1, types.at(BondTypeKey{s.bonds.r0(b), s.bonds.break_reference()[b]}),
                 s.bonds.i(b) + 1, s.bonds.j(b) + 1);
  return file.text();
}

// The scene's terms' parts of the export, merged: lines in term order; the header's phrases and the
// dropped physics fast terms first (the shell and its contacts), then slow (the fluid), each once.
struct TermsScript {
  LammpsScript script;
  std::vector<std::string> carried, dropped, refusals;
};

void add_once(std::vector<std::string>& to, const std::vector<std::string>& from) {
  for (const std::string& s : from)
    if (std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
}

TermsScript terms_script(const SceneTerms& terms, const LammpsContext& ctx) {
  TermsScript out;
  LammpsScript& all = out.script;
  std::vector<LammpsScript> parts;
  for (const auto& term : terms.terms) {
    LammpsScript part;
    term->add_lammps(ctx, part);
    for (const std::string& why : part.refusals) out.refusals.push_back(std::string(term->name()) + ": " + why);
    for (const LammpsPairStyle& st : part.pair_styles) {
      const bool known = std::any_of(all.pair_styles.begin(), all.pair_styles.end(), [&](const LammpsPairStyle& o) {
        return o.name == st.name && o.args == st.args && o.all_pairs == st.all_pairs;
      });
      if (!known) all.pair_styles.push_back(st);
    }
    all.pair_coeffs.insert(all.pair_coeffs.end(), part.pair_coeffs.begin(), part.pair_coeffs.end());
    all.bond_lines.insert(all.bond_lines.end(), part.bond_lines.begin(), part.bond_lines.end());
    all.ghost_cutoff = std::max(all.ghost_cutoff, part.ghost_cutoff);
    all.group_lines.insert(all.group_lines.end(), part.group_lines.begin(), part.group_lines.end());
    all.fix_lines.insert(all.fix_lines.end(), part.fix_lines.begin(), part.fix_lines.end());
    all.thermo_columns.insert(all.thermo_columns.end(), part.thermo_columns.begin(), part.thermo_columns.end());
    parts.push_back(std::move(part));
  }
  for (TimeClass c : {TimeClass::Fast, TimeClass::Slow})
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (terms.terms[k]->time_class() == c) {
        add_once(out.carried, parts[k].carried);
        add_once(out.dropped, parts[k].dropped);
      }
  return out;
}

// The pair styles and their coefficients. With one style its coefficient lines name none (and keep the
// double space of the export's first version, so that the files of today's scenes stay byte for byte).
void write_pair_styles(std::FILE* f, const LammpsScript& s) {
  if (s.pair_styles.empty()) return;
  const bool hybrid = s.pair_styles.size() > 1;
  std::string line = hybrid ? "pair_style hybrid/overlay" : "pair_style";
  for (const LammpsPairStyle& st : s.pair_styles) line += " " + st.name + (st.args.empty() ? "" : " " + st.args);
  std::fprintf(f, "%s\n", line.c_str());
  for (const LammpsPairStyle& st : s.pair_styles) {
    if (!st.all_pairs.empty())
      std::fprintf(f, "pair_coeff * * %s%s\n", hybrid ? (st.name + " ").c_str() : "", st.all_pairs.c_str());
    for (const LammpsPairCoeff& pc : s.pair_coeffs)
      if (pc.style == st.name)
        std::fprintf(f, "pair_coeff %s %s %s\n", pc.types.c_str(), hybrid ? pc.style.c_str() : "", pc.coeffs.c_str());
  }
  std::fprintf(f, "pair_modify shift no\n");
}

// What the export itself (not a term) does not carry.
std::vector<std::string> exporter_dropped(const SceneConfig& c) {
  std::vector<std::string> d;
  if (c.integrator.mode == TimestepMode::Adaptive)
    d.emplace_back("the adaptive timestep: LAMMPS runs the fixed integrator.dt");
  return d;
}

// The keys whose values the exported files carry (conditions: the value LAMMPS runs as capsim does).
// Every other key a scene sets is listed as dropped, so a new key is reported until the export carries it.
std::set<std::string> carried_keys(const SceneConfig& c, bool sph) {
  std::set<std::string> k{"scene.geometry",         "capsule.outer_diameter",
                          "capsule.inner_diameter", "lattice.spacing",
                          "fluid.enabled",          "shell.spring_constant",
                          "shell.youngs_modulus",   "shell.break_ratio",
                          "shell.particle_mass",    "shell.next_nearest_bonds",
                          "shell.bond_law",         "shell.damping_ratio",
                          "repulsion.epsilon",      "repulsion.sigma_ratio",
                          "repulsion.exponent_a",   "repulsion.exponent_b",
                          "plates.model",           "plates.drive",
                          "plates.speed",           "plates.width",
                          "plates.layers",          "plates.clearance",
                          "integrator.dt",          "integrator.skin_ratio",
                          "run.end_displacement",   "run.domain_factor"};
  if (c.geometry.kind == Geometry::FluidBox) k.insert("fluid_box.side");
  if (c.shell.youngs_modulus || c.shell.lattice == ShellLattice::SphereQuad) k.insert("shell.layers");
  for (const char* key : {"shell.lattice", "shell.break_length", "shell.breakable_bonds"}) k.insert(key);
  if (!c.repulsion.shift_force) k.insert("repulsion.shift_force");
  if (c.integrator.mode == TimestepMode::Fixed) k.insert("integrator.timestep");
  if (sph) {
    for (const char* key : {"fluid.rest_density", "fluid.sound_speed", "fluid.support_ratio", "fluid.particle_mass",
                            "fluid.kernel", "fluid.viscosity_law"})
      k.insert(key);
    // Artificial: sph/taitwater's alpha and its b = 0.01; morris: sph/taitwater/morris's mu, no guard.
    const bool morris = c.fluid.viscosity_law == ViscosityLaw::Morris;
    if (!morris) k.insert("fluid.alpha");
    if (morris || !c.fluid.alpha) k.insert("fluid.dynamic_viscosity");
    if (c.fluid.density_kernel == SphKernel::Quadric) k.insert("fluid.density_kernel");
    if (!morris && c.fluid.viscosity_b == 0.01) k.insert("fluid.viscosity_b");
    if (!c.coupling.virtual_particles) k.insert("coupling.virtual_particles");
  }
  return k;
}

// Why the export does not carry a key (the physics it stands for), for the keys it never carries.
std::string not_carried_because(const std::string& key) {
  static const std::map<std::string, std::string> why{
      {"settle.gravity", "gravity: the exported run has none"},
      {"settle.duration", "settling: the exported plate moves from step 0"},
      {"integrator.timestep", "the adaptive timestep: LAMMPS runs the fixed integrator.dt"},
      {"integrator.safety", "the adaptive timestep"},
      {"integrator.dt_max", "the adaptive timestep"},
      {"integrator.dt_min", "the adaptive timestep"},
      {"integrator.max_speed", "capsim's blow-up guard"},
      {"integrator.max_step_travel", "capsim's blow-up guard"},
      {"integrator.respa", "capsim's multiple time stepping: the exported run applies every force every step"},
      {"run.max_time", "the LAMMPS run's length is -var steps (default: to run.end_displacement)"},
      {"run.max_steps", "the LAMMPS run's length is -var steps (default: to run.end_displacement)"},
      {"coupling.virtual_particles", "capsim's virtual particles"},
      {"coupling.no_slip", "capsim's virtual particles"},
      {"fluid.density_kernel", "sph/rhosum sums with the quadric kernel"},
      {"fluid.viscosity_b",
       "sph/taitwater's artificial viscosity has b = 0.01, sph/taitwater/morris's viscosity no guard"},
      {"repulsion.shift_force", "lj/cut and mie/cut keep Eq. 12's force jump"}};
  if (const auto it = why.find(key); it != why.end()) return it->second;
  if (key.rfind("output.", 0) == 0) return "capsim's output files (LAMMPS prints thermo)";
  return "not carried by the export";
}

// "key = value (origin): why" of every key the scene sets that the exported files do not carry.
std::vector<std::string> dropped_keys(const SceneConfig& c, bool sph) {
  const std::set<std::string> carried = carried_keys(c, sph);
  std::map<std::string, std::string> idle;
  for (const IdleKey& k : idle_keys(c)) idle[k.given.key] = k.why;
  std::vector<std::string> out;
  for (const GivenKey& g : c.given) {
    if (carried.count(g.key)) continue;
    const auto it = idle.find(g.key);
    const std::string why =
        it != idle.end() ? "not used by this scene's physics (" + it->second + ")" : not_carried_because(g.key);
    out.push_back(g.key + " = " + g.value + " (" + g.origin + "): " + why);
  }
  return out;
}

std::string input_text(const SceneConfig& c, const Scene& s, const std::string& path, const std::string& data_name,
                       const TermsScript& terms, const std::vector<std::string>& dropped_keys, long steps) {
  MemoryFile file;
  std::FILE* f = file.get();
  const bool sph = s.particles.fluid.size() > 0;
  const LammpsScript& t = terms.script;
  std::fprintf(f, "# capsim export-lammps: %s\n# Run: lmp -in %s [-var steps N] [-var thermo_every N]\n",
               c.name.c_str(), fs::path(path).filename().c_str());
  std::string carried;
  for (const std::string& phrase : terms.carried) carried += phrase + ", ";
  std::fprintf(f, "# Carried: %sfixed dt, plate at constant speed.\n", carried.c_str());
  std::vector<std::string> dropped = terms.dropped;
  add_once(dropped, exporter_dropped(c));
  if (dropped.empty()) std::fprintf(f, "# Dropped: nothing this scene uses.\n");
  for (const std::string& d : dropped) std::fprintf(f, "# Dropped: %s.\n", d.c_str());
  // Every key the scene sets is carried or listed here (the same list goes to stderr).
  if (dropped_keys.empty()) std::fprintf(f, "# Dropped keys: none (every key the scene sets is carried).\n");
  for (const std::string& k : dropped_keys) std::fprintf(f, "# Dropped key: %s.\n", k.c_str());
  std::fprintf(f, "units si\ndimension 3\nboundary f f f\natom_style %s\n", sph ? "hybrid bond sph" : "bond");
  std::fprintf(f, "atom_modify map array\nread_data %s\nvariable steps index %ld\n", data_name.c_str(), steps);
  write_pair_styles(f, t);
  for (const std::string& line : t.bond_lines) std::fprintf(f, "%s\n", line.c_str());
  const double skin = c.integrator.skin_ratio * c.lattice.spacing;
  std::fprintf(f, "neighbor %.16e bin\nneigh_modify every 1 delay 0 check yes\n", skin);
  if (t.ghost_cutoff > 0) std::fprintf(f, "comm_modify cutoff %.16e\n", t.ghost_cutoff);
  std::fprintf(f, "group shell type 1\ngroup lower type 2\ngroup upper type 3\n");
  for (const std::string& line : t.group_lines) std::fprintf(f, "%s\n", line.c_str());
  std::fprintf(f, "fix shell_nve shell nve\nfix drive upper move linear 0 0 %.16e\n", -c.plates.speed);
  for (const std::string& line : t.fix_lines) std::fprintf(f, "%s\n", line.c_str());
  // Columns: step, time, the upper plate's z force, then the terms' (the bonds broken so far of each type,
  // bond/break's cumulative count: the cross-check finds the first break from them).
  std::fprintf(f, "compute plate_fz upper reduce sum fz\nthermo_style custom step time c_plate_fz");
  for (const std::string& col : t.thermo_columns) std::fprintf(f, " %s", col.c_str());
  std::fprintf(f,
               "\nthermo_modify norm no lost ignore format float %%.16e\nvariable thermo_every index %ld\n"
               "thermo ${thermo_every}\ntimestep %.16e\nrun ${steps}\n",
               std::max(1L, steps / 100), c.integrator.dt);
  return file.text();
}

}  // namespace

std::vector<std::string> lammps_refusals(const SceneTerms& terms, const LammpsContext& ctx) {
  return terms_script(terms, ctx).refusals;
}

LammpsExport export_lammps(const SceneConfig& c, const std::string& directory) {
  // The plate drive is not a term: it refuses here; each term refuses or writes its own lines below.
  if (c.plates.drive != PlateDrive::Displacement)
    throw Error("export-lammps: plates.drive = force has no LAMMPS equivalent here; use displacement");
  const Scene s = build_scene(c);
  std::vector<double> r0_of_type, reference_of_type;
  const auto types = bond_types(s.bonds, r0_of_type, reference_of_type);
  const SceneTerms terms = build_terms(c, s, 1);
  const LammpsContext ctx{r0_of_type, reference_of_type, c.shell.break_ratio,
                          c.integrator.skin_ratio * c.lattice.spacing};
  const TermsScript script = terms_script(terms, ctx);
  if (!script.refusals.empty()) {
    std::string why;
    for (const std::string& r : script.refusals) why += (why.empty() ? "" : "; ") + r;
    throw Error("export-lammps: " + why);
  }
  const bool sph = s.particles.fluid.size() > 0;
  LammpsExport out;
  out.data_file = (fs::path(directory) / "capsule.data").string();
  out.input_file = (fs::path(directory) / "in.capsule").string();
  out.bond_types = types.size();
  const double travel = c.run.end_displacement * s.capsule_height + c.plates.clearance;
  out.default_steps = std::lround(travel / c.plates.speed / c.integrator.dt);
  out.dropped_keys = dropped_keys(c, sph);
  std::vector<std::pair<fs::path, std::string>> files = {
      {out.data_file, data_text(s, c, types)},
      {out.input_file, input_text(c, s, out.input_file, "capsule.data", script, out.dropped_keys, out.default_steps)}};
  // The scene is built and both files composed before the folder is made: a
  // refused scene leaves nothing, and a full disk neither file half written.
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError(directory + ": cannot create output directory (" +
                  (ec ? ec.message() : std::string("a file of that name is in the way")) + ")");
  write_files_durably(files);
  out.warnings = script.dropped;
  add_once(out.warnings, exporter_dropped(c));
  return out;
}

}  // namespace capsim
