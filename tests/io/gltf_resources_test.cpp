// Tests for what a glTF asset may reach besides its own file (morph/io.h
// readGltfPair; io/src/gltf_resources.h): external buffers inside the asset's
// folder are read, and only the bytes their bufferViews cover; absolute
// paths, schemes, "../" (also percent-encoded), symlinks out of the folder,
// FIFOs and devices are refused with one line; a short file's size is not
// told; JSON nesting is bounded before parsing; names are escaped.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hostile_support.h"
#include "morph/io.h"
#include "support/io_fixture.h"

namespace morph {
namespace {

namespace fs = std::filesystem;
using test::Bytes;
using test::IoTest;

// A quad (4 vertices, 2 triangles) and one target raising vertex 2 by 0.5:
// bytes 0-47 base, 48-95 deltas, 96-107 ushort indices.
std::string quadBytes() {
  Bytes b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) b.put<float>(v);
  for (float v : {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.5f, 0.f, 0.f, 0.f}) b.put<float>(v);
  for (uint16_t i : {0, 1, 2, 0, 2, 3}) b.put<uint16_t>(i);
  return b.data;
}

// The quad's JSON with `buffers` (a JSON array) holding its 108 bytes as
// buffer 0; `extra` is added to the top-level object.
std::string quadJson(const std::string& buffers, const std::string& extra = "") {
  return R"({"asset":{"version":"2.0"},"buffers":)" + buffers + R"(,
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
{"buffer":0,"byteOffset":96,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":2,"targets":[{"POSITION":1}]}]}])" +
         extra + "}";
}

// Buffer 0 as a file reference.
std::string external(const std::string& uri, uint64_t byteLength = 108) {
  return R"([{"uri":")" + uri + R"(","byteLength":)" + std::to_string(byteLength) + "}]";
}

bool isGlb(const std::string& name) { return name.size() > 4 && name.compare(name.size() - 4, 4, ".glb") == 0; }

// `json` as a GLB without a BIN chunk.
std::string glbOf(std::string json) {
  while (json.size() % 4 != 0) json += ' ';
  Bytes b;
  b.data = "glTF";
  b.put<uint32_t>(2).put<uint32_t>(static_cast<uint32_t>(20 + json.size()));
  b.put<uint32_t>(static_cast<uint32_t>(json.size())).put<uint32_t>(0x4E4F534A);
  return b.data + json;
}

class GltfResources : public IoTest {
 protected:
  // The asset's folder is asset/; beside it, outside, secret.bin holds a valid
  // quad, so a reader that followed a URI out of the folder would succeed.
  void SetUp() override {
    IoTest::SetUp();
    fs::create_directories(path("asset/sub"));
    write("secret.bin", quadBytes());
    write("asset/quad.bin", quadBytes());
  }

  Status read(const std::string& name, const std::string& contents) {
    const std::string p = write("asset/" + name, contents);
    return readGltfPair(p, "0", &from_, &to_);
  }

  Mesh from_, to_;
};

TEST_F(GltfResources, FilesInsideTheFolderAreRead) {
  fs::copy_file(path("asset/quad.bin"), path("asset/sub/my quad.bin"));
  for (const char* uri : {"quad.bin", "./sub/../quad.bin", "sub/my%20quad.bin", "sub/my+quad.bin"}) {
    const Status s = read("inside.gltf", quadJson(external(uri)));
    ASSERT_TRUE(s) << uri << ": " << s.message;
    EXPECT_EQ(to_.positions[2], glm::vec3(1, 1, 0.5f)) << uri;
  }
  // A symbolic link that stays inside is followed.
  fs::create_symlink("quad.bin", path("asset/link_inside.bin"));
  EXPECT_TRUE(read("link.gltf", quadJson(external("link_inside.bin"))));
  EXPECT_TRUE(read("link.glb", glbOf(quadJson(external("link_inside.bin")))));
}

TEST_F(GltfResources, UrisOutOfTheFolderAreRefused) {
  const std::string secret = path("secret.bin");
  const std::string why = "; external files must be inside the asset's folder";
  const struct {
    std::string uri, message;
  } cases[] = {
      {secret, "buffer 0 ('" + secret + "') is an absolute path" + why},
      {"../secret.bin", "buffer 0 ('../secret.bin') climbs out of the asset's folder" + why},
      {"sub/../../secret.bin", "buffer 0 ('sub/../../secret.bin') climbs out of the asset's folder" + why},
      {"%2e%2e/secret.bin", "buffer 0 ('%2e%2e/secret.bin') climbs out of the asset's folder" + why},
      {"%2Fetc%2Fpasswd", "buffer 0 ('%2Fetc%2Fpasswd') is an absolute path" + why},
      {"file://" + secret, "buffer 0 ('file://" + secret + "') has a URI scheme" + why},
      {"quad.bin%00.png", "buffer 0 ('quad.bin%00.png') holds a NUL byte" + why},
  };
  for (const auto& c : cases) {
    for (const char* name : {"out.gltf", "out.glb"}) {
      const std::string json = quadJson(external(c.uri));
      const std::string p = write(std::string("asset/") + name, isGlb(name) ? glbOf(json) : json);
      EXPECT_EQ(readGltfPair(p, "0", &from_, &to_).message, p + ": " + c.message);
    }
  }
  // An image is never read, but its URI is held to the same rule.
  const std::string p = write("asset/image.gltf", quadJson(external("quad.bin"), R"(,"images":[{"uri":"../x.png"}])"));
  EXPECT_EQ(readGltfPair(p, "0", &from_, &to_).message,
            p + ": image 0 ('../x.png') climbs out of the asset's folder" + why);
}

TEST_F(GltfResources, SymlinksOutOfTheFolderAreRefused) {
  fs::create_symlink("../secret.bin", path("asset/link.bin"));
  fs::create_symlink(path("secret.bin"), path("asset/sub/absolute_link.bin"));
  fs::create_symlink("../..", path("asset/sub/up"));  // a folder link: sub/up/secret.bin is secret.bin
  for (const char* uri : {"link.bin", "sub/absolute_link.bin", "sub/up/secret.bin"}) {
    const std::string p = write("asset/link.gltf", quadJson(external(uri)));
    EXPECT_EQ(readGltfPair(p, "0", &from_, &to_).message,
              p + ": buffer 0 ('" + uri + "') lies outside the asset's folder (through a symbolic link)");
  }
}

TEST_F(GltfResources, FifosAndDevicesAreRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(path("asset/fifo.bin").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", path("asset/zero.bin"));
  fs::create_directories(path("asset/folder.bin"));
  const struct {
    const char *uri, *kind;
  } cases[] = {{"fifo.bin", "a FIFO"}, {"zero.bin", "a device"}, {"folder.bin", "a directory"}};
  for (const auto& c : cases) {
    const std::string p = write("asset/special.gltf", quadJson(external(c.uri)));
    // In a child, so that a reader that blocks on the FIFO is ended by the alarm.
    const test::ChildResult result = test::runInChild(
        [&] {
          Mesh from, to;
          return readGltfPair(p, "0", &from, &to).message;
        },
        20);
    EXPECT_TRUE(result.exited) << c.uri << ": ended by signal " << result.signal;
    EXPECT_EQ(result.output, p + ": buffer 0 ('" + c.uri + "') is " + c.kind + ", not a regular file");
  }
}

TEST_F(GltfResources, OnlyTheBytesTheBufferViewsCoverAreRead) {
  // A 1 GiB file (sparse: the quad, then a hole) whose buffer says 1 GiB:
  // the views use 108 bytes, and only those are read.
  const uint64_t big = uint64_t{1} << 30;
  ASSERT_EQ(::truncate(path("asset/quad.bin").c_str(), static_cast<off_t>(big)), 0);
  const std::string p = write("asset/big.gltf", quadJson(external("quad.bin", big)));
  const int64_t before = test::bytesRead();
  if (before < 0) GTEST_SKIP() << "no /proc/self/io";
  const Status s = readGltfPair(p, "0", &from_, &to_);
  const int64_t read = test::bytesRead() - before;
  ASSERT_TRUE(s) << s.message;
  EXPECT_EQ(to_.positions[2], glm::vec3(1, 1, 0.5f));
  EXPECT_LT(read, int64_t{1} << 20) << "bytes read for a 108-byte buffer";
  // The same from a GLB.
  const std::string g = write("asset/big.glb", glbOf(quadJson(external("quad.bin", big))));
  const int64_t beforeGlb = test::bytesRead();
  ASSERT_TRUE(readGltfPair(g, "0", &from_, &to_));
  EXPECT_LT(test::bytesRead() - beforeGlb, int64_t{1} << 20);
}

TEST_F(GltfResources, AShortFileFailsWithoutTellingItsSize) {
  write("asset/short.bin", quadBytes().substr(0, 77));
  const std::string p = write("asset/short.gltf", quadJson(external("short.bin", 108)));
  const std::string message = readGltfPair(p, "0", &from_, &to_).message;
  EXPECT_EQ(message, p + ": buffer 0 ('short.bin') is shorter than its byteLength 108");
  EXPECT_EQ(message.find("77"), std::string::npos) << message;
  // A file longer than byteLength: only byteLength is read, and it is enough.
  write("asset/long.bin", quadBytes() + std::string(1000, '\1'));
  EXPECT_TRUE(read("long.gltf", quadJson(external("long.bin", 108))));
}

TEST_F(GltfResources, JsonNestingIsBoundedBeforeParsing) {
  const std::string data = R"([{"uri":"quad.bin","byteLength":108}])";
  const auto nested = [](int depth) {
    return R"(,"extras":)" + std::string(size_t(depth), '[') + std::string(size_t(depth), ']');
  };
  // 20,000 levels in 40 KB overflowed tinygltf's recursion (SIGSEGV).
  const std::string deep = quadJson(data, nested(20000));
  const size_t at = deep.find("[[") + 63;  // the 65th level: the document is level 1
  for (const char* name : {"deep.gltf", "deep.glb"}) {
    const std::string p = write(std::string("asset/") + name, isGlb(name) ? glbOf(deep) : deep);
    EXPECT_EQ(readGltfPair(p, "0", &from_, &to_).message,
              p + ": JSON nested deeper than 64 levels (at byte " + std::to_string(at) + ")");
  }
  // Brackets inside strings do not count; 64 levels are allowed.
  EXPECT_TRUE(read("strings.gltf", quadJson(data, R"(,"extras":{"s":"[[[[\"[[[[)" + std::string(100, '[') + "\"}")));
  EXPECT_TRUE(read("deepest.gltf", quadJson(data, nested(63))));
  EXPECT_FALSE(read("too_deep.gltf", quadJson(data, nested(64))));
}

TEST_F(GltfResources, NamesAndOverflowsInMessages) {
  const std::string names = R"(,"extras":{"targetNames":["\u001b]0;pwned\u0007"]})";
  std::string json = quadJson(external("quad.bin"));
  json.replace(json.find(R"("meshes":[{)") + 11, 0, R"("name":"\u001b[2J",)" + names.substr(1) + ",");
  const std::string p = write("asset/names.gltf", json);
  EXPECT_EQ(readGltfPair(p, "smile\x1b", &from_, &to_).message,
            p + ": no morph target 'smile\\x1b' (targets: \\x1b]0;pwned\\x07)");
  // Base and delta finite, their sum beyond float: named as an overflow.
  Bytes b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 3e38f, 0.f, 1.f, 0.f}) b.put<float>(v);
  for (float v : {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 3e38f, 0.f, 0.f, 0.f}) b.put<float>(v);
  write("asset/overflow.bin", b.data + quadBytes().substr(96));
  const std::string o = write("asset/overflow.gltf", quadJson(external("overflow.bin")));
  EXPECT_EQ(readGltfPair(o, "0", &from_, &to_).message,
            o + ": mesh 0 primitive 0 vertex 2's target position (base + delta) overflows the float range");
}

}  // namespace
}  // namespace morph
