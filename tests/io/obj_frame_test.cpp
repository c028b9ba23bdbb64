// Tests for morph/obj_frame.h: an OBJ's structure kept by readObj and written
// back around new positions by writeObjFrame; the mtllib names relocated.
// Expected files and layouts are written out by hand; the ICT face's counts
// come from its SOURCE.md and its lines from the file itself.
#include "morph/obj_frame.h"
#include "morph/io.h"
#include "support/common.h"
#include "support/io_fixture.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace morph {
namespace {

namespace fs = std::filesystem;
using test::IoTest;
using test::tris;

constexpr uint32_t N = ObjLayout::kNone;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A unit quad and a triangle on top of it in z = 0, textured, with groups,
// materials, smoothing groups and some corners with normals.
const char* const kTextured =
    "# made by hand\n"
    "mtllib quad.mtl\n"
    "o thing\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 1.0e0 0\n"
    "vn 0 0 1\n"
    "g base   \t\n"
    "usemtl skin   # a comment\n"
    "s 1\n"
    "f 1/1 2/2 3/3 4/4\n"
    "g roof\n"
    "s off\n"
    "f 4/-2/1 3//1 5/5/-1\n";

TEST_F(IoTest, ObjLayoutKeepsPolygonsTexcoordsAndStatements) {
  Mesh mesh;
  ObjLayout l;
  const Status s = readObj(write("t.obj", kTextured), &mesh, &l);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(mesh.triangles, tris({{0, 1, 2}, {0, 2, 3}, {3, 2, 4}}));
  EXPECT_EQ(l.vertex_count, 5u);
  EXPECT_EQ(l.texcoord_count, 5u);
  EXPECT_EQ(l.texcoord_lines, "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 1.0e0 0\n");
  EXPECT_EQ(l.normal_count, 1u);
  EXPECT_EQ(l.faceCount(), 2u);
  EXPECT_EQ(l.face_offsets, (std::vector<uint32_t>{0, 4, 7}));
  EXPECT_EQ(l.corner_vertex, (std::vector<uint32_t>{0, 1, 2, 3, 3, 2, 4}));
  EXPECT_EQ(l.corner_texcoord, (std::vector<uint32_t>{0, 1, 2, 3, 3, N, 4}));
  EXPECT_EQ(l.corner_has_normal, (std::vector<uint8_t>{0, 0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(l.statements, "mtllib quad.mtlo thingg baseusemtl skins 1g roofs off");
  EXPECT_EQ(l.statement_offsets, (std::vector<size_t>{0, 15, 22, 28, 39, 42, 48}));
  EXPECT_EQ(l.statement_faces, (std::vector<uint32_t>{0, 0, 0, 0, 0, 1, 1}));
  EXPECT_EQ(l.header_statements, 2u);  // mtllib and o came before the first v
}

TEST_F(IoTest, ObjFrameIsTheInputsStructureAroundNewPositionsAndFreshNormals) {
  Mesh mesh;
  ObjLayout l;
  ASSERT_TRUE(readObj(write("t.obj", kTextured), &mesh, &l));
  // The shape moved up by 1 and still flat: every fresh normal is +z.
  std::vector<glm::vec3> moved = mesh.positions;
  for (glm::vec3& p : moved) p.z += 1;
  const std::vector<glm::vec3> normals(5, glm::vec3(0, 0, 1));
  const std::string out = path("frame.obj");
  const Status s = writeObjFrame(out, moved, normals, l, "frame 1");
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(slurp(out),
            "# frame 1\n"
            "mtllib quad.mtl\no thing\n"
            "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nv 0.5 2 1\n"
            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 1.0e0 0\n"
            "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
            "g base\nusemtl skin\ns 1\n"
            "f 1/1 2/2 3/3 4/4\n"
            "g roof\ns off\n"
            "f 4/4/4 3//3 5/5/5\n");
  // Read back: the same polygons, corners and statements; normals one per vertex.
  Mesh again;
  ObjLayout back;
  ASSERT_TRUE(readObj(out, &again, &back));
  EXPECT_EQ(again.triangles, mesh.triangles);
  EXPECT_EQ(again.positions, moved);
  EXPECT_EQ(back.face_offsets, l.face_offsets);
  EXPECT_EQ(back.corner_vertex, l.corner_vertex);
  EXPECT_EQ(back.corner_texcoord, l.corner_texcoord);
  EXPECT_EQ(back.corner_has_normal, l.corner_has_normal);
  EXPECT_EQ(back.texcoord_lines, l.texcoord_lines);
  EXPECT_EQ(back.statements, l.statements);
  EXPECT_EQ(back.statement_faces, l.statement_faces);
  EXPECT_EQ(back.header_statements, l.header_statements);
  EXPECT_EQ(back.normal_count, 5u);
}

TEST_F(IoTest, ObjFrameOfATriangleFileIsWriteObjsFile) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  Mesh mesh;
  ObjLayout l;
  ASSERT_TRUE(readObj(write("tet.obj", text), &mesh, &l));
  EXPECT_FALSE(l.hasNormals());
  EXPECT_TRUE(l.corner_texcoord.empty());
  ASSERT_TRUE(writeObjFrame(path("a.obj"), mesh.positions, {}, l, "c"));
  ASSERT_TRUE(writeObj(path("b.obj"), mesh.positions, mesh.triangles, "c"));
  EXPECT_EQ(slurp(path("a.obj")), slurp(path("b.obj")));
  EXPECT_EQ(slurp(path("a.obj")), "# c\n" + text);
}

TEST_F(IoTest, ObjFrameRefusesCountsThatDisagreeAndWritesNothing) {
  Mesh mesh;
  ObjLayout l;
  ASSERT_TRUE(readObj(write("t.obj", kTextured), &mesh, &l));
  const std::vector<glm::vec3> normals(5, glm::vec3(0, 0, 1));
  const std::string out = path("frame.obj");
  std::vector<glm::vec3> four(mesh.positions.begin(), mesh.positions.begin() + 4);
  EXPECT_EQ(writeObjFrame(out, four, normals, l).message,
            out + ": cannot write the frame: 4 positions for a layout of 5 vertices");
  EXPECT_EQ(writeObjFrame(out, mesh.positions, {}, l).message,
            out + ": cannot write the frame: 0 normals for 5 vertices (the layout has normals)");
  std::vector<glm::vec3> bad = normals;
  bad[2].y = NAN;
  EXPECT_EQ(writeObjFrame(out, mesh.positions, bad, l).message,
            out + ": cannot write the frame: normal 2 has a non-finite coordinate");
  ObjLayout broken = l;
  broken.corner_texcoord[1] = 5;
  EXPECT_EQ(writeObjFrame(out, mesh.positions, normals, broken).message,
            out + ": cannot write the frame: a corner's texture coordinate 5 out of range");
  EXPECT_EQ(entries(), std::vector<std::string>{"t.obj"});  // no frame, no temporary file
}

TEST_F(IoTest, ObjTexcoordAndNormalErrorsNameTheFileAndLine) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string uv = "vt 0 0\nvt 1 0\n";
  const ErrorCase cases[] = {
      {"vtnan.obj", "vt 0 nan\n", ":1: texture coordinate 'nan' is not a finite number"},
      {"vtword.obj", "vt 0 u\n", ":1: texture coordinate 'u' is not a number"},
      {"vtnone.obj", "vt\n", ":1: texture coordinate has no values (needs 1 to 3)"},
      {"vtfour.obj", "vt 0 0 0 0\n", ":1: texture coordinate has more than 3 values"},
      {"vnshort.obj", "vn 0 1\n", ":1: normal has 2 coordinates (needs 3)"},
      {"vnbig.obj", "vn 0 1 1e39\n", ":1: normal coordinate '1e39' is out of float range"},
      {"vtzero.obj", vertices + uv + "f 1/0 2/1 3/2\n",
       ":6: texture coordinate index 0 is invalid (OBJ indices start at 1)"},
      {"vtrange.obj", vertices + uv + "f 1/1 2/2 3/3\nvt 0 1\nf 1/1 2/2 3/9\n",
       ":8: texture coordinate index 9 is out of range (the file has 3 texture coordinates)"},
      {"vtback.obj", vertices + uv + "f 1/-3 2/1 3/2\n",
       ":6: texture coordinate index -3 is out of range (2 texture coordinates so far)"},
      {"vnrange.obj", vertices + "f 1//1 2//1 3//1\n", ":4: normal index 1 is out of range (the file has 0 normals)"},
      {"vtbig.obj", vertices + "f 1/99999999999999999999 2 3\n",
       ":4: texture coordinate index '99999999999999999999' is out of range"},
      {"slash.obj", vertices + uv + "f 1/ 2/1 3/2\n", ":6: malformed face corner '1/'"},
      {"slashes.obj", vertices + uv + "f 1// 2/1 3/2\n", ":6: malformed face corner '1//'"},
      {"slash3.obj", vertices + uv + "f 1/1/ 2/1 3/2\n", ":6: malformed face corner '1/1/'"},
  };
  for (const ErrorCase& c : cases) {
    const std::string p = write(c.name, c.text);
    Mesh mesh, before;
    ObjLayout layout;
    layout.vertex_count = 77;
    EXPECT_EQ(readObj(p, &mesh, &layout).message, p + c.message) << c.name;
    EXPECT_EQ(layout.vertex_count, 77u) << c.name << ": the layout was touched";
    EXPECT_EQ(readObj(p, &before).message, p + c.message) << c.name << " without a layout";
  }
}

TEST_F(IoTest, MaterialLibrariesNameTheSameFilesFromTheFrameFolder) {
  fs::create_directories(path("in/sub"));
  fs::create_directories(path("runs/out"));
  const std::string obj = write("in/t.obj", "mtllib a.mtl  sub/b.mtl /abs/c.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                            "usemtl a\nf 1 2 3\nmtllib ../up.mtl\n");
  Mesh mesh;
  ObjLayout l;
  ASSERT_TRUE(readObj(obj, &mesh, &l));
  relocateMaterialLibraries(obj, path("runs/out/frames"), &l);  // the folder need not exist yet
  ASSERT_EQ(l.statement_offsets.size(), 3u);
  EXPECT_EQ(l.statements,
            "mtllib ../../../in/a.mtl ../../../in/sub/b.mtl /abs/c.mtl"
            "usemtl a"
            "mtllib ../../../up.mtl");
  EXPECT_EQ(l.statement_offsets, (std::vector<size_t>{0, 57, 65}));
  // From the frame folder, the names reach the files beside the input.
  fs::create_directories(path("runs/out/frames"));
  std::ofstream(path("in/a.mtl")) << "newmtl a\n";
  EXPECT_TRUE(fs::exists(path("runs/out/frames") + "/../../../in/a.mtl"));
}

// Two unit quads side by side, with u v, a colour and a quality per vertex;
// and a triangle list of faces with an extra property before the list.
const char* const kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty float u\nproperty float quality\nproperty float v\n"
    "element face 2\nproperty uchar flags\nproperty list uchar int vertex_indices\nend_header\n";
const char* const kPlyBody =
    "0 0 0 255 0 9 0\n1 0 0 255 0.5 9 0\n2 0 0 255 1 9 0\n0 1 0 255 0 9 1\n1 1 0 255 0.5 9 1\n2 1 0 255 1 9 1\n"
    "7 4 0 1 4 3\n7 4 1 2 5 4\n";

TEST_F(IoTest, PlyLayoutKeepsPolygonsAndTexcoords) {
  Mesh mesh;
  ObjLayout l;
  const Status s = readPly(write("q.ply", std::string(kPlyHeader) + kPlyBody), &mesh, &l);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(mesh.triangles, tris({{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}}));
  EXPECT_EQ(l.vertex_count, 6u);
  EXPECT_EQ(l.face_offsets, (std::vector<uint32_t>{0, 4, 8}));
  EXPECT_EQ(l.corner_vertex, (std::vector<uint32_t>{0, 1, 4, 3, 1, 2, 5, 4}));
  EXPECT_EQ(l.corner_texcoord, l.corner_vertex);
  EXPECT_EQ(l.texcoord_count, 6u);
  EXPECT_EQ(l.texcoord_lines, "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 1\nvt 0.5 1\nvt 1 1\n");
  EXPECT_FALSE(l.hasNormals());
  ASSERT_TRUE(writeObjFrame(path("f.obj"), mesh.positions, {}, l));
  EXPECT_EQ(slurp(path("f.obj")),
            "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
            "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 1\nvt 0.5 1\nvt 1 1\n"
            "f 1/1 2/2 5/5 4/4\nf 2/2 3/3 6/6 5/5\n");
  // Without u and v: the polygons only.
  Mesh plain;
  ObjLayout p;
  std::string header = kPlyHeader;
  header.replace(header.find("property float u\n"), 17, "property float w\n");
  ASSERT_TRUE(readPly(write("w.ply", header + kPlyBody), &plain, &p));
  EXPECT_EQ(p.corner_vertex, l.corner_vertex);
  EXPECT_TRUE(p.corner_texcoord.empty());
  EXPECT_EQ(p.texcoord_count, 0u);
  // A u of NaN fails like a coordinate, with or without a layout, and leaves the layout alone.
  std::string body = kPlyBody;
  body.replace(body.find("255 0.5"), 7, "255 nan");
  ObjLayout untouched;
  untouched.vertex_count = 77;
  EXPECT_EQ(readPly(write("nan.ply", std::string(kPlyHeader) + body), &plain, &untouched).message,
            path("nan.ply") + ":16: vertex coordinate 'nan' is not a finite number");
  EXPECT_EQ(untouched.vertex_count, 77u);
  // Binary: the value itself is checked (in ascii the token already fails).
  test::Bytes b;
  for (int k = 0; k < 6; ++k) {
    b.put<float>(float(k % 3)).put<float>(float(k / 3)).put<float>(0).put<uint8_t>(255);
    b.put<float>(k == 2 ? INFINITY : 0.5f).put<float>(9).put<float>(0);
  }
  for (int f = 0; f < 2; ++f) {
    b.put<uint8_t>(7).put<uint8_t>(4);
    for (int c : {f, f + 1, f + 4, f + 3}) b.put<int32_t>(c);
  }
  header = kPlyHeader;
  header.replace(header.find("ascii"), 5, "binary_little_endian");
  const std::string inf = write("inf.ply", header + b.data);
  EXPECT_EQ(readPly(inf, &plain, &untouched).message, inf + ": vertex 2 has a non-finite coordinate");
  EXPECT_EQ(readPly(inf, &plain).message, inf + ": vertex 2 has a non-finite coordinate");
  EXPECT_EQ(untouched.vertex_count, 77u);
}

TEST_F(IoTest, VertexColoursAreKeptFromObjAndPly) {
  Mesh mesh;
  ObjLayout l;
  const std::string tri = "f 1 2 3\n";
  ASSERT_TRUE(readObj(write("c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.25\n" + tri), &mesh, &l));
  EXPECT_EQ(l.vertex_colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 1, 0}, {0, 0, 0.25f}}));
  ASSERT_TRUE(writeObjFrame(path("c_frame.obj"), {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, {}, l));
  EXPECT_EQ(slurp(path("c_frame.obj")), "v 0 0 1 1 0 0\nv 1 0 1 0 1 0\nv 0 1 1 0 0 0.25\n" + tri);
  // One vertex without a colour (or with w only): none kept.
  ASSERT_TRUE(readObj(write("w.obj", "v 0 0 0 1 0 0\nv 1 0 0 1\nv 0 1 0 0 0 1\n" + tri), &mesh, &l));
  EXPECT_TRUE(l.vertex_colours.empty());
  // PLY: uchar channels / 255, float ones as they are; alpha dropped.
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 255 0 51 7\n1 0 0 0 255 0 7\n0 1 0 0 0 255 7\n3 0 1 2\n";
  ASSERT_TRUE(readPly(write("c.ply", ply), &mesh, &l));
  EXPECT_EQ(l.vertex_colours, (std::vector<glm::vec3>{{1, 0, 0.2f}, {0, 1, 0}, {0, 0, 1}}));
  ASSERT_TRUE(writeObjFrame(path("p_frame.obj"), mesh.positions, {}, l));
  EXPECT_EQ(slurp(path("p_frame.obj")), "v 0 0 0 1 0 0.200000003\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\n" + tri);
  std::string floats = ply;
  for (const char* c : {"red", "green", "blue"})
    floats.replace(floats.find(std::string("uchar ") + c), 5, "float");
  floats.replace(floats.find("255 0 51"), 8, "0.5 0 0.125");
  ASSERT_TRUE(readPly(write("f.ply", floats), &mesh, &l));
  EXPECT_EQ(l.vertex_colours[0], glm::vec3(0.5f, 0, 0.125f));
}

// The ICT face (../shared/data, skipped when absent): 26,384 polygons (25,836
// quads, 548 triangles) and 28,911 vt per its SOURCE.md; a frame's vt and f
// lines are the input file's own, line for line.
TEST_F(IoTest, IctFaceFrameKeepsQuadsAndTexcoordsLineForLine) {
  const std::string neutral = test::sharedDataDir() + "/ict-facekit/generic_neutral_mesh.obj";
  if (!fs::exists(neutral)) GTEST_SKIP() << neutral << " absent: skipped";
  Mesh mesh;
  ObjLayout l;
  ASSERT_TRUE(readObj(neutral, &mesh, &l));
  EXPECT_EQ(l.faceCount(), 26384u);
  size_t quads = 0, triangles = 0;
  for (size_t f = 0; f < l.faceCount(); ++f) {
    const uint32_t n = l.face_offsets[f + 1] - l.face_offsets[f];
    quads += n == 4;
    triangles += n == 3;
  }
  EXPECT_EQ(quads, 25836u);
  EXPECT_EQ(triangles, 548u);
  EXPECT_EQ(l.texcoord_count, 28911u);
  EXPECT_EQ(mesh.triangles.size(), 52220u);
  const std::string out = path("frame.obj");
  ASSERT_TRUE(writeObjFrame(out, mesh.positions, {}, l));
  const auto lines = [](const std::string& file) {
    std::vector<std::string> kept;
    std::istringstream in(slurp(file));
    for (std::string line; std::getline(in, line);) {
      while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
      if (line.rfind("f ", 0) == 0 || line.rfind("vt ", 0) == 0) kept.push_back(line);
    }
    return kept;
  };
  const std::vector<std::string> want = lines(neutral), got = lines(out);
  EXPECT_EQ(want.size(), 26384u + 28911u);
  EXPECT_TRUE(want == got) << "the frame's vt and f lines differ from the input's";
}

}  // namespace
}  // namespace morph
