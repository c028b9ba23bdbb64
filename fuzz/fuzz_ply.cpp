// libFuzzer target: readPly on arbitrary bytes (ascii and binary bodies; see
// fuzz_common.h for what is checked), with and without an ObjLayout
// (fuzz_layout.h), and with a PlyLayout: a frame written back into the file
// with the mesh's own positions reads as the same mesh. Seeds: fuzz/corpus/ply/.
#include "fuzz_common.h"
#include "fuzz_layout.h"
#include "morph/ply_frame.h"

namespace {

// With a PlyLayout: the same mesh, spans in file order inside the file, and a
// frame written with the mesh's own positions reads back as the same mesh.
void checkPlyLayout(const std::string& path, const morph::Status& status, const morph::Mesh& mesh) {
  using namespace morph;
  Mesh kept;
  ObjLayout layout;
  PlyLayout ply;
  const Status again = readPly(path, &kept, &layout, &ply);
  MORPH_FUZZ_CHECK(again.ok() == status.ok());
  if (!again || !ply.usable()) return;
  MORPH_FUZZ_CHECK(fuzz::sameMesh(mesh, kept));
  MORPH_FUZZ_CHECK(ply.vertex_count == mesh.positions.size());
  MORPH_FUZZ_CHECK(ply.spans.size() == mesh.positions.size() * (ply.has_normals ? 6 : 3));
  uint64_t at = ply.comment_offset;
  for (const PlyLayout::Span& span : ply.spans) {
    MORPH_FUZZ_CHECK(span.offset >= at && span.offset + span.length <= ply.bytes.size());
    at = span.offset + span.length;
  }
  const std::vector<glm::vec3> normals(ply.has_normals ? mesh.positions.size() : 0, glm::vec3(0, 0, 1));
  const std::string frame = fuzz::Scratch::get().path("frame.ply");
  MORPH_FUZZ_CHECK(writePlyFrame(frame, mesh.positions, normals, ply, "fuzz").ok());
  Mesh back;
  MORPH_FUZZ_CHECK(readPly(frame, &back).ok());
  MORPH_FUZZ_CHECK(fuzz::sameMesh(mesh, back));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  const std::string path = fuzz::Scratch::get().write("input.ply", data, size);
  Mesh mesh;
  const Status status = readPly(path, &mesh);
  fuzz::checkLayout(path, status, mesh, [](const std::string& p, Mesh* m, ObjLayout* l) { return readPly(p, m, l); });
  if (!status) {
    fuzz::checkFailure(status, path);
    return 0;
  }
  fuzz::checkAcceptedMesh(mesh);
  checkPlyLayout(path, status, mesh);
  Mesh again;
  MORPH_FUZZ_CHECK(readMesh(path, &again).ok());
  MORPH_FUZZ_CHECK(fuzz::sameMesh(mesh, again));
  return 0;
}
