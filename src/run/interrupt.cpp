#include "run/interrupt.hpp"

#include <csignal>

namespace wheelsoil {

namespace {
volatile std::sig_atomic_t g_signal = 0;
void on_interrupt_signal(int signal_number) { g_signal = signal_number; }
}  // namespace

void install_interrupt_handlers() {
  g_signal = 0;
  std::signal(SIGINT, on_interrupt_signal);
  std::signal(SIGTERM, on_interrupt_signal);
}

bool interrupt_requested() { return g_signal != 0; }
int interrupt_signal() { return int(g_signal); }
void request_interrupt(int signal_number) { g_signal = signal_number; }

}  // namespace wheelsoil
