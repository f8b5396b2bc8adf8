#pragma once
// The SPH fluid (paper Eqs. 2-6 with LAMMPS semantics): density by summation
// over fluid neighbours and over solid particles acting as virtual fluid
// particles, pressure from the Tait EOS; the fluid-fluid pressure and
// viscosity forces are the term of sph/fluid_force_term.hpp:
//   rho_i = sum_j m_j W(r_ij)                                   (self included)
//   F_i   = -sum_j m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W(r_ij),  F_j = -F_i
// grad_i W points from j to i times dW/dr < 0, so positive pressure repels.
// The viscosity is the law of fluid.viscosity_law (sph/viscosity_law.hpp): Pi_ij above
// (artificial), or Morris's force along v_ij in its place (morris).
#include <vector>

#include "common/thread_buffers.hpp"
#include "config/scene_config.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "kernels/sph_kernel.hpp"
#include "sph/tait_eos.hpp"
#include "sph/viscosity_law.hpp"

namespace capsim {

struct SphParams {
  double support;                              // m, h
  double rest_density;                         // kg/m^3
  double sound_speed;                          // m/s
  double alpha;                                // -, artificial viscosity (ViscosityLaw::Artificial)
  double viscosity_b;                          // -, guard b h^2 of either law
  double fluid_mass;                           // kg, also the mass of a virtual particle
  SphKernel kernel = SphKernel::Lucy;          // forces and virtual particles
  SphKernel density_kernel = SphKernel::Lucy;  // density sum
  bool virtual_particles = true;               // solids within h count in the density sum
  ViscosityLaw viscosity_law = ViscosityLaw::Artificial;
  double dynamic_viscosity = 0;  // Pa s, mu of ViscosityLaw::Morris
};

class SphFluid {
 public:
  SphFluid(const SphParams& params, int threads);

  // Writes density and pressure of every active fluid particle, and P / rho^2.
  void compute_density(const ForceContext& ctx);
  // P_i / rho_i^2 (m^5 / (kg s^2)) of the last density pass, indexed by particle (fluid entries
  // only): the pressure term of every SPH pair, once per particle instead of once per pair.
  const double* pressure_over_rho_sq() const { return p_over_rho_sq_.data(); }

  const ForceKernel& kernel() const { return kernel_; }
  double support() const { return params_.support; }  // m
  bool virtual_particles() const { return params_.virtual_particles; }
  const TaitEOS& eos() const { return eos_; }
  const FluidViscosity& viscosity() const { return visc_; }
  double fluid_mass() const { return params_.fluid_mass; }
  const SphParams& params() const { return params_; }

 private:
  template <typename Kernel>
  void sum_density(const ForceContext& ctx, const Kernel& kernel);
  SphParams params_;
  ForceKernel kernel_;
  DensityKernelFn density_kernel_;
  TaitEOS eos_;
  FluidViscosity visc_;
  int threads_;
  ThreadBuffers<double> density_buffers_;  // thread 0's is p.density itself (bound at the first density pass)
  std::vector<double> p_over_rho_sq_;      // m^5 / (kg s^2), a cache of the density pass, not state
};

}  // namespace capsim
