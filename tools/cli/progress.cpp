#include "progress.h"

#include <cstdio>

#include <unistd.h>

namespace morph::tools {
namespace {
bool g_enabled = false;
bool g_line_drawn = false;  // a progress line is on the terminal now
}

void clearProgressLine() {
  if (!g_line_drawn) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  g_line_drawn = false;
}

void enableProgress(bool on) { g_enabled = on; }

bool progressShown() { return g_enabled && ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)), total_(total), shown_(progressShown()),
      start_(std::chrono::steady_clock::now()), last_(start_) {
  if (shown_) draw(0);
}

Progress::~Progress() {
  if (shown_) clearProgressLine();
}

void Progress::update(size_t done) {
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  draw(done);
}

void Progress::draw(size_t done) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (total_ > 0)
    std::fprintf(stderr, "\r\033[K%s %zu/%zu (%.0f %%), %.1f s", label_.c_str(), done, total_,
                 100.0 * double(done) / double(total_), seconds);
  else
    std::fprintf(stderr, "\r\033[K%s… %.1f s", label_.c_str(), seconds);
  std::fflush(stderr);
  g_line_drawn = true;
}

}  // namespace morph::tools
