// Tests for the glTF reader of morph/io.h and morph/rig_io.h: morph targets by
// name or index, rigs and their animation weights, .glb, sparse accessors,
// merged primitives and the errors. Inputs are written into a temporary
// directory by the tests themselves.
#include "morph/io.h"
#include "morph/rig_io.h"
#include "support/io_fixture.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace morph {
namespace {

using test::Bytes;
using test::expectSameMesh;
using test::IoTest;
using test::tris;

// ---------------------------------------------------------------- glTF

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// A glTF document whose buffer 0 is `bin` as a data: URI; `rest` adds bufferViews, accessors, meshes.
std::string gltf(const std::string& bin, const std::string& rest) {
  return "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"uri\":\"data:application/octet-stream;base64," +
         base64(bin) + "\",\"byteLength\":" + std::to_string(bin.size()) + "}]," + rest + "}";
}

// The same document as a .glb: JSON chunk + BIN chunk, buffer 0 without a URI.
std::string glb(const std::string& bin, const std::string& rest) {
  std::string json = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":" +
                     std::to_string(bin.size()) + "}]," + rest + "}";
  while (json.size() % 4 != 0) json += ' ';
  std::string padded = bin;
  while (padded.size() % 4 != 0) padded += '\0';
  Bytes b;
  b.data = "glTF";
  b.put<uint32_t>(2).put<uint32_t>(static_cast<uint32_t>(12 + 8 + json.size() + 8 + padded.size()));
  b.put<uint32_t>(static_cast<uint32_t>(json.size())).put<uint32_t>(0x4E4F534A);
  b.data += json;
  b.put<uint32_t>(static_cast<uint32_t>(padded.size())).put<uint32_t>(0x004E4942);
  b.data += padded;
  return b.data;
}

Bytes& putVec3s(Bytes& b, std::initializer_list<float> values) {
  for (float v : values) b.put<float>(v);
  return b;
}

// A quad (two triangles, ushort indices) with two targets named smile and frown.
// bytes 0-11 indices, 12-59 base, 60-107 smile deltas, 108-155 frown deltas.
std::string quadBin() {
  Bytes b;
  for (uint16_t i : {0, 1, 2, 0, 2, 3}) b.put<uint16_t>(i);
  putVec3s(b, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  putVec3s(b, {0, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0});
  putVec3s(b, {0, 0, -1, 0, 0, 0, 0, 0, 0, 0.25f, 0, 0});
  return b.data;
}

std::string quadRest(const std::string& primitiveExtra = "", const std::string& meshExtra = "") {
  return R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":12},{"buffer":0,"byteOffset":12,"byteLength":144}],
"accessors":[{"bufferView":0,"componentType":5123,"count":6,"type":"SCALAR"},
{"bufferView":1,"byteOffset":0,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":1,"byteOffset":48,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":1,"byteOffset":96,"componentType":5126,"count":4,"type":"VEC3"}],
"meshes":[{"name":"plain"},{"name":"quad","primitives":[{"attributes":{"POSITION":1},"indices":0,)" +
         primitiveExtra + R"("targets":[{"POSITION":2},{"POSITION":3}]}])" + meshExtra + "}]";
}

const std::string kNames = R"(,"extras":{"targetNames":["smile","frown"]})";

TEST_F(IoTest, GltfTargetByNameOrIndexAddsItsDeltas) {
  const std::string p = write("quad.gltf", gltf(quadBin(), quadRest("", kNames)));
  Mesh from, to;
  Status s = readGltfPair(p, "frown", &from, &to);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(from.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  EXPECT_EQ(to.positions, (std::vector<glm::vec3>{{0, 0, -1}, {1, 0, 0}, {1, 1, 0}, {0.25f, 1, 0}}));
  EXPECT_EQ(from.triangles, tris({{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(to.triangles, from.triangles);
  Mesh from0, to0;
  ASSERT_TRUE(readGltfPair(p, "0", &from0, &to0));
  EXPECT_EQ(to0.positions[2], glm::vec3(1, 1, 0.5f));
  EXPECT_EQ(readGltfPair(p, "xyz", &from, &to).message, p + ": no morph target 'xyz' (targets: smile, frown)");
  EXPECT_EQ(readGltfPair(p, "2", &from, &to).message, p + ": no morph target '2' (targets: smile, frown)");

  const std::string unnamed = write("unnamed.gltf", gltf(quadBin(), quadRest()));
  ASSERT_TRUE(readGltfPair(unnamed, "1", &from, &to));
  EXPECT_EQ(to.positions[3], glm::vec3(0.25f, 1, 0));
  EXPECT_EQ(readGltfPair(unnamed, "frown", &from, &to).message, unnamed + ": no morph target 'frown' (targets: 0, 1)");
}

TEST_F(IoTest, GltfRigReadsEveryTargetByName) {
  // morph/rig_io.h readGltfRig: the base as the neutral mesh, each target as
  // base + its deltas (quadBin's numbers), named from extras.targetNames.
  const std::string p = write("quad_rig.gltf", gltf(quadBin(), quadRest("", kNames)));
  Mesh neutral;
  std::vector<NamedMesh> targets;
  Status s = readGltfRig(p, &neutral, &targets);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(neutral.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  EXPECT_EQ(neutral.triangles, tris({{0, 1, 2}, {0, 2, 3}}));
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].name, "smile");
  EXPECT_EQ(targets[0].mesh.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}}));
  EXPECT_EQ(targets[1].name, "frown");
  EXPECT_EQ(targets[1].mesh.positions, (std::vector<glm::vec3>{{0, 0, -1}, {1, 0, 0}, {1, 1, 0}, {0.25f, 1, 0}}));
  EXPECT_EQ(targets[1].mesh.triangles, neutral.triangles);
  // Without names, the indices.
  ASSERT_TRUE(readGltfRig(write("quad_rig_unnamed.gltf", gltf(quadBin(), quadRest())), &neutral, &targets));
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].name, "0");
  EXPECT_EQ(targets[1].name, "1");
  const std::string none = write("none.gltf", gltf(quadBin(), R"("meshes":[{"name":"plain"}])"));
  EXPECT_EQ(readGltfRig(none, &neutral, &targets).message, none + ": no mesh has morph targets");
}

// The quad with a weights animation on a node showing it: keyframes at 0, 1, 2
// s with the weights (smile, frown) given here (bytes 156-167 the times,
// 168-191 the weights).
std::string animatedQuad(const std::vector<float>& weights, const std::string& interpolation = "LINEAR") {
  Bytes b;
  b.data = quadBin();
  putVec3s(b, {0.0f, 1.0f, 2.0f});
  for (float w : weights) b.put<float>(w);
  std::string rest = quadRest("", kNames);
  const std::string views_end = R"("byteLength":144}])";
  const std::string accessors_end = R"("byteOffset":96,"componentType":5126,"count":4,"type":"VEC3"}])";
  rest.replace(rest.find(views_end), views_end.size(),
               R"("byteLength":144},{"buffer":0,"byteOffset":156,"byteLength":)" +
                   std::to_string(12 + 4 * weights.size()) + "}]");
  rest.replace(rest.find(accessors_end), accessors_end.size(),
               R"("byteOffset":96,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":2,"byteOffset":0,"componentType":5126,"count":3,"type":"SCALAR"},
{"bufferView":2,"byteOffset":12,"componentType":5126,"count":)" +
                   std::to_string(weights.size()) + R"(,"type":"SCALAR"}])");
  rest += R"(,"nodes":[{"mesh":1}],"animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":"weights"}}],
"samplers":[{"input":4,"output":5,"interpolation":")" + interpolation + R"("}]}])";
  return gltf(b.data, rest);
}

