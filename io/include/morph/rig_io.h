// morph/rig_io.h — reading a rig's files: the neutral mesh and its targets
// (one mesh file per target, named by its file stem, or one glTF file with
// morph targets), and weight tables.
//
// Every failure is one line naming the file ("PATH: what is wrong", with the
// line number for the weights CSV).
#pragma once

#include <string>
#include <vector>

#include "morph/rig.h"
#include "morph/status.h"

namespace morph {

/// Reads the neutral mesh and each target (morph/io.h readMesh); a target's
/// name is its file's stem ("shapes/jawOpen.obj" → "jawOpen"). Fails on an
/// unreadable file or two targets with the same stem ("PATH: target name
/// 'jawOpen' is also OTHER_PATH's"). Connectivity is checked by buildRig.
Status readRigMeshes(const std::string& neutral_path, const std::vector<std::string>& target_paths, Mesh* neutral,
                     std::vector<NamedMesh>* targets);

/// A glTF 2.0 file (.gltf, .glb) as a rig: the first mesh with morph targets
/// (as readGltfPair in morph/io.h reads it: primitives merged, sparse
/// accessors applied), its base POSITION as the neutral mesh and every morph
/// target as a target, named from extras.targetNames (its 0-based index where
/// a name is missing). Fails like readGltfPair.
Status readGltfRig(const std::string& path, Mesh* neutral, std::vector<NamedMesh>* targets);

/// One weight vector per frame, in the rig's target order.
struct RigWeights {
  std::vector<std::vector<float>> frames;  ///< frames[f][k]: target k in frame f
};

/// A weights CSV: a header row of target names (each one of `target_names`,
/// none twice; targets not named get weight 0 in every frame), then one row
/// per frame of as many numbers, each in [0, 1] (decimal or exponent
/// notation, as the OBJ reader reads coordinates; spaces around fields, CRLF
/// and a UTF-8 byte order mark allowed; blank lines ignored). At least one
/// frame. Fails with "PATH:LINE: what is wrong" — an unknown or
/// repeated name, a row with the wrong number of fields, a field that is not
/// a number, a weight outside [0, 1] (weights are not extrapolated: see
/// morph/rig_layout.h), no frames.
Status readRigWeights(const std::string& path, const std::vector<std::string>& target_names, RigWeights* out);

/// The weights animation of a glTF rig (readGltfRig): the first animation
/// channel, in file order, that animates the `weights` of a node showing the
/// rig's mesh; one frame per keyframe, its weights as stored (the value of a
/// CUBICSPLINE keyframe, not its tangents), in the mesh's target order. Fails
/// with "PATH: …" when there is none, its accessors are malformed or not
/// float, the count is not keyframes × targets, or a weight is outside [0, 1].
Status readGltfRigWeights(const std::string& path, RigWeights* out);

/// The same from text in memory (`path` only names it in messages).
Status parseRigWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                       RigWeights* out);

}  // namespace morph
