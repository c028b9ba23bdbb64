// tests/support/gpu_reference.h — the GPU tests' comparison with the CPU
// reference: every vertex within vk::gpuTolerance (morph/vk/tolerance.h) of
// morph::evaluate, and the bit-exact endpoints.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/plan.h"
#include "morph/vk/tolerance.h"

namespace morph::test {

/// Adds a failure (naming `what`, the method, t and the first few vertices)
/// for every vertex of `got` farther from evaluate(plan, t, m) than
/// vk::gpuTolerance allows (for a keyed plan, that of t's segment's record);
/// at t ≤ 0 and t ≥ 1, for every vertex not bit for bit P or P'.
inline void expectNearReference(const Plan& plan, const std::vector<glm::vec3>& got, float t, Evaluation m,
                                const std::string& what = "") {
  ASSERT_EQ(got.size(), plan.vertexCount()) << what;
  size_t failures = 0;
  if (!(t > 0.0f) || !(t < 1.0f)) {
    for (size_t i = 0; i < got.size(); ++i) {
      const void* want = !(t > 0.0f) ? static_cast<const void*>(&plan.records[i].origin_angle)
                                     : static_cast<const void*>(&plan.targets[i]);
      if (std::memcmp(&got[i], want, 12) != 0 && failures++ < 5)
        ADD_FAILURE() << what << " " << toString(m) << " t=" << t << " vertex " << i << " is not the endpoint";
    }
    EXPECT_EQ(failures, 0u) << what;
    return;
  }
  const std::vector<glm::vec3> want = evaluate(plan, t, m);
  const size_t first = m == Evaluation::Keyed ? gpu::morphKeyedSegment(t, plan.segments) * got.size() : 0;
  for (size_t i = 0; i < got.size(); ++i) {
    const double err = glm::length(glm::dvec3(got[i]) - glm::dvec3(want[i]));
    const double bound = vk::gpuTolerance(plan.records[first + i], plan.targets[i], m, t);
    if (!(err <= bound) && failures++ < 5)
      ADD_FAILURE() << what << " " << toString(m) << " t=" << t << " vertex " << i << ": error " << err << " > bound "
                    << bound;
  }
  EXPECT_EQ(failures, 0u) << what << " " << toString(m) << " t=" << t;
}

}  // namespace morph::test
