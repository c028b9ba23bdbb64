// tests/io/hostile_support.h — what the tests of hostile input share
// (gltf_resources_test.cpp, input_limits_test.cpp): a reader run in a child
// process (for inputs that would block, or with little memory) and the bytes
// this process has read.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define MORPH_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MORPH_TEST_ASAN 1
#endif
#endif

namespace morph::test {

/// How a child process ended and what it said.
struct ChildResult {
  bool exited = false;  ///< it returned (else a signal ended it)
  int signal = 0;       ///< the signal that ended it
  std::string output;   ///< what `work` returned
};

/// The virtual memory this process holds, in bytes (0 when unknown).
inline uint64_t virtualBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  uint64_t kib = 0;
  while (status >> key) {
    if (key == "VmSize:" && status >> kib) return kib * 1024;
  }
  return 0;
}

/// Runs `work` in a forked child that SIGALRM ends after `seconds`; with
/// `extra_address_space` > 0 the child may map only that many bytes beyond
/// what it holds at the fork (RLIMIT_AS).
inline ChildResult runInChild(const std::function<std::string()>& work, unsigned seconds,
                              uint64_t extra_address_space = 0) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(seconds);
    if (extra_address_space > 0) {
      const rlimit limit{virtualBytes() + extra_address_space, virtualBytes() + extra_address_space};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    const std::string out = work();
    ssize_t ignored = ::write(fds[1], out.data(), out.size());
    (void)ignored;
    ::_exit(0);
  }
  ::close(fds[1]);
  ChildResult result;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) result.output.append(buffer, size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return result;
}

/// The bytes this process has read from files and pipes so far
/// (/proc/self/io rchar); -1 when the system does not tell.
inline int64_t bytesRead() {
  std::ifstream io("/proc/self/io");
  std::string key;
  int64_t value = -1;
  while (io >> key >> value)
    if (key == "rchar:") return value;
  return -1;
}

}  // namespace morph::test
