// morph/gltf_asset.h — any Morph baked into glTF: a minimal asset from a mesh
// pair, or the input glTF asset itself with the morph added.
//
// Baking (both functions): the shapes at t_k = k/K, k = 1 … K, become morph
// targets (POSITION deltas from the pair's `from` shape) and an animation
// "morph" walks the weights from one to the next, as morph/gltf_export.h
// describes. Every method bakes: for all but arap, K and the shapes are
// exactly exportGltf's (chooseGltfTargetCount on morph.plan(),
// morph.evaluation()); for arap (frames from an ARAP solve, Morph::frame) the
// search starts at its midpoint plan's K and raises K until the blend of the
// sampled ARAP frames is within the tolerance of ARAP frames at the quarter
// points of every step (report: measured_error = chord_error_bound = that
// error), capped at max_targets. options.method is ignored (the Morph's own).
//
// glTF in → glTF out (exportMorphIntoGltf): the output is the asset the pair
// was read from (readGltfPair, morph/io.h) with the morph added; nothing else
// changes:
// - Every node, scene, material, texture, sampler, image, skin (joints,
//   inverse bind matrices), camera, extension and attribute is kept, and so
//   is every existing morph target and animation. The buffers are merged
//   into one (buffer 0: the GLB's BIN chunk, or a data URI in a .gltf);
//   data-URI images move into bufferViews of it; external image files are
//   neither read nor copied, their URIs rewritten relative to the output's
//   folder (so they name the same files from there); external buffers are
//   embedded.
// - The morphed mesh is the one readGltfPair reads: the first mesh with morph
//   targets, its triangle primitives merged in order into the pair (the
//   engine does not weld or reorder: pair vertex offset_p + i is vertex i of
//   primitive p). Each primitive gets the K new targets for its own vertices,
//   appended after the mesh's existing targets (all primitives keep the same
//   count), with a NORMAL delta wherever the primitive has float NORMALs:
//   the asset's normal n turned by the rotation that takes the morph's smooth
//   normal at t = 0 (morph/smooth_normals.h, of the merged triangles) to the
//   one at t_k — authored hard edges and detail survive, and at t = 0 the
//   normal is the asset's own. mesh.weights and every node.weights that are
//   given grow by K zeros; extras.targetNames grows by "morph t=…" (the old
//   targets are named by their index when it had none); mesh.extras.morph
//   tells the method, the first baked target's index, K and the errors.
// - Existing `weights` animations of nodes showing the mesh get K zeros per
//   keyframe appended (CUBICSPLINE: per tangent and value; normalized
//   integer weights become float): they play as before. The new animation
//   "morph" (appended last) animates every node that shows the mesh.
// Before writing, the asset's positions are read again and must equal the
// pair's `from` bit for bit (else "PATH: … changed since it was read").
#pragma once

#include <string>

#include "morph/gltf_export.h"
#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/status.h"

namespace morph {

/// The minimal asset of morph/gltf_export.h for any Morph: exportGltf of
/// morph.plan() with morph.evaluation() (plan_attributes as given; they
/// need a plan method with one segment), or for arap its sampled frames
/// (plan_attributes refused). Fails as exportGltf does.
Status exportMorphGltf(const Morph& morph, const MeshPair& pair, const GltfExportOptions& options,
                       const std::string& path, GltfExportReport* report);

/// `asset` (the glTF the pair was read from) with the morph added, as
/// described above, written to `path` (.gltf or .glb, either way round)
/// atomically. Fails, with a message starting with the file's path, on an
/// unknown extension, options out of range (plan_attributes and quantize are refused), an
/// asset that changed or whose morphed mesh is shown by no node, an
/// existing weights animation that is malformed or shared with another
/// mesh, or a write error; nothing is written then.
Status exportMorphIntoGltf(const Morph& morph, const MeshPair& pair, const std::string& asset,
                           const GltfExportOptions& options, const std::string& path, GltfExportReport* report);

}  // namespace morph
