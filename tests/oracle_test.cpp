// The fast path (Simulation::compute_forces, one term at a time) against the
// reference oracle of tests/oracle/ (O(N^2), serial, no lists): forces per
// particle, the stiffness sums of the adaptive dt, the energy, the densities,
// the plate loads and the stability limits, on scenes from the real scene
// builder: a fresh lattice build, random jitter below half the skin (lists
// kept), a move past half the skin (lists rebuilt), bonds stretched until they
// break, particles pushed out of the domain (deactivated); each at 1 and at 2
// threads, and twice at each thread count (bit-identical runs).
//
// Tolerance, kTol = 1e-12 relative to the per-particle scale of the term (the
// sum of the magnitudes of the pair contributions the particle receives; for
// SPH pressures the EOS scale |P| + B in place of P, since P = B (x^7 - 1)
// cancels near rho0): the fast path and the oracle add the same <= ~100 terms
// in different orders (list order, per-thread buffers, and std::pow instead of
// repeated products), and each addition or product rounds by at most 2^-53 =
// 1.1e-16 of the running magnitude, so they differ by at most ~100 x 1.1e-16 =
// 1e-14 of the scale (the density entering P adds the same relative error
// times 7). 1e-12 leaves a factor ~100 above that, and is still some ten
// orders of magnitude below the smallest physical error (a missing or extra
// pair, a wrong factor, a stale position). One exception to "each operation
// rounds by 2^-53": near the kernel's edge the gradient's factor (1 - q)^n
// (Lucy n = 2, Wendland C2 n = 3) amplifies the rounding of q = r/h by
// n q / (1 - q) (a pair at q = 0.9999 loses four digits in either code), so
// the oracle's scale of a kernel pair carries that factor
// (oracle/reference_forces.cpp, edge_conditioning).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <sstream>

#include "energy_support.hpp"
#include "oracle/reference_forces.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

constexpr double kTol = 1e-12;

