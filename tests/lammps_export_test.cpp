// export-lammps states what of capsim's physics a scene uses that LAMMPS will
// not run (src/lammps/lammps_export.hpp), in in.capsule's header and as warnings;
// a term without an export is refused by name; every key a scene sets is carried
// or listed as dropped.
#include "lammps/lammps_export.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "scene/scene.hpp"
#include "terms/term_registry.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

std::string header_of(const LammpsExport& e) {
  std::ifstream in(e.input_file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str().substr(0, s.str().find("units si"));
}

}  // namespace

TEST(LammpsExport, FilledSceneNamesTheCouplingAndDensityKernelItDrops) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-dropped";
  const LammpsExport e = export_lammps(test::config_with(test::coarse()), dir.string());
  ASSERT_EQ(e.warnings.size(), 3u);
  const std::string h = header_of(e);
  EXPECT_NE(h.find("Dropped: capsim's virtual particles"), std::string::npos) << h;
  EXPECT_NE(h.find("Dropped: the Lucy density sum"), std::string::npos) << h;
  EXPECT_NE(h.find("Dropped: the adaptive timestep"), std::string::npos) << h;
  std::filesystem::remove_all(dir);
}

// A law or term without a LAMMPS equivalent is refused, naming the term, with the reason the term gives.
TEST(LammpsExport, RefusesTheBilinearBondTheWendlandKernelAndWalls) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-refused";
  const auto refusal = [&](const std::vector<std::string>& set) {
    try {
      export_lammps(test::config_with(test::coarse(set)), dir.string());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("exported");
  };
  const std::string bilinear = refusal({"shell.bond_law=bilinear", "shell.soften_ratio=1.1"});
  EXPECT_NE(bilinear.find("export-lammps: shell bonds: its bond law (shell.bond_law) has no LAMMPS bond style"),
            std::string::npos)
      << bilinear;
  EXPECT_NE(refusal({"fluid.kernel=wendland_c2"}).find("SPH fluid-fluid: fluid.kernel = wendland_c2"),
            std::string::npos);
  EXPECT_NE(refusal({"fluid.kernel=wendland_c2"}).find("Lucy kernel only"), std::string::npos);
  EXPECT_NE(refusal({"shell.damping_ratio=0.5"}).find("shell bonds: shell.damping_ratio > 0"), std::string::npos);
  EXPECT_NE(refusal({"plates.model=wall"}).find("wall repulsion: plates.model = wall"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "in.capsule"));
  std::filesystem::remove_all(dir);
}

