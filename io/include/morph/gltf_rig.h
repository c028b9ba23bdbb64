// morph/gltf_rig.h — a rig (morph/rig.h) and its weights (morph/rig_io.h) as a
// glTF 2.0 asset that any viewer plays, and read back as the same rig.
//
// glTF blends targets linearly; a rig target's arcs are not linear in its
// weight, so each rig target k is baked as M_k in-between targets: its shape
// at w = j/M_k, j = 1 … M_k (neutral + (arc_k(j/M_k) − neutral), the rig's own
// evaluation with weight j/M_k on k alone), as POSITION deltas. A weight w of
// k becomes, with s = w·M_k, j = ⌊s⌋: 1 − (s − j) on in-between j (none for
// j = 0) and s − j on in-between j + 1, i.e. the chord between the two
// samples of every arc; w = 1 gives in-between M_k alone, w = 0 nothing.
// M_k is chooseGltfTargetCount's K (morph/gltf_export.h) for the target's own
// plan (its sparse records) with a tolerance of `tolerance` × the rig's
// bounding diagonal (the neutral and every target), capped at max_targets;
// 1 for a linear rig. A frame with several active targets errs by at most the
// sum of their chord errors.
//
// The file: one mesh, one node, one scene. POSITION = the neutral mesh
// (indices as exportGltf writes them); every in-between is a sparse accessor
// (count = vertices, no bufferView: zeros but at the target's moved vertices,
// whose ascending indices one bufferView per rig target holds), with
// min/max. In-between M_k's delta is chosen so that neutral + delta rounds,
// in float, to the target's position exactly (a rounded difference is moved
// by an ulp where it does not; report.inexact counts those that still miss),
// so that reading the file back gives the rig's own targets. Names
// (extras.targetNames): the rig target's own name for in-between M_k,
// "NAME@w" for the others. mesh.extras.morph.rig = {method, segments,
// tolerance, targets: [{name, first, count}, …]} (first: the index of its
// first in-between; count: M_k). One animation "morph" of the node's weights,
// LINEAR, one keyframe per frame of the weights: at the weights' times
// where they increase strictly, else at f/fps.
//
// Reading back (readGltfRig, readGltfRigWeights in morph/rig_io.h): with
// extras.morph.rig the rig's targets are the in-betweens M_k under their
// names, and each keyframe's weight of target k is Σ_j (j/M_k)·u_j over its
// in-betweens' weights u_j (the inverse of the mapping above).
#pragma once

#include <string>
#include <vector>

#include "morph/rig.h"
#include "morph/rig_io.h"
#include "morph/status.h"

namespace morph {

struct GltfRigExportOptions {
  /// Largest chord error per target, relative to the rig's bounding diagonal.
  double tolerance = 1e-3;
  /// At most this many in-betweens per rig target (1 … kGltfMaxTargets).
  int max_targets = 64;
  /// Keyframes per second when the weights have no strictly increasing times.
  double fps = 30.0;
};

/// What exportRigGltf chose and achieved.
struct GltfRigExportReport {
  std::vector<int> inbetweens;   ///< M_k per rig target
  size_t targets = 0;            ///< Σ M_k, the glTF targets
  bool capped = false;           ///< some target needed more than max_targets
  double diagonal = 0.0;         ///< the rig's bounding diagonal
  double tolerance_abs = 0.0;    ///< tolerance × diagonal
  double chord_error = 0.0;      ///< max over targets of the achieved error
  size_t inexact = 0;            ///< full-target entries whose position does not round-trip
  bool times_from_weights = false;  ///< keyframes at the weights' own times (else f/fps)
  double duration = 0.0;         ///< the animation's length in seconds
  size_t bytes = 0;              ///< size of the file written
};

/// Writes the rig and its frames' weights (weights.frames[f][k], rig target
/// order) as described above to `path` (.gltf or .glb), atomically. Fails,
/// with a message starting with `path`, on an unknown extension, options out
/// of range, no targets, no frames, a frame with the wrong number of weights,
/// no triangles, or a write error; nothing is written then. `report` may be null.
Status exportRigGltf(const Rig& rig, const RigWeights& weights, const GltfRigExportOptions& options,
                     const std::string& path, GltfRigExportReport* report);

}  // namespace morph
