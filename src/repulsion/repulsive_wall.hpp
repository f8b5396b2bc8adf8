#pragma once
// Analytic plate: Eq. 12 evaluated at a particle's normal distance d from the
// plate's contact plane, as if the plate particle directly below it were the
// only one in range (the form of LAMMPS fix wall/lj126):
//   U(d) = eps [ (sigma/d)^a - (sigma/d)^b ]  for d < sigma     [J]
//   F(d) = -dU/dd, pushing the particle away from the plane.
// Why not the layer-integrated (smeared) form: with sigma = 1.1 dL one plate
// layer is far from smooth, and the capsule is built in registry with the
// plate lattice, so each contacting shell particle meets one plate particle
// head-on. The smeared law vanishes at d = sigma where Eq. 12 jumps, and
// differed from the particle plates by 22 % of the peak force; this law
// follows them (tests/plates_test.cpp states the tolerance).
#include "repulsion/repulsive_pair.hpp"

namespace capsim {

class RepulsiveWall {
 public:
  explicit RepulsiveWall(const RepulsivePair& pair) : pair_(pair) {}

  double cutoff() const { return pair_.cutoff(); }
  double energy(double d) const { return pair_.energy(d); }
  double force(double d) const { return pair_.force(d); }
  double stiffness(double d) const { return std::abs(pair_.stiffness(d)); }

 private:
  RepulsivePair pair_;
};

}  // namespace capsim
