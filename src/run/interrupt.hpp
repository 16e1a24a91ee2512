#pragma once
// SIGINT and SIGTERM during a run: the handler only raises a flag; the time loop stops at the end
// of the current step, flushes every output and writes a checkpoint (model.md 11).
namespace wheelsoil {

// Installs the handlers (idempotent) and clears the flag.
void install_interrupt_handlers();
bool interrupt_requested();
// The signal that raised the flag (0 if none).
int interrupt_signal();
// For tests: raises the flag as a signal would.
void request_interrupt(int signal_number);

}  // namespace wheelsoil
