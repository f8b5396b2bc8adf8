#pragma once
// capsim's default OpenMP wait policy: GOMP_SPINCOUNT=kDefaultSpinCount unless the user set
// OMP_WAIT_POLICY or GOMP_SPINCOUNT (docs/performance.md, "Under load").
//
// libgomp's default spins ~300,000 iterations (a few ms) in a barrier before sleeping. When another
// process holds the second core, the waiting thread spins through most of its time slice while its
// partner is descheduled: a 2-thread bench then costs 1.9x the CPU time of an idle one (2 cores,
// one busy process). 1000 iterations cost 1.06x, at the idle ms/step of libgomp's default
// (scripts/bench_under_load.py).
//
// libgomp reads these variables once, in its ELF constructor, before main(). The capsim binary links
// GCC's static libgomp (CMakeLists.txt), so that this constructor is one of the binary's own, and
// apply_omp_wait_defaults() runs before it from a constructor of the highest user priority (app/main.cpp):
// the process sets its own environment and libgomp reads it, with no second program image. It sets
// CAPSIM_OMP_DEFAULTS=applied beside GOMP_SPINCOUNT (processes started by this one inherit both);
// CAPSIM_OMP_DEFAULTS set to anything beforehand (e.g. off) keeps libgomp's own default.
#include <string>

namespace capsim {

// Iterations of libgomp's spin before a waiting thread sleeps (GOMP_SPINCOUNT).
inline constexpr const char* kDefaultSpinCount = "1000";

// Sets the default in this process's environment unless the user chose. Runs before the C++ runtime of
// the binary is set up: it calls the C library only.
void apply_omp_wait_defaults();

// One phrase saying which wait setting this process runs with, for bench output.
std::string omp_wait_setting();

}  // namespace capsim
