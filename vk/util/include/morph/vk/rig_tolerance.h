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
// ## Keyed arcs (morphArcKeyed; gpuKeyedArcTolerance below)
// The segment k and local time s come from the host (morphRigWeight), the
// same floats on both sides. Then, with the notation of tolerance.h:
// - g = a/(a + (1 − s)(1 − f)), a = s·f: a, 1 − s, 1 − f are identical
//   (correctly rounded, no multiply to fuse); the product (1 − s)(1 − f) may
//   fuse into the add: δden ≤ u(|(1 − s)(1 − f)| + 2den) ≤ 3u·den (all terms
//   positive, each ≤ den); the division, 2.5 ULP on the GPU against 0.5 on
//   the CPU (6u·g): δg ≤ g·3u + 6u·g = 9u·g ≤ 9u (g ≤ 1).
// - x = 0.25·g·θ (0.25·g exact), θ < 2π: δx ≤ θ·9u·g/4 ≤ 9u·x and x < π/2,
//   inside morphSinCos's domain (δsin ≤ 4.0u, δcos ≤ 3.8u, tolerance.h) plus
//   the propagated δx.
// - sh = 2·sin·cos, ch = 1 − 2·sin² (each fusable once): with |sin|, |cos|
//   ≤ 1 and δx entering sin and cos as cos·δx and sin·δx,
//   δsh ≤ 2(4.0u + 3.8u + δx) + 4u ≤ 48u (δx ≤ 9u·π/2 < 14.2u) and
//   δch ≤ 4(4.0u + δx) + 3u ≤ 76u: the half angle's sine and cosine are
//   within 76u where the uniform arc's (computed directly) are within 4u.
// - P + 2sh·(ch·e2 − sh·e1) is the uniform arc's formula without the axial
//   term: its frame and roundings are the uniform arc's, whose measured bound
//   is 187u·M (tolerance.h); the sine and cosine enter it through three
//   products with e1 or e2 (|e1| = |e2| = r ≤ M), each at most 2·|δ|·r:
//   3·2·(76u − 4u)·M = 432u·M more. 187u + 432u < 1024u:
//   keyed arc:     2^-14·M, M = max(|P|∞, |e1|, |P'|∞) (f, the timing, is
//                  not a length and stays out of M);
//   keyed line (θ == 0, P + g·e1, one fusable add per component):
//                  |e1|·9u + u(|g·e1ᵢ| + 2|outᵢ|) ≤ 12u·M per component,
//                  √3·12u < 32u: 2^-19·M.
// Plus, as for every arc, 2^-122/r for flushed squares and 2^-120.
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

/// The largest |GPU − CPU reference| (Euclidean) of one keyed segment's
/// record `r` at any local time (see above).
inline double gpuKeyedArcTolerance(const gpu::MorphArcRecord& r, const glm::vec3& target) {
  const glm::dvec3 p(glm::vec3(r.origin_angle)), e1(glm::vec3(r.radius_axial)), q(target);
  const double radius = std::sqrt(e1.x * e1.x + e1.y * e1.y + e1.z * e1.z);
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), radius, std::abs(q.x), std::abs(q.y),
                                 std::abs(q.z)});
  constexpr double kDenormals = 0x1p-120;
  if (!(r.origin_angle.w > 0.0f)) return std::ldexp(scale, -19) + kDenormals;
  return std::ldexp(scale, -14) + 0x1p-122 / radius + kDenormals;
}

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
      const gpu::MorphRigWeight wt = gpu::morphRigWeight(w, uint32_t(method), csr.segments);
      const size_t at = size_t(e) * csr.segments + wt.segment;
      const glm::vec3 a = gpu::morphRigArc(csr.records[at], csr.axes[at], csr.targets[e], wt, uint32_t(method));
      s += n == 0 ? inf(a) : inf(a - p);
      if (w < 1.0f)
        arcs += method == Evaluation::Keyed ? gpuKeyedArcTolerance(csr.records[at], csr.targets[e])
                                            : gpuTolerance(csr.records[at], csr.targets[e], method, w);
    }
    ++n;
  }
  const double per_op = std::ldexp(s, -21) + 0x1p-120;
  if (kernel == RigKernel::Linear) return n * per_op;
  return arcs + std::max(0, n - 1) * per_op;
}

}  // namespace morph::vk
