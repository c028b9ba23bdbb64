// Tests for morph/io.h: OBJ, PLY and glTF readers, OBJ and atomic writers.
// Inputs are written into a temporary directory by the tests themselves.
#include "morph/io.h"
#include "morph/rig_io.h"
#include "support/common.h"
#include "support/temp_dir.h"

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

// Each test gets an empty directory of its own, removed afterwards.
class IoTest : public test::TempDirTest {
 protected:
  IoTest() : TempDirTest("morph_io_") {}

  std::string write(const std::string& name, const std::string& contents) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

  // A file to write, and the message reading it must give after its path.
  struct ErrorCase {
    const char* name;
    std::string text;
    std::string message;
  };

  template <size_t N>
  void expectErrors(Status (*reader)(const std::string&, Mesh*), const ErrorCase (&cases)[N]) const {
    for (const ErrorCase& c : cases) {
      const std::string p = write(c.name, c.text);
      Mesh mesh;
      EXPECT_EQ(reader(p, &mesh).message, p + c.message) << c.name;
    }
  }
};

std::vector<Triangle> tris(std::initializer_list<Triangle> list) { return list; }

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(a.positions[i][c]), bits(b.positions[i][c])) << "vertex " << i;
  EXPECT_EQ(a.triangles, b.triangles);
}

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

// Appends values in either byte order.
struct Bytes {
  bool bigEndian = false;
  std::string data;

  template <class T>
  Bytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T); ++i) data += static_cast<char>(raw[bigEndian ? sizeof(T) - 1 - i : i]);
    return *this;
  }
};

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
