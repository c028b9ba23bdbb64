// libFuzzer target: readGltfPair on arbitrary bytes, as .glb when they start
// with the GLB magic "glTF", else as .gltf (JSON), with target "0" and then by
// the name "t1". Checks (fuzz_common.h): failures name the file in one line;
// an accepted pair has one connectivity, both meshes valid and round-tripping
// through OBJ, and it morphs (endpoints exact, finite, deterministic). Then
// readGltfRig and readGltfRigWeights on the same bytes (see below).
// Seeds: fuzz/corpus/gltf/.
#include "fuzz_common.h"
#include "morph/rig_io.h"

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
  // The same file as a rig (morph/rig_io.h): every target shares the neutral
  // mesh's triangles and vertex count, target 0 is readGltfPair's (when its
  // name is unique), and the
  // weights animation has one weight in [0, 1] per target and keyframe.
  Mesh neutral;
  std::vector<NamedMesh> targets;
  const Status rig = readGltfRig(path, &neutral, &targets);
  if (!rig) {
    fuzz::checkFailure(rig, path);
  } else {
    MORPH_FUZZ_CHECK(validateMesh(neutral).ok());
    for (const NamedMesh& t : targets) {
      MORPH_FUZZ_CHECK(t.mesh.triangles == neutral.triangles);
      MORPH_FUZZ_CHECK(t.mesh.positions.size() == neutral.positions.size());
    }
    // Target 0 by its name (the first of that name is target 0, unless a
    // later one has the same name as an index-named first one).
    size_t same_name = 0;
    for (const NamedMesh& t : targets) same_name += !targets.empty() && t.name == targets[0].name;
    Mesh from, to;
    if (same_name == 1 && readGltfPair(path, targets[0].name, &from, &to).ok())
      MORPH_FUZZ_CHECK(from.positions == neutral.positions && to.positions == targets[0].mesh.positions);
  }
  RigWeights weights;
  const Status animation = readGltfRigWeights(path, &weights);
  if (!animation) {
    fuzz::checkFailure(animation, path);
  } else {
    MORPH_FUZZ_CHECK(!weights.frames.empty());
    for (const std::vector<float>& frame : weights.frames) {
      if (rig) MORPH_FUZZ_CHECK(frame.size() == targets.size());
      for (float w : frame) MORPH_FUZZ_CHECK(w >= 0.0f && w <= 1.0f);
    }
  }
  return 0;
}
