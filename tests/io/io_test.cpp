// Tests for morph/io.h: OBJ and PLY readers, OBJ and atomic writers, and the
// readers on the shared data. Inputs are written into a temporary directory by
// the tests themselves (the glTF reader: gltf_test.cpp).
#include "morph/io.h"
#include "morph/rig_io.h"
#include "support/common.h"
#include "support/io_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace morph {
namespace {

namespace fs = std::filesystem;
using test::Bytes;
using test::expectSameMesh;
using test::IoTest;
using test::tris;

// ---------------------------------------------------------------- OBJ

TEST_F(IoTest, ObjPolygonsAreFannedFromTheFirstCornerWhateverTheirShape) {
  // The same polygons; in the first file the quad's short diagonal is 1-3, in the second 2-4.
  const std::string faces = "f 1 2 3 4\nf 1 2 3 4 5\n";
  Mesh wide, tall;
  ASSERT_TRUE(readObj(write("wide.obj", "v 0 0 0\nv 10 0 0\nv 10 1 0\nv 0 1 0\nv 5 2 0\n" + faces), &wide));
  ASSERT_TRUE(readObj(write("tall.obj", "v 0 0 0\nv 1 0 0\nv 1 10 0\nv 0 10 0\nv 0.5 12 0\n" + faces), &tall));
  const auto expected = tris({{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
  EXPECT_EQ(wide.triangles, expected);
  EXPECT_EQ(tall.triangles, expected);
  ASSERT_EQ(wide.positions.size(), 5u);
  EXPECT_EQ(wide.positions[1], glm::vec3(10, 0, 0));
}

TEST_F(IoTest, ObjNegativeIndicesCountBackFromTheLastVertexSoFar) {
  Mesh mesh;
  ASSERT_TRUE(readObj(write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                       "v 1 1 0\nf -3 -1 -2\nf 1 -1 3\n"),
                      &mesh));
  EXPECT_EQ(mesh.triangles, tris({{0, 1, 2}, {1, 3, 2}, {0, 3, 2}}));
}

TEST_F(IoTest, ObjCornerFormsAndIgnoredStatements) {
  const std::string text =
      "# a comment\r\n"
      "mtllib does_not_exist.mtl\r\n"
      "o thing\r\ng group\r\ns 1\r\nusemtl nothing\r\n"
      "v 0 0 0 1.0\r\nv 1 0 0\r\nv\t0 1 0   # trailing comment\r\nv 1 1 0\r\n"
      "vt 0 0\r\nvt 1 0\r\nvt 0 1\r\nvn 0 0 1\r\nvp 0.5\r\n"
      "f 1/1 2/2 3/3\r\n"
      "f 2//1 4//1 3//1\r\n"
      "f 1/1/1 2/2/1 4/3/1\r\n"
      "f 3/1/-1 2/-2/1 1\r\n"
      "l 1 2\r\n";
  Mesh mesh;
  const Status s = readObj(write("forms.obj", text), &mesh);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.triangles, tris({{0, 1, 2}, {1, 3, 2}, {0, 1, 3}, {2, 1, 0}}));
}

TEST_F(IoTest, ObjAcceptsSignsExponentsAndTinyValues) {
  Mesh mesh;
  const Status s = readObj(write("n.obj", "v +1.5 -2e3 .25\nv 1E-50 -0 3.\nv 0 0 1\nf 1 2 3\n"), &mesh);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(mesh.positions[0], glm::vec3(1.5f, -2000.0f, 0.25f));
  EXPECT_EQ(mesh.positions[1], glm::vec3(0.0f, 0.0f, 3.0f));
  EXPECT_TRUE(std::signbit(mesh.positions[1].y));
}

TEST_F(IoTest, ObjErrorsNameTheFileAndLine) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const ErrorCase cases[] = {
      {"nan.obj", "v 0 0 0\nv 1 nan 0\n", ":2: vertex coordinate 'nan' is not a finite number"},
      {"inf.obj", "v -inf 0 0\n", ":1: vertex coordinate '-inf' is not a finite number"},
      {"big.obj", "v 0 0 1e39\n", ":1: vertex coordinate '1e39' is out of float range"},
      {"huge.obj", "v 0 0 1e400\n", ":1: vertex coordinate '1e400' is out of float range"},
      {"word.obj", "v 0 zero 0\n", ":1: vertex coordinate 'zero' is not a number"},
      {"junk.obj", "v 0 1.5x 0\n", ":1: vertex coordinate '1.5x' is not a number"},
      {"short.obj", "v 0 1\n", ":1: vertex has 2 coordinates (needs 3)"},
      {"zero.obj", vertices + "f 1 2 0\n", ":4: face index 0 is invalid (OBJ indices start at 1)"},
      {"range.obj", vertices + "f 1 2 3\n\nf 1 2 120\nv 1 1 1\n",
       ":6: face index 120 is out of range (the file has 4 vertices)"},
      {"back.obj", vertices + "f -1 -2 -4\n", ":4: face index -4 is out of range (3 vertices so far)"},
      {"two.obj", vertices + "f 1 2\n", ":4: face has 2 corners (needs at least 3)"},
      {"corner.obj", vertices + "f 1 2/x 3\n", ":4: malformed face corner '2/x'"},
      {"corner2.obj", vertices + "f 1 2 3/4/5/6\n", ":4: malformed face corner '3/4/5/6'"},
      {"overflow.obj", vertices + "f 1 2 99999999999999999999\n",
       ":4: face index '99999999999999999999' is out of range"},
      {"empty.obj", "", ": no vertices"},
      {"comments.obj", "# nothing\nvt 0 0\n", ": no vertices"},
      {"nofaces.obj", vertices, ": no faces"},
  };
  expectErrors(readObj, cases);
}

TEST_F(IoTest, MissingFilesAndDirectoriesCannotBeOpened) {
  Mesh mesh, other;
  const std::string missing = path("missing.obj");
  EXPECT_EQ(readObj(missing, &mesh).message, missing + ": cannot open (No such file or directory)");
  EXPECT_EQ(readPly(path("missing.ply"), &mesh).message,
            path("missing.ply") + ": cannot open (No such file or directory)");
  EXPECT_EQ(readGltfPair(path("missing.gltf"), "0", &mesh, &other).message,
            path("missing.gltf") + ": cannot open (No such file or directory)");
  fs::create_directory(path("dir.obj"));
  EXPECT_EQ(readObj(path("dir.obj"), &mesh).message, path("dir.obj") + ": cannot open (Is a directory)");
}

TEST_F(IoTest, ReadMeshChoosesTheReaderByExtension) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  Mesh a, b;
  ASSERT_TRUE(readMesh(write("a.OBJ", obj), &a));
  ASSERT_TRUE(readMesh(write("b.Ply", ply), &b));
  expectSameMesh(a, b);
  const std::string stl = write("c.stl", obj);
  EXPECT_EQ(readMesh(stl, &a).message, stl + ": unknown mesh format '.stl' (expected .obj or .ply)");
}

