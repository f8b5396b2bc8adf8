#pragma once
// The one loop over a neighbour list, templated on a pair evaluator (the
// pattern of HOOMD-blue's PotentialPair<Evaluator>). For every active owner i
// of `owners` and every j of its list within the evaluator's cutoff:
//   s = eval.pair(o, j, d, r_sq, out)  with d = x_i - x_j,
//   F_i += s d, F_j -= s d  (so s > 0 repels),
// plus out.stiffness (N/m) on both and out.energy (J) when the accumulator
// tracks them. In parallel over owners, each thread in its own buffers
// (ForceAccumulator::for_each_owner), so a fixed thread count gives the same
// sums every run.
//
// An evaluator provides:
//   using Owner = ...;  Owner owner(const ParticleSystem&, uint32_t i) const;  what i's pairs share
//   double cutoff_sq() const;                                                   m^2
//   double pair(const Owner&, uint32_t j, const Vec3& d, double r_sq, PairExtras& out) const;
//     (fills out.stiffness / out.energy only when out.want_stiffness / out.want_energy)
//   static constexpr bool kStiffness, kEnergy;  whether it fills out (else no stiffness/energy work)
//   static constexpr bool kSkipZero;            whether s == 0 adds nothing (skips the two force adds)
#include <cstdint>

#include "forces/force_accumulator.hpp"
#include "neighbor/pair_list.hpp"

namespace capsim {

// What an evaluator adds besides s; it fills a field only when the loop asks
// for it (want_*), so a pass that tracks neither computes neither.
struct PairExtras {
  bool want_stiffness = false, want_energy = false;
  double stiffness = 0;  // N/m, |d2U/dr2| of the pair
  double energy = 0;     // J
};

template <typename Eval>
void add_pair_forces(const ParticleSystem& p, const PairList& list, IndexRange owners, const Eval& eval,
                     ForceAccumulator& acc) {
  const double cutoff_sq = eval.cutoff_sq();
  const bool stiffness = Eval::kStiffness && acc.track_stiffness;
  const bool energy = Eval::kEnergy && acc.track_energy;
  // always_inline: GCC 12 otherwise keeps the body out of the owner loop, a call per owner that cost the
  // coupling pass 35 % and the shell-plate pass 55 % more instructions (callgrind, docs/performance.md).
  acc.potential_energy += acc.for_each_owner(
      p, owners, [&](std::uint32_t i, ForceAccumulator::ThreadView & t) __attribute__((always_inline)) {
        const Vec3 xi = p.position[i];
        const typename Eval::Owner o = eval.owner(p, i);
        Vec3 fi = Vec3::Zero();
        for (std::uint32_t n = list.begin(i); n < list.end(i); ++n) {
          const std::uint32_t j = list.neighbor[n];
          const Vec3 d = xi - p.position[j];
          const double r_sq = d.squaredNorm();
          if (r_sq >= cutoff_sq) continue;
          PairExtras out{stiffness, energy};
          const double s = eval.pair(o, j, d, r_sq, out);
          if constexpr (Eval::kStiffness)
            if (stiffness && out.stiffness != 0) {
              t.stiffness[i] += out.stiffness;
              t.stiffness[j] += out.stiffness;
            }
          if constexpr (Eval::kEnergy)
            if (energy) t.energy += out.energy;
          if constexpr (Eval::kSkipZero)
            if (s == 0) continue;
          const Vec3 f = s * d;
          fi += f;
          t.force[j] -= f;
        }
        t.force[i] += fi;
      });
}

}  // namespace capsim