// A small filled capsule: dL = 1 um, 12 um across, plates 16 um wide
// (about 640 shell, 120 fluid and 580 plate particles).
std::vector<std::string> small_capsule(std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"lattice.spacing=1e-6", "capsule.outer_diameter=12e-6", "capsule.inner_diameter=8e-6",
                             "plates.width=16e-6",   "output.frame_interval=1e-5",   "output.observable_interval=1e-6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

const std::vector<TermBit> kTerms{kTermSph, kTermCoupling, kTermBonds, kTermShellPlate, kTermWalls, kTermGravity};

std::string bit_name(TermBit t) {
  switch (t) {
    case kTermSph:
      return "SPH fluid-fluid";
    case kTermCoupling:
      return "fluid-solid coupling";
    case kTermBonds:
      return "shell bonds";
    case kTermShellPlate:
      return "shell-plate repulsion";
    case kTermWalls:
      return "wall repulsion";
    case kTermGravity:
      return "gravity";
    default:
      return "all terms";
  }
}

// What the fast path gives at the current state.
struct Fast {
  std::vector<std::vector<Vec3>> force;  // per term
  std::vector<std::vector<double>> stiffness;
  std::vector<double> energy;
  std::vector<double> density;  // after the density pass
  double internal_energy = 0;
  std::vector<Vec3> all_force;
  std::vector<double> all_stiffness;
  PlateLoads loads;
  DtLimits limits;
  std::vector<std::int64_t> broken_step;
  std::vector<std::uint8_t> active;
  std::vector<Vec3> position;

  bool operator==(const Fast& o) const {
    return force == o.force && stiffness == o.stiffness && energy == o.energy && density == o.density &&
           internal_energy == o.internal_energy && all_force == o.all_force && all_stiffness == o.all_stiffness &&
           loads.upper == o.loads.upper && loads.lower == o.loads.lower &&
           loads.upper_stiffness == o.loads.upper_stiffness && bound_dts(limits) == bound_dts(o.limits) &&
           broken_step == o.broken_step && active == o.active && position == o.position;
  }
  static std::vector<double> bound_dts(const DtLimits& l) {
    std::vector<double> out;
    for (const DtBound& b : l.bounds()) out.push_back(b.dt);
    return out;
  }
};

Fast evaluate(Simulation& sim) {
  Fast f;
  const ParticleSystem& p = sim.particles();
  for (TermBit t : kTerms) {
    f.energy.push_back(sim.potential_energy(t));
    f.force.push_back(p.force);
    f.stiffness.push_back(sim.stiffness());
    if (t == kTermSph) {
      f.density = p.density;
      f.internal_energy = test::fluid_internal_energy(sim);
    }
  }
  sim.compute_forces(kAllTerms);
  f.all_force = p.force;
  f.all_stiffness = sim.stiffness();
  f.loads = sim.loads();
  f.limits = sim.stability_limits();
  f.broken_step = sim.bonds().broken_step();
  f.active = p.active;
  f.position = p.position;
  return f;
}

oracle::State state_of(const Simulation& sim) {
  return {sim.config(),         sim.particles(), sim.velocity_estimate(), sim.bonds(), sim.scene().plates.lower_z,
          sim.upper_plate().z()};
}

oracle::Term oracle_term(TermBit t, const oracle::State& s, const std::vector<double>& rho) {
  const bool fluid = s.particles.fluid.size() > 0;
  switch (t) {
    case kTermSph:
      return fluid ? oracle::sph_fluid(s, rho) : oracle::Term(s.particles.size());
    case kTermCoupling:
      return fluid ? oracle::coupling(s, rho) : oracle::Term(s.particles.size());
    case kTermBonds:
      return oracle::bonds(s);
    case kTermShellPlate:
      return oracle::shell_plate(s);
    case kTermWalls:
      return oracle::walls(s);
    case kTermGravity:
      return oracle::gravity(s);
    default:
      return oracle::all_terms(s, rho);
  }
}

// Forces and stiffness of one term against the oracle; returns how many particles the term acts on.
int expect_matches(const std::vector<Vec3>& force, const std::vector<double>& stiffness, const oracle::Term& ref,
                   const ParticleSystem& p, bool stiffness_tracked, const std::string& what) {
  int acted = 0, bad_f = 0, bad_k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (ref.force_scale[i] > 0) ++acted;
    const double err = (force[i] - ref.force[i]).norm();
    if (!(err <= kTol * ref.force_scale[i]) && bad_f++ < 5)
      ADD_FAILURE() << what << ": force on " << kind_name(p.kind[i]) << " particle " << i << " (active "
                    << int(p.active[i]) << "): fast " << force[i].transpose() << " N, oracle "
                    << ref.force[i].transpose() << " N, |diff| " << err << " N > " << kTol << " x scale "
                    << ref.force_scale[i] << " N";
    if (!stiffness_tracked) continue;
    const double k_err = std::abs(stiffness[i] - ref.stiffness[i]);
    if (!(k_err <= kTol * ref.stiffness_scale[i]) && bad_k++ < 5)
      ADD_FAILURE() << what << ": stiffness of " << kind_name(p.kind[i]) << " particle " << i << ": fast "
                    << stiffness[i] << " N/m, oracle " << ref.stiffness[i] << " N/m";
  }
  EXPECT_EQ(bad_f, 0) << what << ": particles with a force outside the tolerance";
  EXPECT_EQ(bad_k, 0) << what << ": particles with a stiffness outside the tolerance";
  return acted;
}

