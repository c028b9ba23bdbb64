#include "output.h"

#include <cmath>
#include <cstdio>

namespace morph::tools {

std::string frameName(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.obj", index);
  return buf;
}

Status checkFrameFinite(const std::vector<glm::vec3>& frame, const std::string& what, const std::string& method) {
  size_t first = frame.size();
  float largest = 0.0f;
  for (size_t i = 0; i < frame.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float x = frame[i][c];
      if (std::isfinite(x))
        largest = std::max(largest, std::fabs(x));
      else if (first == frame.size())
        first = i;
    }
  }
  if (first == frame.size()) return Status::success();
  std::vector<std::string> names;
  for (const char* name : {"keyed", "arap", "linear"})
    if (method != name) names.push_back(name);
  const std::string others = names.size() == 2 ? names[0] + " or " + names[1]
                                               : names[0] + ", " + names[1] + " or " + names[2];
  char line[320];
  std::snprintf(line, sizeof line,
                "%s: vertex %zu is not finite: %s overflowed float with coordinates up to %.3g; "
                "scale the meshes down, or try --method %s",
                what.c_str(), first, method.c_str(), double(largest), others.c_str());
  return Status::failure(line);
}

}  // namespace morph::tools
