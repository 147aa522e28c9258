// Ctrl-C (SIGINT) and SIGTERM during a long command: the handler only records
// the signal; the runner then starts no new episode and abandons the ones in
// progress (they are redone on --resume), the results file keeps every
// finished episode, and the command says how to continue and exits with the
// conventional status 128 + signal (130 for Ctrl-C).
#pragma once

namespace hublab::cli {

// Installs the handlers (idempotent).
void install_interrupt_handlers();
// The signal received since, or 0.
int interrupt_signal();

// Thrown by the runner when a signal stops it.
struct Interrupted {
  int signal;
};

}  // namespace hublab::cli
