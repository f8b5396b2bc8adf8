#include "common/stop_signal.hpp"

#include <csignal>

namespace capsim {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_stop(int sig) { g_signal = sig; }
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
}
int stop_signal_received() { return g_signal; }
void reset_stop_signal() { g_signal = 0; }

}  // namespace capsim
