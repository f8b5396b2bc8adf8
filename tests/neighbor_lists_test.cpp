// Verlet lists (neighbor/neighbor_lists.hpp) against brute force over all pairs:
// at the build positions a list holds exactly the pairs of its kinds closer than
// cutoff + skin (so every pair within the cutoff, none beyond cutoff + skin),
// the fluid-fluid list once per pair (j > i); after moves below half the skin
// every pair within the cutoff is still listed; inactive particles are in no
// list; the shell-plate z-band skip loses no pair; the rebuild trigger is half
// the skin; the lists do not depend on the thread count.
#include "neighbor/neighbor_lists.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "integrate/velocity_verlet.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet listed(const PairList& l) {
  PairSet s;
  if (!l.enabled) return s;
  for (std::uint32_t i = l.owners.begin; i < l.owners.end; ++i)
    for (std::uint32_t n = l.begin(i); n < l.end(i); ++n) {
      EXPECT_TRUE(s.insert({i, l.neighbor[n]}).second) << "pair " << i << "-" << l.neighbor[n] << " listed twice";
    }
  return s;
}

bool fluid(Kind k) { return k == Kind::Fluid; }
bool solid(Kind k) { return k != Kind::Fluid; }
bool plate(Kind k) { return k == Kind::LowerPlate || k == Kind::UpperPlate; }

// Brute force: pairs (i, j) with owner kind, neighbour kind, both active, |x_i - x_j| < c.
PairSet brute(const ParticleSystem& p, const std::vector<Vec3>& x, double c, bool (*owner)(Kind), bool (*other)(Kind),
              bool half) {
  PairSet s;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (!owner(p.kind[i]) || !p.active[i]) continue;
    for (std::uint32_t j = 0; j < p.size(); ++j) {
      if (j == i || !other(p.kind[j]) || !p.active[j] || (half && j < i)) continue;
      if ((x[i] - x[j]).squaredNorm() < c * c) s.insert({i, j});
    }
  }
  return s;
}

bool includes(const PairSet& big, const PairSet& small, std::string& missing) {
  for (const auto& pr : small)
    if (!big.count(pr)) {
      missing = std::to_string(pr.first) + "-" + std::to_string(pr.second);
      return false;
    }
  return true;
}

struct Cutoffs {
  double ff, fs, sp, skin;
};

// The three lists against brute force: equal to the pairs within c + skin at the build
// positions, and containing every pair within c now.
void expect_lists_exact(const NeighborLists& nl, const ParticleSystem& p, const Cutoffs& c, const std::string& stage) {
  const std::vector<Vec3>& x0 = nl.reference();
  struct Case {
    const char* name;
    const PairList& list;
    double cutoff;
    bool (*owner)(Kind);
    bool (*other)(Kind);
    bool half;
  };
  const Case cases[] = {{"fluid_fluid", nl.fluid_fluid(), c.ff, fluid, fluid, true},
                        {"fluid_solid", nl.fluid_solid(), c.fs, fluid, solid, false},
                        {"shell_plate", nl.shell_plate(), c.sp, [](Kind k) { return k == Kind::Shell; }, plate, false}};
  for (const Case& k : cases) {
    if (!k.list.enabled) continue;
    const PairSet got = listed(k.list);
    const PairSet at_build = brute(p, x0, k.cutoff + c.skin, k.owner, k.other, k.half);
    EXPECT_EQ(got.size(), at_build.size()) << stage << " " << k.name;
    std::string missing;
    EXPECT_TRUE(includes(got, at_build, missing))
        << stage << " " << k.name << ": pair within cutoff + skin missing: " << missing;
    EXPECT_TRUE(includes(at_build, got, missing))
        << stage << " " << k.name << ": pair beyond cutoff + skin listed: " << missing;
    const PairSet now = brute(p, p.position, k.cutoff, k.owner, k.other, k.half);
    EXPECT_TRUE(includes(got, now, missing))
        << stage << " " << k.name << ": pair within the cutoff now missing: " << missing;
    EXPECT_FALSE(k.half && at_build.empty()) << stage << " " << k.name << ": nothing to compare";
  }
}

