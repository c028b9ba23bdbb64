// tests/gpu/tolerance.h — how far the GPU may be from the CPU reference, and why.
//
// Both evaluate the same float expressions of morph/plan_layout.h. By the
// Vulkan precision rules ("Precision and Operation of SPIR-V Instructions"):
// - OpFAdd, OpFSub, OpFMul are correctly rounded, but an implementation may
//   fuse a multiply and an add (one rounding instead of two);
// - OpFDiv has at most 2.5 ULP error; sqrt inherits from 1/inversesqrt
//   (inversesqrt: 2 ULP), so about 3 ULP;
// - the GLSL sin/cos built-ins would only be good to 2^-11 absolute: the shaders
//   do not use them (morphSinCos is a polynomial of adds and multiplies).
// So each of the ≈ 40 operations of one evaluation may differ from the CPU's by
// at most ≈ 3 ULP of its result, and no intermediate exceeds ≈ 4·M, where
// M = max(|P|∞, |e1|, |h|) for a record (also |P'|∞ for linear). Summed:
// 40 · 3 · 4 · 2^-24 · M < 2^-17 · M (= 64 float ULPs of M), the bound used.
// The paper method divides by |q| ≥ r·cos(θ/2) (the chord point's distance from
// C), which amplifies the errors of q by up to 1/cos(θ/2): its bound is
// multiplied by that factor.
// At t = 0 and t = 1 both copy the stored positions: the bound there is 0.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "morph/plan.h"

namespace morph::test {

inline double gpuTolerance(const gpu::MorphArcRecord& r, const glm::vec3& target, Method m) {
  const glm::vec3 p(r.origin_angle);
  double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const glm::vec3 e1(r.radius_axial);
  scale = std::max(scale, double(std::sqrt(e1.x * e1.x + e1.y * e1.y + e1.z * e1.z)));
  scale = std::max(scale, double(std::abs(r.radius_axial.w)));
  scale = std::max({scale, double(std::abs(target.x)), double(std::abs(target.y)), double(std::abs(target.z))});
  double bound = std::ldexp(scale, -17);
  if (m == Method::Paper && r.origin_angle.w > 0.0f)
    bound /= std::max(std::cos(0.5 * double(r.origin_angle.w)), 1e-3);
  return bound;
}

}  // namespace morph::test
