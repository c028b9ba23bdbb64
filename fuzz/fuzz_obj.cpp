// libFuzzer target: readObj on arbitrary bytes (see fuzz_common.h for what is
// checked), with and without an ObjLayout (fuzz_layout.h). Seeds:
// fuzz/corpus/obj/.
#include "fuzz_common.h"
#include "fuzz_layout.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  const std::string path = fuzz::Scratch::get().write("input.obj", data, size);
  Mesh mesh;
  const Status status = readObj(path, &mesh);
  fuzz::checkLayout(path, status, mesh, [](const std::string& p, Mesh* m, ObjLayout* l) { return readObj(p, m, l); });
  if (!status) {
    fuzz::checkFailure(status, path);
    return 0;
  }
  fuzz::checkAcceptedMesh(mesh);
  // readMesh picks the same reader by extension and gives the same mesh.
  Mesh again;
  MORPH_FUZZ_CHECK(readMesh(path, &again).ok());
  MORPH_FUZZ_CHECK(fuzz::sameMesh(mesh, again));
  return 0;
}
