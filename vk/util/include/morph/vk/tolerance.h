// morph/vk/tolerance.h — how far a conforming Vulkan implementation may be
// from the CPU reference (morph/evaluate.h), and why.
//
// ## What may differ
// The GPU and the CPU evaluate the same float expressions of
// morph/plan_layout.h. By the Vulkan precision rules ("Precision and
// Operation of SPIR-V Instructions"):
// - OpFAdd, OpFSub, OpFMul are correctly rounded, so given the same inputs
//   both sides get the same bits — except that an implementation may fuse a
//   multiply into the add it feeds (one rounding instead of two);
// - OpFDiv is within 2.5 ULP; sqrt is "inherited from 1.0 / inversesqrt()"
//   (2 ULP, then a division): within about 4.5 ULP. The CPU rounds both
//   correctly (0.5 ULP);
// - denormals may be flushed to zero, as inputs or results of any operation;
// - no reassociation: everything else is the same sequence of operations
//   (the sin and cos are morphSinCos, a polynomial of adds and multiplies,
//   not the GLSL built-ins, which Vulkan bounds only by 2^-11 absolute).
// The CPU may also fuse (a compiler with -ffp-contract=fast and FMA): the
// bound below does not care which side fuses.
//
// ## The derivation
// u = 2^-24 (float's unit roundoff; 1 ULP of x is at most 2u·|x|). First-order
// propagation of those differences through the formulas: every intermediate z
// carries a bound δz on |GPU − CPU|, with
//   z = x·y                      δz = |x|δy + |y|δx           (identical rounding)
//   z = x·y + c, fusable         δz = |x|δy + |y|δx + δc + u(|x·y| + 2|z|)
//   z = x/y                      δz = δx/|y| + |x|δy/y² + 6u|z|    (2.5 + 0.5 ULP)
//   z = sqrt(x)                  δz = δx/(2z) + 10u·z             (4.5 + 0.5 ULP)
// Stage by stage, for a record with r = |e1| (M as below):
//   morphSinCos, |x| ≤ π/2 (Horner, every level fusable)   δ ≤ 4.0u (sin), 3.8u (cos)
//   r² = dot(e1, e1); 1/sqrt(r²)                           relative δ ≤ 19u
//   n = e1/r, then Duff's basis b1, b2 (|a| ≤ 1)           |δb| ≤ 76u each
//   w, e2/r from b1, b2 and sin ψ, cos ψ: s = tan(ψ/4) is exact (a 24-bit
//     integer times 2^-23, minus 1), then 1/(1 + s²) (a division) and a few
//     products give cos ψ, sin ψ within about 8u
//   uniform: P + 2 sin·(cos·e2 − sin·e1) + t·h·w
//   paper:   P + t·chord + k·q + t·h·w, whose k·q = (r − |q|)·q/|q| carries
//            the errors of q amplified by r/|q|, where q is the chord point
//            minus C: |q| = r·sqrt(1 − 4t(1 − t) sin²(θ/2)) ≥ r·cos(θ/2)
// Run over 10^5 random records and the adversarial directions of the corpus
// (e1 along ±x, ±y, ±z, e1.z = ±10^-9·|e1|, θ from 10^-7 to π − 10^-5, t from
// 10^-6 to 1 − 2^-24), the largest bound found is 187u·M for uniform and
// 195u·M·r/|q| for paper. With M = max(|P|∞, |e1|, |h|, |P'|∞):
//   uniform arc:          256u·M        = 2^-16·M
//   paper arc:            2^-16·M·r/|q|, and never more than 2r + 2^-16·M:
//                         both results lie on the arc's circle (radius r
//                         about the same centre, up to rounding), so they are
//                         at most its diameter apart. That cap is what is left
//                         at θ → π, t → 1/2: the chord point passes within
//                         rounding of the centre, its direction is rounding
//                         noise, and two conforming implementations may put
//                         the vertex anywhere on the circle (packArc keeps
//                         θ ≤ 3.14159250f, so |q| ≥ about 7.6e-8·r and the
//                         |q| == 0 midpoint branch is practically never
//                         taken: what is left is rounding noise);
//   linear, and θ == 0 records in every method (P + t·(P' − P) or
//   (1 − t)·P + t·P', one fusable add per component):
//                         ≤ u(|t·e1ᵢ| + 2|outᵢ|) ≤ 8u·M per component,
//                         so 14u·M, taken as 16u·M = 2^-20·M.
// Keyed (morphArcKeyed, local time s, timing f, 0 ≤ θ < 2π, no axial part;
// the host computes s = morphKeyedLocal and the segment, so both sides start
// from the same s and the same record):
//   g = s·f / (s·f + (1 − s)(1 − f)): 1 − s, 1 − f and s·f are identical; the
//     denominator d is fusable (either product into the add): δd ≤ 3u·d; the
//     division then δg ≤ g·3u + 6u·g = 9u·g
//   x = 0.25·g·θ ≤ π/2 (θ < 2π: morphSinCos's domain): δx ≤ 9u·x ≤ 14.2u
//   morphSinCos(x): δsin x ≤ 4.0u + cos x·δx, δcos x ≤ 3.8u + sin x·δx
//   sh = 2 sin x cos x: δsh ≤ 2(cos x·δsin x + sin x·δcos x) ≤ 39.3u;
//   ch = 1 − 2 sin²x (fusable): δch ≤ 4 sin x·δsin x + u(2 sin²x + 2|ch|)
//   v = ch·e2 − sh·e1 (fusable), |v| = r, with the frame's
//     |δe2| ≤ r·(76√2 + 8 + 8 + 19)u ≤ 143u·r (b1, b2, sin ψ, cos ψ, r)
//   out = P + 2sh·v (fusable): 2|sh|·|δv| + 2r·δsh + u(2r + 2|out|)
// The maximum over the half angle gθ/2 in [0, π) of all but the last term is
// 306u·r (at gθ/2 ≈ 2.25: the double angle doubles the sine's error and the
// division's 9u grows with the angle, both where uniform's half angle never
// goes); the last adds at most u(6r + 2√3·M). So 316u·M, taken as
//   keyed arc:            512u·M        = 2^-15·M,
// with M = max(|P|∞, |e1|) (f is a time, not a length, and the segment's
// end lies within 2r of P: the vertex's final P' plays no part), and
//   keyed line (θ == 0, P + g·(end − P)): |e1|·9u (g) + u(3|e1| + 2|P|)
//                         ≤ 15.5u·M, taken as 32u·M = 2^-19·M.
// A flushed s·f (s below about 2^-106) makes g = 0: the vertex moves by less
// than 2π·2^-106·r there, far inside either bound. The denormal terms below
// are those of uniform (the same frame and squares).
// Flushed denormals: a flushed value is off by less than 2^-126. Where that
// value is a length (P, t·e1, …) the output moves by a few 2^-126: 2^-120 is
// added to every bound. Where it is a product of two lengths — the components
// of |e1|², |chord|², |q|² — the relative error it makes is 3·2^-126 over that
// square, which reaches the output multiplied by r: about 16·2^-126/r for
// uniform (through 1/|e1| and the frame), 2^-126/r·(3(r/|q|)² + 1) for paper
// (through k). Both are added: 2^-122/r, times (r/|q|)² for paper. They
// matter only for radii below about 10^-16, where the squares come near
// float's smallest normal number (1.2e-38).
// Check: plan_layout.h compiled for the CPU with FMA contraction everywhere
// (-mfma -ffp-contract=fast: a conforming implementation that fuses, which
// lavapipe does not) stays within 0.25 of these bounds on the corpus and
// 10^5 random records, and with flush-to-zero on as well, within them except
// for the records the section below excludes. For keyed (2026-12-17), the
// same fused build with every division of morphFrame and morphKeyedTiming
// also made 2 ULP off (in a pseudo-random direction) against the plain one,
// on 2·10^6 evaluations of random keyed records (θ up to 2π, f at 2^-20,
// 1/2, 1 − 2^-20 and random, e1 along ±x, ±y, ±z and 10^-9 off the xy
// plane, one in eight a line, s from 2^-24 to 1): 0.10 of the arc bound,
// 0.22 of the line bound.
// (The previous form of this bound, 2^-17·M from "40 operations × 3 ULP × 4M",
// did not follow from its own numbers — 40·3·4·2^-24 is 2^-15.1, not under
// 2^-17 — and ignored how the unit-vector errors are multiplied by r; its
// paper factor 1/max(cos(θ/2), 10^-3) stopped growing at θ = π − 2e-3, so the
// fused build above exceeded it 54-fold at θ = π − 10^-6, t = 0.5.)
//
// ## Not covered
// - t ≤ 0 and t ≥ 1: both sides copy P and P', the bound there is 0 (the
//   conformance suite compares them bit for bit). So is a keyed segment's
//   start (s == 0: g = 0 and sin 0 = 0 exactly, so both give its P).
// - Records outside float's range for morphFrame: |e1|² must be a normal float
//   (about 1.1e-19 ≤ |e1| ≤ 1.8e19), else the CPU gets inf or NaN, or a
//   flushing GPU does where the CPU used a denormal; and e1.z/|e1| must not be
//   a negative denormal, whose flush to −0 flips the basis branch
//   (n.z ≥ 0) and with it the decoded axis. The bound says nothing there.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "morph/morph.h"
#include "morph/plan.h"

