/* morph/rig_layout.h — how a face rig's frame is summed, defined once for C++
 * and GLSL (the CPU reference morph/rig.h and shaders/rig.comp,
 * shaders/rig_linear.comp include it), so both do the same float operations
 * in the same order. Same language subset as morph/plan_layout.h.
 *
 * ## The frame
 * A rig is a neutral mesh P and K targets, each with its own plan
 * (neutral → target k). For weights w, the frame is
 *     P + Σ_k (arc_k(w_k) − P),
 * summed per vertex over the targets that move it and are active (w_k > 0), in
 * ascending target order, as
 *     value = arc_first;  then  value = value + (arc_k − P)  for each later one
 * — the same sum, written so that a vertex moved by exactly one active target
 * gets that target's arc bit for bit (so w_k = 1 alone gives the target's
 * positions exactly), and one moved by none keeps P bit for bit.
 *
 * ## Weights
 * w ≤ 0 (and NaN) means inactive: the target is skipped (a branch only);
 * w ≥ 1 means the whole target (P' copied, as every plan evaluation does at
 * t ≥ 1). Weights are not extrapolated: arcs are defined on [0, 1].
 * Per frame the host turns each target's weight into a MorphRigWeight
 * (morphRigWeight, once per target, never per vertex): the weight, and for a
 * keyed rig (MORPH_METHOD_KEYED, K segments per entry) the segment of w and
 * its local time, exactly as a keyed plan's evaluation takes them from t
 * (morphKeyedSegment, morphKeyedLocal). Every kernel reads the same table.
 *
 * ## The vertex-major layout the GPU reads (morph/rig.h RigCsr)
 *   offsets[v] … offsets[v + 1]   the entries of vertex v (V + 1 words)
 *   entry_targets[e]             the target of entry e, ascending within a vertex
 *   records[e·K + k], axes[e·K + k]  that target's plan record and axis word
 *                                for v in segment k (morph/plan_layout.h;
 *                                K = 1 but for keyed rigs)
 *   targets[e]                   that target's P' for v (vec4, w = 1)
 * Only the vertices a target moves (at some weight) have an entry for it.
 * The K records of an entry are adjacent (entry-major), not segment-major as
 * in a keyed plan: a range of entries, as the GPU binds them in chunks, is
 * then one range of records, and a record (32 bytes) is a whole memory
 * transaction on GPUs, so reading one in K costs no extra bandwidth.
 *
 * ## The linear rig (classic blend shapes, the baseline)
 *     P + Σ_k w_k·(P'_k − P), w clamped to [0, 1], in ascending target order.
 */
#ifndef MORPH_RIG_LAYOUT_H
#define MORPH_RIG_LAYOUT_H

#include "morph/plan_layout.h"

#ifdef __cplusplus
namespace morph {
namespace gpu {
#define MORPH_FN inline
#else
#define MORPH_FN
#endif

/* One target's weight for a frame, computed by the host once per target:
 * w as given; for MORPH_METHOD_KEYED (0 < w < 1) the segment of w among the
 * rig's `segments` K and its local time (0 and w for every other method, and
 * at w ≤ 0 or w ≥ 1); and K itself, so that entry e's record is
 * records[e·segments + segment]. 16 bytes, std430 stride 16. */
struct MorphRigWeight {
  float w;
  float local;
  uint segment;
  uint segments;
};

MORPH_FN MorphRigWeight morphRigWeight(float w, uint method, uint segments) {
  MorphRigWeight r;
  r.w = w;
  r.local = w;
  r.segment = 0u;
  r.segments = segments;
  if (method == MORPH_METHOD_KEYED && w > 0.0f && w < 1.0f) {
    r.segment = morphKeyedSegment(w, segments);
    r.local = morphKeyedLocal(w, segments, r.segment);
  }
  return r;
}

/* One target's position for this vertex at weight wt.w > 0 (the caller skips
 * inactive targets): P' at w ≥ 1, else the method's evaluation of the record
 * (for MORPH_METHOD_KEYED the record of segment wt.segment, at wt.local). */
MORPH_FN vec3 morphRigArc(MorphArcRecord rec, uint axis_word, vec3 target, MorphRigWeight wt, uint method) {
  float w = wt.w;
  if (!(w < 1.0f)) return target;
  if (method == MORPH_METHOD_LINEAR) return (1.0f - w) * vec3(rec.origin_angle) + w * target;
  if (method == MORPH_METHOD_PAPER) return morphArcPaper(rec, axis_word, w);
  if (method == MORPH_METHOD_KEYED) return morphArcKeyed(rec, axis_word, wt.local);
  return morphArcUniform(rec, axis_word, w);
}

/* The running sum of one vertex: `value` and whether an active target has
 * been added yet. Start with {P, false}. */
struct MorphRigSum {
  vec3 value;
  bool any;
};

/* Adds one active target's position `a` (p = the neutral position). */
MORPH_FN MorphRigSum morphRigAdd(MorphRigSum s, vec3 p, vec3 a) {
  if (s.any) {
    s.value = s.value + (a - p);
  } else {
    s.value = a;
    s.any = true;
  }
  return s;
}

/* Classic blend shapes: adds min(w, 1)·(P' − P), 0 < w (the caller skips the
 * inactive targets, as for the arcs). */
MORPH_FN vec3 morphRigLinearAdd(vec3 sum, vec3 p, vec3 target, float w) {
  float c = w < 1.0f ? w : 1.0f;
  return sum + c * (target - p);
}

#ifdef __cplusplus
static_assert(sizeof(MorphRigWeight) == 16, "the weight must match std430: four words");
}  // namespace gpu
}  // namespace morph
#endif
#undef MORPH_FN

#endif /* MORPH_RIG_LAYOUT_H */