// Every term, the density, the loads and the limits at the current state of `sim` (already evaluated as `fast`).
// acted[k] counts the particles term k acts on (summed over the stages).
void expect_matches_oracle(const Simulation& sim, const Fast& fast, const std::string& stage, std::vector<int>& acted) {
  const oracle::State s = state_of(sim);
  const ParticleSystem& p = sim.particles();
  const SceneConfig& c = sim.config();
  const bool tracked = c.integrator.mode == TimestepMode::Adaptive;
  const std::vector<double> rho = oracle::density(s);
  const bool fluid = p.fluid.size() > 0;
  if (fluid) {
    int bad = 0;
    for (auto i = p.fluid.begin; i < p.fluid.end; ++i)
      if (p.active[i] && !(std::abs(fast.density[i] - rho[i]) <= kTol * rho[i]) && bad++ < 5)
        ADD_FAILURE() << stage << ": density of fluid particle " << i << ": fast " << fast.density[i] << ", oracle "
                      << rho[i];
    EXPECT_EQ(bad, 0) << stage << ": densities";
    // Internal energy: u cancels near rho0, so the scale is sum m B/rho0 (x^6/6 + 1/x + 7/6), each part positive.
    double scale = 0;
    const double b = c.fluid.sound_speed * c.fluid.sound_speed * c.fluid.rest_density / 7.0;
    for (auto i = p.fluid.begin; i < p.fluid.end; ++i)
      if (p.active[i]) {
        const double x = rho[i] / c.fluid.rest_density;
        scale += p.mass[i] * b / c.fluid.rest_density * (std::pow(x, 6) / 6 + 1 / x + 7.0 / 6);
      }
    EXPECT_NEAR(fast.internal_energy, oracle::fluid_internal_energy(s, rho), kTol * scale) << stage;
  }
  for (std::size_t k = 0; k < kTerms.size(); ++k) {
    const std::string what = stage + " / " + bit_name(kTerms[k]);
    const oracle::Term ref = oracle_term(kTerms[k], s, rho);
    const int ref_acted = expect_matches(fast.force[k], fast.stiffness[k], ref, p, tracked, what);
    acted[k] += ref_acted;
    // SPH adds no energy to the tally (its energy is the internal energy above), gravity adds m g z.
    EXPECT_NEAR(fast.energy[k], ref.energy, kTol * ref.energy_scale) << what << ": energy";
  }
  const oracle::Term all = oracle::all_terms(s, rho);
  expect_matches(fast.all_force, fast.all_stiffness, all, p, tracked, stage + " / all terms");
  // Plate loads: analytic walls tally them, particle plates sum the forces on their particles.
  if (c.plates.model == PlateModel::Wall) {
    EXPECT_NEAR(fast.loads.upper, all.on_upper, kTol * all.on_upper_scale) << stage;
    EXPECT_NEAR(fast.loads.lower, all.on_lower, kTol * all.on_lower_scale) << stage;
    EXPECT_NEAR(fast.loads.upper_stiffness, all.upper_stiffness, kTol * all.upper_stiffness_scale) << stage;
  } else {
    double up = 0, up_scale = 0, low = 0, low_scale = 0, up_k = 0, up_k_scale = 0;
    for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i) {
      up += all.force[i].z();
      up_scale += all.force_scale[i];
      up_k += all.stiffness[i];
      up_k_scale += all.stiffness_scale[i];
    }
    for (auto i = p.lower_plate.begin; i < p.lower_plate.end; ++i) {
      low += all.force[i].z();
      low_scale += all.force_scale[i];
    }
    EXPECT_NEAR(fast.loads.upper, up, kTol * up_scale) << stage;
    EXPECT_NEAR(fast.loads.lower, low, kTol * low_scale) << stage;
    if (tracked) {
      EXPECT_NEAR(fast.loads.upper_stiffness, up_k, kTol * up_k_scale) << stage;
    }
  }
  // The dt bounds the terms state (forces/dt_limits.hpp) against the oracle's, from its forces,
  // stiffness and densities: the SPH term's acoustic and viscous bounds (slow class), the fast
  // class's stiffness bound, named by the stiff terms of the scene.
  if (tracked) {
    const double plate_k = c.plates.model == PlateModel::Wall ? all.upper_stiffness : fast.loads.upper_stiffness;
    const oracle::Limits l = oracle::stability_limits(s, all, rho, plate_k);
    std::set<std::string> stiff_terms;
    for (const DtBound& b : fast.limits.bounds()) {
      const std::string what = b.what;
      if (what == "acoustic CFL" || what == "viscous diffusion") {
        EXPECT_EQ(b.source, "SPH fluid-fluid") << stage;
        EXPECT_EQ(b.time_class, TimeClass::Slow) << stage << ": " << what;
      }
      if (what == "stiffness") {
        EXPECT_EQ(b.time_class, TimeClass::Fast) << stage;
        std::stringstream sources(b.source);
        for (std::string t; std::getline(sources >> std::ws, t, ',');) stiff_terms.insert(t);
      }
    }
    std::set<std::string> expected_stiff;
    for (const auto& term : sim.terms())
      if (term->time_class() == TimeClass::Fast) expected_stiff.insert(term->name());
    if (c.plates.drive == PlateDrive::Force) expected_stiff.insert("upper plate");
    if (l.stiffness < 1e300) {
      EXPECT_EQ(stiff_terms, expected_stiff) << stage;
    }
    EXPECT_NEAR(fast.limits.of("acoustic CFL"), l.acoustic, kTol * l.acoustic) << stage;
    EXPECT_NEAR(fast.limits.of("viscous diffusion"), l.viscous, kTol * l.viscous) << stage;
    EXPECT_NEAR(fast.limits.of("stiffness"), l.stiffness, kTol * l.stiffness) << stage;
    EXPECT_NEAR(fast.limits.tightest(TimeClass::Slow), l.slow(), kTol * l.slow()) << stage;
    EXPECT_NEAR(fast.limits.tightest(TimeClass::Fast), l.fast(), kTol * l.fast()) << stage;
    // The force limit is sqrt(L / a_max): compare a_max against the scale of the forces behind it.
    const double length = fluid ? c.support_radius() : c.lattice.spacing;
    double a_scale = 0;
    for (auto i = p.fluid.begin; i < p.shell.end; ++i)
      if (p.active[i]) a_scale = std::max(a_scale, all.force_scale[i] / p.mass[i]);
    const double f_fast = fast.limits.of("force/acceleration");
    const double a_fast = length / (f_fast * f_fast);
    const double a_ref = length / (l.force * l.force);
    EXPECT_NEAR(a_fast, a_ref, 10 * kTol * a_scale) << stage << ": largest acceleration";
  }
}

