// morph/status.h — how every fallible engine function reports failure.
//
// Engine functions never throw. A function that can fail returns a Status; an
// empty message means success. Messages are one line, lower-case, without a
// trailing period, and name what is wrong ("vertex 12 has a NaN coordinate").
// Callers that know the file prepend it: "to.obj: vertex 12 has a NaN coordinate".
#pragma once

#include <string>
#include <utility>

namespace morph {

/// Success (empty message) or one line saying what went wrong.
struct Status {
  std::string message;

  /// True when the operation succeeded.
  bool ok() const { return message.empty(); }
  explicit operator bool() const { return ok(); }

  static Status success() { return {}; }
  static Status failure(std::string why) { return Status{std::move(why)}; }
};

}  // namespace morph
