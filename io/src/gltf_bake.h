// io/src/gltf_bake.h — baking any Morph (morph/morph.h) into glTF morph
// targets: how many, the shapes, and the minimal asset that holds them
// (private to io/; defined in gltf_bake.cpp, writeMinimalGltf in
// gltf_export.cpp).
#pragma once

#include <tiny_gltf.h>

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/gltf_export.h"
#include "morph/morph.h"

namespace morph::io_detail {

/// Writes target k's deltas from the base (k = 1 … count) into *delta.
using BakedDeltas = std::function<void(int k, std::vector<glm::vec3>* delta)>;

/// The baked shapes of one Morph: shapes[k − 1] is Morph::frame(k/K).
struct MorphBake {
  std::vector<std::vector<glm::vec3>> shapes;
  GltfExportReport report;  ///< targets, error, diagonal (bytes: 0)
};

/// Chooses K and samples the shapes. For a method with a plan (all but arap)
/// K is chooseGltfTargetCount's for morph.plan() and morph.evaluation(); for
/// arap the search starts at its midpoint plan's K and raises K (as for
/// Evaluation::Projection) until the measured error — the blend of the
/// sampled ARAP frames against ARAP frames at the quarter points of every
/// step — meets the tolerance or max_targets is reached. options.method is
/// ignored. Fails on options out of range, or an ARAP solve that fails.
Status bakeMorph(const Morph& morph, const MeshPair& pair, const GltfExportOptions& options, MorphBake* out);

/// mesh.extras.morph of a baked Morph: method, targets, tolerance, errors,
/// volumes, the chosen plane when the method has one.
tinygltf::Value::Object bakeInfo(const Morph& morph, const GltfExportOptions& options, const GltfExportReport& r);

/// Fails "PATH: vertex I has a non-finite position at t=…" when a delta is.
Status checkFinite(const std::vector<glm::vec3>& delta, int k, int count, const std::string& path);

/// The minimal asset (morph/gltf_export.h's file): `base`, the triangles,
/// r->targets targets from `deltas`, `info` as mesh.extras.morph, and with
/// `plan` its _MORPH_* attributes; sets r->bytes. Atomic.
Status writeMinimalGltf(const std::vector<glm::vec3>& base, const std::vector<Triangle>& triangles,
                        const BakedDeltas& deltas, tinygltf::Value::Object info, const Plan* plan,
                        const GltfExportOptions& options, const std::string& path, GltfExportReport* r);

}  // namespace morph::io_detail
