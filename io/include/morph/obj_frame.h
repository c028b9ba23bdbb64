// morph/obj_frame.h — what an OBJ file holds beyond positions and triangles,
// and writing a morphed frame with that structure.
//
// A morph runs on triangles (morph/mesh.h); a frame written for a user should
// still be the input's mesh: its polygons (quads stay quads), texture
// coordinates, groups, objects, materials and smoothing groups. readObj with
// an ObjLayout keeps them; writeObjFrame writes new positions (and fresh
// normals) into them. The layout's polygons fan, from their first corner, into
// exactly the triangles of the Mesh read with it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/status.h"

namespace morph {

/// The structure of an OBJ file as readObj found it (or what an OBJ frame can
/// carry of a PLY, readPly). Indices are 0-based and absolute (relative
/// indices of the file resolved).
struct ObjLayout {
  /// A corner without a texture coordinate or a normal.
  static constexpr uint32_t kNone = UINT32_MAX;

  size_t vertex_count = 0;
  /// Per vertex its colour r g b, written after x y z (`v x y z r g b`, the
  /// extension Blender, MeshLab and three.js read); empty when FROM has none:
  /// an OBJ only when every `v` has exactly 6 values, a PLY from its scalar
  /// red, green, blue (8-bit integers divided by 255, 16-bit ones by 65535,
  /// wider ones by 255; floating point as it is).
  std::vector<glm::vec3> vertex_colours;
  /// The `vt` statements with their values as the file wrote them (each
  /// number checked to be a finite float), one line each: "vt u v\n" (1 to 3
  /// values, single spaces), so that every frame copies them in one piece.
  std::string texcoord_lines;
  size_t texcoord_count = 0;
  /// The number of `vn` statements. A frame gets fresh normals (one per
  /// vertex) instead of these: the file's own belong to the unmorphed shape.
  size_t normal_count = 0;
  /// Polygon p has the corners [face_offsets[p], face_offsets[p + 1]).
  std::vector<uint32_t> face_offsets = {0};
  std::vector<uint32_t> corner_vertex;
  /// Per corner its `vt` index or kNone; empty when no corner has one.
  std::vector<uint32_t> corner_texcoord;
  /// Per corner whether it named a normal (1) or not (0); empty when none did.
  std::vector<uint8_t> corner_has_normal;
  /// `mtllib`, `usemtl`, `g`, `o` and `s` statements in file order, each the
  /// keyword and its arguments as written (comments and outer blanks removed),
  /// one after another without separator: statement i starts at
  /// statement_offsets[i] (and ends where the next starts) and comes before
  /// polygon statement_faces[i] (= polygon count: after the last).
  std::string statements;
  std::vector<size_t> statement_offsets;
  std::vector<uint32_t> statement_faces;
  /// How many of the statements came before the first `v`, `vt`, `vn` or
  /// `f` (e.g. `mtllib`, `o`): a frame writes them above its vertices.
  size_t header_statements = 0;

  size_t faceCount() const { return face_offsets.size() - 1; }
  /// Whether any corner names a normal, so that frames carry normals.
  bool hasNormals() const { return !corner_has_normal.empty(); }
};

/// readObj (morph/io.h) that also fills `layout`. Beyond readObj's checks it
/// fails on a `vt` without values or with more than 3, a `vn` without 3
/// values, and a corner's texture coordinate or normal index of 0 or out of
/// range. Neither output is touched on failure.
Status readObj(const std::string& path, Mesh* out, ObjLayout* layout);

/// readPly (morph/io.h) that also fills `layout` with what an OBJ frame can
/// carry of a PLY: the face element's polygons, corners as listed; when the
/// vertex element has a scalar pair u v (or s t, texture_u texture_v,
/// texture_s texture_t) one `vt` per vertex (9 significant digits), every
/// corner naming its vertex's; red, green and blue as vertex_colours. Other
/// properties (alpha, normals, …) and elements are not kept. The same checks as readPly; neither output is
/// touched on failure.
Status readPly(const std::string& path, Mesh* out, ObjLayout* layout);

/// Rewrites the layout's relative `mtllib` names, which name files beside
/// `obj_path`, so that they name the same files from `frame_folder`: a path
/// relative to that folder ("../data/face.mtl"), both folders taken with
/// their symbolic links resolved. Absolute names are kept. The .mtl is
/// neither read nor copied.
void relocateMaterialLibraries(const std::string& obj_path, const std::string& frame_folder, ObjLayout* layout);

/// Writes `positions` in the structure of `layout`: a `# ` comment line (if
/// any), the header statements, `v` lines (9 significant digits, as
/// writeObj; with the layout's colours after x y z), the `vt` lines as read, one `vn` per vertex from `normals` when
/// the layout has normals (empty otherwise), then the other statements and
/// the polygons in file order, each corner in its own form (`v`, `v/vt`, `v//vn`,
/// `v/vt/vn`, 1-based; the normal index is the vertex's). Fails, writing
/// nothing, when the counts disagree with the layout or a value is not
/// finite. Atomic (morph/io.h).
Status writeObjFrame(const std::string& path, const std::vector<glm::vec3>& positions,
                     const std::vector<glm::vec3>& normals, const ObjLayout& layout,
                     const std::string& comment = {});

}  // namespace morph
