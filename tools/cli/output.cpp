#include "output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace morph::tools {

std::string frameName(size_t index, const char* extension) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frame_%04zu%s", index, extension);
  return buf;
}

Status checkFrameFinite(const std::vector<glm::vec3>& frame, const std::string& inputs, size_t index, float t,
                        const std::string& method) {
  const auto finite = [](const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  const auto bad = std::find_if_not(frame.begin(), frame.end(), finite);
  if (bad == frame.end()) return Status::success();
  float largest = 0.0f;
  for (const glm::vec3& p : frame)
    for (int c = 0; c < 3; ++c)
      if (std::isfinite(p[c])) largest = std::max(largest, std::fabs(p[c]));
  char where[96];
  if (inputs.empty())
    std::snprintf(where, sizeof where, "frame %zu", index);
  else
    std::snprintf(where, sizeof where, ", frame %zu (t = %.9g)", index, double(t));
  const std::string what = inputs + where;
  const size_t first = size_t(bad - frame.begin());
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
