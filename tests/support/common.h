// tests/support/common.h — what the CPU tests share: π, a validated pair, its
// plan on the paper's three planes, vector comparisons and the shared data.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "morph/morph.h"
#include "morph/plan.h"

namespace morph::test {


/// The validated pair of `a` and `b`; a validation failure is a test failure
/// (with the validation's message).
MeshPair pairOf(const Mesh& a, const Mesh& b);

/// buildPlan of `pair` on the first `planes` candidate planes (3: XOY, XOZ,
/// YOZ) and the other options' defaults; a failure is a test failure.
Plan planOf(const MeshPair& pair, int planes = 3);

/// EXPECT_NEAR on each coordinate, `what` appended to any failure.
void expectVecNear(const glm::dvec3& got, const glm::dvec3& want, double tol, const std::string& what = "");

/// The folder of the shared meshes (../shared/data beside the source tree, or
/// $MORPH_SHARED_DATA where set); the tests that read it skip without it.
std::string sharedDataDir();

}  // namespace morph::test
