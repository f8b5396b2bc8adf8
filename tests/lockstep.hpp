#pragma once
// Checks shared by the tests in which two simulations must go on in lockstep (a restored state,
// another integrator setting that must not change the bits).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "simulation/simulation.hpp"

namespace capsim::test {

inline bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// The same step, time, dt and broken bonds, and positions and velocities bit for bit.
inline void expect_lockstep(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.dt(), b.dt());
  EXPECT_EQ(a.bonds().broken_step(), b.bonds().broken_step());
  EXPECT_TRUE(same_bits(a.particles().position, b.particles().position));
  EXPECT_TRUE(same_bits(a.particles().velocity, b.particles().velocity));
}

}  // namespace capsim::test
