// SIGINT/SIGTERM as an orderly stop: the handler only records the signal, and long-running work
// polls it between steps (a file written, a time step done) and throws Interrupted there, so
// unwinding removes staging directories and nothing is left half-written. A second signal
// while the first is pending kills the process the default way, for a run that does not poll.
#pragma once

#include <string>

namespace wctgv {

// Installs the handlers for SIGINT and SIGTERM (the executable's main, once).
void installInterruptHandlers();

// The signal received since the handlers were installed (SIGINT, SIGTERM), or 0.
int interruptSignal();

// Interrupted "WHAT: interrupted by SIGINT" when a signal has arrived; nothing otherwise.
void throwIfInterrupted(const std::string& what);

}  // namespace wctgv
