#pragma once
// The SPH fluid (paper Eqs. 2-6 with LAMMPS semantics): density by summation
// over fluid neighbours and over solid particles acting as virtual fluid
// particles, pressure from the Tait EOS, and the fluid-fluid pressure and
// artificial-viscosity forces:
//   rho_i = sum_j m_j W(r_ij)                                   (self included)
//   F_i   = -sum_j m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W(r_ij),  F_j = -F_i
// grad_i W points from j to i times dW/dr < 0, so positive pressure repels.
#include "common/thread_buffers.hpp"
#include "config/scene_config.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/lucy_kernel.hpp"
#include "sph/tait_eos.hpp"

namespace capsim {

struct SphParams {
  double support;       // m, h
  double rest_density;  // kg/m^3
  double sound_speed;   // m/s
  double alpha;         // -
  double viscosity_b;   // -
  double fluid_mass;    // kg, also the mass of a virtual particle
  DensityKernel density_kernel = DensityKernel::Lucy;
  bool virtual_particles = true;  // solids within h count in the density sum
};

class SphFluid {
 public:
  SphFluid(const SphParams& params, int threads);

  // Writes density and pressure of every active fluid particle.
  void compute_density(const ForceContext& ctx);
  // Fluid-fluid pressure and viscosity forces.
  void add_fluid_forces(const ForceContext& ctx, ForceAccumulator& acc) const;

  const LucyKernel& kernel() const { return kernel_; }
  bool virtual_particles() const { return params_.virtual_particles; }
  const TaitEOS& eos() const { return eos_; }
  const ArtificialViscosity& viscosity() const { return visc_; }
  double fluid_mass() const { return params_.fluid_mass; }

 private:
  template <typename Kernel>
  void sum_density(const ForceContext& ctx, const Kernel& w);
  SphParams params_;
  LucyKernel kernel_;
  TaitEOS eos_;
  ArtificialViscosity visc_;
  int threads_;
  ThreadBuffers<double> density_buffers_;  // thread 0's is p.density itself (bound at the first density pass)
};

}  // namespace capsim
