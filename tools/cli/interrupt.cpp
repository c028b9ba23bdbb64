#include "interrupt.h"

#include <csignal>

namespace morph::tools {
namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int, g_previous_term;

extern "C" void onSignal(int signal) { g_signal = signal; }

}  // namespace

InterruptScope::InterruptScope() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // The second signal of a kind takes the default action.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int interruptedSignal() { return int(g_signal); }

Status checkInterrupted() {
  const int s = interruptedSignal();
  if (s == 0) return Status::success();
  return Status::failure(std::string("interrupted by ") + (s == SIGINT ? "SIGINT" : "SIGTERM") +
                         " (nothing written)");
}

int exitCodeAfterFailure(int code) {
  const int s = interruptedSignal();
  return s != 0 ? 128 + s : code;
}

}  // namespace morph::tools
