// libFuzzer target: readPly on arbitrary bytes (ascii and binary bodies; see
// fuzz_common.h for what is checked), with and without an ObjLayout
// (fuzz_layout.h). Seeds: fuzz/corpus/ply/.
#include "fuzz_common.h"
#include "fuzz_layout.h"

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
  Mesh again;
  MORPH_FUZZ_CHECK(readMesh(path, &again).ok());
  MORPH_FUZZ_CHECK(fuzz::sameMesh(mesh, again));
  return 0;
}
