#pragma once
// SPH fluid-fluid forces (paper Eqs. 3-4 with LAMMPS sph/taitwater semantics):
//   F_i = -sum_j m^2 (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W(r_ij) + V_ij,  F_j = -F_i
// grad_i W = (x_i - x_j) dW/dr / r with dW/dr < 0, so positive pressure repels
// (s > 0 in the pair loop's convention). The viscosity is the law of fluid.viscosity_law
// (sph/viscosity_law.hpp): artificial, Pi_ij of sph/artificial_viscosity.hpp and V_ij = 0;
// morris, Pi_ij = 0 and V_ij Morris's force along v_ij (sph/morris_viscosity.hpp), the pair
// loop's non-central part.
// No stiffness and no energy term (the fluid's internal energy sum m u(rho) is
// not a pair energy). Its dt bounds, slow class (forces/dt_limits.hpp):
//   acoustic  h / (c + v_max), c = c0 max(1, (rho_max/rho0)^3): the Tait sound speed at
//             the densest fluid particle, c0 (rho/rho0)^3, never below c0
//   viscous   h^2 / (8 nu): artificial, nu = alpha h c0 / 8 (the viscosity alpha stands for,
//             Eq. 5); morris, nu = mu / rho0 (Morris et al.'s 0.125 h^2 / nu); no bound for nu = 0
#include "forces/force_term.hpp"
#include "forces/pair_loop.hpp"
#include "sph/sph_fluid.hpp"

namespace capsim {

// Pair evaluator of forces/pair_loop.hpp over the fluid_fluid half list; Visc is the viscosity law.
// Values and raw pointers, not references: the pair loop keeps them in registers.
template <typename Kernel, typename Visc>
struct FluidPair {
  const double* density;        // kg/m^3, ParticleSystem::density
  const double* p_over_rho_sq;  // m^5 / (kg s^2), P / rho^2 (SphFluid::pressure_over_rho_sq)
  const Vec3* v;                // m/s, velocity estimate
  Kernel w;
  Visc visc;
  double m;      // kg, fluid particle mass
  double c_sum;  // m/s, c_i + c_j = 2 c0
  static constexpr bool kStiffness = false, kEnergy = false, kSkipZero = false;
  static constexpr bool kNonCentral = Visc::kNonCentral;

  struct Owner {
    Vec3 v;
    double p_over_rho_sq;  // P_i / rho_i^2
    double rho;
  };
  Owner owner(const ParticleSystem&, std::uint32_t i) const { return {v[i], p_over_rho_sq[i], density[i]}; }
  double cutoff_sq() const { return w.support() * w.support(); }
  double pair(const Owner& o, std::uint32_t j, const Vec3& d, double r_sq, PairExtras& out) const {
    const double g = w.gradient_over_r(std::sqrt(r_sq));
    if constexpr (Visc::kNonCentral) {
      out.noncentral = visc.force(o.v - v[j], r_sq, g, m * m, o.rho, density[j]);
      return -m * m * (o.p_over_rho_sq + p_over_rho_sq[j]) * g;
    } else {
      const double pi_ij = visc.pi((o.v - v[j]).dot(d), r_sq, c_sum, o.rho + density[j]);
      return -m * m * (o.p_over_rho_sq + p_over_rho_sq[j] + pi_ij) * g;
    }
  }
};

class FluidForceTerm final : public ForceTerm {
 public:
  explicit FluidForceTerm(const SphFluid& sph) : sph_(sph) {}
  const char* name() const override { return "SPH fluid-fluid"; }
  TermBit bit() const override { return kTermSph; }
  Stage stage() const override { return Stage::Sph; }
  void plan_neighbors(NeighborPlan& plan) const override;
  bool reads_density() const override { return true; }
  void add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport& report) override;
  TimeClass time_class() const override { return TimeClass::Slow; }
  void add_dt_limits(const LimitScan& scan, DtLimits& limits) const override;
  // Acoustic: c_i + |v_i| of fluid particle i (-1 for the others); viscous: |v_i|.
  double limit_measure(int id, const ParticleSystem& p, const std::vector<double>& stiffness,
                       std::uint32_t i) const override;
  enum Bound { kAcoustic, kViscous };
  // sph/rhosum (quadric density) and sph/taitwater (Lucy forces; sph/taitwater/morris with the Morris law)
  // between fluid particles; other kernels refused.
  void add_lammps(const LammpsContext& ctx, LammpsScript& out) const override;

 private:
  const SphFluid& sph_;
};

}  // namespace capsim
