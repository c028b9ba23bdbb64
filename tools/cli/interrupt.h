// tools/cli/interrupt.h — SIGINT and SIGTERM during commands that write files.
//
// While an InterruptScope is alive, the first SIGINT or SIGTERM only records
// the signal (the handler is async-signal-safe: it stores a number); the
// command notices it at its next check (interrupted(), checkInterrupted()),
// unwinds through its normal error path — staged outputs are removed by their
// destructors, files already in place are left as they were — and the
// process exits with 128 + the signal number, as a shell expects. A second
// signal of the same kind takes the default action (terminates at once), so
// a command that does not reach a check can still be stopped.
#pragma once

#include <string>

#include "morph/status.h"

namespace morph::tools {

class InterruptScope {
 public:
  /// Installs the handlers for SIGINT and SIGTERM and clears any earlier signal.
  InterruptScope();
  /// Restores the handlers that were in place before.
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// The signal received inside an InterruptScope (SIGINT or SIGTERM), or 0.
int interruptedSignal();

/// Failure "interrupted by SIGINT (nothing written)" (or SIGTERM) once a
/// signal has arrived; success before.
Status checkInterrupted();

/// The exit code for a command that failed: 128 + signal when it was
/// interrupted, else `code`.
int exitCodeAfterFailure(int code);

}  // namespace morph::tools
