// tests/support/io_fixture.h — what the tests of the file formats share
// (tests/io/): the IoTest fixture, which writes its inputs into a directory of
// its own, a byte writer in either order, and bit-exact mesh comparison.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "morph/mesh.h"
#include "morph/status.h"
#include "support/temp_dir.h"

namespace morph::test {

/// Each test gets an empty directory of its own, removed afterwards.
class IoTest : public TempDirTest {
 protected:
  IoTest() : TempDirTest("morph_io_") {}

  /// Writes `contents` to `name` in the test's directory; returns its path.
  std::string write(const std::string& name, const std::string& contents) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

  /// A file to write, and the message reading it must give after its path.
  struct ErrorCase {
    const char* name;
    std::string text;
    std::string message;
  };

  /// Writes each case and expects `reader` to fail on it with its path and message.
  template <size_t N>
  void expectErrors(Status (*reader)(const std::string&, Mesh*), const ErrorCase (&cases)[N]) const {
    for (const ErrorCase& c : cases) {
      const std::string p = write(c.name, c.text);
      Mesh mesh;
      EXPECT_EQ(reader(p, &mesh).message, p + c.message) << c.name;
    }
  }
};

/// The triangles of a braced list, as a vector.
inline std::vector<Triangle> tris(std::initializer_list<Triangle> list) { return list; }

/// The bits of a float.
inline uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

/// The same positions bit for bit and the same triangles.
inline void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(a.positions[i][c]), bits(b.positions[i][c])) << "vertex " << i;
  EXPECT_EQ(a.triangles, b.triangles);
}

/// Appends values in either byte order.
struct Bytes {
  bool bigEndian = false;
  std::string data;

  /// Appends the bytes of `value`, most significant first when bigEndian.
  template <class T>
  Bytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T); ++i) data += static_cast<char>(raw[bigEndian ? sizeof(T) - 1 - i : i]);
    return *this;
  }
};

}  // namespace morph::test
