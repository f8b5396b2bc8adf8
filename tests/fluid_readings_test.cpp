// The fluid keys of the paper's readings (paper/DEVIATIONS.md D2, D8):
// fluid.density_kernel (LAMMPS sph/rhosum's quadric), fluid.particle_mass
// (the literal 2.7e-15 kg) and coupling.virtual_particles = false (what an
// exported scene runs in LAMMPS), each against a value computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernel_support.hpp"
#include "kernels/lucy_kernel.hpp"
#include "kernels/quadric_kernel.hpp"
#include "scene/scene.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

// The density of the fluid particle farthest from every solid particle (the centre).
double central_density(const Simulation& sim) {
  const ParticleSystem& p = sim.particles();
  Vec3 c = Vec3::Zero();
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) c += p.position[i];
  c /= double(p.fluid.size());
  auto best = p.fluid.begin;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i)
    if ((p.position[i] - c).norm() < (p.position[best] - c).norm()) best = i;
  return p.density[best];
}

}  // namespace

TEST(QuadricKernel, IntegratesToOneAndVanishesAtSupport) {
  const double h = 1.9e-6;
  const QuadricKernel w(h);
  EXPECT_NEAR(test::kernel_integral(w, h), 1.0, 1e-8);
  EXPECT_EQ(w.value(h), 0.0);
  EXPECT_GT(w.value(0.999 * h), 0.0);
  // LAMMPS's form: 2.1541870227 / h^3 (1 - r^2/h^2)^4.
  const double r = 0.37 * h, u = 1 - 0.37 * 0.37;
  EXPECT_NEAR(w.value(r), 2.1541870227086614782 / (h * h * h) * std::pow(u, 4), 1e-12 * w.value(r));
}

TEST(FluidReadings, QuadricDensityKernelStartsTheBulkAtRestDensity) {
  // The default mass follows the density kernel, so either kernel starts at rho0.
  for (const char* kernel : {"lucy", "quadric"}) {
    Simulation sim(test::config_with(test::coarse({std::string("fluid.density_kernel=") + kernel})), test::kThreads);
    EXPECT_NEAR(central_density(sim) / 900.0, 1.0, 1e-12) << kernel;
  }
  const double dl = 1.6e-6, h = 1.1 * dl;
  const Simulation lucy(test::config_with(test::coarse()), test::kThreads);
  const Simulation quadric(test::config_with(test::coarse({"fluid.density_kernel=quadric"})), test::kThreads);
  // m = rho0 / sum_j W_j: the self term plus 6 face neighbours inside h = 1.1 dL.
  const double quadric_sum = QuadricKernel(h).value(0) + 6 * QuadricKernel(h).value(dl);
  const double lucy_sum = LucyKernel(h).value(0) + 6 * LucyKernel(h).value(dl);
  EXPECT_NEAR(quadric.scene().fluid_particle_mass, 900.0 / quadric_sum, 1e-12 * 900.0 / quadric_sum);
  EXPECT_NEAR(lucy.scene().fluid_particle_mass, 900.0 / lucy_sum, 1e-12 * 900.0 / lucy_sum);
}

TEST(FluidReadings, LiteralParticleMassStartsTheCoreCompressed) {
  // Table 1's 2.7e-15 kg: the bulk density is that mass times the lattice kernel sum.
  Simulation sim(test::config_with(test::coarse({"fluid.particle_mass=2.7e-15"})), test::kThreads);
  EXPECT_EQ(sim.scene().fluid_particle_mass, 2.7e-15);
  const double expected = 2.7e-15 * lattice_kernel_sum(1.6e-6, 1.1 * 1.6e-6);
  EXPECT_NEAR(central_density(sim), expected, 1e-9 * expected);
  EXPECT_GT(central_density(sim), 1.1 * 900.0);  // 1.17 rho0 at this dL; 4.1 rho0 at the paper's 1.07 um
}

TEST(FluidReadings, WithoutVirtualParticlesSolidsLeaveTheDensityAlone) {
  // A fluid particle next to the shell: its density misses the solid
  // neighbours' m W terms exactly when the virtual particles are off. The
  // fluid starts sigma = 1.1 dL from the shell, so h = 2.2 dL (the smoothing-
  // length reading) is needed for solids to be inside the kernel at t = 0.
  Simulation with(test::config_with(test::coarse({"fluid.support_ratio=2.2"})), test::kThreads);
  Simulation without(test::config_with(test::coarse({"fluid.support_ratio=2.2", "coupling.virtual_particles=false"})),
                     test::kThreads);
  const ParticleSystem& p = with.particles();
  const LucyKernel w(with.config().support_radius());
  const double m = with.scene().fluid_particle_mass;
  int checked = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end && checked < 50; ++i) {
    double solid_part = 0;
    for (auto j = p.shell.begin; j < p.shell.end; ++j)
      solid_part += m * w.value((p.position[i] - p.position[j]).norm());
    if (solid_part == 0) continue;
    EXPECT_NEAR(with.particles().density[i] - without.particles().density[i], solid_part, 1e-9 * solid_part);
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no fluid particle within h of the shell: the case shows nothing";
}