Cutoffs cutoffs_of(const SceneConfig& c) {
  const double h = c.support_radius(), sigma = c.sigma();
  return {h, std::max(h, c.repulsion.epsilon > 0 ? sigma : 0.0), sigma, c.integrator.skin_ratio * c.lattice.spacing};
}

std::vector<std::string> small_capsule(std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"lattice.spacing=1e-6", "capsule.outer_diameter=12e-6", "capsule.inner_diameter=8e-6",
                             "plates.width=16e-6",   "output.frame_interval=1e-5",   "output.observable_interval=1e-6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

}  // namespace

// The lists of a real scene through its stages: fresh, jittered (kept), moved past half
// the skin (rebuilt), particles outside the domain (deactivated, then in no list).
TEST(NeighborLists, CapsuleListsAreTheBruteForcePairsThroughRebuilds) {
  Simulation sim(test::config_with(small_capsule()), test::kThreads);
  const Cutoffs c = cutoffs_of(sim.config());
  ParticleSystem& p = sim.particles();
  expect_lists_exact(sim.neighbors(), p, c, "fresh");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 0.45 * c.skin / std::sqrt(3.0);  // every move below half the skin
  for (auto i = p.fluid.begin; i < p.shell.end; ++i) p.position[i] += a * Vec3(u(rng), u(rng), u(rng));
  const long builds = sim.neighbors().builds();
  sim.step();
  EXPECT_EQ(sim.neighbors().builds(), builds);
  expect_lists_exact(sim.neighbors(), p, c, "jittered, kept");
  // The fluid (built at least sqrt(2) dL from the shell, beyond cutoff + skin) moved towards it.
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) p.position[i] += Vec3(0.6 * c.skin, -0.3 * c.skin, 0.1 * c.skin);
  sim.step();
  EXPECT_EQ(sim.neighbors().builds(), builds + 1);
  expect_lists_exact(sim.neighbors(), p, c, "shifted, rebuilt");
  EXPECT_GT(sim.neighbors().fluid_solid().pairs(), 0u);
  EXPECT_GT(sim.neighbors().shell_plate().pairs(), 0u);
  const std::uint32_t gone_fluid = p.fluid.begin + 5, gone_shell = p.shell.begin + 7;
  p.position[gone_fluid].y() = -sim.scene().domain_half_width - 1e-6;
  p.position[gone_shell].x() = sim.scene().domain_half_width + 1e-6;
  sim.step();
  ASSERT_EQ(p.active[gone_fluid], 0);
  ASSERT_EQ(p.active[gone_shell], 0);
  expect_lists_exact(sim.neighbors(), p, c, "after deactivation");
  for (const PairList* l :
       {&sim.neighbors().fluid_fluid(), &sim.neighbors().fluid_solid(), &sim.neighbors().shell_plate()})
    for (std::uint32_t n : l->neighbor) EXPECT_TRUE(p.active[n]) << "inactive particle " << n << " listed";
}

