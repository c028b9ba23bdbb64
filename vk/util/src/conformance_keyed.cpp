// The keyed plans of the conformance suite (conformance_keyed.h).
#include "conformance_keyed.h"

#include <algorithm>
#include <cmath>

#include "keyed/keyed_plan.h"
#include "morph/shapes.h"

namespace morph::vk::detail {

std::vector<float> keyedTimes(uint32_t segments, const std::vector<float>& extra) {
  std::vector<float> ts = extra;
  const uint32_t keys = 2 * segments;
  for (uint32_t j = 1; j < keys; ++j) ts.push_back(float(double(j) / double(keys)));
  for (uint32_t k = 0; k <= segments; ++k) {
    const float boundary = float(double(k) / double(segments));
    ts.push_back(std::nextafter(boundary, 0.0f));
    ts.push_back(std::nextafter(boundary, 1.0f));
  }
  ts.push_back(0x1p-24f);
  ts.push_back(1.0f - 0x1p-24f);
  for (int i = 0; i < 64; ++i) ts.push_back(float((i + 0.5) / 64.0));
  ts.erase(std::remove_if(ts.begin(), ts.end(), [](float t) { return !(t > 0.0f && t < 1.0f); }), ts.end());
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

Status keyedCapsuleCases(std::vector<KeyedPlanCase>* out) {
  const Mesh capsule = capsuleMesh(24, 40, 8, 0.3, 4.0);
  MeshPair pair;
  if (Status s = validatePair(capsule, bent(twisted(capsule, 1.0, 4.0), 0.75 * kPi, 1.0, 4.0), &pair); !s)
    return Status::failure("keyed capsule: " + s.message);
  ArapInterpolation arap;
  if (Status s = ArapInterpolation::create(pair, &arap, 0); !s) return Status::failure("keyed capsule: " + s.message);
  for (uint32_t k : {1u, 2u, 3u, 8u}) {
    KeyedPlanCase c;
    c.name = "keyed_capsule_K" + std::to_string(k);
    if (Status s = buildKeyedPlan(pair, arap, k, 0, &c.plan); !s) return Status::failure("keyed capsule: " + s.message);
    out->push_back(std::move(c));
  }
  return Status::success();
}

}  // namespace morph::vk::detail