// ---------------------------------------------------------------- writing

TEST_F(IoTest, WriteObjRoundTripsFloatsBitExactly) {
  const std::vector<glm::vec3> positions = {
      {0.1f, 1e-30f, 3.4e38f},
      {-0.0f, FLT_MAX, -FLT_MAX},
      {std::numeric_limits<float>::denorm_min(), FLT_MIN, 1.0f / 3.0f},
      {123456.789f, -7.0e-12f, 16777217.0f},
  };
  const std::vector<Triangle> triangles = {{0, 1, 2}, {2, 1, 3}};
  const std::string p = path("round.obj");
  const Status written = writeObj(p, positions, triangles, "frame 3\nof 10");
  ASSERT_TRUE(written) << written.message;
  Mesh mesh;
  const Status read = readObj(p, &mesh);
  ASSERT_TRUE(read) << read.message;
  expectSameMesh(mesh, Mesh{positions, triangles});
  std::ifstream in(p);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(first, "# frame 3");
  EXPECT_EQ(second, "# of 10");
  EXPECT_EQ(entries(), std::vector<std::string>{"round.obj"});  // no temporary left behind
}

TEST_F(IoTest, WriteObjRefusesBadInput) {
  const std::string p = path("bad.obj");
  EXPECT_EQ(writeObj(p, {{0, 0, 0}, {1, 0, 0}}, {{0, 1, 2}}).message,
            p + ": cannot write triangle 0: index 2 is out of range (2 vertices)");
  EXPECT_EQ(writeObj(p, {{0, NAN, 0}}, {}).message, p + ": cannot write vertex 0: it has a non-finite coordinate");
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoTest, WriteFileAtomicReplacesOnlyOnSuccess) {
  const std::string p = path("out.txt");
  ASSERT_TRUE(writeFileAtomic(p, "first"));
  ASSERT_TRUE(writeFileAtomic(p, "second"));
  std::ifstream in(p);
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(contents, "second");
  ASSERT_TRUE(writeFileAtomic(path("empty.txt"), ""));
  EXPECT_EQ(fs::file_size(path("empty.txt")), 0u);

  const std::string intoMissing = path("no/such/dir/out.obj");
  EXPECT_EQ(writeFileAtomic(intoMissing, "x").message, intoMissing + ": cannot write (No such file or directory)");
  EXPECT_EQ(writeObj(intoMissing, {{0, 0, 0}}, {}).message,
            intoMissing + ": cannot write (No such file or directory)");

  // The rename onto a directory fails: the temporary must be removed.
  fs::create_directory(path("taken"));
  const Status onDirectory = writeFileAtomic(path("taken"), "x");
  EXPECT_FALSE(onDirectory);
  EXPECT_EQ(onDirectory.message.rfind(path("taken") + ": cannot write (", 0), 0u) << onDirectory.message;
  EXPECT_TRUE(fs::is_empty(path("taken")));
  std::vector<std::string> names = entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"empty.txt", "out.txt", "taken"}));
}