// The shell-plate sweep skips owners whose z is far from both plates. The plate moving
// down (displacement drive, fast) must rebuild the lists in time: at every step every
// shell-plate pair within sigma is listed, and rebuilds happen.
TEST(NeighborLists, ZBandSkipKeepsUpWithTheMovingPlate) {
  Simulation sim(test::config_with(small_capsule({"fluid.enabled=false", "plates.speed=5", "plates.clearance=0.5e-6",
                                                  "integrator.timestep=fixed", "integrator.dt=2e-9"})),
                 test::kThreads);
  const Cutoffs c = cutoffs_of(sim.config());
  const ParticleSystem& p = sim.particles();
  // The skip is in effect: the middle of the shell has empty shell-plate rows.
  const PairList& sp = sim.neighbors().shell_plate();
  int skipped = 0;
  for (auto i = p.shell.begin; i < p.shell.end; ++i)
    if (std::abs(p.position[i].z()) < 2e-6) skipped += sp.begin(i) == sp.end(i);
  EXPECT_GT(skipped, 0);
  const long builds = sim.neighbors().builds();
  int in_contact = 0;
  for (int k = 0; k < 80; ++k) {
    sim.step();
    std::string missing;
    const PairSet got = listed(sim.neighbors().shell_plate());
    const PairSet now = brute(
        p, p.position, c.sp, [](Kind q) { return q == Kind::Shell; }, plate, false);
    ASSERT_TRUE(includes(got, now, missing)) << "step " << k << ": shell-plate pair within sigma missing: " << missing;
    in_contact += !now.empty();
  }
  EXPECT_GT(in_contact, 10);  // the plate reached the shell: pairs within sigma were checked
  // 80 steps x 2e-9 s x 5 m/s = 0.8 um = 2.7 skins of plate travel: rebuilt about every half skin.
  EXPECT_GE(sim.neighbors().builds() - builds, 4);
  expect_lists_exact(sim.neighbors(), p, c, "after the plate moved");
}

namespace {

// A random cloud of every kind, with three different cutoffs, in a 10 x 10 x 10 um box.
struct Cloud {
  ParticleSystem p;
  NeighborLists lists;
  Cutoffs c{1.1e-6, 1.3e-6, 0.9e-6, 0.4e-6};
  explicit Cloud(unsigned seed, int threads = test::kThreads) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-5e-6, 5e-6);
    const int counts[] = {300, 200, 60, 60};
    const Kind kinds[] = {Kind::Fluid, Kind::Shell, Kind::LowerPlate, Kind::UpperPlate};
    for (int k = 0; k < 4; ++k)
      for (int n = 0; n < counts[k]; ++n) {
        Vec3 x(u(rng), u(rng), u(rng));
        if (kinds[k] == Kind::LowerPlate) x.z() = -4e-6;  // flat plates
        if (kinds[k] == Kind::UpperPlate) x.z() = 4e-6;
        p.add(kinds[k], x, 1e-15);
      }
    p.finish();
    NeighborPlan plan;
    plan.fluid_fluid = plan.fluid_solid = plan.shell_plate = true;
    plan.cutoff_ff = c.ff;
    plan.cutoff_fs = c.fs;
    plan.cutoff_sp = c.sp;
    plan.skin = c.skin;
    plan.domain_lo = Vec3::Constant(-6e-6);
    plan.domain_hi = Vec3::Constant(6e-6);
    lists.configure(plan, p, threads);
    lists.build(p);
  }
};

}  // namespace

TEST(NeighborLists, RandomCloudPerKindCutoffsAndInactiveParticles) {
  Cloud s(11);
  expect_lists_exact(s.lists, s.p, s.c, "random cloud");
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto i = s.p.fluid.begin; i < s.p.shell.end; ++i)
    s.p.position[i] += 0.49 * s.c.skin / std::sqrt(3.0) * Vec3(u(rng), u(rng), u(rng));
  EXPECT_FALSE(s.lists.needs_rebuild(s.p));
  expect_lists_exact(s.lists, s.p, s.c, "moved below half the skin");
  for (std::uint32_t i = 0; i < s.p.size(); i += 7) s.p.active[i] = 0;
  s.lists.build(s.p);
  expect_lists_exact(s.lists, s.p, s.c, "every 7th inactive");
}

