// libFuzzer target: readGltfPair on arbitrary bytes, as .glb when they start
// with the GLB magic "glTF", else as .gltf (JSON), with target "0" and then by
// the name "t1". Checks (fuzz_common.h): failures name the file in one line;
// an accepted pair has one connectivity, both meshes valid and round-tripping
// through OBJ, and it morphs (endpoints exact, finite, deterministic).
// Seeds: fuzz/corpus/gltf/.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = fuzz::Scratch::get().write(glb ? "input.glb" : "input.gltf", data, size);
  for (const char* target : {"0", "t1"}) {
    Mesh from, to;
    const Status status = readGltfPair(path, target, &from, &to);
    if (!status) {
      fuzz::checkFailure(status, path);
      continue;
    }
    MORPH_FUZZ_CHECK(validateMesh(from).ok());
    MORPH_FUZZ_CHECK(validateMesh(to).ok());
    MORPH_FUZZ_CHECK(from.triangles == to.triangles);
    fuzz::checkObjRoundTrip(from);
    fuzz::checkObjRoundTrip(to);
    MeshPair pair;
    MORPH_FUZZ_CHECK(validatePair(from, to, &pair).ok());
    fuzz::checkPlan(pair, fuzz::optionsWithPlanes(12));
  }
  return 0;
}
