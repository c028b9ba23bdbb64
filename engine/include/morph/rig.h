// morph/rig.h — face rigs: a neutral mesh and K named targets, each morphed
// along its own plan, blended per frame by a weight vector.
//
// A frame is neutral + Σ_k (arc_k(w_k) − neutral) (morph/rig_layout.h gives the
// exact order of the float operations, shared with the GPU kernel). Every
// target gets its own plan, neutral → target (morph/plan.h buildPlan, with the
// rig's options: the same method for every target), stored sparsely: only the
// vertices the target moves, i.e. those whose target position differs from the
// neutral one (P' != P in float, compared exactly, component by component; an
// exact comparison, not a threshold, so that every vertex a target does not
// move stays bit for bit where it is — a threshold would drop real, small
// motions and make the result depend on the mesh's scale; a keyed target also
// keeps the vertices its ARAP path moves and brings back, see sparseTarget).
// The price, on the
// ICT face kit: its 57 shapes differ from the neutral mesh at 665,454 vertex
// entries (44 % of 57 × 26,719 vertices); 460,490 of them move by more than
// 10^-6 of the bounding diagonal and 296,252 by more than 10^-4 — the rest is
// mostly the shapes' export noise, which the rig keeps and reproduces.
//
// Exactness (CPU reference and GPU kernel alike):
// - all weights 0 → the neutral positions, bit for bit;
// - one weight w_k > 0, the others 0 → target k's plan evaluated at w_k, bit
//   for bit (so w_k = 1 gives target k's positions exactly), on every vertex;
// - targets moving disjoint sets of vertices → each vertex gets its own
//   target's plan result, bit for bit.
// Where several active targets move one vertex, the sum is rounded once per
// addition (float).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/rig_layout.h"
#include "morph/status.h"

namespace morph {

/// One target, sparse: the vertices it moves (ascending) and, for each, its
/// plan's records, axis words and target position. A keyed rig's target
/// (Rig::segments = K > 1) holds K records and axis words per vertex,
/// segment-major as in its plan: record k·vertices.size() + e is entry e's
/// in segment k.
struct RigTarget {
  std::string name;
  std::vector<uint32_t> vertices;
  std::vector<gpu::MorphArcRecord> records;
  std::vector<uint32_t> axes;
  std::vector<glm::vec3> targets;
  /// The plane its plan chose (empty for methods that choose none).
  std::string plane;
};

/// The neutral mesh and its targets. `method` is how every target's arc is
/// evaluated (paper, uniform, linear or keyed; the `axis` method of `morph
/// run` is Centres::VertexAxis in the plan options with Evaluation::Uniform,
/// `keyed` is Centres::ArapKeys with Evaluation::Keyed).
struct Rig {
  std::vector<glm::vec3> neutral;
  std::vector<Triangle> triangles;
  std::vector<RigTarget> targets;
  Evaluation method = Evaluation::Uniform;
  /// Records per entry: K (PlanOptions::segments) for a keyed rig, else 1.
  uint32_t segments = 1;

  size_t vertexCount() const { return neutral.size(); }
  /// Σ over targets of the vertices each moves (the entries the GPU reads).
  size_t entryCount() const;
};

/// A rig's target as a mesh of its own, with its name (a file stem, a glTF
/// target name).
struct NamedMesh {
  std::string name;
  Mesh mesh;
};

/// Builds every target's plan (neutral → target, buildPlan with `options`) and
/// keeps the vertices it moves. With Evaluation::Keyed (which must come with
/// options.centres = Centres::ArapKeys, and only with it) every target gets
/// its own ARAP interpolation and keyed plan of options.segments segments. Fails with "NAME: …" when a target does not
/// share the neutral mesh's vertices and triangles (validatePair's message),
/// "neutral mesh: …" when the neutral mesh is invalid, or on duplicate or empty
/// names ("NAME: duplicate target name"). No targets is allowed (every frame is
/// the neutral mesh).
Status buildRig(const Mesh& neutral, const std::vector<NamedMesh>& targets, const PlanOptions& options,
                Evaluation method, Rig* out);

/// The sparse form of one plan over `neutral` (plan.vertexCount() ==
/// neutral.size()): the vertices with plan.targets[i] != neutral[i] and, for
/// a keyed plan (report.keyed.used), also those that move on the way and
/// come back (some segment's record not the stationary one of P: origin P,
/// θ = 0, e1 = 0), since ARAP moves vertices the target leaves in place.
RigTarget sparseTarget(const std::string& name, const Plan& plan, const std::vector<glm::vec3>& neutral);

/// The CPU reference: writes rig.vertexCount() positions to `out`
/// (caller-owned) for `weights` (rig.targets.size() of them; w ≤ 0 or NaN:
/// inactive, w ≥ 1: the whole target, see morph/rig_layout.h).
void evaluateRig(const Rig& rig, const float* weights, glm::vec3* out);
std::vector<glm::vec3> evaluateRig(const Rig& rig, const std::vector<float>& weights);

/// The linear rig (classic blend shapes), the baseline:
/// neutral + Σ_k clamp(w_k, 0, 1)·(P'_k − neutral), same sparse data.
void evaluateRigLinear(const Rig& rig, const float* weights, glm::vec3* out);

/// The vertex-major layout of morph/rig_layout.h, which the GPU kernel reads:
/// per vertex its entries, one per target that moves it, targets ascending;
/// per entry e its `segments` records and axis words, records[e·segments + k].
struct RigCsr {
  std::vector<uint32_t> offsets;        ///< vertexCount() + 1
  std::vector<uint32_t> entry_targets;  ///< entryCount()
  std::vector<gpu::MorphArcRecord> records;  ///< entryCount() · segments
  std::vector<uint32_t> axes;                ///< entryCount() · segments
  std::vector<glm::vec3> targets;            ///< entryCount()
  uint32_t segments = 1;
};

/// The per-target weights of one frame as every rig kernel reads them:
/// out[j] = morphRigWeight(weights[j], method, segments) (morph/rig_layout.h),
/// j < count — once per target per frame, on the host.
void rigFrameWeights(Evaluation method, uint32_t segments, const float* weights, size_t count,
                     gpu::MorphRigWeight* out);

/// Transposes the rig's target-major sparse data into RigCsr.
RigCsr rigVertexMajor(const Rig& rig);

}  // namespace morph
