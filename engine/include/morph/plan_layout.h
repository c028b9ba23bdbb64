/* morph/plan_layout.h — THE packed per-vertex plan, defined once for C++ and GLSL.
 *
 * Included by the engine (C++17 with GLM) and by the compute shaders (GLSL 450
 * with GL_GOOGLE_include_directive), so both read and evaluate the same bits
 * with the same arithmetic. Keep to the common subset of the two languages:
 * value parameters only, float literals with an f suffix, no references, no
 * overloading, no templates.
 *
 * ## The record: 32 bytes per vertex (two vec4, std430 array stride 32)
 *   origin_angle.xyz  P, the vertex's initial position (bit-exact copy)
 *   origin_angle.w    θ, the turning angle in radians, 0 ≤ θ < π.
 *                     θ == 0 means a straight line.
 *   radius_axial.xyz  θ > 0: e1 = P − C, the radius vector from the centre C to P
 *                            (radius r = |e1|, centre C = P − e1);
 *                     θ == 0: P' − P, the whole displacement.
 *   radius_axial.w    θ > 0: h, the signed distance moved along the axis w by
 *                            t = 1 (the paper's linear motion along the
 *                            transformation plane's normal); θ == 0: 0.
 * plus one 32-bit axis word per vertex, in a second array (4 bytes per vertex):
 *   bits 0–23   q, the rotation axis w as an angle ψ in the plane perpendicular
 *               to e1: w = cos ψ·b1 + sin ψ·b2 with (b1, b2) the orthonormal
 *               basis that morphFrame builds from e1, coded as
 *               tan(ψ/4) = q / 2^23 − 1 in [−1, 1) (ψ in [−π, π)), which decodes
 *               with one division and no trigonometry. The step in ψ is at
 *               most 4·2^-23 rad = 4.8e-7 rad.
 *               The vertex turns by +θ about w (right-hand rule). Unused (0)
 *               when θ == 0.
 *   bits 24–25  kind: MORPH_KIND_* below (how the arc was found; for reports
 *               and debugging, never needed to evaluate).
 *   bits 26–31  reserved, 0.
 * and the target positions P' (read only for t == 1 and by the linear method).
 *
 * ## Keyed plans (MORPH_METHOD_KEYED): K segments, segment-major
 * A keyed plan holds K ≥ 1 segments of records and axis words, segment after
 * segment: record k·N + v is vertex v's arc over t in [k/K, (k+1)/K] (N the
 * vertex count), so a frame reads one segment, 36 bytes per vertex as above.
 * A segment's record is the circle through three points of the vertex's path
 * (its keys, the as-rigid-as-possible shapes at the segment's start, middle
 * and end), with one change: radius_axial.w is not h (a keyed arc has no
 * axial part) but the timing f in (0, 1), the fraction of the arc's angle (of
 * the line's length when θ == 0) covered at the segment's middle. The local
 * time s in [0, 1) of the segment (morphKeyedSegment, morphKeyedLocal) goes
 * through g(s) = s·f / (s·f + (1 − s)·(1 − f)) (morphKeyedTiming: g(0) = 0,
 * g(1/2) = f, g(1) = 1, increasing), and the vertex is at the angle g(s)·θ:
 *   keyed:   P(s) = P + 2 sin(gθ/2)·(cos(gθ/2)·e2 − sin(gθ/2)·e1),
 *            θ == 0: P + g·(end − P), radius_axial.xyz holding end − P.
 * f = 1/2 is constant angular speed. A keyed arc may turn by up to θ < 2π (a
 * path that goes out and comes back within one segment), so sin and cos of
 * gθ/2 come from the quarter angle gθ/4 (within morphSinCos's domain) by the
 * double-angle formulas.
 *
 * Why this shape: the per-frame kernel reads 36 bytes per vertex where a lerp
 * of two vec4 positions reads 32; C is stored relative to P so that nearly
 * straight arcs (huge r, tiny θ) keep their precision in float; the arc is
 * rotation-based so θ up to π is well defined.
 *
 * ## Evaluation, 0 < t < 1 (t ≤ 0 gives P, t ≥ 1 gives P', both bit-exact)
 *   uniform: P(t) = P + 2 sin(tθ/2)·(cos(tθ/2)·e2 − sin(tθ/2)·e1) + t·h·w,
 *            with e2 = w × e1 — constant angular speed along the arc.
 *   paper:   the paper's eq. 17–19: the chord point of the arc's plane,
 *            P + t·(P'' − P) with P'' = the arc's end before the axial part,
 *            projected from C onto the circle, plus t·h·w.
 *   linear:  (1 − t)·P + t·P' (eq. 14–16).
 * sin and cos come from morphSinCos (a polynomial, |error| < 2e-7 on
 * [−π/2, π/2]), not from the GLSL built-ins, whose absolute error Vulkan only
 * bounds by 2^-11.
 */
