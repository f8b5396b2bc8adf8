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
// libgomp reads these variables in its constructor, before main(), so setting them in main() is too
// late: apply_omp_wait_defaults() sets GOMP_SPINCOUNT and re-executes /proc/self/exe with the same
// argv, once (the guard CAPSIM_OMP_DEFAULTS=applied stops a second round). CAPSIM_OMP_DEFAULTS set to
// anything beforehand (e.g. off) keeps libgomp's own default. Not under valgrind, which would stop
// tracing at the exec.
#include <string>

namespace capsim {

// Iterations of libgomp's spin before a waiting thread sleeps (GOMP_SPINCOUNT).
inline constexpr const char* kDefaultSpinCount = "1000";

// Call first in main(). Returns only when no re-exec was needed or the exec failed (then the run goes
// on with libgomp's default).
void apply_omp_wait_defaults(char** argv);

// One phrase saying which wait setting this process runs with, for bench output.
std::string omp_wait_setting();

}  // namespace capsim