TEST(LammpsExport, SceneWithLammpsPhysicsDropsNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-same";
  const LammpsExport e =
      export_lammps(test::config_with(test::coarse({"coupling.virtual_particles=false", "fluid.density_kernel=quadric",
                                                    "integrator.timestep=fixed"})),
                    dir.string());
  EXPECT_TRUE(e.warnings.empty());
  EXPECT_NE(header_of(e).find("Dropped: nothing this scene uses."), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The LAMMPS run starts from capsim's doubles: each bond type's r0 is its bonds' rest length bit for bit,
// and the positions and masses read back exactly. The type's r0 was the grouping key, rounded to 1e-6
// (the sqrt(2) dL diagonals 3e-7 too long), which pre-stressed the LAMMPS shell at step 0: the bottom
// shell particles, at exactly sigma from the lower plate, crossed Eq. 12's jump a few steps in and the
// filled capsule's plate force drifted from capsim's (7e-6 in 25 steps, 5 % of the peak before the
// first break); a mean of the members is 2e-14 off and does the same.
static void expect_export_holds_capsims_doubles(const SceneConfig& c, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  const LammpsExport e = export_lammps(c, dir.string());
  const Scene s = build_scene(c);

  std::map<int, double> r0_of_type, rmax_of_type;
  std::ifstream in(e.input_file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    int type = 0;
    double k = 0, r0 = 0;
    if (word == "bond_coeff" && l >> type >> k >> r0) r0_of_type[type] = r0;
    std::string id, group, style;
    if (word == "fix" && (l >> id >> group >> style) && style == "bond/break") {
      int every = 0;
      double rmax = 0;
      l >> every >> type >> rmax;
      rmax_of_type[type] = rmax;
    }
  }
  ASSERT_EQ(r0_of_type.size(), e.bond_types);
  ASSERT_EQ(rmax_of_type.size(), e.bond_types);
  for (const auto& [t, r0] : r0_of_type) EXPECT_EQ(rmax_of_type[t], c.shell.break_ratio * r0);
  // One type per distinct rest length: no two types share an r0.
  std::set<double> distinct;
  for (const auto& [t, r0] : r0_of_type) distinct.insert(r0);
  EXPECT_EQ(distinct.size(), r0_of_type.size());

  // Positions (Atoms section) and the fluid mass (Masses, type 4) as doubles, bit for bit; each bond of the
  // Bonds section joins capsim's two atoms with a type whose r0 is that bond's rest length exactly.
  std::ifstream data(e.data_file);
  std::string line;
  std::size_t atoms = 0, bonds = 0;
  std::string section;
  double fluid_mass = 0;
  std::map<int, std::size_t> members;
  while (std::getline(data, line)) {
    for (const char* name : {"Masses", "Atoms", "Bonds"})
      if (line.rfind(name, 0) == 0) section = name;
    if (line.empty() || line.rfind(section, 0) == 0) continue;
    std::istringstream l(line);
    if (section == "Masses") {
      int type = 0;
      double m = 0;
      l >> type >> m;
      if (type == 4) fluid_mass = m;
    } else if (section == "Atoms") {
      std::size_t id = 0;
      int type = 0;
      double x = 0, y = 0, z = 0;
      l >> id >> type >> x >> y >> z;
      const Vec3& p = s.particles.position[id - 1];
      ASSERT_TRUE(x == p.x() && y == p.y() && z == p.z()) << "atom " << id << ": " << line;
      ++atoms;
    } else if (section == "Bonds") {
      std::size_t id = 0, i = 0, j = 0;
      int type = 0;
      l >> id >> type >> i >> j;
      const std::size_t b = id - 1;
      ASSERT_LT(b, s.bonds.size()) << line;
      ASSERT_EQ(i, s.bonds.i(b) + 1u) << line;
      ASSERT_EQ(j, s.bonds.j(b) + 1u) << line;
      ASSERT_EQ(r0_of_type.at(type), s.bonds.r0(b)) << "bond " << id << ": " << line;
      ++members[type];
      ++bonds;
    }
  }
  EXPECT_EQ(atoms, s.particles.size());
  EXPECT_EQ(bonds, s.bonds.size());
  EXPECT_EQ(members.size(), e.bond_types);  // every type has bonds
  EXPECT_EQ(fluid_mass, s.fluid_particle_mass);
  std::filesystem::remove_all(dir);
}

TEST(LammpsExport, WritesTheRestLengthsPositionsAndMassesCapsimHolds) {
  const SceneConfig c = test::config_with(
      test::coarse({"coupling.virtual_particles=false", "fluid.density_kernel=quadric", "integrator.timestep=fixed"}));
  expect_export_holds_capsims_doubles(c, "capsim-export-precision");
  // The cubic lattice: its nearest and its next-nearest bonds, two rest lengths.
  EXPECT_EQ(export_lammps(c, (std::filesystem::temp_directory_path() / "capsim-export-types").string()).bond_types, 2u);
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "capsim-export-types");
}

// The sphere_quad shell: every bond its own r0, one bond type (and one fix bond/break) per distinct length.
TEST(LammpsExport, SphereQuadShellBondsKeepTheirOwnRestLengths) {
  const SceneConfig c = test::config_with(test::coarse({"shell.lattice=sphere_quad", "coupling.virtual_particles=false",
                                                        "fluid.density_kernel=quadric", "integrator.timestep=fixed"}));
  expect_export_holds_capsims_doubles(c, "capsim-export-sphere-quad");
  const Scene s = build_scene(c);
  std::set<double> lengths;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) lengths.insert(s.bonds.r0(b));
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-sphere-quad-types";
  EXPECT_EQ(export_lammps(c, dir.string()).bond_types, lengths.size());
  EXPECT_GT(lengths.size(), 2u);
  std::filesystem::remove_all(dir);
}

