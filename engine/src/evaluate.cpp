#include "morph/evaluate.h"

namespace morph {

glm::vec3 evaluateVertex(const Plan& plan, size_t i, float t, Method method) {
  const gpu::MorphArcRecord& r = plan.records[i];
  if (!(t > 0.0f)) return glm::vec3(r.origin_angle);
  if (!(t < 1.0f)) return plan.targets[i];
  switch (method) {
    case Method::Paper: return gpu::morphArcPaper(r, plan.axes[i], t);
    case Method::Uniform: return gpu::morphArcUniform(r, plan.axes[i], t);
    case Method::Linear: break;
  }
  return (1.0f - t) * glm::vec3(r.origin_angle) + t * plan.targets[i];
}

void evaluate(const Plan& plan, float t, Method method, glm::vec3* out) {
  const size_t n = plan.vertexCount();
  const gpu::MorphArcRecord* rec = plan.records.data();
  const uint32_t* axes = plan.axes.data();
  // Method and endpoints are decided once per call, not per vertex.
  if (!(t > 0.0f)) {
    for (size_t i = 0; i < n; ++i) out[i] = glm::vec3(rec[i].origin_angle);
  } else if (!(t < 1.0f)) {
    for (size_t i = 0; i < n; ++i) out[i] = plan.targets[i];
  } else if (method == Method::Paper) {
    for (size_t i = 0; i < n; ++i) out[i] = gpu::morphArcPaper(rec[i], axes[i], t);
  } else if (method == Method::Uniform) {
    for (size_t i = 0; i < n; ++i) out[i] = gpu::morphArcUniform(rec[i], axes[i], t);
  } else {
    const float s = 1.0f - t;
    for (size_t i = 0; i < n; ++i) out[i] = s * glm::vec3(rec[i].origin_angle) + t * plan.targets[i];
  }
}

std::vector<glm::vec3> evaluate(const Plan& plan, float t, Method method) {
  std::vector<glm::vec3> out(plan.vertexCount());
  evaluate(plan, t, method, out.data());
  return out;
}

}  // namespace morph
