#include "core/interrupt.hpp"

#include <signal.h>

#include <csignal>

#include "core/error.hpp"

namespace wctgv {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int signo) {
  if (received != 0) {
    // The first request was not honoured in time: let the second one act at once.
    ::signal(signo, SIG_DFL);
    ::raise(signo);
    return;
  }
  received = signo;
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // reads and writes in flight complete rather than fail with EINTR
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

int interruptSignal() {
  return received;
}

void throwIfInterrupted(const std::string& what) {
  const int s = received;
  if (s == 0) return;
  throw Interrupted(what + ": interrupted by " + (s == SIGINT ? "SIGINT" : "SIGTERM"));
}

}  // namespace wctgv
