// fuzz/fuzz_layout.h — what fuzz_obj and fuzz_ply check of an ObjLayout
// (morph/obj_frame.h) read with an accepted mesh: it fans into the mesh's
// triangles, and a frame written in it reads back as the same mesh and layout.
#pragma once

#include <vector>

#include "morph/obj_frame.h"
#include "fuzz_common.h"

namespace morph::fuzz {

// The layout agrees with the mesh: its polygons fan into the triangles.
inline bool layoutFansIntoTriangles(const ObjLayout& l, const Mesh& mesh) {
  if (l.vertex_count != mesh.positions.size()) return false;
  size_t t = 0;
  for (size_t f = 0; f < l.faceCount(); ++f) {
    const uint32_t first = l.face_offsets[f], end = l.face_offsets[f + 1];
    if (end < first + 3) return false;
    for (uint32_t c = first + 1; c + 1 < end; ++c, ++t) {
      const Triangle want = {l.corner_vertex[first], l.corner_vertex[c], l.corner_vertex[c + 1]};
      if (t >= mesh.triangles.size() || mesh.triangles[t] != want) return false;
    }
  }
  return t == mesh.triangles.size();
}

// A frame written in the layout reads back as the same mesh and layout (the
// normals then one per vertex).
inline void checkFrameRoundTrip(const Mesh& mesh, const ObjLayout& layout) {
  const std::string path = Scratch::get().path("frame.obj");
  const std::vector<glm::vec3> normals(layout.hasNormals() ? mesh.positions.size() : 0, glm::vec3(0, 0, 1));
  MORPH_FUZZ_CHECK(writeObjFrame(path, mesh.positions, normals, layout, "fuzz").ok());
  Mesh back;
  ObjLayout again;
  MORPH_FUZZ_CHECK(readObj(path, &back, &again).ok());
  MORPH_FUZZ_CHECK(sameMesh(mesh, back));
  MORPH_FUZZ_CHECK(again.face_offsets == layout.face_offsets && again.corner_vertex == layout.corner_vertex &&
                   again.corner_texcoord == layout.corner_texcoord &&
                   again.corner_has_normal == layout.corner_has_normal &&
                   again.texcoord_lines == layout.texcoord_lines && again.texcoord_count == layout.texcoord_count &&
                   again.statements == layout.statements && again.statement_offsets == layout.statement_offsets &&
                   again.statement_faces == layout.statement_faces &&
                   again.header_statements == layout.header_statements &&
                   again.vertex_colours == layout.vertex_colours &&
                   again.normal_count == normals.size());
}

/// Reads `path` again with `read_layout` (readObj or readPly with a layout):
/// the same verdict and message as `status`, and when accepted the same mesh
/// as `mesh`, a layout that fans into it and a frame that round-trips.
template <class Read>
void checkLayout(const std::string& path, const Status& status, const Mesh& mesh, Read&& read_layout) {
  Mesh with_layout;
  ObjLayout layout;
  const Status kept = read_layout(path, &with_layout, &layout);
  // The layout changes what is kept, never what is accepted.
  MORPH_FUZZ_CHECK(kept.ok() == status.ok() && kept.message == status.message);
  if (!status) return;
  MORPH_FUZZ_CHECK(sameMesh(mesh, with_layout));
  MORPH_FUZZ_CHECK(layoutFansIntoTriangles(layout, mesh));
  checkFrameRoundTrip(mesh, layout);
}

}  // namespace morph::fuzz