// Uniform jitter of every free particle (< half the skin when `amplitude` x sqrt 3 is), random velocities.
void jitter(Simulation& sim, double amplitude, double speed, unsigned seed) {
  ParticleSystem& p = sim.particles();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, speed);
  for (auto i = p.fluid.begin; i < p.shell.end; ++i) {
    p.position[i] += amplitude * Vec3(u(rng), u(rng), u(rng));
    p.velocity[i] = Vec3(g(rng), g(rng), g(rng));
  }
}

// The stages one scene goes through, with the fast path's result at each.
struct Run {
  std::vector<std::string> stages;
  std::vector<Fast> results;
  std::vector<int> acted = std::vector<int>(kTerms.size(), 0);
};

Run run_stages(const SceneConfig& config, int threads, bool check_oracle) {
  Simulation sim(config, threads);
  const ParticleSystem& p = sim.particles();
  const double dl = config.lattice.spacing;
  const double half_skin = 0.5 * config.integrator.skin_ratio * dl;
  Run run;
  auto record = [&](const std::string& stage) {
    run.stages.push_back(stage);
    run.results.push_back(evaluate(sim));
    if (check_oracle)
      expect_matches_oracle(sim, run.results.back(), stage + " (" + std::to_string(threads) + " threads)", run.acted);
  };
  record("fresh build");

  // Jitter below half the skin: the step keeps the lists.
  const long builds = sim.neighbors().builds();
  jitter(sim, 0.9 * half_skin / std::sqrt(3.0), 0.02, 17);
  sim.step();
  EXPECT_EQ(sim.neighbors().builds(), builds) << "moves below half the skin rebuilt the lists";
  record("jitter below half the skin, lists kept");

  // The fluid shifted by 0.3 dL against the shell (which moves by 0.1 dL), plus jitter: the step rebuilds
  // the lists, and the fluid, built at least sqrt(2) dL from the shell, now meets it within h and sigma.
  ParticleSystem& pm = sim.particles();
  for (auto i = pm.fluid.begin; i < pm.fluid.end; ++i) pm.position[i] += 0.3 * dl * Vec3(1, 0.5, -0.3).normalized();
  for (auto i = pm.shell.begin; i < pm.shell.end; ++i) pm.position[i] += 0.1 * dl * Vec3(-0.2, 1, 0.4).normalized();
  jitter(sim, 0.9 * half_skin / std::sqrt(3.0), 0.02, 29);
  sim.step();
  EXPECT_EQ(sim.neighbors().builds(), builds + 1) << "moves past half the skin did not rebuild the lists";
  record("moved past half the skin, lists rebuilt");

  // Pull five outer-layer shell particles outwards by 0.4 dL: their radial bonds break in the step.
  {
    const BondNetwork before = sim.bonds();
    std::vector<std::uint32_t> pulled;
    double r_max = 0;
    for (auto i = p.shell.begin; i < p.shell.end; ++i) r_max = std::max(r_max, p.position[i].norm());
    for (auto i = p.shell.begin; i < p.shell.end && pulled.size() < 5; i += 37)
      if (p.position[i].norm() > r_max - 1.5 * dl) pulled.push_back(i);
    EXPECT_EQ(pulled.size(), 5u);
    for (auto i : pulled) pm.position[i] += 0.4 * dl * p.position[i].normalized();
    sim.step();
    // The bonds that broke in this step are those the oracle finds overstretched at the new positions.
    const oracle::State s{config, p, sim.velocity_estimate(), before, 0, 0};
    const std::vector<std::size_t> expected = oracle::bonds_to_break(s);
    std::vector<std::size_t> broke;
    for (std::size_t b = 0; b < sim.bonds().size(); ++b)
      if (sim.bonds().broken_step()[b] == sim.step_count()) {
        broke.push_back(b);
        EXPECT_EQ(sim.bonds().broken_time()[b], sim.time());
      }
    EXPECT_GE(expected.size(), 5u);
    EXPECT_EQ(broke, expected);
    EXPECT_EQ(sim.bonds().broken_count(), before.broken_count() + expected.size());
  }
  record("bonds broken");

  // Push three fluid and three shell particles beyond the domain's side, and a shell fragment (a particle
  // and its bonded neighbours, shifted together so that the bonds between them stay at their length):
  // deactivated at the next rebuild, and every bond of theirs broken, not only the stretched ones.
  {
    const double w = sim.scene().domain_half_width;
    std::vector<std::uint32_t> out{p.fluid.begin + 3,  p.fluid.begin + 40,  p.fluid.end - 2,
                                   p.shell.begin + 11, p.shell.begin + 300, p.shell.end - 5};
    for (auto i : out) pm.position[i].x() = w + dl;
    const std::uint32_t centre = p.shell.begin + 200;
    std::set<std::uint32_t> fragment{centre};
    for (auto n = sim.bonds().row_begin(centre); n < sim.bonds().row_end(centre); ++n) {
      const auto b = sim.bonds().row_bond(n);
      if (sim.bonds().intact(b)) fragment.insert(sim.bonds().i(b) == centre ? sim.bonds().j(b) : sim.bonds().i(b));
    }
    EXPECT_GE(fragment.size(), 5u);
    const Vec3 shift(w + 3 * dl - p.position[centre].x(), 0, 0);
    for (auto i : fragment) {
      pm.position[i] += shift;
      out.push_back(i);
    }
    const long before = sim.neighbors().builds();
    sim.step();
    EXPECT_GT(sim.neighbors().builds(), before);
    for (auto i : out) {
      EXPECT_EQ(p.active[i], 0) << "particle " << i << " outside the domain is still active";
      EXPECT_EQ(p.velocity[i], Vec3::Zero());
      if (p.kind[i] != Kind::Shell) continue;
      for (auto n = sim.bonds().row_begin(i); n < sim.bonds().row_end(i); ++n)
        EXPECT_FALSE(sim.bonds().intact(sim.bonds().row_bond(n))) << "a bond of particle " << i << " survived";
    }
  }
  record("particles left the domain");
  return run;
}