#ifndef MORPH_PLAN_LAYOUT_H
#define MORPH_PLAN_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
namespace morph {
namespace gpu {
using glm::cross;
using glm::dot;
using glm::length;
using glm::normalize;
using glm::sqrt;
using glm::vec2;
using glm::vec3;
using glm::vec4;
typedef uint32_t uint;
#define MORPH_CONST static constexpr
#define MORPH_FN inline
#else
#define MORPH_CONST const
#define MORPH_FN
#endif

/* Methods, as passed to the evaluators (and the shader's push constants). */
MORPH_CONST uint MORPH_METHOD_PAPER = 0u;
MORPH_CONST uint MORPH_METHOD_UNIFORM = 1u;
MORPH_CONST uint MORPH_METHOD_LINEAR = 2u;
MORPH_CONST uint MORPH_METHOD_KEYED = 3u;

/* Kinds of arc, bits 24–25 of the axis word. */
MORPH_CONST uint MORPH_KIND_LINE = 0u;      /* straight line (θ == 0) */
MORPH_CONST uint MORPH_KIND_OWN = 1u;       /* directory vertex: its own circle */
MORPH_CONST uint MORPH_KIND_PLANE = 2u;     /* stolen θ, centre in the plane, nearest own C */
MORPH_CONST uint MORPH_KIND_FALLBACK = 3u;  /* stolen θ, no own C: side by the donor's sense */

MORPH_CONST uint MORPH_AXIS_BITS = 24u;
MORPH_CONST uint MORPH_AXIS_MASK = 0x00ffffffu;
MORPH_CONST uint MORPH_KIND_SHIFT = 24u;
MORPH_CONST float MORPH_TWO_PI = 6.28318530717958647692f;

struct MorphArcRecord {
  vec4 origin_angle;
  vec4 radius_axial;
};

/* sin and cos of x, |x| ≤ π/2, by Taylor polynomials to x^13 and x^14 in Horner
 * form: truncation error < 6e-10 there, so the float rounding (a few ulp of 1)
 * dominates. Returns vec2(sin x, cos x). */
MORPH_FN vec2 morphSinCos(float x) {
  float x2 = x * x;
  float s = x * (1.0f + x2 * (-1.6666666666666667e-1f + x2 * (8.3333333333333333e-3f +
            x2 * (-1.9841269841269841e-4f + x2 * (2.7557319223985891e-6f +
            x2 * (-2.5052108385441719e-8f + x2 * 1.6059043836821615e-10f))))));
  float c = 1.0f + x2 * (-0.5f + x2 * (4.1666666666666667e-2f + x2 * (-1.3888888888888889e-3f +
            x2 * (2.4801587301587302e-5f + x2 * (-2.7557319223985891e-7f +
            x2 * (2.0876756987868099e-9f - x2 * 1.1470745597729725e-11f))))));
  return vec2(s, c);
}

/* The arc's frame at a vertex: the unit axis w and e2 = w × e1 (the radius
 * vector a quarter turn ahead), decoded from e1 and the axis word. With
 * n = e1/|e1| and (b1, b2) the orthonormal basis of the plane perpendicular to
 * n from Duff et al., "Building an Orthonormal Basis, Revisited" (JCGT 2017),
 * for which b1 × b2 = n: w = cos ψ·b1 + sin ψ·b2 and
 * e2 = w × e1 = |e1|·(sin ψ·b1 − cos ψ·b2). */
struct MorphFrame {
  vec3 w;
  vec3 e2;
  float r; /* |e1| */
};

MORPH_FN MorphFrame morphFrame(vec3 e1, uint axis_word) {
  float r2 = dot(e1, e1);
  float inv_r = 1.0f / sqrt(r2);
  vec3 n = e1 * inv_r;
  float sgn = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (sgn + n.z);
  float b = n.x * n.y * a;
  vec3 b1 = vec3(1.0f + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  vec3 b2 = vec3(b, sgn + n.y * n.y * a, -n.y);
  /* s = tan(ψ/4) in [−1, 1), exact from the 24-bit code; then the half angle
   * by the rational parametrisation (no trigonometry): cos(ψ/2) = (1 − s²)/(1 + s²),
   * sin(ψ/2) = 2s/(1 + s²). */
  float s = float(axis_word & MORPH_AXIS_MASK) * (1.0f / 8388608.0f) - 1.0f;
  float inv = 1.0f / (1.0f + s * s);
  float ch = (1.0f - s * s) * inv;
  float sh = 2.0f * s * inv;
  float cos_psi = 1.0f - 2.0f * sh * sh;
  float sin_psi = 2.0f * sh * ch;
  MorphFrame f;
  f.w = cos_psi * b1 + sin_psi * b2;
  f.r = r2 * inv_r;
  f.e2 = f.r * (sin_psi * b1 - cos_psi * b2);
  return f;
}

/* The unit rotation axis w alone. */
MORPH_FN vec3 morphDecodeAxis(vec3 e1, uint axis_word) { return morphFrame(e1, axis_word).w; }

/* The kind bits of an axis word (MORPH_KIND_*). */
MORPH_FN uint morphKind(uint axis_word) { return axis_word >> MORPH_KIND_SHIFT; }

/* Constant angular speed, 0 < t < 1. */
MORPH_FN vec3 morphArcUniform(MorphArcRecord rec, uint axis_word, float t) {
  vec3 p = vec3(rec.origin_angle);
  float theta = rec.origin_angle.w;
  vec3 e1 = vec3(rec.radius_axial);
  if (theta == 0.0f) return p + t * e1;
  MorphFrame f = morphFrame(e1, axis_word);
  vec2 sc = morphSinCos(0.5f * t * theta);
  return p + (2.0f * sc.x) * (sc.y * f.e2 - sc.x * e1) + (t * rec.radius_axial.w) * f.w;
}

/* The paper's central projection (eq. 17–19), 0 < t < 1. With q = the chord
 * point minus C, C + r·q/|q| = P + t·chord + k·q where
 * k = (r − |q|)/|q| = |chord|²·t(1 − t) / (|q|(r + |q|)), an identity that keeps
 * the result precise when r is huge. At the chord's midpoint through C
 * (θ → π, where the paper's formula is undefined) it returns the arc's midpoint. */
MORPH_FN vec3 morphArcPaper(MorphArcRecord rec, uint axis_word, float t) {
  vec3 p = vec3(rec.origin_angle);
  float theta = rec.origin_angle.w;
  vec3 e1 = vec3(rec.radius_axial);
  if (theta == 0.0f) return p + t * e1;
  MorphFrame f = morphFrame(e1, axis_word);
  vec2 sc = morphSinCos(0.5f * theta);
  vec3 chord = (2.0f * sc.x) * (sc.y * f.e2 - sc.x * e1);
  /* q = e1 + t·chord, written as (c² + (1 − 2t)s²)·e1 + 2tsc·e2 so that near
   * θ = π, t = 0.5 (where q → 0) it does not come from a cancellation. */
  vec3 q = (sc.y * sc.y + (1.0f - 2.0f * t) * sc.x * sc.x) * e1 + (2.0f * t * sc.x * sc.y) * f.e2;
  float r = f.r;
  float ql = sqrt(dot(q, q));
  vec3 axial = (t * rec.radius_axial.w) * f.w;
  if (!(ql > 0.0f)) {
    vec2 m = morphSinCos(0.25f * theta);
    return p + (2.0f * m.x) * (m.y * f.e2 - m.x * e1) + axial;
  }
  float k = dot(chord, chord) * (t * (1.0f - t)) / (ql * (r + ql));
  return p + t * chord + k * q + axial;
}

/* A keyed plan's segment at 0 < t < 1 for K segments: floor(t·K), at most
 * K − 1. Computed once per frame by the host (CPU evaluator and GPU dispatch
 * alike), never per vertex. */
MORPH_FN uint morphKeyedSegment(float t, uint segments) {
  float x = t * float(segments);
  uint k = uint(x);
  return k < segments ? k : segments - 1u;
}

/* The local time in segment k: t·K − k, in [0, 1] (1 only for the last
 * segment's end, which t < 1 never reaches but rounding of t·K may). */
MORPH_FN float morphKeyedLocal(float t, uint segments, uint segment) {
  float s = t * float(segments) - float(segment);
  return s < 1.0f ? s : 1.0f;
}

/* The keyed timing g(s) = s·f / (s·f + (1 − s)·(1 − f)), 0 ≤ s ≤ 1, for
 * 0 < f < 1: exactly 0 at s = 0 and 1 at s = 1, f at s = 1/2 to rounding. */
MORPH_FN float morphKeyedTiming(float s, float f) {
  float a = s * f;
  return a / (a + (1.0f - s) * (1.0f - f));
}

/* A keyed segment's point at local time s (0 ≤ s ≤ 1): the uniform arc's
 * formula at the angle g(s)·θ, 0 ≤ θ < 2π, no axial part; sin and cos of the
 * half angle from the quarter angle q = gθ/4: sin = 2 sin q cos q,
 * cos = 1 − 2 sin² q. s == 0 gives P bit for bit. */
MORPH_FN vec3 morphArcKeyed(MorphArcRecord rec, uint axis_word, float s) {
  vec3 p = vec3(rec.origin_angle);
  float theta = rec.origin_angle.w;
  vec3 e1 = vec3(rec.radius_axial);
  float g = morphKeyedTiming(s, rec.radius_axial.w);
  if (theta == 0.0f) return p + g * e1;
  MorphFrame f = morphFrame(e1, axis_word);
  vec2 q = morphSinCos(0.25f * g * theta);
  float sh = 2.0f * q.x * q.y;
  float ch = 1.0f - 2.0f * q.x * q.x;
  return p + (2.0f * sh) * (ch * f.e2 - sh * e1);
}

/* ## Instances (morph/vk/embed.h Evaluator::cmdEvaluateInstances)
 * Several plans uploaded together (a GpuPlanSet) lie one after another in
 * one buffer: all their records and axis words, plan after plan (each plan's
 * K segments segment-major as above), then all their targets; a directory of
 * MorphPlanEntry, one per plan, says where each begins. An instance table of
 * MorphInstance, in a buffer the host writes (by vkCmdUpdateBuffer, a
 * mapping, or a compute pass of its own), says for each instance which plan,
 * at which time, and where its vertices go. Both are std430 arrays of
 * 32-byte structs of scalars. */
struct MorphPlanEntry {
  uint first_record; /* the plan's segment 0, vertex 0 in the set's records and axis words */
  uint first_target; /* its vertex 0 in the set's targets */
  uint vertex_count; /* N */
  uint segments;     /* K >= 1 (1 but for keyed plans) */
  uint method;       /* MORPH_METHOD_* it is evaluated with */
  uint pad0;
  uint pad1;
  uint pad2;
};

struct MorphInstance {
  uint plan;          /* index of the plan in the set (an instance past the set is skipped) */
  uint output_vertex; /* the output vertex its vertex 0 goes to (the layout's vertex index) */
  float t;            /* the instance's time, 0 <= t <= 1 */
  uint segment;       /* 0 < t < 1: morphKeyedSegment(t, K) (read by keyed plans only) */
  float local;        /* 0 < t < 1: morphKeyedLocal(t, K, segment) (read by keyed plans only) */
  uint pad0;
  uint pad1;
  uint pad2;
};

/* The instance of plan `plan` (K = `segments` of it) at t, its vertex 0 at
 * output vertex `output_vertex`: the segment and local time of a keyed plan
 * computed here (for any plan at 0 < t < 1; only keyed plans read them),
 * once per instance, by the host or by a compute pass that writes the table,
 * with the same arithmetic as cmdEvaluate's. `segments` >= 1. */
MORPH_FN MorphInstance morphInstanceAt(uint plan, uint output_vertex, float t, uint segments) {
  MorphInstance i;
  i.plan = plan;
  i.output_vertex = output_vertex;
  i.t = t;
  i.segment = 0u;
  i.local = 0.0f;
  if (t > 0.0f && t < 1.0f) {
    i.segment = morphKeyedSegment(t, segments);
    i.local = morphKeyedLocal(t, segments, i.segment);
  }
  i.pad0 = 0u;
  i.pad1 = 0u;
  i.pad2 = 0u;
  return i;
}

/* Smooth normals (morph/smooth_normals.h and shaders/normals.comp): a face's
 * contribution is its cross product (twice its area times its unit normal);
 * the vertex normal is the normalised sum, or 0 where the sum is 0. */
MORPH_FN vec3 morphFaceCross(vec3 a, vec3 b, vec3 c) { return cross(b - a, c - a); }
MORPH_FN vec3 morphFinishNormal(vec3 sum) {
  float len2 = dot(sum, sum);
  return len2 > 0.0f ? sum * (1.0f / sqrt(len2)) : vec3(0.0f);
}

#ifdef __cplusplus
static_assert(sizeof(MorphArcRecord) == 32, "the record must match std430: two vec4");
static_assert(sizeof(MorphPlanEntry) == 32 && sizeof(MorphInstance) == 32, "std430: eight scalars");
}  // namespace gpu
}  // namespace morph
#endif
#undef MORPH_CONST
#undef MORPH_FN

#endif /* MORPH_PLAN_LAYOUT_H */
