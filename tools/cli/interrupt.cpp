#include "interrupt.h"

#include <semaphore.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <thread>
#include <utility>
#include <vector>

namespace morph::tools {
namespace {

// Who deals with a signal: nobody yet, the command (it saw it at a check),
// the watchdog (it is ending the process), or nobody because a commit runs.
enum State : int { kRunning, kCommandOwns, kWatchdogOwns, kCommitting };

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int, g_previous_term;
sem_t g_wake;
std::atomic<int> g_state{kRunning};
std::atomic<bool> g_stop{false};
std::thread g_watchdog;
const char* g_command = "morph";

std::mutex g_cleanup_mutex;
std::vector<std::pair<int, std::function<void()>>> g_cleanups;
int g_next_cleanup = 0;

extern "C" void onSignal(int signal) {
  const int saved = errno;
  g_signal = signal;
  sem_post(&g_wake);
  errno = saved;
}

const char* signalName(int s) { return s == SIGINT ? "SIGINT" : "SIGTERM"; }

// Waits for a signal; after the grace period, unless the command or a commit
// has it, undoes the registered outputs and ends the process.
void watch() {
  for (;;) {
    while (sem_wait(&g_wake) != 0) {}
    if (g_stop) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kInterruptGraceMs);
    while (!g_stop && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (g_stop) return;
    int expected = kRunning;
    if (!g_state.compare_exchange_strong(expected, kWatchdogOwns)) continue;
    {
      std::lock_guard<std::mutex> lock(g_cleanup_mutex);
      for (auto c = g_cleanups.rbegin(); c != g_cleanups.rend(); ++c) c->second();
    }
    const int s = g_signal;
    const std::string line = std::string("\r\033[K") + g_command + ": interrupted by " + signalName(s) +
                             " (nothing written)\n";
    // Only the erase of a progress line needs a terminal.
    const std::string shown = ::isatty(2) ? line : line.substr(4);
    if (::write(2, shown.data(), shown.size()) < 0) {}
    ::_exit(128 + s);
  }
}

}  // namespace

InterruptScope::InterruptScope(const char* command) {
  g_signal = 0;
  g_command = command;
  g_state = kRunning;
  g_stop = false;
  sem_init(&g_wake, 0, 0);
  g_watchdog = std::thread(watch);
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
  g_stop = true;
  sem_post(&g_wake);
  g_watchdog.join();
  sem_destroy(&g_wake);
}

int interruptedSignal() { return int(g_signal); }

Status checkInterrupted() {
  const int s = interruptedSignal();
  if (s == 0) return Status::success();
  int expected = kRunning;
  g_state.compare_exchange_strong(expected, kCommandOwns);
  return Status::failure(std::string("interrupted by ") + signalName(s) + " (nothing written)");
}

int exitCodeAfterFailure(int code) {
  const int s = interruptedSignal();
  return s != 0 ? 128 + s : code;
}

int registerCleanup(std::function<void()> cleanup) {
  std::lock_guard<std::mutex> lock(g_cleanup_mutex);
  g_cleanups.emplace_back(++g_next_cleanup, std::move(cleanup));
  return g_next_cleanup;
}

void unregisterCleanup(int id) {
  std::lock_guard<std::mutex> lock(g_cleanup_mutex);
  for (auto c = g_cleanups.begin(); c != g_cleanups.end(); ++c)
    if (c->first == id) {
      g_cleanups.erase(c);
      return;
    }
}

std::unique_lock<std::mutex> cleanupLock() { return std::unique_lock<std::mutex>(g_cleanup_mutex); }

Status beginCommit() {
  int expected = kRunning;
  if (g_state.compare_exchange_strong(expected, kCommitting)) return Status::success();
  if (expected == kWatchdogOwns)
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // the watchdog is ending the process
  if (Status s = checkInterrupted(); !s) return s;
  return Status::success();  // a nested commit
}

void endCommit() {
  int expected = kCommitting;
  g_state.compare_exchange_strong(expected, kRunning);
}

}  // namespace morph::tools
