// Tests for how the readers of morph/io.h and morph/rig_io.h meet hostile
// input: a UTF-8 byte order mark, the format checked from the first bytes
// (not after reading a whole large file), the input limit (regular files and
// pipes, glTF buffers counted), running out of memory as a one-line failure,
// and messages escaped and cut.
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hostile_support.h"
#include "morph/io.h"
#include "morph/rig_io.h"
#include "support/io_fixture.h"

namespace morph {
namespace {

namespace fs = std::filesystem;
using test::Bytes;
using test::IoTest;

/// setMaxInputBytes for one scope; the default again afterwards.
struct ScopedInputLimit {
  explicit ScopedInputLimit(uint64_t bytes) { setMaxInputBytes(bytes); }
  ~ScopedInputLimit() { setMaxInputBytes(0); }
  ScopedInputLimit(const ScopedInputLimit&) = delete;
  ScopedInputLimit& operator=(const ScopedInputLimit&) = delete;
};

const std::string kBom = "\xEF\xBB\xBF";
const std::string kTetraObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST_F(IoTest, ObjAndPlyAcceptAByteOrderMark) {
  // Five vertices, the fifth unused: losing the first to the mark shifted
  // every face by one and still read as a valid mesh.
  Mesh mesh;
  ASSERT_TRUE(readObj(write("bom.obj", kBom + "v 7 8 9\n" + kTetraObj), &mesh));
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[0], glm::vec3(7, 8, 9));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 2, 1}));

  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const Status s = readPly(write("bom.ply", kBom + header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), &mesh);
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  const std::string p = write("bom_only.ply", kBom + "obj\n");
  EXPECT_EQ(readPly(p, &mesh).message, p + ": not a PLY file");
}

TEST_F(IoTest, TheFormatIsCheckedBeforeTheWholeFileIsRead) {
  // 16 MiB that are not the format from their first byte: rejected after a
  // first block, not after reading (and holding) all of it.
  const std::string garbage(16 << 20, '\0');
  const std::string obj = write("nul.obj", garbage), ply = write("nul.ply", garbage),
                    glb = write("nul.glb", garbage), gltf = write("nul.gltf", garbage);
  const int64_t before = test::bytesRead();
  if (before < 0) GTEST_SKIP() << "no /proc/self/io";
  Mesh mesh, to;
  EXPECT_EQ(readObj(obj, &mesh).message, obj + ": binary data (a NUL byte at offset 0): not an OBJ text file");
  EXPECT_EQ(readPly(ply, &mesh).message, ply + ": not a PLY file");
  EXPECT_EQ(readGltfPair(glb, "0", &mesh, &to).message, glb + ": is not valid glTF (no GLB magic 'glTF')");
  EXPECT_EQ(readGltfPair(gltf, "0", &mesh, &to).message,
            gltf + ": is not valid glTF (JSON that does not start with '{')");
  EXPECT_LT(test::bytesRead() - before, int64_t{4} << 20);
  // A NUL further on is found where it is, as the file is read.
  const std::string late = write("late.obj", kTetraObj + std::string(100000, ' ') + '\0' + std::string(1 << 20, ' '));
  EXPECT_EQ(readObj(late, &mesh).message, late + ": binary data (a NUL byte at offset " +
                                              std::to_string(kTetraObj.size() + 100000) + "): not an OBJ text file");
}

TEST_F(IoTest, TheInputLimitRefusesLargerInputs) {
  const std::string big = write("big.obj", kTetraObj + std::string(200000, '\n'));
  Mesh mesh, to;
  ASSERT_TRUE(readObj(big, &mesh));
  ScopedInputLimit limit(100000);
  const int64_t before = test::bytesRead();
  EXPECT_EQ(readObj(big, &mesh).message, big + ": larger than the input limit of 100000 bytes");
  if (before >= 0) EXPECT_LT(test::bytesRead() - before, 100000) << "read before the size was checked";
  EXPECT_EQ(readMesh(big, &mesh).message, big + ": larger than the input limit of 100000 bytes");
  const std::string csv = write("big.csv", "a\n" + std::string(200000, '\n') + "1\n");
  RigWeights weights;
  EXPECT_EQ(readRigWeights(csv, {"a"}, &weights).message, csv + ": larger than the input limit of 100000 bytes");
  EXPECT_TRUE(readObj(write("small.obj", kTetraObj), &mesh));

  // A pipe has no size to check first: it is read up to the limit (and the
  // writer then meets a closed pipe: EPIPE, not SIGPIPE, here).
  struct IgnoreSigpipe {
    void (*old)(int) = ::signal(SIGPIPE, SIG_IGN);
    ~IgnoreSigpipe() { ::signal(SIGPIPE, old); }
  } ignore;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::thread writer([fd = fds[1]] {
    const std::string text = kTetraObj + std::string(300000, '\n');
    for (size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += size_t(n);
    }
    ::close(fd);
  });
  const std::string pipe = "/dev/fd/" + std::to_string(fds[0]);
  EXPECT_EQ(readObj(pipe, &mesh).message, pipe + ": larger than the input limit of 100000 bytes");
  ::close(fds[0]);
  writer.join();
}

TEST_F(IoTest, TheInputLimitCountsAGltfFileAndItsBuffers) {
  // A triangle whose buffer (36 bytes of positions, 36 of zero deltas) is a file.
  Bytes b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put<float>(v);
  write("tri.bin", b.data + std::string(36, '\0'));
  const std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"uri":"tri.bin","byteLength":72}],
"bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"targets":[{"POSITION":1}]}]}]})";
  const std::string p = write("tri.gltf", json);
  Mesh from, to;
  ASSERT_TRUE(readGltfPair(p, "0", &from, &to));
  {
    ScopedInputLimit limit(json.size() + 72);
    EXPECT_TRUE(readGltfPair(p, "0", &from, &to));
  }
  ScopedInputLimit limit(json.size() + 71);
  EXPECT_EQ(readGltfPair(p, "0", &from, &to).message,
            p + ": buffer 0 ('tri.bin') needs 72 bytes, more than the input limit leaves");
}

TEST_F(IoTest, OutOfMemoryWhileReadingIsAOneLineFailure) {
#ifdef MORPH_TEST_ASAN
  GTEST_SKIP() << "an address-space limit and AddressSanitizer do not mix";
#endif
  // One face of 3,000,000 corners: 6 MB of text fanned into 36 MB of
  // triangles, in a child allowed 24 MiB more than it holds.
  std::string face = "v 0 0 0\nf";
  for (int i = 0; i < 3000000; ++i) face += " 1";
  const std::string p = write("fan.obj", face + "\n");
  const test::ChildResult result = test::runInChild(
      [&] {
        Mesh mesh;
        return readObj(p, &mesh).message;
      },
      60, uint64_t{24} << 20);
  EXPECT_TRUE(result.exited) << "ended by signal " << result.signal;
  EXPECT_EQ(result.output, p + ": out of memory while reading the OBJ file");
}

TEST_F(IoTest, MessagesAreEscapedAndCut) {
  Mesh mesh, to;
  // Terminal control bytes from a token, shown escaped.
  const std::string esc = write("esc.obj", "v 0 0 0\nf 1 1 \x1b]0;title\x07\n");
  EXPECT_EQ(readObj(esc, &mesh).message, esc + ":2: malformed face corner '\\x1b]0;title\\x07'");
  const std::string number = write("number.obj", "v 0 \x1b[2J 0\n");
  EXPECT_EQ(readObj(number, &mesh).message, number + ":1: vertex coordinate '\\x1b[2J' is not a number");
  // A 1 MB token: its start, then "…".
  const std::string token(1 << 20, 'x');
  const std::string big = write("token.obj", "v 0 0 0\nf 1 1 " + token + "\n");
  EXPECT_EQ(readObj(big, &mesh).message, big + ":2: malformed face corner '" + token.substr(0, 40) + "…'");
  // PLY names from the header.
  const std::string ply2 = write("element2.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                                 "property float y\nproperty float z\nelement \x1b[5m 2\n"
                                                 "property int a\nend_header\n0 0 0\n");
  EXPECT_EQ(readPly(ply2, &mesh).message, ply2 + ": truncated: expected 2 '\\x1b[5m' elements, file ends after 0");
  // A weights CSV's header names.
  RigWeights w;
  EXPECT_EQ(parseRigWeights("w.csv", "\x1b[31mred\n1\n", {"a"}, &w).message,
            "w.csv:1: '\\x1b[31mred' is not a target (targets: a)");
  const std::string longName(100000, 'n');
  const std::string message = parseRigWeights("w.csv", longName + "\n1\n", {"a"}, &w).message;
  EXPECT_EQ(message, "w.csv:1: '" + longName.substr(0, 60) + "…' is not a target (targets: a)");
}

TEST_F(IoTest, ALongPathShowsItsEndAndAMessageIsAtMost300Characters) {
  std::string dir = "d";
  for (int i = 0; i < 30; ++i) dir += "/directory_" + std::to_string(i);
  fs::create_directories(path(dir));
  const std::string p = write(dir + "/\x1b" "esc.obj", "");
  Mesh mesh;
  const std::string message = readObj(p, &mesh).message;
  const std::string tail = ": no vertices";
  ASSERT_GT(message.size(), tail.size());
  EXPECT_EQ(message.compare(0, 3, "…"), 0) << message;
  const std::string end = "/\\x1besc.obj" + tail;
  EXPECT_EQ(message.compare(message.size() - end.size(), std::string::npos, end), 0) << message;
  EXPECT_EQ(message.size(), 3 + 119 + tail.size()) << message;  // "…" and 119 characters of the path
  // 30 target names of 100 characters: the list is cut, the message too.
  std::string names, json = R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0},)"
                            R"("targets":[)";
  for (int i = 0; i < 30; ++i) {
    names += std::string(i ? "," : "") + "\"" + std::string(100, char('a' + i % 26)) + "\"";
    json += std::string(i ? "," : "") + R"({"POSITION":0})";
  }
  json += R"(]}],"extras":{"targetNames":[)" + names + R"(]}}],"accessors":[{"componentType":5126,"count":3,"type":"VEC3"}]})";
  const std::string g = write("names.gltf", json);
  Mesh to;
  const std::string cut = readGltfPair(g, "smile", &mesh, &to).message;
  EXPECT_EQ(cut.rfind(g + ": no morph target 'smile' (targets: aaaa", 0), 0u) << cut;
  size_t characters = 0;
  for (unsigned char c : cut) characters += (c & 0xc0) != 0x80;
  EXPECT_LE(characters, 301u) << cut;
  EXPECT_EQ(cut.compare(cut.size() - 3, 3, "…"), 0) << cut;
}

}  // namespace
}  // namespace morph
