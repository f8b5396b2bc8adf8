#pragma once
// The shell's springs as a force term: the bond loop (forces/bond_loop.hpp)
// with one bond law (harmonic_bond.hpp, bilinear_bond.hpp) and the optional
// dashpot. Breakage is fused into the pass when ForceContext::breaking is set.
#include "forces/bond_loop.hpp"
#include "forces/force_term.hpp"

namespace capsim {

template <typename Law>
class BondTerm final : public ForceTerm {
 public:
  BondTerm(const Law& law, const BondDashpot& dashpot) : law_(law), dashpot_(dashpot) {}
  const char* name() const override { return "shell bonds"; }
  TermBit bit() const override { return kTermBonds; }
  Stage stage() const override { return Stage::Bonds; }
  void add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport& report) override {
    report.bonds_broken += add_bond_forces(ctx, law_, dashpot_, acc);
  }
  const Law& law() const { return law_; }

 private:
  Law law_;
  BondDashpot dashpot_;
};

}  // namespace capsim
