#pragma once
// The shell's bonds: a flat list (for breakage and output) and compressed rows
// per shell particle (for a scatter-free, thread-deterministic force loop).
// A bond breaks for good when r > break_ratio * its break reference length, which is its r0 unless
// set_break_reference gave it another (one length per bond type, or infinity for a bond that never
// breaks: scene/break_reference.hpp); broken_step records when.
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "particles/particle_system.hpp"

namespace capsim {

// Nearest: a lattice axis neighbour, a quad edge or a radial pair of the sphere mesh; next-nearest: a
// face diagonal of the lattice, a quad diagonal or a cross pair between layers. Set by the builder,
// which knows it; the breaking rules of scene/break_reference.hpp read it.
enum class BondType : std::uint8_t { Nearest, NextNearest };

class BondNetwork {
 public:
  void add(std::uint32_t i, std::uint32_t j, double r0, BondType type = BondType::Nearest);
  // Builds the per-particle rows; call once after all bonds are added.
  void finalize(const IndexRange& shell);

  // Marks every intact bond longer than its threshold broken at `step`.
  // Returns the number that broke now.
  std::size_t break_overstretched(const std::vector<Vec3>& x, double break_ratio, std::int64_t step, double time,
                                  int threads);
  // The same test for one bond of squared length r_sq (the fused force pass of
  // forces/bond_loop.hpp). Safe in parallel over distinct bonds; the caller adds
  // the number that broke with count_new_breaks.
  bool break_if_overstretched(std::size_t b, double r_sq, double break_ratio_sq, std::int64_t step, double time) {
    const double rb = break_reference()[b];
    if (!(r_sq > break_ratio_sq * rb * rb)) return false;
    broken_step_[b] = step;
    broken_time_[b] = time;
    return true;
  }
  void count_new_breaks(std::size_t n) { broken_count_ += n; }

  std::size_t size() const { return r0_.size(); }
  std::size_t broken_count() const { return broken_count_; }
  bool intact(std::size_t b) const { return broken_step_[b] < 0; }
  std::uint32_t i(std::size_t b) const { return i_[b]; }
  std::uint32_t j(std::size_t b) const { return j_[b]; }
  double r0(std::size_t b) const { return r0_[b]; }
  BondType type(std::size_t b) const { return type_[b]; }
  // m, per bond: the length break_ratio multiplies (r0 itself unless set_break_reference replaced it).
  const double* break_reference() const { return break_reference_.empty() ? r0_.data() : break_reference_.data(); }
  // One entry per bond (m, > 0; infinity: never breaks). Call after all bonds are added.
  void set_break_reference(std::vector<double> lengths);
  // The per-bond arrays as raw pointers, for the bond loop (forces/bond_loop.hpp) to keep in
  // registers: Eigen's packet stores may alias anything reached through a reference.
  struct Arrays {
    const std::uint32_t* i;
    const std::uint32_t* j;
    const double* r0;                 // m
    const double* break_reference;    // m, what the breaking ratio multiplies (r0 itself by default)
    const std::int64_t* broken_step;  // < 0: intact
  };
  Arrays arrays() const { return {i_.data(), j_.data(), r0_.data(), break_reference(), broken_step_.data()}; }
  const std::vector<std::int64_t>& broken_step() const { return broken_step_; }
  const std::vector<double>& broken_time() const { return broken_time_; }  // s, -1 intact
  // Sets a bond's break record (restart, bonds of particles that left, tests).
  void set_broken(std::size_t b, std::int64_t step, double time);
  // Replaces the whole break record (restart); sizes must match the bonds.
  void restore_record(const std::vector<std::int64_t>& step, const std::vector<double>& time);

  // Row of shell particle p: bond ids in [row_begin(p), row_end(p)).
  std::uint32_t row_begin(std::uint32_t p) const { return row_offset_[p - shell_.begin]; }
  std::uint32_t row_end(std::uint32_t p) const { return row_offset_[p - shell_.begin + 1]; }
  std::uint32_t row_bond(std::uint32_t k) const { return row_bond_[k]; }
  // Intact bonds per particle (0 for non-shell particles), for output.
  std::vector<std::int32_t> intact_per_particle(std::size_t n_particles) const;

 private:
  std::vector<std::uint32_t> i_, j_;
  std::vector<double> r0_;
  std::vector<BondType> type_;
  std::vector<double> break_reference_;  // empty: r0_
  std::vector<std::int64_t> broken_step_;
  std::vector<double> broken_time_;
  std::size_t broken_count_ = 0;
  IndexRange shell_;
  std::vector<std::uint32_t> row_offset_, row_bond_;
};

}  // namespace capsim
