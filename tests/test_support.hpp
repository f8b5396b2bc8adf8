#pragma once
// Shared helpers for the test suites: small scenes, hand-built particle sets.
#include <string>
#include <vector>

#include "config/scene_config.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_term.hpp"
#include "neighbor/neighbor_lists.hpp"
#include "particles/bond_network.hpp"
#include "particles/particle_system.hpp"

namespace capsim::test {

// The thread count of the suites' simulations and passes, given explicitly as capsim's commands
// give theirs (2: both the thread-0 buffers and a reduction over a second one are exercised).
inline constexpr int kThreads = 2;

// A scene from built-in defaults plus overrides ("section.key=value").
inline SceneConfig config_with(const std::vector<std::string>& overrides) {
  ConfigSource src = ConfigSource::empty("test");
  for (const auto& o : overrides) src.apply_override(o);
  return load_scene_config(src);
}

// A coarse capsule (about 1.7k shell, 1.5k fluid particles) that runs in seconds.
inline std::vector<std::string> coarse(std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"lattice.spacing=1.6e-6", "output.frame_interval=1e-5", "output.observable_interval=1e-6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

// Particles placed by hand, with neighbour lists over a box around them.
struct ManualSystem {
  ParticleSystem p;
  NeighborLists lists;
  ForceAccumulator acc;
  std::vector<double> stiffness;
  std::vector<Vec3> vest;
  BondNetwork no_bonds;  // the pair terms read none

  void finish(double cutoff, double box = 1e-4) {
    p.finish();
    NeighborPlan plan;
    plan.fluid_fluid = plan.fluid_solid = plan.shell_plate = true;
    plan.cutoff_ff = plan.cutoff_fs = plan.cutoff_sp = cutoff;
    plan.skin = 0.1 * cutoff;
    plan.domain_lo = Vec3::Constant(-box);
    plan.domain_hi = Vec3::Constant(box);
    lists.configure(plan, p, kThreads);
    lists.build(p);
    stiffness.assign(p.size(), 0.0);
    acc.bind(kThreads, p, stiffness);
    acc.track_stiffness = true;
    vest = p.velocity;
  }
  ForceContext context() { return ForceContext{p, vest, lists, no_bonds, 0, 0}; }
  // Runs one term's add_forces on this system (no breaking) and returns its report.
  TermReport add(ForceTerm& term) {
    TermReport report;
    term.add_forces(context(), acc, report);
    return report;
  }
  void zero() {
    std::fill(p.force.begin(), p.force.end(), Vec3::Zero());
    std::fill(stiffness.begin(), stiffness.end(), 0.0);
    acc.potential_energy = 0;
  }
};

}  // namespace capsim::test
