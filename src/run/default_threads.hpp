#pragma once
// The thread count of a new `capsim run` without --threads: the cores that the load average leaves
// free (docs/performance.md, "Under load"). On an idle 2-core machine 2 threads run the paper capsule
// faster than 1; when another process keeps a core busy, a second thread mostly waits for its
// descheduled partner, so 1 is as fast and costs half the CPU time.
#include <optional>
#include <string>

namespace capsim {

// round(cores - load), clamped to [1, cores]: one busy process (load ~1) on 2 cores gives 1 thread,
// an idle machine (load < 0.5) gives 2. A missing load average counts as idle.
int default_threads(int cores, std::optional<double> load);

// The 1-minute load average from /proc/loadavg; nothing if it cannot be read.
std::optional<double> load_average();

// The line `capsim run` prints: "capsim: 2 threads (2 cores, load 0.30; --threads to choose)".
std::string default_threads_message(int threads, int cores, std::optional<double> load);

}  // namespace capsim
