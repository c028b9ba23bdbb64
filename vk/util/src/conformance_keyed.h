// conformance_keyed.h — the keyed plans of the conformance suite
// (morph/vk/conformance.h): the bent capsule's real keyed plans and the
// interior times every keyed case is checked at. Internal to morph_vk_util.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "morph/plan.h"
#include "morph/status.h"

namespace morph::vk::detail {

/// A generated keyed case: its name and plan (Plan::segments = K).
struct KeyedPlanCase {
  std::string name;
  Plan plan;
};

/// The interior times a keyed case of `segments` segments is checked at,
/// sorted, each once, all in (0, 1): `extra`; the keys j/(2K) (segment
/// starts, middles, ends); the floats next to every segment boundary k/K on
/// both sides (and next to 0 and 1); 2^-24 and 1 − 2^-24; and 64 evenly spread
/// times (i + 0.5)/64.
std::vector<float> keyedTimes(uint32_t segments, const std::vector<float>& extra);

/// buildKeyedPlan on a capsule (1,298 vertices: not a multiple of the
/// 64-entry blocks, so every segment after the first is bound with a skew)
/// twisted by 1 rad and bent by 3π/4, for K = 1, 2, 3 and 8: cases
/// "keyed_capsule_K1" … "keyed_capsule_K8". Fails where the ARAP
/// interpolation does.
Status keyedCapsuleCases(std::vector<KeyedPlanCase>* out);

}  // namespace morph::vk::detail