// ---------------------------------------------------------------- PLY

// A square of 4 vertices + 1 apex, one quad and one triangle, in a uchar/int/double mix
// with properties and elements the reader must skip.
std::string plyHeader(const std::string& format) {
  return "ply\nformat " + format +
         " 1.0\ncomment made by io_test\nobj_info nothing\n"
         "element material 1\nproperty list uchar float colour\nproperty uint id\n"
         "element vertex 5\nproperty double x\nproperty float nx\nproperty uchar y\nproperty int z\n"
         "property list int uint16 neighbours\n"
         "element face 2\nproperty uint8 flags\nproperty list uchar int vertex_indices\n"
         "element edge 1\nproperty int32 a\nproperty int32 b\nend_header\n";
}

const double kPlyVertices[5][3] = {{0, 0, 0}, {2.5, 0, 0}, {2.5, 2, 0}, {0, 2, -7}, {1.25, 1, 3}};
const std::vector<Triangle> kPlyTriangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};

std::string binaryPly(bool bigEndian) {
  Bytes b;
  b.bigEndian = bigEndian;
  b.data = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian");
  b.put<uint8_t>(2).put<float>(0.5f).put<float>(1.0f).put<uint32_t>(7);  // material
  for (int v = 0; v < 5; ++v) {
    b.put<double>(kPlyVertices[v][0]).put<float>(9.0f).put<uint8_t>(static_cast<uint8_t>(kPlyVertices[v][1]));
    b.put<int32_t>(static_cast<int32_t>(kPlyVertices[v][2]));
    b.put<int32_t>(v % 3);
    for (int k = 0; k < v % 3; ++k) b.put<uint16_t>(static_cast<uint16_t>(k));
  }
  b.put<uint8_t>(1).put<uint8_t>(4).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2).put<int32_t>(3);
  b.put<uint8_t>(0).put<uint8_t>(3).put<int32_t>(3).put<int32_t>(2).put<int32_t>(4);
  b.put<int32_t>(0).put<int32_t>(1);  // edge
  return b.data;
}

std::string asciiPly() {
  return plyHeader("ascii") +
         "2 0.5 1 7\n"
         "0 9 0 0 0\n2.5 9 0 0 1 0\n2.5 9 2 0 2 0 1\n0 9 2 -7 0\n1.25 9 1 3 1 0\n"
         "1 4 0 1 2 3\n0 3 3 2 4\n"
         "0 1\n";
}

