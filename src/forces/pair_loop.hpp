#pragma once
// The one loop over a neighbour list, templated on a pair evaluator (the
// pattern of HOOMD-blue's PotentialPair<Evaluator>). For every active owner i
// of `owners` and every j of its list within the evaluator's cutoff:
//   s = eval.pair(o, j, d, r_sq, out)  with d = x_i - x_j,
//   F_i += s d + n, F_j -= s d + n  (so s > 0 repels),
// where n = out.noncentral (N) is the part of the pair force not along d (a
// velocity-dependent law such as sph/morris_viscosity.hpp), added only by
// evaluators with kNonCentral: the pair's forces stay equal and opposite.
// plus out.stiffness (N/m) on both and out.energy (J) when the accumulator
// tracks them. In parallel over owners (contiguous blocks, common/static_block.hpp),
// each thread in its own buffers, so a fixed thread count gives the same sums
// every run. The evaluator is copied into each thread's loop: it should hold
// values and raw pointers, not references, so that its fields stay in registers.
//
// An evaluator provides:
//   using Owner = ...;  Owner owner(const ParticleSystem&, uint32_t i) const;  what i's pairs share
//   double cutoff_sq() const;                                                   m^2
//   double pair(const Owner&, uint32_t j, const Vec3& d, double r_sq, PairExtras& out) const;
//     (fills out.stiffness / out.energy only when out.want_stiffness / out.want_energy,
//      which are compile-time constants in the loop)
//   static constexpr bool kStiffness, kEnergy;  whether it fills out (else no stiffness/energy work)
//   static constexpr bool kSkipZero;            whether s == 0 (and n == 0) adds nothing (skips the force adds)
//   static constexpr bool kNonCentral;          whether it fills out.noncentral (else the loop never reads it)
#include <cstdint>

#include "common/bool_dispatch.hpp"
#include "common/static_block.hpp"
#include "forces/force_accumulator.hpp"
#include "neighbor/pair_list.hpp"

namespace capsim {

// What an evaluator adds besides s; it fills a field only when the loop asks
// for it (want_*), so a pass that tracks neither computes neither.
struct PairExtras {
  bool want_stiffness = false, want_energy = false;
  double stiffness = 0;            // N/m, |d2U/dr2| of the pair
  double energy = 0;               // J
  Vec3 noncentral = Vec3::Zero();  // N, on i (minus on j), besides s d; read only with Eval::kNonCentral
};

namespace pair_loop_detail {

// What one thread's pair pass reads and writes, as locals (see forces/bond_loop.hpp:
// through references GCC reloads every pointer after each force store).
struct ThreadArrays {
  const Vec3* x;                  // m
  const std::uint8_t* active;     // ParticleSystem::active
  const std::uint32_t* offset;    // PairList::offset, indexed by owner - list.owners.begin
  const std::uint32_t* neighbor;  // PairList::neighbor
  std::uint32_t list_begin;       // PairList::owners.begin
  Vec3* f;                        // N, this thread's force buffer
  double* stiff;                  // N/m, this thread's stiffness buffer
};

// The owners owners.begin + [block.begin, block.end) of one thread.
template <bool kStiffness, bool kEnergy, typename Eval>
void pair_block(const ThreadArrays a, const Eval eval, const ParticleSystem& p, std::uint32_t owners_begin,
                StaticBlock block, double& energy) {
  const double cutoff_sq = eval.cutoff_sq();
  for (std::int64_t k = block.begin; k < block.end; ++k) {
    const auto i = owners_begin + static_cast<std::uint32_t>(k);
    if (!a.active[i]) continue;
    const Vec3 xi = a.x[i];
    const typename Eval::Owner o = eval.owner(p, i);
    Vec3 fi = Vec3::Zero();
    const std::uint32_t end = a.offset[i - a.list_begin + 1];
    for (std::uint32_t n = a.offset[i - a.list_begin]; n < end; ++n) {
      const std::uint32_t j = a.neighbor[n];
      const Vec3 d = xi - a.x[j];
      const double r_sq = d.squaredNorm();
      if (r_sq >= cutoff_sq) continue;
      PairExtras out{kStiffness, kEnergy};
      const double s = eval.pair(o, j, d, r_sq, out);
      if constexpr (kStiffness)
        if (out.stiffness != 0) {
          a.stiff[i] += out.stiffness;
          a.stiff[j] += out.stiffness;
        }
      if constexpr (kEnergy) energy += out.energy;
      if constexpr (Eval::kSkipZero)
        if (s == 0 && (!Eval::kNonCentral || out.noncentral.isZero(0.0))) continue;
      Vec3 f = s * d;
      if constexpr (Eval::kNonCentral) f += out.noncentral;
      fi += f;
      a.f[j] -= f;
    }
    a.f[i] += fi;
  }
}

}  // namespace pair_loop_detail

template <typename Eval>
void add_pair_forces(const ParticleSystem& p, const PairList& list, IndexRange owners, const Eval& eval,
                     ForceAccumulator& acc) {
  using namespace pair_loop_detail;
  const bool stiffness = Eval::kStiffness && acc.track_stiffness;
  const bool energy = Eval::kEnergy && acc.track_energy;
  OrderedSum energy_sum;
#pragma omp parallel num_threads(acc.threads())
  {
    const int t = ForceAccumulator::thread();
    const ThreadArrays a{p.position.data(), p.active.data(),        list.offset.data(),        list.neighbor.data(),
                         list.owners.begin, acc.force.of(t).data(), acc.stiffness.of(t).data()};
    const StaticBlock block = static_block(std::int64_t(owners.size()), t, omp_get_num_threads());
    double& e = energy_sum.local();
    with_flags(stiffness, energy, [&](auto with_stiffness, auto with_energy) {
      pair_block<decltype(with_stiffness)::value, decltype(with_energy)::value>(a, eval, p, owners.begin, block, e);
    });
  }
  acc.potential_energy += energy_sum.total();
}

}  // namespace capsim
