// morph/vk/rig_tolerance.h — how far a conforming Vulkan implementation may be
// from the CPU rig reference (morph/rig.h evaluateRig, evaluateRigLinear), and
// why. It builds on morph/vk/tolerance.h (one plan record).
//
// ## Arc kernel
// A vertex with active entries a_1 … a_n (targets ascending; a_k = target k's
// arc at w_k) is value = a_1, then value = value + (a_k − P) (morph/rig_layout.h).
// - Each a_k differs from the CPU's by at most gpuTolerance(record, P', method,
//   w_k) (0 where w_k ≥ 1: both copy P').
// - The subtractions and additions have no multiply to fuse, so each is
//   correctly rounded on both sides; of inputs that already differ by δ,
//   |fl(x) − fl(y)| ≤ δ + 2u·|x| per component (u = 2^-24). With S = |a_1|∞ +
//   Σ_{k>1} |a_k − P|∞, every partial result is at most S per component, so the
//   two operations per later entry add at most 4u·S per component, √3·4u·S ≤
//   2^-21·S in length. Flushed denormals add at most 2^-120 per operation.
// Bound: Σ_k gpuTolerance_k + (n − 1)·(2^-21·S + 2^-120). n ≤ 1: exactly the
// single arc's bound (0 for n = 0: the neutral position is copied).
// ## Linear kernel
// sum = P, then sum = sum + c·(P' − P), c = min(w, 1): the difference has the
// same inputs on both sides (identical), the multiply-add may be fused:
// δ ≤ δsum + u(|c·d| + 2|sum|) ≤ δsum + 3u·S per component with S = |P|∞ +
// Σ|c·d|∞; √3·3u ≤ 2^-21. Bound: n·(2^-21·S + 2^-120).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "morph/rig.h"
#include "morph/vk/rig.h"
#include "morph/vk/tolerance.h"

namespace morph::vk {

/// The largest |GPU − CPU reference| (Euclidean) a conforming implementation
/// may produce at vertex `v` of the rig (its vertex-major form `csr`, neutral
/// position `p`) for `weights`, with the given kernel (see above).
inline double gpuRigTolerance(const RigCsr& csr, const glm::vec3& p, uint32_t v, const float* weights, Evaluation method,
                              RigKernel kernel) {
  auto inf = [](const glm::vec3& x) { return double(std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)})); };
  double arcs = 0.0, s = kernel == RigKernel::Linear ? inf(p) : 0.0;
  int n = 0;
  for (uint32_t e = csr.offsets[v]; e < csr.offsets[v + 1]; ++e) {
    const float w = weights[csr.entry_targets[e]];
    if (!(w > 0.0f)) continue;
    if (kernel == RigKernel::Linear) {
      s += inf(std::min(w, 1.0f) * (csr.targets[e] - p));
    } else {
      const glm::vec3 a = gpu::morphRigArc(csr.records[e], csr.axes[e], csr.targets[e], w, uint32_t(method));
      s += n == 0 ? inf(a) : inf(a - p);
      if (w < 1.0f) arcs += gpuTolerance(csr.records[e], csr.targets[e], method, w);
    }
    ++n;
  }
  const double per_op = std::ldexp(s, -21) + 0x1p-120;
  if (kernel == RigKernel::Linear) return n * per_op;
  return arcs + std::max(0, n - 1) * per_op;
}

}  // namespace morph::vk
