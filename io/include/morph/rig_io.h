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
/// a name is missing). A file of exportRigGltf (morph/gltf_rig.h, with
/// mesh.extras.morph.rig) is read as the rig it was written from: one target
/// per rig target, its last in-between, under its name. Fails like
/// readGltfPair, or on a malformed extras.morph.rig.
Status readGltfRig(const std::string& path, Mesh* neutral, std::vector<NamedMesh>* targets);

/// One weight vector per frame, in the rig's target order.
struct RigWeights {
  std::vector<std::vector<float>> frames;  ///< frames[f][k]: target k in frame f
  /// Each frame's time in seconds after the first frame's, from the CSV's
  /// time column; empty when it has none (the frames are then just in order).
  std::vector<double> times;
  std::string time_column;                   ///< the time column's header name, or ""
  std::vector<std::string> ignored_columns;  ///< header names of columns read as no target
};

/// A map from a weights CSV's column names to a rig's target names (`morph
/// rig --map FILE`), e.g. ARKit's "eyeBlinkLeft" → the ICT kit's "eyeBlink_L".
struct RigNameMap {
  struct Entry {
    std::string column;                ///< a CSV header name, matched ignoring ASCII case
    std::vector<std::string> targets;  ///< the targets it drives; none: the column is ignored
    size_t line = 0;                   ///< the map file's line, for messages
  };
  std::string path;  ///< the map file, for messages
  std::vector<Entry> entries;
};

/// A name map file: CSV records (as the weights CSV, RFC 4180 quoting
/// allowed), one per CSV column name: `COLUMN,TARGET` maps the column to a
/// target, `COLUMN,TARGET1,TARGET2…` drives several targets with the same
/// weight, `COLUMN` or `COLUMN,` alone ignores the column; lines starting
/// with '#' are comments, blank lines ignored; no header row. Fails with
/// "PATH:LINE: what is wrong" on an empty column or target name, a column
/// mapped twice (ignoring case) or a quoting fault, "PATH: empty: …" with no
/// mapping. Whether the targets exist is checked with the weights.
Status readRigNameMap(const std::string& path, RigNameMap* out);
/// The same from text in memory (`path` only names it in messages).
Status parseRigNameMap(const std::string& path, const std::string& text, RigNameMap* out);

/// How a weights CSV is read beyond its header.
struct RigWeightsOptions {
  const RigNameMap* map = nullptr;  ///< header names mapped to target names first (null: none)
  double timecode_fps = 60.0;       ///< the frame rate of a Timecode column's frames (FF)
};

/// A weights CSV as spreadsheets and face-capture tools (Live Link Face)
/// write it: RFC 4180 records (io/src/csv.h: quoted fields with "" and
/// commas, CRLF, a UTF-8 byte order mark, spaces around fields, blank lines
/// ignored). The header row names the columns; each header name is, in this
/// order: a column of `options.map` (ignoring case); a target of
/// `target_names`; a time column — `Timecode` (HH:MM:SS:FF or
/// HH:MM:SS:FF.ffff, FF at `options.timecode_fps`, ';' allowed before FF, a
/// wrap past midnight allowed) or `time`, `time_s`, `seconds` (a number of
/// seconds), ignoring case, at most one; or a Live Link Face column that is
/// no weight (BlendShapeCount, HeadYaw/Pitch/Roll, LeftEye… and
/// RightEyeYaw/Pitch/Roll), ignored. Targets not named get weight 0 in every
/// frame. Then one row per frame of as many fields: weights are numbers in
/// [0, 1] (decimal or exponent notation, as the OBJ reader reads
/// coordinates), times do not go back. At least one frame. Fails with
/// "PATH:LINE: what is wrong" — an unknown name (listing the targets, cut
/// with "…"), a target driven twice, a row with the wrong number of fields, a
/// field that is not a number or a time, a weight outside [0, 1] (weights are
/// not extrapolated: see morph/rig_layout.h), a time that goes back, no
/// frames; or "MAP:LINE: …" for a map entry naming no target of the rig.
Status readRigWeights(const std::string& path, const std::vector<std::string>& target_names, RigWeights* out,
                      const RigWeightsOptions& options = {});

/// The weights animation of a glTF rig (readGltfRig): the first animation
/// channel, in file order, that animates the `weights` of a node showing the
/// rig's mesh; one frame per keyframe, its weights as stored (the value of a
/// CUBICSPLINE keyframe, not its tangents), in the mesh's target order; the
/// keyframes' times (from the first) in `times` where they are finite and
/// increasing, time_column "animation N input". For a file of exportRigGltf,
/// each rig target's weight is Σ_j (j/M)·u_j over its M in-betweens' weights
/// u_j (at most 1), the inverse of the export's mapping. Fails
/// with "PATH: …" when there is none, its accessors are malformed or not
/// float, the count is not keyframes × targets, or a weight is outside [0, 1].
Status readGltfRigWeights(const std::string& path, RigWeights* out);

/// The same from text in memory (`path` only names it in messages).
Status parseRigWeights(const std::string& path, const std::string& text, const std::vector<std::string>& target_names,
                       RigWeights* out, const RigWeightsOptions& options = {});

}  // namespace morph