TEST(NeighborLists, RebuildTriggerIsHalfTheSkinForEveryKind) {
  for (Kind k : {Kind::Fluid, Kind::Shell, Kind::LowerPlate, Kind::UpperPlate}) {
    Cloud s(5);
    std::uint32_t i = k == Kind::Fluid        ? s.p.fluid.begin + 9
                      : k == Kind::Shell      ? s.p.shell.begin + 9
                      : k == Kind::LowerPlate ? s.p.lower_plate.begin + 9
                                              : s.p.upper_plate.begin + 9;
    const Vec3 x0 = s.p.position[i];
    const Vec3 dir = Vec3(1, 2, -2) / 3.0;
    s.p.position[i] = x0 + 0.499 * s.c.skin * dir;
    EXPECT_FALSE(s.lists.needs_rebuild(s.p)) << kind_name(k);
    s.p.position[i] = x0 + 0.501 * s.c.skin * dir;
    EXPECT_TRUE(s.lists.needs_rebuild(s.p)) << kind_name(k);
    s.p.active[i] = 0;  // an inactive particle never asks for a rebuild
    EXPECT_FALSE(s.lists.needs_rebuild(s.p)) << kind_name(k);
  }
}

// The drift pass makes the rebuild test of the particles it moves (Simulation::step), and
// zeroes their forces and stiffness: it must decide as needs_rebuild does, leave the plates
// to needs_rebuild(p, plates), and zero nothing of the plates.
TEST(NeighborLists, DriftPassMakesTheSameRebuildTestAsTheLists) {
  for (Kind k : {Kind::Fluid, Kind::Shell})
    for (const double travel : {0.499, 0.501}) {
      Cloud s(5);
      const std::uint32_t i = (k == Kind::Fluid ? s.p.fluid.begin : s.p.shell.begin) + 9;
      const double dt = 1e-9;
      s.p.velocity[i] = travel * s.c.skin / dt * Vec3(1, 2, -2) / 3.0;  // x moves by travel x skin
      std::vector<Vec3> v_est;
      std::vector<double> stiffness(s.p.size(), 1.0);
      std::fill(s.p.force.begin(), s.p.force.end(), Vec3(0, 0, 1e-30));  // too small to move anything
      const bool moved = opening_kick_drift(test::kThreads, s.p, 0.5 * dt, dt, v_est,
                                            {&s.lists.reference(), s.lists.rebuild_limit_sq(), &stiffness});
      EXPECT_EQ(moved, travel > 0.5) << kind_name(k) << " " << travel;
      EXPECT_EQ(moved, s.lists.needs_rebuild(s.p)) << kind_name(k) << " " << travel;
      for (std::uint32_t j = 0; j < s.p.size(); ++j) {
        const bool free = s.p.fluid.contains(j) || s.p.shell.contains(j);
        EXPECT_EQ(s.p.force[j], free ? Vec3::Zero() : Vec3(0, 0, 1e-30)) << j;
        EXPECT_EQ(stiffness[j], free ? 0.0 : 1.0) << j;
      }
    }
  Cloud s(5);
  const std::uint32_t i = s.p.upper_plate.begin + 9;
  s.p.position[i] += 0.501 * s.c.skin * Vec3(0, 0, -1);
  std::vector<Vec3> v_est;
  EXPECT_FALSE(
      opening_kick_drift(test::kThreads, s.p, 0.0, 0.0, v_est, {&s.lists.reference(), s.lists.rebuild_limit_sq()}))
      << "the drift pass does not test the plates";
  EXPECT_TRUE(s.lists.needs_rebuild(s.p, {s.p.lower_plate, s.p.upper_plate}));
  EXPECT_FALSE(s.lists.needs_rebuild(s.p, {s.p.fluid, s.p.shell}));
}

TEST(NeighborLists, SameListsAtOneAndTwoThreads) {
  std::vector<std::vector<std::uint32_t>> rows[2];
  for (int t : {1, 2}) {
    Cloud s(23, t);
    for (const PairList* l : {&s.lists.fluid_fluid(), &s.lists.fluid_solid(), &s.lists.shell_plate()}) {
      rows[t - 1].push_back(l->offset);
      rows[t - 1].push_back(l->neighbor);
    }
  }
  EXPECT_EQ(rows[0], rows[1]);
}
