// Writing a morphed frame into a copy of its input PLY (morph/ply_frame.h).
#include "morph/ply_frame.h"

#include <cstring>
#include <string>

#include "morph/io.h"
#include "detail.h"

namespace morph {

namespace {

// `bits` (size bytes of a float or double) in the file's byte order.
void appendBinary(std::string* out, const void* value, size_t size, bool big_endian) {
  unsigned char bytes[8];
  std::memcpy(bytes, value, size);
  for (size_t i = 0; i < size; ++i) out->push_back(char(bytes[big_endian ? size - 1 - i : i]));
}

// The value replacing `span` in the frame.
float valueOf(const PlyLayout::Span& span, const std::vector<glm::vec3>& positions,
              const std::vector<glm::vec3>& normals) {
  return span.component < 3 ? positions[span.vertex][span.component] : normals[span.vertex][span.component - 3];
}

// Only a comment's printable ASCII, so that the header stays one line per
// statement whatever the comment holds.
std::string commentLine(const std::string& comment) {
  std::string line = "comment ";
  for (char c : comment) line += (c >= 0x20 && c < 0x7f) ? c : '?';
  return line + '\n';
}

}  // namespace

Status writePlyFrame(const std::string& path, const std::vector<glm::vec3>& positions,
                     const std::vector<glm::vec3>& normals, const PlyLayout& ply, const std::string& comment) {
  if (!ply.usable()) return Status::failure(path + ": cannot write the frame: no PLY layout");
  if (positions.size() != ply.vertex_count || normals.size() != (ply.has_normals ? ply.vertex_count : 0))
    return Status::failure(path + ": cannot write the frame: " + std::to_string(positions.size()) + " positions and " +
                           std::to_string(normals.size()) + " normals for a PLY of " +
                           std::to_string(ply.vertex_count) + " vertices" + (ply.has_normals ? " with normals" : ""));
  const bool ascii = ply.encoding == PlyLayout::Encoding::Ascii;
  const bool big_endian = ply.encoding == PlyLayout::Encoding::BinaryBigEndian;
  const std::string line = commentLine(comment);
  std::string out;
  out.reserve(ply.bytes.size() + line.size() + (ascii ? ply.spans.size() * 8 : 0));
  out.append(ply.bytes, 0, ply.comment_offset);
  out += line;
  uint64_t at = ply.comment_offset;
  for (const PlyLayout::Span& span : ply.spans) {
    out.append(ply.bytes, at, span.offset - at);
    const float value = valueOf(span, positions, normals);
    if (ascii) {
      io_detail::appendFloat(&out, value);
    } else if (span.is_double) {
      const double wide = value;
      appendBinary(&out, &wide, sizeof wide, big_endian);
    } else {
      appendBinary(&out, &value, sizeof value, big_endian);
    }
    at = span.offset + span.length;
  }
  out.append(ply.bytes, at, std::string::npos);
  return writeFileAtomic(path, out);
}

}  // namespace morph
