// morph/gltf_export.h — a plan as a glTF 2.0 asset that any viewer plays.
//
// glTF morph targets blend linearly, so the circular morph is baked: the file
// holds the base mesh (the shape at t = 0), K morph targets — the shapes at
// t_k = k/K, k = 1..K, as POSITION deltas from the base — and an animation of
// the mesh's `weights` that walks from one target to the next:
//   at time t in [t_{k−1}, t_k]: w_k = (t − t_{k−1})·K, w_{k−1} = 1 − w_k,
//   all others 0,
// i.e. LINEAR keyframes at every t_k, keyframe j having weight 1 on target j
// alone (keyframe 0: all 0, the base). Blending base + Σ w·delta then gives
// (1 − w)·S(t_{k−1}) + w·S(t_k): the chord between two consecutive samples of
// each vertex's arc.
//
// K is the smallest count whose chord error, max over vertices of
// r_i·(1 − cos(θ_i / 2K)) (r = |e1|, θ from the record: the sagitta of one
// step of a constant-speed arc; straight lines and the axial part are exact
// with K = 1), is at most `tolerance` × the pair's bounding diagonal, capped
// at `max_targets`. For Evaluation::Projection the step angle is the largest of the
// paper's non-uniform steps (the one at t = 1/2), and K is then raised until
// the measured error (which includes the paper's timing) meets the tolerance.
// For Evaluation::Linear, K = 1.
//
// The file: one mesh with one TRIANGLES primitive (indices UNSIGNED_SHORT
// below 65535 vertices, else UNSIGNED_INT), POSITION and every target's
// POSITION with min/max, extras.targetNames = "t=0.125", …, mesh.weights all
// 0, one node, one scene, one animation "morph" with a `weights` channel
// lasting `seconds`. mesh.extras.morph holds the method, the chosen plane and
// the volumes.
//
// With `plan_attributes`, the plan itself is stored as application-specific
// vertex attributes (glTF: names start with '_'; UNSIGNED_INT is not allowed
// for them, so the axis word is split in two 16-bit halves):
//   _MORPH_ORIGIN_ANGLE  VEC4 FLOAT           record.origin_angle, bit for bit
//   _MORPH_RADIUS_AXIAL  VEC4 FLOAT           record.radius_axial, bit for bit
//   _MORPH_AXIS          VEC2 UNSIGNED_SHORT  (axis word & 0xffff, axis word >> 16)
//   _MORPH_TARGET        VEC3 FLOAT           P', bit for bit (base + the last
//                                             target's delta need not round to it)
// and importGltfPlan rebuilds the plan from them exactly.
//
// The file is written atomically (temporary file + rename, morph/io.h).
#pragma once

#include <string>
#include <vector>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

struct GltfExportOptions {
  /// Largest chord error allowed, relative to the pair's bounding diagonal.
  double tolerance = 1e-3;
  /// At most this many targets (1 … kGltfMaxTargets); when the tolerance
  /// needs more, the report says which error was achieved.
  int max_targets = 64;
  /// The method whose shapes are baked.
  Evaluation method = Evaluation::Uniform;
  /// Length of the animation in seconds.
  float seconds = 2.0f;
  /// Also store the plan as `_MORPH_*` vertex attributes (see above).
  bool plan_attributes = false;
  /// KHR_mesh_quantization (minimal assets only: exportGltf, exportMorphGltf
  /// of morph/gltf_asset.h): POSITION and the targets as 16-bit snorm in the
  /// box of every shape (meshoptimizer's meshopt_quantizeSnorm), the node's
  /// translation and scale mapping them back; each vertex then within
  /// quantization_error (√3·E/(2·32767), E the box's largest side) of its
  /// float position, and the file about a third smaller.
  bool quantize = false;
};

/// The most targets exportGltf accepts as max_targets.
constexpr int kGltfMaxTargets = 1024;

/// What exportGltf chose and achieved.
struct GltfExportReport {
  int targets = 0;               ///< K, the targets written
  int targets_needed = 0;        ///< K the tolerance asks for (> targets when capped)
  bool capped = false;           ///< targets_needed > max_targets
  double diagonal = 0.0;         ///< bounding diagonal of P and P'
  double tolerance_abs = 0.0;    ///< tolerance × diagonal
  double bound_error = 0.0;      ///< max_i r_i(1 − cos(Δθ_i/2)) at K (absolute)
  /// Max over vertices, and over the midpoints of every step (plus the
  /// quarter points for Evaluation::Projection), of |blend of the float targets −
  /// evaluate(plan, t, method)|: what a viewer shows against the engine.
  double measured_error = 0.0;
  size_t bytes = 0;              ///< size of the file written
  double quantization_error = 0.0;  ///< with quantize: the bound above (absolute), else 0
};

/// Chooses K as described above and fills report->targets, targets_needed,
/// capped, diagonal, tolerance_abs, bound_error, measured_error. Fails on
/// options out of range.
Status chooseGltfTargetCount(const Plan& plan, const GltfExportOptions& options, GltfExportReport* report);

/// Writes the glTF (.gltf: JSON with the buffer as a data URI) or GLB (.glb)
/// file. Fails, with a message starting with `path`, on an unknown extension,
/// options out of range, a triangle index out of range, no triangles, or a
/// write error; nothing is written then. `report` may be null.
Status exportGltf(const Plan& plan, const std::vector<Triangle>& triangles, const GltfExportOptions& options,
                  const std::string& path, GltfExportReport* report);

/// Rebuilds the plan from a file written with plan_attributes: records, axis
/// words and targets bit for bit, and one trial (chosen) with the plane's
/// name, normal and the volumes from mesh.extras.morph. Reads the first mesh
/// whose first primitive has _MORPH_ORIGIN_ANGLE (one primitive). Fails, with
/// a message starting with `path`, when there is none or an accessor is
/// malformed.
Status importGltfPlan(const std::string& path, Plan* out);

}  // namespace morph