TEST_F(IoTest, GltfRigWeightsComeFromItsAnimation) {
  RigWeights w;
  const std::string p = write("animated.gltf", animatedQuad({0, 0, 1, 0, 0.25f, 0.5f}));
  Status s = readGltfRigWeights(p, &w);
  ASSERT_TRUE(s) << s.message;
  ASSERT_EQ(w.frames.size(), 3u);
  EXPECT_EQ(w.frames[0], (std::vector<float>{0, 0}));
  EXPECT_EQ(w.frames[1], (std::vector<float>{1, 0}));
  EXPECT_EQ(w.frames[2], (std::vector<float>{0.25f, 0.5f}));
  EXPECT_EQ(w.times, (std::vector<double>{0.0, 1.0, 2.0}));  // the keyframes at 0, 1 and 2 s
  EXPECT_EQ(w.time_column, "animation 0 input");
  // CUBICSPLINE: (in-tangent, value, out-tangent) per keyframe, 2 weights each.
  const std::string c = write("cubic.gltf", animatedQuad({9, 9, 0.5f, 0.125f, 9, 9, 7, 7, 1, 0, 7, 7, 5, 5, 0, 1, 5, 5},
                                                         "CUBICSPLINE"));
  s = readGltfRigWeights(c, &w);
  ASSERT_TRUE(s) << s.message;
  ASSERT_EQ(w.frames.size(), 3u);
  EXPECT_EQ(w.frames[0], (std::vector<float>{0.5f, 0.125f}));
  EXPECT_EQ(w.frames[2], (std::vector<float>{0, 1}));
  const std::string bad = write("bad_weight.gltf", animatedQuad({0, 0, 1.5f, 0, 0, 0}));
  EXPECT_EQ(readGltfRigWeights(bad, &w).message,
            bad + ": animation 0 keyframe 1: weight 1.500000 of target 0 is outside [0, 1]");
  const std::string short_ = write("short_weights.gltf", animatedQuad({0, 0, 1, 0, 0.25f}));
  EXPECT_EQ(readGltfRigWeights(short_, &w).message,
            short_ + ": animation 0 has 5 weights for 3 keyframes of 2 targets");
  const std::string still = write("still.gltf", gltf(quadBin(), quadRest("", kNames)));
  EXPECT_EQ(readGltfRigWeights(still, &w).message, still + ": no animation of the weights of mesh 1 'quad'");
}

