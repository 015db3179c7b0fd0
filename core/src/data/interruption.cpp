#include "sosvr/core/data/interruption.hpp"

#include <csignal>
#include <string>

namespace sosvr {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int signal) { received = signal; }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace

Interrupted::Interrupted(int signal) : Error("interrupted by " + signalName(signal) + "; nothing half-written was kept"), signal_(signal) {}

void installInterruptHandlers() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // blocking reads carry on; the next check stops the work
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
}

int interruptSignal() { return received; }

void throwIfInterrupted() {
  if (const int signal = received; signal != 0) throw Interrupted(signal);
}

}  // namespace sosvr