namespace {

// A term that states its dt bounds but writes no export: ForceTerm::add_lammps's default.
struct UnexportedTerm final : ForceTerm {
  const char* name() const override { return "a new bond law"; }
  TermBit bit() const override { return kTermBonds; }
  Stage stage() const override { return Stage::Bonds; }
  void add_forces(const ForceContext&, ForceAccumulator&, TermReport&) override {}
  TimeClass time_class() const override { return TimeClass::Fast; }
  void add_dt_limits(const LimitScan&, DtLimits&) const override {}
};

}  // namespace

// A term that writes no LAMMPS lines is refused by the interface's default, with its name: it can never
// go out as another term's lines (as a new bond law once would have, as harmonic bonds).
TEST(LammpsExport, ATermWithoutAnExportIsRefusedByName) {
  SceneTerms terms;
  terms.terms.push_back(std::make_unique<UnexportedTerm>());
  const std::vector<std::string> refused = lammps_refusals(terms, LammpsContext{});
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0], "a new bond law: this term has no LAMMPS export");
  // The scene's own terms, harmonic bonds and particle plates, all export.
  const SceneConfig c = test::config_with(test::coarse());
  const Scene s = build_scene(c);
  EXPECT_TRUE(lammps_refusals(build_terms(c, s, 1), LammpsContext{{1e-6}, {1e-6}, 1.2, 3e-7}).empty());
}

// settle.gravity and settle.duration (no gravity, no settling in the exported run) are listed as dropped
// in the header and in dropped_keys, with where they were set; a key the files carry is not, and the
// files are otherwise those of the scene without them.
TEST(LammpsExport, ListsTheKeysItDrops) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-dropped-keys";
  const LammpsExport e =
      export_lammps(test::config_with(test::coarse({"settle.gravity=9.81", "settle.duration=1e-6"})), dir.string());
  const std::string h = header_of(e);
  EXPECT_NE(h.find("# Dropped key: settle.gravity = 9.81 (--set settle.gravity): gravity"), std::string::npos) << h;
  EXPECT_NE(h.find("# Dropped key: settle.duration = 1e-6 (--set settle.duration): settling"), std::string::npos) << h;
  EXPECT_EQ(h.find("lattice.spacing"), std::string::npos) << h;  // carried: the positions
  EXPECT_NE(h.find("# Dropped key: output.frame_interval = 1e-5 (--set output.frame_interval): capsim's output"),
            std::string::npos)
      << h;
  auto listed = [&](const std::string& key) {
    return std::any_of(e.dropped_keys.begin(), e.dropped_keys.end(),
                       [&](const std::string& d) { return d.rfind(key + " = ", 0) == 0; });
  };
  EXPECT_TRUE(listed("settle.gravity"));
  EXPECT_TRUE(listed("settle.duration"));
  EXPECT_FALSE(listed("lattice.spacing"));
  EXPECT_NE(std::find(e.warnings.begin(), e.warnings.end(), "gravity (settle.gravity): the exported run has none"),
            e.warnings.end());
  // Without the two keys: the same files but for the header lines that name them.
  const auto plain_dir = std::filesystem::temp_directory_path() / "capsim-export-dropped-keys-plain";
  const LammpsExport plain = export_lammps(test::config_with(test::coarse()), plain_dir.string());
  auto body = [](const std::string& path) {
    std::ifstream in(path);
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (line.rfind("# Dropped", 0) != 0) out += line + "\n";
    return out;
  };
  EXPECT_EQ(body(e.input_file), body(plain.input_file));
  EXPECT_EQ(body(e.data_file), body(plain.data_file));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(plain_dir);
}

