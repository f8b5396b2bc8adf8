#pragma once
// The one loop over the shell's bonds, templated on a bond law (lsm/*_bond.hpp).
// For every intact bond b = (i, j) with d = x_i - x_j, r = |d|:
//   s = law.force_over_r(r, r0) [+ dashpot.force_over_r(d, v_i - v_j, r)],
//   F_i += s d, F_j -= s d,
// plus law.stiffness(r, r0) (N/m) on both and law.energy(r, r0) (J) when the
// accumulator tracks them. With ctx.breaking set, a bond longer than ratio x its
// break reference (r0 unless the scene set another) breaks now (recorded in the BondNetwork) and exerts no force:
// breakage fused into the force pass. In parallel over contiguous blocks of the
// bond list (common/static_block.hpp), each thread adding to both ends in its own
// buffer (reduced in thread order, so a fixed thread count gives identical sums).
#include <cmath>
#include <cstddef>

#include "common/bool_dispatch.hpp"
#include "common/static_block.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"

namespace capsim {

// Optional dashpot along a bond (not in the paper; default off):
//   F_i += -gamma ((v_i - v_j) . e) e,  e = (x_i - x_j)/r,
//   gamma = damping_ratio * 2 sqrt(2 kb * m/2)  (critical damping of one harmonic bond).
// It removes the shell's ringing without touching the static force curve.
struct BondDashpot {
  double gamma = 0;  // N s/m (0: undamped)
  // Scalar s with F_i = s * (x_i - x_j), for relative velocity v_ij.
  double force_over_r(const Vec3& d, const Vec3& v_ij, double r) const { return -gamma * v_ij.dot(d) / (r * r); }
  static double gamma_for(double damping_ratio, double kb, double mass) {
    return damping_ratio * 2.0 * std::sqrt(2.0 * kb * 0.5 * mass);
  }
};

namespace bond_loop_detail {

// What one thread's bond pass reads and writes, as locals: GCC then keeps the
// pointers and parameters in registers, where through references it reloads
// them after every force store (Eigen's packet stores may alias anything).
struct ThreadArrays {
  const Vec3* x;  // m
  const Vec3* v;  // m/s, velocity estimate (the dashpot only)
  BondNetwork::Arrays bond;
  Vec3* f;        // N, this thread's force buffer
  double* stiff;  // N/m, this thread's stiffness buffer
};

// The bonds [begin, end) of one thread, with the accumulator's options fixed at
// compile time so that an untracked quantity costs nothing per bond.
template <bool kDamped, bool kStiffness, bool kEnergy, typename Law>
std::size_t bond_block(const ThreadArrays a, const Law law, const BondDashpot dashpot, const BondBreakRule* rule,
                       BondNetwork& bonds, std::int64_t begin, std::int64_t end, double& energy) {
  const bool breaking = rule != nullptr;
  const double ratio_sq = breaking ? rule->ratio * rule->ratio : 0.0;
  std::size_t broke = 0;
  for (std::int64_t b = begin; b < end; ++b) {
    if (a.bond.broken_step[b] >= 0) continue;
    const std::uint32_t i = a.bond.i[b], j = a.bond.j[b];
    const Vec3 d = a.x[i] - a.x[j];
    const double r_sq = d.squaredNorm(), r0 = a.bond.r0[b], rb = a.bond.break_reference[b];
    // The network's own test, asked only of a bond that fails the same test done here on locals.
    if (breaking && r_sq > ratio_sq * rb * rb &&
        bonds.break_if_overstretched(static_cast<std::size_t>(b), r_sq, ratio_sq, rule->step, rule->time)) {
      ++broke;
      continue;
    }
    const double r = std::sqrt(r_sq);
    double s = law.force_over_r(r, r0);
    if constexpr (kDamped) s += dashpot.force_over_r(d, a.v[i] - a.v[j], r);
    a.f[i] += s * d;
    a.f[j] -= s * d;
    if constexpr (kStiffness) {
      const double k = law.stiffness(r, r0);
      a.stiff[i] += k;
      a.stiff[j] += k;
    }
    if constexpr (kEnergy) energy += law.energy(r, r0);
  }
  return broke;
}

}  // namespace bond_loop_detail

// Returns the number of bonds that broke in this pass.
template <typename Law>
std::size_t add_bond_forces(const ForceContext& ctx, const Law& law, const BondDashpot& dashpot,
                            ForceAccumulator& acc) {
  using namespace bond_loop_detail;
  BondNetwork& bonds = ctx.bonds;
  const auto n = static_cast<std::int64_t>(bonds.size());
  const BondBreakRule* rule = ctx.breaking;
  OrderedSum energy;
  std::size_t broke = 0;
#pragma omp parallel num_threads(acc.threads()) reduction(+ : broke)
  {
    const int t = ForceAccumulator::thread();
    const ThreadArrays a{ctx.particles.position.data(), ctx.velocity_estimate.data(), bonds.arrays(),
                         acc.force.of(t).data(), acc.stiffness.of(t).data()};
    const StaticBlock block = static_block(n, t, omp_get_num_threads());
    double& e = energy.local();
    broke +=
        with_flags(dashpot.gamma > 0, acc.track_stiffness, acc.track_energy, [&](auto damped, auto stiff, auto en) {
          return bond_block<decltype(damped)::value, decltype(stiff)::value, decltype(en)::value>(
              a, law, dashpot, rule, bonds, block.begin, block.end, e);
        });
  }
  acc.potential_energy += energy.total();
  if (rule) bonds.count_new_breaks(broke);
  return broke;
}

}  // namespace capsim
