// tools/cli/interrupt.h — SIGINT and SIGTERM during commands that write files.
//
// While an InterruptScope is alive, the first SIGINT or SIGTERM only records
// the signal (the handler is async-signal-safe: it stores a number and posts
// a semaphore); the command notices it at its next check (interrupted(),
// checkInterrupted()), unwinds through its normal error path — staged outputs
// are removed by their destructors, files already in place are left as they
// were — and the process exits with 128 + the signal number, as a shell
// expects.
//
// Work that reaches no check for long (a sparse factorisation of 500k
// vertices is one library call of tens of seconds; reading a rig's targets)
// is covered by a watchdog thread: when the command has not claimed the
// signal kInterruptGraceMs after it arrived, the watchdog runs the registered
// cleanups (every live OutputCommit's staging, locks and created folders),
// prints the same one line and ends the process with _exit(128 + signal).
// A commit in progress (beginCommit … endCommit) is never cut: the watchdog
// leaves it to finish. A second signal of the same kind takes the default
// action (terminates at once; the next run into the output removes what was
// staged).
#pragma once

#include <functional>
#include <mutex>
#include <string>

#include "morph/status.h"

namespace morph::tools {

/// How long the command has to notice a signal itself before the watchdog
/// stops the process.
constexpr int kInterruptGraceMs = 100;

class InterruptScope {
 public:
  /// Installs the handlers for SIGINT and SIGTERM, clears any earlier signal
  /// and starts the watchdog. `command` ("morph run") prefixes its line.
  explicit InterruptScope(const char* command = "morph");
  /// Stops the watchdog and restores the handlers that were in place before.
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// The signal received inside an InterruptScope (SIGINT or SIGTERM), or 0.
int interruptedSignal();

/// Failure "interrupted by SIGINT (nothing written)" (or SIGTERM) once a
/// signal has arrived, which the command then owns (the watchdog stands
/// aside); success before.
Status checkInterrupted();

/// The exit code for a command that failed: 128 + signal when it was
/// interrupted, else `code`.
int exitCodeAfterFailure(int code);

/// Registers what the watchdog must undo before it ends the process; returns
/// an id for unregisterCleanup. The cleanup runs on the watchdog thread with
/// cleanupLock() held, so code that changes what it undoes holds it too.
int registerCleanup(std::function<void()> cleanup);
void unregisterCleanup(int id);
std::unique_lock<std::mutex> cleanupLock();

/// Brackets a commit: after beginCommit() the watchdog no longer stops the
/// process (a signal during the commit is left to the command). Returns the
/// interrupt's failure instead when a signal has already been claimed.
Status beginCommit();
void endCommit();

}  // namespace morph::tools