TEST_F(IoTest, PlyAsciiAndBothBinaryOrdersGiveTheSameMesh) {
  Mesh ascii, little, big;
  Status s = readPly(write("a.ply", asciiPly()), &ascii);
  ASSERT_TRUE(s) << s.message;
  s = readPly(write("le.ply", binaryPly(false)), &little);
  ASSERT_TRUE(s) << s.message;
  s = readPly(write("be.ply", binaryPly(true)), &big);
  ASSERT_TRUE(s) << s.message;
  Mesh expected;
  for (const auto& v : kPlyVertices)
    expected.positions.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  expected.triangles = kPlyTriangles;
  expectSameMesh(ascii, expected);
  expectSameMesh(little, expected);
  expectSameMesh(big, expected);
}

TEST_F(IoTest, PlyTypeAliasesVertexIndexAndCrLfHeader) {
  Bytes b;
  b.data = "ply\r\nformat binary_little_endian 1.0\r\nelement face 1\r\nproperty list uint8 uint32 vertex_index\r\n"
           "element vertex 3\r\nproperty int16 x\r\nproperty uint16 y\r\nproperty float64 z\r\nend_header\r\n";
  b.put<uint8_t>(3).put<uint32_t>(2).put<uint32_t>(1).put<uint32_t>(0);
  b.put<int16_t>(-3).put<uint16_t>(60000).put<double>(0.1);
  b.put<int16_t>(1).put<uint16_t>(0).put<double>(0);
  b.put<int16_t>(0).put<uint16_t>(1).put<double>(0);
  Mesh mesh;
  const Status s = readPly(write("alias.ply", b.data), &mesh);
  ASSERT_TRUE(s) << s.message;
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[0], glm::vec3(-3.0f, 60000.0f, 0.1f));
  EXPECT_EQ(mesh.triangles, tris({{2, 1, 0}}));
}

TEST_F(IoTest, PlyErrorsNameTheFile) {
  const std::string header3 =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices3 = "0 0 0\n1 0 0\n0 1 0\n";
  Bytes nan;
  nan.data = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  nan.bigEndian = true;
  nan.put<float>(0).put<float>(0).put<float>(0).put<float>(1).put<float>(NAN).put<float>(0);
  nan.put<float>(0).put<float>(1).put<float>(0).put<uint8_t>(3).put<int32_t>(0).put<int32_t>(1).put<int32_t>(2);
  Bytes shortBinary;
  shortBinary.data = "ply\nformat binary_little_endian 1.0\nelement vertex 96\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n";
  for (int i = 0; i < 40 * 3 + 2; ++i) shortBinary.put<float>(1.0f);
  const ErrorCase cases[] = {
      {"obj.ply", "v 0 0 0\n", ": not a PLY file"},
      {"plyx.ply", "plyx\n", ": not a PLY file"},
      {"empty.ply", "", ": not a PLY file"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", ": truncated header (no end_header line)"},
      {"format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", ":2: unknown format 'binary_middle_endian'"},
      {"noformat.ply", "ply\nelement vertex 1\nend_header\n", ": PLY header has no format line"},
      {"type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
       ":4: unknown property type 'quad'"},
      {"orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3: property before any element"},
      {"keyword.ply", "ply\nformat ascii 1.0\nelephant 3\nend_header\n", ":3: unknown header line 'elephant'"},
      {"novertex.ply", "ply\nformat ascii 1.0\nend_header\n", ": no vertices"},
      {"noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
       ": the vertex element has no x, y and z properties"},
      {"noface.ply", header3.substr(0, header3.find("element face")) + "end_header\n" + vertices3, ": no faces"},
      {"truncated.ply", header3 + "0 0 0\n1 0", ": truncated: expected 3 vertices, file ends after 1"},
      {"truncbin.ply", shortBinary.data, ": truncated: expected 96 vertices, file ends after 40"},
      {"truncface.ply", header3 + vertices3 + "3 0 1", ": truncated: expected 1 faces, file ends after 0"},
      {"range.ply", header3 + vertices3 + "3 0 1 200\n", ": face 0 has index 200 out of range (3 vertices)"},
      {"negative.ply", header3 + vertices3 + "3 0 -1 2\n", ": face 0 has negative index -1"},
      {"corners.ply", header3 + vertices3 + "2 0 1\n", ": face 0 has 2 corners (needs at least 3)"},
      {"asciinan.ply", header3 + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
       ":11: vertex coordinate 'nan' is not a finite number"},
      {"asciiword.ply", header3 + vertices3 + "3 0 one 2\n", ":13: 'one' is not an integer"},
      {"binnan.ply", nan.data, ": vertex 1 has a non-finite coordinate"},
  };
  expectErrors(readPly, cases);
}

// ---------------------------------------------------------------- shared data

std::string sharedData(const std::string& relative) {
  return (fs::path(test::sharedDataDir()) / relative).string();
}

TEST(IoSharedData, KhronosSimpleMorphTargets) {
  const std::string p = sharedData("khronos-simplemorph/SimpleMorph.gltf");
  if (!fs::exists(p)) GTEST_SKIP() << "shared data not found: " << p;
  Mesh from, to;
  Status s = readGltfPair(p, "0", &from, &to);
  ASSERT_TRUE(s) << s.message;
  const std::vector<glm::vec3> base = {{0, 0, 0}, {1, 0, 0}, {0.5f, 0.5f, 0}};
  EXPECT_EQ(from.positions, base);
  EXPECT_EQ(from.triangles, tris({{0, 1, 2}}));
  EXPECT_EQ(to.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {-0.5f, 1.5f, 0}}));
  s = readGltfPair(p, "1", &from, &to);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(from.positions, base);
  EXPECT_EQ(to.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1.5f, 1.5f, 0}}));
  EXPECT_EQ(readGltfPair(p, "2", &from, &to).message, p + ": no morph target '2' (targets: 0, 1)");
}