void check_scene(const SceneConfig& config) {
  for (int threads : {1, 2}) {
    const Run first = run_stages(config, threads, true);
    const Run second = run_stages(config, threads, false);
    // The terms the scene has must act somewhere over the stages: no comparison of zeros with zeros only.
    for (std::size_t k = 0; k < kTerms.size(); ++k) {
      const TermBit t = kTerms[k];
      const bool fluid = config.fluid.enabled;
      const bool present = (t == kTermSph || t == kTermCoupling) ? fluid
                           : t == kTermShellPlate                ? config.plates.model == PlateModel::Particles
                           : t == kTermWalls                     ? config.plates.model == PlateModel::Wall
                           : t == kTermGravity                   ? config.settle.gravity > 0
                                                                 : true;
      if (present)
        EXPECT_GT(first.acted[k], 0) << bit_name(t) << " acts on no particle in any stage";
      else
        EXPECT_EQ(first.acted[k], 0) << bit_name(t);
    }
    ASSERT_EQ(first.results.size(), second.results.size());
    for (std::size_t k = 0; k < first.results.size(); ++k)
      EXPECT_TRUE(first.results[k] == second.results[k])
          << first.stages[k] << ": two runs at " << threads << " threads differ";
  }
}

}  // namespace

// The paper's physics: particle plates, Eq. 12 as printed, Lucy density, no-slip virtual particles;
// with the bond dashpot on so that its term is compared too.
TEST(Oracle, ParticlePlatesNoSlipDashpot) {
  check_scene(test::config_with(small_capsule({"shell.damping_ratio=0.3"})));
}