TEST_F(IoTest, GlbGivesTheSameAsGltf) {
  Mesh a, b, c, d;
  ASSERT_TRUE(readGltfPair(write("q.gltf", gltf(quadBin(), quadRest("", kNames))), "smile", &a, &b));
  const Status s = readGltfPair(write("q.GLB", glb(quadBin(), quadRest("", kNames))), "smile", &c, &d);
  ASSERT_TRUE(s) << s.message;
  expectSameMesh(a, c);
  expectSameMesh(b, d);
}

TEST_F(IoTest, GltfSparseAccessorsAreApplied) {
  // Base: 3 vertices in a strided view (byteStride 16). Target 0: no bufferView, sparse only.
  // Target 1: dense data with one value replaced by sparse. The base itself has a sparse override.
  Bytes b;
  putVec3s(b, {0, 0, 0}).put<float>(99);  // 0: stride padding
  putVec3s(b, {1, 0, 0}).put<float>(99);
  putVec3s(b, {0, 1, 0}).put<float>(99);  // ends at 48
  putVec3s(b, {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f});  // 48-83 dense target 1
  b.put<uint8_t>(2).put<uint8_t>(0).put<uint8_t>(0).put<uint8_t>(0);  // 84-87 sparse indices (ubyte) + pad
  putVec3s(b, {0, 0, 7});                                             // 88-99 values for target 0
  b.put<uint16_t>(1).put<uint16_t>(0);                                // 100-103 ushort index 1 + pad
  putVec3s(b, {-1, -1, -1});                                          // 104-115 values for target 1
  b.put<uint32_t>(0);                                                 // 116-119 uint index 0
  putVec3s(b, {0, 0, 2});                                             // 120-131 new base vertex 0
  const std::string rest = R"("bufferViews":[
{"buffer":0,"byteOffset":0,"byteLength":48,"byteStride":16},
{"buffer":0,"byteOffset":48,"byteLength":36},
{"buffer":0,"byteOffset":84,"byteLength":1},
{"buffer":0,"byteOffset":88,"byteLength":12},
{"buffer":0,"byteOffset":100,"byteLength":2},
{"buffer":0,"byteOffset":104,"byteLength":12},
{"buffer":0,"byteOffset":116,"byteLength":16}],
"accessors":[
{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
 "sparse":{"count":1,"indices":{"bufferView":6,"componentType":5125},"values":{"bufferView":6,"byteOffset":4}}},
{"componentType":5126,"count":3,"type":"VEC3",
 "sparse":{"count":1,"indices":{"bufferView":2,"componentType":5121},"values":{"bufferView":3}}},
{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3",
 "sparse":{"count":1,"indices":{"bufferView":4,"componentType":5123},"values":{"bufferView":5}}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"targets":[{"POSITION":1},{"POSITION":2}]}]}])";
  const std::string p = write("sparse.gltf", gltf(b.data, rest));
  Mesh from, to;
  Status s = readGltfPair(p, "0", &from, &to);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(from.positions, (std::vector<glm::vec3>{{0, 0, 2}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(to.positions, (std::vector<glm::vec3>{{0, 0, 2}, {1, 0, 0}, {0, 1, 7}}));
  EXPECT_EQ(from.triangles, tris({{0, 1, 2}}));  // no indices: 0, 1, 2
  s = readGltfPair(p, "1", &from, &to);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(to.positions, (std::vector<glm::vec3>{{0.5f, 0.5f, 2.5f}, {0, -1, -1}, {0.5f, 1.5f, 0.5f}}));

  // A sparse index past the accessor's count, and sparse values past their view.
  std::string bad = rest;
  bad.replace(bad.find("\"count\":1,\"indices\":{\"bufferView\":2"), 9, "\"count\":2");
  const std::string p2 = write("sparse2.gltf", gltf(b.data, bad));
  s = readGltfPair(p2, "0", &from, &to);
  EXPECT_EQ(s.message.rfind(p2 + ": accessor 1 (mesh 0 primitive 0 target 0 POSITION): its sparse indices read "
                                 "past the end of bufferView 2",
                            0),
            0u)
      << s.message;
  b.data[84] = 5;
  const std::string p3 = write("sparse3.gltf", gltf(b.data, rest));
  EXPECT_EQ(readGltfPair(p3, "0", &from, &to).message,
            p3 + ": accessor 1 (mesh 0 primitive 0 target 0 POSITION) has sparse index 5 out of range (count 3)");
}

TEST_F(IoTest, GltfPrimitivesAreMergedInOrder) {
  // Primitive 0: the quad (ushort indices). Primitive 1: a triangle with ubyte indices
  // reversed. Primitive 2: a triangle without indices. Positions interleaved with deltas.
  Bytes b;
  for (uint16_t i : {0, 1, 2, 0, 2, 3}) b.put<uint16_t>(i);
  b.put<uint8_t>(2).put<uint8_t>(1).put<uint8_t>(0).put<uint8_t>(0);  // 12-15
  for (int i = 0; i < 15; ++i) {  // 16-375: 15 slots of base (i, i, i) and delta (1, 2, 3)
    const float v = static_cast<float>(i);
    putVec3s(b, {v, v, v, 1, 2, 3});
  }
  const std::string rest = R"("bufferViews":[
{"buffer":0,"byteOffset":0,"byteLength":12},{"buffer":0,"byteOffset":12,"byteLength":3},
{"buffer":0,"byteOffset":16,"byteLength":360,"byteStride":24}],
"accessors":[{"bufferView":0,"componentType":5123,"count":6,"type":"SCALAR"},
{"bufferView":1,"componentType":5121,"count":3,"type":"SCALAR"},
{"bufferView":2,"byteOffset":0,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":2,"byteOffset":12,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":2,"byteOffset":96,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":2,"byteOffset":108,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":2,"byteOffset":168,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":2,"byteOffset":180,"componentType":5126,"count":3,"type":"VEC3"}],
"meshes":[{"primitives":[
{"attributes":{"POSITION":2},"indices":0,"targets":[{"POSITION":3}]},
{"attributes":{"POSITION":4},"indices":1,"mode":4,"targets":[{"POSITION":5}]},
{"attributes":{"POSITION":6},"targets":[{"POSITION":7}]}]}])";
  Mesh from, to;
  const std::string p = write("merged.gltf", gltf(b.data, rest));
  const Status s = readGltfPair(p, "0", &from, &to);
  ASSERT_TRUE(s) << s.message;
  ASSERT_EQ(from.positions.size(), 10u);
  EXPECT_EQ(from.triangles, tris({{0, 1, 2}, {0, 2, 3}, {6, 5, 4}, {7, 8, 9}}));
  for (size_t i = 0; i < 10; ++i) {
    const float v = static_cast<float>(i);
    EXPECT_EQ(from.positions[i], glm::vec3(v, v, v)) << i;
    EXPECT_EQ(to.positions[i], glm::vec3(v + 1, v + 2, v + 3)) << i;
  }

  // One byte short in the strided view: the last accessor reads past its end.
  std::string shortView = rest;
  shortView.replace(shortView.find("360"), 3, "239");
  const std::string p2 = write("short.gltf", gltf(b.data, shortView));
  EXPECT_EQ(readGltfPair(p2, "0", &from, &to).message,
            p2 + ": accessor 7 (mesh 0 primitive 2 target 0 POSITION) reads past the end of bufferView 2 "
                 "(byteOffset 180, count 3, stride 24, bufferView byteLength 239)");
}

TEST_F(IoTest, GltfErrorsNameTheFileAndThePlace) {
  const std::string bin = quadBin();
  Mesh from, to;
  const auto message = [&](const char* name, const std::string& document) {
    const std::string p = write(name, document);
    const std::string m = readGltfPair(p, "0", &from, &to).message;
    EXPECT_EQ(m.rfind(p + ": ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m.substr(std::min(m.size(), p.size() + 2));
  };
  const auto edit = [](std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  EXPECT_EQ(message("lines.gltf", gltf(bin, quadRest("\"mode\":1,"))),
            "mesh 1 'quad' primitive 0 has mode 1 (LINES); only TRIANGLES is supported");
  EXPECT_EQ(message("notargets.gltf", gltf(bin, edit(quadRest(), R"("targets":[{"POSITION":2},{"POSITION":3}])",
                                                     R"("targets":[])"))),
            "no mesh has morph targets");
  EXPECT_EQ(message("index.gltf", gltf(edit(bin, std::string("\x02\x00", 2), std::string("\x07\x00", 2)),
                                       quadRest())),
            "mesh 1 'quad' primitive 0 triangle 0 has index 7 out of range (4 vertices)");
  EXPECT_EQ(message("type.gltf", gltf(bin, edit(quadRest(), R"("byteOffset":0,"componentType":5126)",
                                                R"("byteOffset":0,"componentType":5123)"))),
            "accessor 1 (mesh 1 'quad' primitive 0 POSITION) must be float VEC3");
  EXPECT_EQ(message("count.gltf", gltf(bin, edit(quadRest(), R"("byteOffset":48,"componentType":5126,"count":4)",
                                                 R"("byteOffset":48,"componentType":5126,"count":9)"))),
            "accessor 2 (mesh 1 'quad' primitive 0 target 0 POSITION) reads past the end of bufferView 1 "
            "(byteOffset 48, count 9, stride 12, bufferView byteLength 144)");
  EXPECT_EQ(message("view.gltf", gltf(bin, edit(quadRest(), R"("byteOffset":12,"byteLength":144)",
                                                R"("byteOffset":12,"byteLength":150)"))),
            "accessor 1 (mesh 1 'quad' primitive 0 POSITION): bufferView 1 (byteOffset 12, byteLength 150) "
            "lies outside buffer 0 (156 bytes)");
  EXPECT_EQ(message("odd.gltf", gltf(bin, edit(quadRest(), R"("count":6)", R"("count":5)"))),
            "mesh 1 'quad' primitive 0 has 5 indices, not a multiple of 3");
  EXPECT_FALSE(message("json.gltf", "{ not json").empty());
  EXPECT_FALSE(message("glb.glb", "glTF but not really").empty());
  EXPECT_EQ(message("x.fbx", "{}"), "unknown glTF extension '.fbx' (expected .gltf or .glb)");
}

}  // namespace
}  // namespace morph
