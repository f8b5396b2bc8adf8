#pragma once
// Eq. 12 repulsion between shell particles and plate particles (see
// repulsion/repulsive_pair.hpp for the energy, force and sign convention), as
// a force term over the shell_plate list. Fast class; its dt bound is the
// Gershgorin frequency of the stiffness it sums into (forces/dt_limits.hpp).
#include "forces/force_term.hpp"
#include "forces/pair_loop.hpp"
#include "repulsion/repulsion_lammps.hpp"
#include "repulsion/repulsive_pair.hpp"

namespace capsim {

// Pair evaluator of forces/pair_loop.hpp: Eq. 12 for r < sigma.
struct RepulsionPair {
  RepulsivePair law;  // a copy, which the pair loop keeps in registers
  static constexpr bool kStiffness = true, kEnergy = true, kSkipZero = false, kNonCentral = false;
  struct Owner {};
  Owner owner(const ParticleSystem&, std::uint32_t) const { return {}; }
  double cutoff_sq() const { return law.cutoff() * law.cutoff(); }
  double pair(const Owner&, std::uint32_t, const Vec3&, double r_sq, PairExtras& out) const {
    const double r = std::sqrt(r_sq);
    if (out.want_stiffness) out.stiffness = std::abs(law.stiffness(r));
    if (out.want_energy) out.energy = law.energy(r);
    return law.force_over_r(r);
  }
};

class ShellPlateRepulsion final : public ForceTerm {
 public:
  explicit ShellPlateRepulsion(const RepulsivePair& law) : law_(law) {}
  const char* name() const override { return "shell-plate repulsion"; }
  TermBit bit() const override { return kTermShellPlate; }
  Stage stage() const override { return Stage::Repulsion; }
  void plan_neighbors(NeighborPlan& plan) const override;
  void add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport& report) override;
  TimeClass time_class() const override { return TimeClass::Fast; }
  void add_dt_limits(const LimitScan& scan, DtLimits& limits) const override {
    limits.add_frequency(TimeClass::Fast, scan.omega_sq_max, name());
  }
  // Eq. 12 between the shell and each plate.
  void add_lammps(const LammpsContext&, LammpsScript& out) const override {
    const int shell = lammps_type(Kind::Shell);
    add_eq12_lammps(law_, {{shell, lammps_type(Kind::LowerPlate)}, {shell, lammps_type(Kind::UpperPlate)}}, out);
  }

 private:
  RepulsivePair law_;
};

}  // namespace capsim
