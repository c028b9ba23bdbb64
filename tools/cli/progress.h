// tools/cli/progress.h — progress of long work on stderr, for a person watching.
//
// Shown only when stderr is a terminal and the command was not given -q:
// a single line rewritten in place ("\r…", at most ten times a second) and
// erased when the work is done, so that it never mixes with the command's
// real output or with its error messages. Nothing at all is written when
// stderr is a file or a pipe (scripts and CI see only messages and results).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace morph::tools {

/// Turns progress on or off for this process (commands call it with !quiet);
/// progress is shown only when this is on and stderr is a terminal.
void enableProgress(bool on);
/// Whether progress lines are being shown.
bool progressShown();
/// Erases the progress line now, if one is on the terminal, so that a
/// message can be printed on a line of its own (the next update redraws it).
/// Commands call it before printing an error.
void clearProgressLine();

/// One piece of long work: `label` and, when `total` > 0, "done/total (p %)".
class Progress {
 public:
  Progress(std::string label, size_t total);
  /// Erases the line.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Reports `done` of the total (drawn when 100 ms have passed since the
  /// last drawing, and at the end).
  void update(size_t done);

 private:
  void draw(size_t done);
  std::string label_;
  size_t total_;
  bool shown_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace morph::tools