// The other branches: analytic walls with two layers, gravity, shifted-force Eq. 12, quadric
// density, free slip.
TEST(Oracle, WallsGravityShiftedQuadricFreeSlip) {
  check_scene(test::config_with(
      small_capsule({"plates.model=wall", "plates.layers=2", "settle.gravity=9.81", "repulsion.shift_force=true",
                     "fluid.density_kernel=quadric", "coupling.no_slip=false"})));
}

// Without virtual particles (Eq. 12 alone at the interface, as LAMMPS runs an exported scene), and the
// force-driven plate (its contact stiffness enters the stiffness limit).
// The two laws added through the term registry: the Wendland C2 kernel at a
// wider support (about 30 fluid neighbours), and bilinear softening bonds,
// whose falling branch the stretch-to-break stage crosses.
TEST(Oracle, WendlandKernelBilinearBonds) {
  check_scene(test::config_with(small_capsule(
      {"fluid.kernel=wendland_c2", "fluid.support_ratio=2", "shell.bond_law=bilinear", "shell.soften_ratio=1.08"})));
}

// Morris's laminar viscosity in place of the artificial one, in the fluid and at the no-slip
// virtual particles: the pair loop's non-central part, and its viscous dt bound.
TEST(Oracle, MorrisViscosity) { check_scene(test::config_with(small_capsule({"fluid.viscosity_law=morris"}))); }

// The breaking rules of LAMMPS's fix bond/break reading: one breaking length per bond type, and
// next-nearest bonds that never break (the stretch-to-break stage breaks radial nearest bonds).
TEST(Oracle, BreakLengthPerBondTypeNearestOnly) {
  check_scene(test::config_with(small_capsule({"shell.break_length=bond_type", "shell.breakable_bonds=nearest"})));
}

TEST(Oracle, NoVirtualParticlesForceDrive) {
  check_scene(
      test::config_with(small_capsule({"coupling.virtual_particles=false", "plates.drive=force", "plates.layers=2"})));
}

// The sphere_quad shell (bonds with their own r0, layers off the fluid's lattice, plates at contact with
// nodes that are not above plate particles): the paper's physics with the dashpot, and walls with
// bilinear bonds and without next-nearest bonds.
TEST(Oracle, SphereQuadShellParticlePlatesDashpot) {
  check_scene(test::config_with(small_capsule({"shell.lattice=sphere_quad", "shell.damping_ratio=0.3"})));
}

