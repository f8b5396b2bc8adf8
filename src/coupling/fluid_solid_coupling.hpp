#pragma once
// Fluid-solid interface (one loop over the fluid_solid list, two effects):
// 1. Virtual particles (the paper's no-slip device): a solid particle j within
//    h of fluid particle i counts in i's density sum with the fluid mass m_f
//    (sph/sph_fluid.cpp), and acts with j's velocity:
//      F_i = -m_f^2 (P_i/rho_i^2 + Pi_ij) grad_i W(r_ij),   F_j = -F_i
//    The pressure part is minus the gradient of the fluid's internal energy
//    sum m_f u(rho_i) (sph/tait_eos.hpp) with respect to x_i and x_j, since
//    rho_i depends on x_j through m_f W(r_ij): energy-consistent
//    (tests/coupling_energy_test.cpp; paper/DEVIATIONS.md D8). The former
//    2 P_i/rho_i^2 (a mirror particle with P_j = P_i) made energy from nothing.
//    Pi_ij (artificial viscosity with v_j = solid velocity) is the no-slip,
//    dissipative part, dropped with coupling.no_slip = false (free slip).
//    With fluid.viscosity_law = morris the no-slip part is Morris's force in
//    place of Pi_ij, the virtual particle taken with the fluid's mass, viscosity
//    and i's density (paper/DEVIATIONS.md D69):
//      F_i = m_f^2 (2 mu) / rho_i^2 (r_ij . grad_i W) / (r_ij^2 + b h^2) (v_i - v_j)
//    coupling.virtual_particles = false drops the virtual particles from the
//    density and from here: Eq. 12 alone, as LAMMPS runs an exported scene.
// 2. Repulsion, Eq. 12 (see repulsion/repulsive_pair.hpp), for r < sigma.
// Fast class, for the contact: its dt bound is the Gershgorin frequency of the
// stiffness Eq. 12 sums into (the virtual particles add none; forces/dt_limits.hpp).
// Its two parts are in different classes: the contact is fast, the virtual
// particles (pressure and no-slip, which read the density pass) slow; under
// integrator.respa > 1 a pass of one class evaluates that part alone (has_part).
#include "forces/force_term.hpp"
#include "forces/pair_loop.hpp"
#include "repulsion/repulsion_lammps.hpp"
#include "repulsion/repulsive_pair.hpp"
#include "sph/sph_fluid.hpp"

namespace capsim {

// Pair evaluator of forces/pair_loop.hpp over the fluid_solid list (owner i
// fluid, j solid): s = -m^2 (P_i/rho_i^2 + Pi_ij) dW/dr / r for r < h (virtual
// particles on), plus Eq. 12's force_over_r for r < sigma; Visc is the viscosity
// law (sph/viscosity_law.hpp), Morris's a non-central part in place of Pi_ij.
// Values and raw pointers, not references: the pair loop keeps them in registers.
template <typename Kernel, typename Visc>
struct CouplingPair {
  const double* density;   // kg/m^3, ParticleSystem::density
  const double* pressure;  // Pa, ParticleSystem::pressure
  const Vec3* v;           // m/s, velocity estimate (solids: their own)
  Kernel w;
  Visc visc;
  RepulsivePair repulsion;
  double m;             // kg, fluid (and virtual) particle mass
  double c_sum;         // m/s, 2 c0
  double h_sq_virtual;  // m^2, h^2 with virtual particles, else 0 (only Eq. 12 acts)
  double sigma_sq;      // m^2, 0 without repulsion
  bool no_slip;
  static constexpr bool kStiffness = true, kEnergy = true, kSkipZero = true;
  static constexpr bool kNonCentral = Visc::kNonCentral;

  struct Owner {
    Vec3 v;
    double rho;
    double p_over_rho_sq;
  };
  Owner owner(const ParticleSystem&, std::uint32_t i) const {
    const double rho = density[i];
    return {v[i], rho, pressure[i] / (rho * rho)};
  }
  double cutoff_sq() const { return std::max(h_sq_virtual, sigma_sq); }
  double pair(const Owner& o, std::uint32_t j, const Vec3& d, double r_sq, PairExtras& out) const {
    double s = 0;
    if (r_sq < h_sq_virtual) {
      const double r = std::sqrt(r_sq);
      if constexpr (Visc::kNonCentral) {
        const double g = w.gradient_over_r(r);
        if (no_slip) out.noncentral = visc.force(o.v - v[j], r_sq, g, m * m, o.rho, o.rho);
        s -= m * m * o.p_over_rho_sq * g;
      } else {
        const double pi = no_slip ? visc.pi((o.v - v[j]).dot(d), r_sq, c_sum, 2.0 * o.rho) : 0.0;
        s -= m * m * (o.p_over_rho_sq + pi) * w.gradient_over_r(r);
      }
    }
    if (r_sq < sigma_sq) {
      const double r = std::sqrt(r_sq);
      s += repulsion.force_over_r(r);
      if (out.want_stiffness) out.stiffness = std::abs(repulsion.stiffness(r));
      if (out.want_energy) out.energy = repulsion.energy(r);
    }
    return s;
  }
};

class FluidSolidCoupling final : public ForceTerm {
 public:
  FluidSolidCoupling(const SphFluid& sph, const RepulsivePair& repulsion, bool no_slip)
      : sph_(sph), repulsion_(repulsion), no_slip_(no_slip) {}
  const char* name() const override { return "fluid-solid coupling"; }
  TermBit bit() const override { return kTermCoupling; }
  Stage stage() const override { return Stage::Repulsion; }
  void plan_neighbors(NeighborPlan& plan) const override;
  bool reads_density() const override { return true; }
  void add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport& report) override;
  TimeClass time_class() const override { return TimeClass::Fast; }
  // Fast: the Eq. 12 contact; slow: the virtual particles.
  bool has_part(TimeClass c) const override {
    return c == TimeClass::Fast ? repulsion_.active() : sph_.virtual_particles();
  }
  void add_dt_limits(const LimitScan& scan, DtLimits& limits) const override {
    limits.add_frequency(TimeClass::Fast, scan.omega_sq_max, name());
  }
  // Eq. 12 between the fluid and each solid type; the virtual particles are not carried.
  void add_lammps(const LammpsContext& ctx, LammpsScript& out) const override;

 private:
  const SphFluid& sph_;
  RepulsivePair repulsion_;
  bool no_slip_;
};

}  // namespace capsim
