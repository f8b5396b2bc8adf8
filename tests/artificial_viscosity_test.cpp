// capsim's artificial viscosity Pi_ij (paper/DEVIATIONS.md D4), measured from
// the fluid force loop on one approaching pair, against the form LAMMPS's
// pair sph/taitwater uses, and against the paper's Eq. 4 as printed:
//   LAMMPS (Monaghan's form with the pair averages (c_i + c_j)/2, (rho_i + rho_j)/2):
//     Pi_ij = -alpha (c_i + c_j) mu_ij / (rho_i + rho_j),  mu_ij = h (v_ij . r_ij) / (r_ij^2 + b h^2)
//   paper Eq. 4:  Pi_ij = -alpha h c0 (v_ij . r_ij) / (rho_ij (r_ij^2 + b h^2)),  rho_ij = rho_i + rho_j
// (v_ij . r_ij taken as (v_i - v_j) . (x_i - x_j), the same product when both
// differences are j - i). With c_i = c_j = c0, capsim's Pi is exactly twice the
// printed Eq. 4: capsim follows LAMMPS, not the printed equation.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/fluid_force_term.hpp"
#include "sph/sph_fluid.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

struct PairRun {
  double pi_measured;  // m^5 / (kg s^2), from the force difference
  double rho_sum;      // kg/m^3
};

// Two fluid particles at distance r along x, i approaching j at closing speed w.
// The viscous part of the pair force is F(v) - F(0) (same positions, so the same
// density and pressure); F_i = -m^2 Pi grad_i W, grad_i W = (x_i - x_j) dW/dr / r.
PairRun approaching_pair(double h, double r, double c0, double alpha, double b, double m, double w) {
  test::ManualSystem s;
  s.p.add(Kind::Fluid, Vec3(0, 0, 0), m);
  s.p.add(Kind::Fluid, Vec3(r, 0, 0), m);
  s.finish(h);
  SphFluid sph({h, 900.0, c0, alpha, b, m}, test::kThreads);
  const ForceContext ctx{s.p, s.vest, s.lists, s.no_bonds, 0, 0};
  const auto force_on_0 = [&](double speed) {
    s.vest[0] = Vec3(speed, 0, 0);  // i = 0 moves toward j = 1
    s.vest[1] = Vec3::Zero();
    s.zero();
    sph.compute_density(ctx);
    FluidForceTerm term(sph);
    s.add(term);
    s.acc.reduce(s.p);
    return s.p.force[0];
  };
  const Vec3 visc = force_on_0(w) - force_on_0(0.0);
  const Vec3 d = s.p.position[0] - s.p.position[1];
  const double g = std::get<LucyKernel>(sph.kernel()).gradient_over_r(d.norm());
  return {-visc.dot(d) / (m * m * g * d.squaredNorm()), s.p.density[0] + s.p.density[1]};
}

}  // namespace

TEST(ArtificialViscosity, IsTheLammpsFormAndTwiceThePrintedEq4) {
  // Validation-scene values: h = 1.1 dL, c0 = 1.1 m/s, alpha = 8 nu / (h c0) (Eq. 5).
  const double dl = 1.07e-6, h = 1.1 * dl, c0 = 1.1, b = 0.01, nu = 1e-3 / 900.0;
  const double alpha = 8 * nu / (h * c0), m = 6.6e-16;
  for (double r : {0.7 * dl, dl}) {
    const double w = 0.05;  // m/s closing speed
    const PairRun run = approaching_pair(h, r, c0, alpha, b, m, w);
    const double vdotr = (-w) * r;  // (v_i - v_j) . (x_i - x_j) < 0: approaching
    const double mu = h * vdotr / (r * r + b * h * h);
    const double lammps = -alpha * (c0 + c0) * mu / run.rho_sum;
    const double printed_eq4 = -alpha * h * c0 / run.rho_sum * vdotr / (r * r + b * h * h);
    // 1e-9: the viscous force is the difference of two force evaluations whose
    // pressure parts cancel exactly (same positions), so only rounding remains.
    EXPECT_GT(run.pi_measured, 0.0);
    EXPECT_NEAR(run.pi_measured, lammps, 1e-9 * lammps) << "r = " << r / dl << " dL";
    EXPECT_NEAR(run.pi_measured / printed_eq4, 2.0, 1e-9) << "r = " << r / dl << " dL";
  }
  // Separating pairs feel none (LAMMPS: only delVdotDelR < 0).
  const PairRun apart = approaching_pair(h, dl, c0, alpha, b, m, -0.05);
  EXPECT_EQ(apart.pi_measured, 0.0);
}