// A key the scene's physics does not read is listed as such: plates.mass under the displacement drive.
TEST(LammpsExport, ListsAKeyThePhysicsDoesNotUse) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-idle-key";
  const LammpsExport e = export_lammps(test::config_with(test::coarse({"plates.mass=1e-9"})), dir.string());
  EXPECT_NE(header_of(e).find("# Dropped key: plates.mass = 1e-9 (--set plates.mass): not used by this scene's "
                              "physics (plates.drive = displacement)"),
            std::string::npos)
      << header_of(e);
  std::filesystem::remove_all(dir);
}

namespace {

// type -> Rmax of every `fix breakN shell bond/break 1 N RMAX` line of an export.
std::map<int, double> breaking_lengths(const LammpsExport& e) {
  std::map<int, double> out;
  std::ifstream in(e.input_file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string fix, id, group, style;
    int every = 0, type = 0;
    double rmax = 0;
    if (l >> fix >> id >> group >> style >> every >> type >> rmax && fix == "fix" && style == "bond/break")
      out[type] = rmax;
  }
  return out;
}

}  // namespace

// The breaking rules go out as LAMMPS has them: one Rmax per bond type, and no fix bond/break at all for a
// type that never breaks (shell.breakable_bonds = nearest); by default each type breaks at r_max x its r0.
TEST(LammpsExport, BreakingRulesBecomeFixBondBreakPerType) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-break-rules";
  const double dl = 1.6e-6, ratio = 1.2;
  const LammpsExport plain = export_lammps(test::config_with(test::coarse()), dir.string());
  const std::map<int, double> all = breaking_lengths(plain);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all.at(1), ratio * dl, 1e-12 * dl);
  EXPECT_NEAR(all.at(2), ratio * std::sqrt(2.0) * dl, 1e-12 * dl);
  std::filesystem::remove_all(dir);
  const LammpsExport nearest =
      export_lammps(test::config_with(test::coarse({"shell.breakable_bonds=nearest"})), dir.string());
  const std::map<int, double> only = breaking_lengths(nearest);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_NEAR(only.begin()->second, ratio * dl, 1e-12 * dl);
  for (const std::string& d : nearest.dropped_keys) EXPECT_EQ(d.find("shell.breakable_bonds"), std::string::npos) << d;
  std::filesystem::remove_all(dir);
}

// fluid.viscosity_law = morris goes out as sph/taitwater/morris with the dynamic viscosity mu as its
// coefficient; its guard b h^2, which sph/taitwater/morris does not have, is listed as dropped, and
// fluid.alpha, idle, is listed as not used.
TEST(LammpsExport, MorrisViscosityBecomesTaitwaterMorris) {
  const auto dir = std::filesystem::temp_directory_path() / "capsim-export-morris";
  const SceneConfig c = test::config_with(test::coarse(
      {"fluid.viscosity_law=morris", "fluid.dynamic_viscosity=2e-3", "fluid.alpha=1", "fluid.density_kernel=quadric"}));
  const LammpsExport e = export_lammps(c, dir.string());
  std::ifstream in(e.input_file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string fluid = std::to_string(lammps_type(Kind::Fluid));
  const std::string coeff = "pair_coeff " + fluid + " " + fluid + " sph/taitwater/morris " +
                            lammps_number(c.fluid.rest_density) + " " + lammps_number(c.fluid.sound_speed) + " " +
                            lammps_number(2e-3) + " " + lammps_number(c.support_radius());
  EXPECT_NE(text.str().find(coeff), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("sph/taitwater "), std::string::npos) << "no artificial viscosity";
  const std::string h = header_of(e);
  EXPECT_NE(h.find("Dropped: the guard fluid.viscosity_b h^2"), std::string::npos) << h;
  EXPECT_NE(h.find("# Dropped key: fluid.alpha = 1 (--set fluid.alpha): not used by this scene's physics "
                   "(fluid.viscosity_law = morris: no artificial viscosity)"),
            std::string::npos)
      << h;
  EXPECT_EQ(h.find("Dropped key: fluid.viscosity_law"), std::string::npos) << h;
  EXPECT_EQ(h.find("Dropped key: fluid.dynamic_viscosity"), std::string::npos) << h;
  std::filesystem::remove_all(dir);
}