TEST(IoSharedData, RobotExpressiveHeadTargets) {
  const std::string p = sharedData("robot-expressive/RobotExpressive.glb");
  if (!fs::exists(p)) GTEST_SKIP() << "shared data not found: " << p;
  Mesh from, to;
  const Status s = readGltfPair(p, "Surprised", &from, &to);
  ASSERT_TRUE(s) << s.message;
  // The Head mesh's three primitives: 302 + 876 + 564 vertices, 154 + 460 + 196 triangles.
  ASSERT_EQ(from.positions.size(), 1742u);
  EXPECT_EQ(from.triangles.size(), 810u);
  size_t moved = 0;
  for (size_t i = 0; i < from.positions.size(); ++i) {
    if (from.positions[i] == to.positions[i]) continue;
    ++moved;
    EXPECT_GE(i, 302u + 876u) << "only primitive 2 moves";
  }
  EXPECT_GT(moved, 0u);
  EXPECT_EQ(readGltfPair(p, "Happy", &from, &to).message,
            p + ": no morph target 'Happy' (targets: Angry, Surprised, Sad)");
}

TEST(IoSharedData, IctFaceObjCountsAndSpeed) {
  const std::string neutral = sharedData("ict-facekit/generic_neutral_mesh.obj");
  const std::string smile = sharedData("ict-facekit/mouthSmile_L.obj");
  if (!fs::exists(neutral) || !fs::exists(smile)) GTEST_SKIP() << "shared data not found: " << neutral;
  Mesh a, b;
  const auto start = std::chrono::steady_clock::now();
  Status s = readObj(neutral, &a);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(a.positions.size(), 26719u);
  EXPECT_EQ(a.triangles.size(), 52220u);  // 548 triangles + 25836 quads split in two
  RecordProperty("read_ms", std::to_string(ms));
  std::printf("[ info ] %s read in %.1f ms\n", neutral.c_str(), ms);
  EXPECT_LT(ms, 2000.0) << "far slower than expected (well under 100 ms in a release build)";
  s = readMesh(smile, &b);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(b.positions.size(), a.positions.size());
  EXPECT_EQ(b.triangles, a.triangles);
  EXPECT_NE(b.positions, a.positions);
}


}  // namespace
}  // namespace morph