namespace morph::vk {

/// The largest |GPU − CPU reference| (Euclidean) a conforming implementation
/// may produce for this record, method and 0 < t < 1 (see above). The
/// default t = 0.5 is the worst case over t. For Evaluation::Keyed, `r` is
/// the record of t's segment (record morphKeyedSegment(t, K)·N + vertex);
/// the bound does not depend on t there.
inline double gpuTolerance(const gpu::MorphArcRecord& r, const glm::vec3& target, Evaluation m, float t = 0.5f) {
  const glm::dvec3 p(glm::vec3(r.origin_angle));
  const glm::dvec3 e1(glm::vec3(r.radius_axial));
  const double radius = std::sqrt(e1.x * e1.x + e1.y * e1.y + e1.z * e1.z);
  double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), radius, std::abs(double(r.radius_axial.w)),
                           std::abs(double(target.x)), std::abs(double(target.y)), std::abs(double(target.z))});
  constexpr double kDenormals = 0x1p-120;
  const double theta = r.origin_angle.w;
  if (m == Evaluation::Keyed) {
    // radius_axial.w is the timing f, not a length; P' is not read.
    scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), radius});
    if (!(theta > 0.0)) return std::ldexp(scale, -19) + kDenormals;
    return std::ldexp(scale, -15) + 0x1p-122 / radius + kDenormals;
  }
  if (m == Evaluation::Linear || !(theta > 0.0)) return std::ldexp(scale, -20) + kDenormals;
  const double arc = std::ldexp(scale, -16);
  const double squares = 0x1p-122 / radius;  // packArc stores arcs with e1 != 0 only
  if (m == Evaluation::Uniform) return arc + squares + kDenormals;
  // Paper: amplified by r/|q| at this t, capped by the circle's diameter.
  const double s = std::sin(0.5 * theta), tt = double(t);
  const double q_over_r = std::sqrt(std::max(0.0, 1.0 - 4.0 * tt * (1.0 - tt) * s * s));
  const double cap = 2.0 * radius + arc;
  const double amplified = q_over_r > 0.0 ? arc / q_over_r + squares / (q_over_r * q_over_r) : cap;
  return std::min(amplified, cap) + kDenormals;
}

}  // namespace morph::vk
