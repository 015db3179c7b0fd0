#pragma once
// SIGINT and SIGTERM as an orderly stop. The handler only records the signal; long loops call throwIfInterrupted()
// between units of work (a frame, a viewpoint, a row of a trace), so the exception unwinds through the RAII staging
// (StagingDirectory, writeFileAtomically), which removes what was half-written and leaves a previous complete output
// untouched; `sosvr` then exits 128 + the signal (130 for SIGINT, 143 for SIGTERM). Commands whose partial output is
// the point (hmd record) poll interruptSignal() and finish normally.
#include "sosvr/core/error.hpp"

namespace sosvr {

class Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  int exitCode() const { return 128 + signal_; }

 private:
  int signal_;
};

/// Installs the handlers for SIGINT and SIGTERM (once per process; later calls do nothing).
void installInterruptHandlers();
/// The signal received since installation, or 0.
int interruptSignal();
/// Throws Interrupted when a signal was received.
void throwIfInterrupted();

}  // namespace sosvr
