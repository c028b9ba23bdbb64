// libFuzzer target: readGltfPair on arbitrary bytes, as .glb when they start
// with the GLB magic "glTF", else as .gltf (JSON), with target "0" and then by
// the name "t1". Checks (fuzz_common.h): failures name the file in one line;
// an accepted pair has one connectivity, both meshes valid and round-tripping
// through OBJ, and it morphs (endpoints exact, finite, deterministic). Then
// readGltfRig and readGltfRigWeights on the same bytes (see below).
//
// The input lies in a folder with files its URIs may name (see Asset): a
// valid quad buffer (buf.bin, sub/buf.bin), and what must never be read — a
// FIFO (reading it would block: libFuzzer's timeout), a link to /dev/zero
// (endless), links out of the folder to ../secret.bin, whose quad has every
// coordinate kSecret: no accepted mesh may hold that vertex.
// Seeds: fuzz/corpus/gltf/ (external_*.gltf name these files).
#include "fuzz_common.h"
#include "morph/rig_io.h"

namespace {

constexpr float kSecret = 12345.678f;

// The quad of buf.bin: 4 positions, 4 deltas (vertex 2 raised by 0.5), 6
// ushort indices; with `secret`, every coordinate kSecret and no deltas.
std::vector<uint8_t> quadBytes(bool secret) {
  const float base[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::vector<uint8_t> out;
  const auto put = [&](const void* p, size_t n) {
    out.insert(out.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
  };
  for (int i = 0; i < 12; ++i) put(secret ? &kSecret : &base[i], 4);
  for (int i = 0; i < 12; ++i) {
    const float delta = !secret && i == 8 ? 0.5f : 0.0f;
    put(&delta, 4);
  }
  for (uint16_t index : {0, 1, 2, 0, 2, 3}) put(&index, 2);
  return out;
}

// The folder the input is written into, made once.
struct Asset {
  Asset() {
    morph::fuzz::Scratch& s = morph::fuzz::Scratch::get();
    const std::vector<uint8_t> quad = quadBytes(false), secret = quadBytes(true);
    s.write("secret.bin", secret.data(), secret.size());
    s.folder("asset");
    s.folder("asset/sub");
    s.write("asset/buf.bin", quad.data(), quad.size());
    s.write("asset/sub/buf.bin", quad.data(), quad.size());
    s.symlink("../secret.bin", "asset/out.bin");
    s.symlink("../..", "asset/sub/up");
    s.symlink("/dev/zero", "asset/zero.bin");
    s.fifo("asset/fifo.bin");
  }
};

void checkNoSecret(const morph::Mesh& mesh) {
  for (const glm::vec3& p : mesh.positions) MORPH_FUZZ_CHECK(!(p.x == kSecret && p.y == kSecret && p.z == kSecret));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  static const Asset asset;
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = fuzz::Scratch::get().write(glb ? "asset/input.glb" : "asset/input.gltf", data, size);
  for (const char* target : {"0", "t1"}) {
    Mesh from, to;
    const Status status = readGltfPair(path, target, &from, &to);
    if (!status) {
      fuzz::checkFailure(status, path);
      continue;
    }
    checkNoSecret(from);
    checkNoSecret(to);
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
    checkNoSecret(neutral);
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