// The breaking rules on the sphere mesh, whose bond types the builder sets (a quad diagonal at a cube
// corner is shorter than an edge elsewhere, yet next-nearest).
TEST(Oracle, SphereQuadShellBreakPerTypeNearestOnly) {
  check_scene(test::config_with(
      small_capsule({"shell.lattice=sphere_quad", "shell.break_length=bond_type", "shell.breakable_bonds=nearest"})));
}

TEST(Oracle, SphereQuadShellWallsBilinearNearestOnly) {
  check_scene(
      test::config_with(small_capsule({"shell.lattice=sphere_quad", "shell.next_nearest_bonds=false",
                                       "plates.model=wall", "shell.bond_law=bilinear", "shell.soften_ratio=1.08"})));
}

// integrator.respa > 1 evaluates the two time classes apart (simulation/respa_step.cpp): the fast
// pass (bonds, the coupling's contact, shell-plate or wall repulsion; no density pass) and the slow
// one (the density pass, SPH, the coupling's virtual particles, gravity; no stiffness) against the
// oracle's classes, after four outer steps from a jittered state, at 1 and 2 threads.
namespace {

void check_class_split(const SceneConfig& config) {
  for (int threads : {1, 2}) {
    Simulation sim(config, threads);
    ASSERT_EQ(sim.respa(), 3);
    jitter(sim, 0.2 * config.integrator.skin_ratio * config.lattice.spacing, 0.05, 41);
    for (int k = 0; k < 4; ++k) sim.step();
    const std::string stage = std::to_string(threads) + " threads";
    const ParticleSystem& p = sim.particles();
    const bool tracked = config.integrator.mode == TimestepMode::Adaptive;

    const std::vector<double> density_before = p.density;
    sim.compute_class_forces(TimeClass::Fast);
    const std::vector<Vec3> fast_force = p.force;
    const std::vector<double> fast_stiffness = sim.stiffness();
    EXPECT_TRUE(p.density == density_before) << stage << ": a fast pass ran the density pass";
    // A fast pass's state is the oracle's (the density it reads is the last slow pass's, not used by its parts).
    const oracle::State s = state_of(sim);
    const std::vector<double> rho = oracle::density(s);
    int acted = expect_matches(fast_force, fast_stiffness, oracle::fast_class(s, rho), p, tracked, stage + " / fast");
    EXPECT_GT(acted, 0) << stage << ": the fast class acts on no particle";

    sim.compute_class_forces(TimeClass::Slow);
    EXPECT_TRUE(sim.stiffness() == fast_stiffness) << stage << ": a slow pass changed the fast stiffness sums";
    int bad = 0;
    for (auto i = p.fluid.begin; i < p.fluid.end; ++i)
      if (p.active[i] && !(std::abs(p.density[i] - rho[i]) <= kTol * rho[i])) ++bad;
    EXPECT_EQ(bad, 0) << stage << ": densities of the slow pass";
    acted = expect_matches(p.force, fast_stiffness, oracle::slow_class(s, rho), p, false, stage + " / slow");
    EXPECT_GT(acted, 0) << stage << ": the slow class acts on no particle";

    // The two classes together are every term.
    std::vector<Vec3> sum = fast_force;
    for (std::size_t i = 0; i < p.size(); ++i) sum[i] += p.force[i];
    expect_matches(sum, fast_stiffness, oracle::all_terms(s, rho), p, false, stage + " / fast + slow");
  }
}

}  // namespace

TEST(Oracle, RespaClassSplitParticlePlatesNoSlipGravity) {
  check_class_split(test::config_with(
      small_capsule({"integrator.respa=3", "shell.damping_ratio=0.3", "settle.gravity=9.81", "plates.speed=2"})));
}

TEST(Oracle, RespaClassSplitWallsFreeSlipMorris) {
  check_class_split(test::config_with(small_capsule({"integrator.respa=3", "plates.model=wall", "plates.speed=2",
                                                     "coupling.no_slip=false", "fluid.viscosity_law=morris"})));
}
