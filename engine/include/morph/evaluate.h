// morph/evaluate.h — the CPU reference evaluator: plan + t → positions.
//
// Uses the shared functions of morph/plan_layout.h in float, exactly as the
// compute shader does, so the GPU is checked against the same arithmetic.
// t ≤ 0 returns the initial positions and t ≥ 1 the target positions, bit for
// bit, for every method.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "morph/plan.h"

namespace morph {

/// Writes plan.vertexCount() positions to `out` (caller-owned, that many;
/// 4-byte aligned as any glm::vec3). Bit for bit evaluateVertex for every
/// vertex. Evaluation::Keyed reads the one segment of t (a keyed plan's);
/// the others read segment 0 (every other plan has one). Paper, Uniform and Keyed run several vertices at a time without branches
/// (SIMD where the compiler vectorises), so for the lanes whose result is
/// discarded (a line's arc, say) they may raise floating-point exception flags
/// that the reference would not: do not call it with FP traps enabled.
void evaluate(const Plan& plan, float t, Evaluation method, glm::vec3* out);

/// Convenience form returning a new vector.
std::vector<glm::vec3> evaluate(const Plan& plan, float t, Evaluation method);

/// One vertex (index < plan.vertexCount()).
glm::vec3 evaluateVertex(const Plan& plan, size_t vertex, float t, Evaluation method);

}  // namespace morph
