// io/src/gltf_targets.h — the sampled shapes the glTF exporter writes as morph
// targets (private; defined in gltf_targets.cpp with chooseGltfTargetCount).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "morph/evaluate.h"
#include "morph/plan.h"

namespace morph::io_detail {

/// The shape's deltas from the base (the records' P) at t_k = k/count, in
/// float, as the exporter writes them: delta->size() becomes the plan's
/// vertex count.
void gltfTargetDeltas(const Plan& plan, int k, int count, Evaluation method, std::vector<glm::vec3>* delta);

}  // namespace morph::io_detail
