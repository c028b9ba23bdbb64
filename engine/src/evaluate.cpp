#include "morph/evaluate.h"

#include <cfloat>
#include <cmath>

namespace morph {

glm::vec3 evaluateVertex(const Plan& plan, size_t i, float t, Evaluation method) {
  const gpu::MorphArcRecord& r = plan.records[i];
  if (!(t > 0.0f)) return glm::vec3(r.origin_angle);
  if (!(t < 1.0f)) return plan.targets[i];
  switch (method) {
    case Evaluation::Projection: return gpu::morphArcPaper(r, plan.axes[i], t);
    case Evaluation::Uniform: return gpu::morphArcUniform(r, plan.axes[i], t);
    case Evaluation::Keyed: {
      const uint32_t k = gpu::morphKeyedSegment(t, plan.segments);
      const size_t at = size_t(k) * plan.vertexCount() + i;
      return gpu::morphArcKeyed(plan.records[at], plan.axes[at], gpu::morphKeyedLocal(t, plan.segments, k));
    }
    case Evaluation::Linear: break;
  }
  return (1.0f - t) * glm::vec3(r.origin_angle) + t * plan.targets[i];
}

namespace {

// The batch path: kLanes vertices at a time, copied into structure-of-arrays
// form, evaluated by one loop over the lanes without branches (each early
// return of the shared function becomes a select), which GCC and Clang
// vectorise at -O2/-O3 with baseline SSE2 (NEON on AArch64), and copied back.
//
// Why the result is bit for bit that of evaluateVertex: every lane performs
// the shared function's float operations (+ − × ÷ sqrt, IEEE in SSE lanes as
// in scalar code) in the same order — morphFrame and morphSinCos are called
// as they are, and the arc formulas below are copies of morphArcUniform's and
// morphArcPaper's lines — and engine/CMakeLists.txt compiles this file with
// -ffp-contract=off, so nothing is fused into an FMA on one path and not on
// the other (its -fno-math-errno and -fno-trapping-math only let GCC turn the
// selects into blends: errno and FP traps are not values). A select returns
// exactly the value the reference returns, computed the same way; the other
// lane values (NaN or Inf for a line whose e1 is 0, say) are dropped. The
// rare paper lanes whose chord point is the centre (q = 0) are redone by the
// shared function itself, and so are the last n mod kLanes vertices. The test
// Evaluate.BatchIsBitIdenticalToTheReference (tests/engine/evaluate_test.cpp) checks
// it; a change to the shared functions that is not copied here fails it.
constexpr size_t kLanes = 8;

// Where float arithmetic is carried out in a wider format (x87 without SSE:
// FLT_EVAL_METHOD != 0), where a value is rounded to float depends on register
// allocation, and the batch and the scalar code could round differently:
// there the scalar loop does all the work.
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
constexpr bool kBatches = true;
#else
constexpr bool kBatches = false;
#endif

// One batch of records, transposed.
struct Lanes {
  float px[kLanes], py[kLanes], pz[kLanes], theta[kLanes];
  float ex[kLanes], ey[kLanes], ez[kLanes], h[kLanes];
  uint32_t word[kLanes];
  float ox[kLanes], oy[kLanes], oz[kLanes];
  int32_t centre[kLanes];
};

void load(const gpu::MorphArcRecord* rec, const uint32_t* axes, Lanes* b) {
  for (size_t l = 0; l < kLanes; ++l) {
    b->px[l] = rec[l].origin_angle.x;
    b->py[l] = rec[l].origin_angle.y;
    b->pz[l] = rec[l].origin_angle.z;
    b->theta[l] = rec[l].origin_angle.w;
    b->ex[l] = rec[l].radius_axial.x;
    b->ey[l] = rec[l].radius_axial.y;
    b->ez[l] = rec[l].radius_axial.z;
    b->h[l] = rec[l].radius_axial.w;
    b->word[l] = axes[l];
  }
}

void store(const Lanes& b, glm::vec3* out) {
  for (size_t l = 0; l < kLanes; ++l) out[l] = glm::vec3(b.ox[l], b.oy[l], b.oz[l]);
}

// The shared arc function of kEvaluation (Projection, Uniform or Keyed) on every lane, but for
// morphArcPaper's q = 0 return (the arc's midpoint): such a lane gets its
// `centre` flag set instead, and its output is left to the caller. Returns
// whether any lane has the flag.
template <Evaluation kEvaluation>
bool arcLanes(float t, Lanes* b) {
  int32_t any_centre = 0;
  for (size_t l = 0; l < kLanes; ++l) {
    const glm::vec3 p(b->px[l], b->py[l], b->pz[l]);
    const float theta = b->theta[l];
    const glm::vec3 e1(b->ex[l], b->ey[l], b->ez[l]);
    glm::vec3 line = p + t * e1;  // the θ == 0 return of Uniform and Projection
    const gpu::MorphFrame f = gpu::morphFrame(e1, b->word[l]);
    glm::vec3 arc;
    int32_t at_centre = 0;
    if constexpr (kEvaluation == Evaluation::Uniform) {
      // morphArcUniform, line for line.
      const glm::vec2 sc = gpu::morphSinCos(0.5f * t * theta);
      arc = p + (2.0f * sc.x) * (sc.y * f.e2 - sc.x * e1) + (t * b->h[l]) * f.w;
    } else if constexpr (kEvaluation == Evaluation::Keyed) {
      // morphArcKeyed, line for line (t is the segment's local time).
      const float g = gpu::morphKeyedTiming(t, b->h[l]);
      line = p + g * e1;
      const glm::vec2 q = gpu::morphSinCos(0.25f * g * theta);
      const float sh = 2.0f * q.x * q.y;
      const float ch = 1.0f - 2.0f * q.x * q.x;
      arc = p + (2.0f * sh) * (ch * f.e2 - sh * e1);
    } else {
      // morphArcPaper, line for line.
      const glm::vec2 sc = gpu::morphSinCos(0.5f * theta);
      const glm::vec3 chord = (2.0f * sc.x) * (sc.y * f.e2 - sc.x * e1);
      const glm::vec3 q =
          (sc.y * sc.y + (1.0f - 2.0f * t) * sc.x * sc.x) * e1 + (2.0f * t * sc.x * sc.y) * f.e2;
      const float r = f.r;
      const float ql = std::sqrt(glm::dot(q, q));
      const glm::vec3 axial = (t * b->h[l]) * f.w;
      const float k = glm::dot(chord, chord) * (t * (1.0f - t)) / (ql * (r + ql));
      arc = p + t * chord + k * q + axial;
      at_centre = theta != 0.0f && !(ql > 0.0f) ? 1 : 0;
    }
    const bool is_line = theta == 0.0f;
    b->ox[l] = is_line ? line.x : arc.x;
    b->oy[l] = is_line ? line.y : arc.y;
    b->oz[l] = is_line ? line.z : arc.z;
    // 32-bit flags, as wide as the floats, so that the loop vectorises.
    b->centre[l] = at_centre;
    any_centre |= at_centre;
  }
  return any_centre != 0;
}

template <Evaluation kEvaluation>
void evaluateArcs(const gpu::MorphArcRecord* rec, const uint32_t* axes, size_t n, float t,
                  glm::vec3* out) {
  Lanes b;
  size_t i = 0;
  for (; kBatches && i + kLanes <= n; i += kLanes) {
    load(rec + i, axes + i, &b);
    const bool any_centre = arcLanes<kEvaluation>(t, &b);
    store(b, out + i);
    if (any_centre)
      for (size_t l = 0; l < kLanes; ++l)
        if (b.centre[l]) out[i + l] = gpu::morphArcPaper(rec[i + l], axes[i + l], t);
  }
  // The last n mod kLanes vertices: the shared functions themselves.
  for (; i < n; ++i) {
    if constexpr (kEvaluation == Evaluation::Projection) out[i] = gpu::morphArcPaper(rec[i], axes[i], t);
    else if constexpr (kEvaluation == Evaluation::Keyed) out[i] = gpu::morphArcKeyed(rec[i], axes[i], t);
    else out[i] = gpu::morphArcUniform(rec[i], axes[i], t);
  }
}

}  // namespace

void evaluate(const Plan& plan, float t, Evaluation method, glm::vec3* out) {
  const size_t n = plan.vertexCount();
  const gpu::MorphArcRecord* rec = plan.records.data();
  const uint32_t* axes = plan.axes.data();
  // Evaluation and endpoints are decided once per call, not per vertex.
  if (!(t > 0.0f)) {
    for (size_t i = 0; i < n; ++i) out[i] = glm::vec3(rec[i].origin_angle);
  } else if (!(t < 1.0f)) {
    for (size_t i = 0; i < n; ++i) out[i] = plan.targets[i];
  } else if (method == Evaluation::Projection) {
    evaluateArcs<Evaluation::Projection>(rec, axes, n, t, out);
  } else if (method == Evaluation::Uniform) {
    evaluateArcs<Evaluation::Uniform>(rec, axes, n, t, out);
  } else if (method == Evaluation::Keyed) {
    const uint32_t k = gpu::morphKeyedSegment(t, plan.segments);
    const size_t at = size_t(k) * n;
    evaluateArcs<Evaluation::Keyed>(rec + at, axes + at, n, gpu::morphKeyedLocal(t, plan.segments, k), out);
  } else {
    const float s = 1.0f - t;
    for (size_t i = 0; i < n; ++i) out[i] = s * glm::vec3(rec[i].origin_angle) + t * plan.targets[i];
  }
}

std::vector<glm::vec3> evaluate(const Plan& plan, float t, Evaluation method) {
  std::vector<glm::vec3> out(plan.vertexCount());
  evaluate(plan, t, method, out.data());
  return out;
}

}  // namespace morph
