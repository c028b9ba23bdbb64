// Reading Wavefront OBJ meshes, choosing a reader by extension, and the number
// and extension helpers the readers share (io_detail, declared in detail.h).
//
// The parser reads the whole file into memory and walks it with pointers; it
// keeps only `v` positions and `f` corners' vertex indices.
#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "morph/io.h"
#include "detail.h"

namespace morph {
namespace io_detail {

std::string parseFloat(const char* begin, const char* end, float* out) {
  const auto quoted = [&] { return "'" + printable(std::string_view(begin, static_cast<size_t>(end - begin)), 40) + "'"; };
  const char* p = begin;
  if (p != end && *p == '+') ++p;  // from_chars does not take a leading '+'
  if (p == end || (p != begin && *p == '-')) return quoted() + " is not a number";
  double value = 0;
  const auto result = std::from_chars(p, end, value, std::chars_format::general);
  if (result.ptr != end || result.ec == std::errc::invalid_argument)
    return quoted() + " is not a number";
  if (result.ec == std::errc::result_out_of_range) {
    // Too large or too small for a double: strtod tells which (inf or 0).
    value = std::strtod(std::string(p, end).c_str(), nullptr);
    if (std::isinf(value)) return quoted() + " is out of float range";
  }
  if (!std::isfinite(value)) return quoted() + " is not a finite number";
  // Below FLT_MAX + half an ulp a double rounds to FLT_MAX, at or above it to inf.
  constexpr double kFloatLimit = static_cast<double>(FLT_MAX) + 0x1p103;
  if (std::fabs(value) >= kFloatLimit) return quoted() + " is out of float range";
  *out = static_cast<float>(value);
  return {};
}

// The extension from the last '.' of the file name, lower-cased ("" if none).
std::string lowerExtension(const std::string& path) {
  const size_t dot = path.rfind('.');
  const size_t slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace io_detail

namespace {

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Cuts the next blank-separated token from [*p, end); false at the end.
inline bool nextToken(const char** p, const char* end, const char** tokenBegin, const char** tokenEnd) {
  const char* q = *p;
  while (q != end && isBlank(*q)) ++q;
  if (q == end) return false;
  *tokenBegin = q;
  while (q != end && !isBlank(*q)) ++q;
  *tokenEnd = q;
  *p = q;
  return true;
}

// Optional signed integer at *p; moves *p past it.
inline bool skipInteger(const char** p, const char* end) {
  int64_t ignored = 0;
  const auto result = std::from_chars(*p, end, ignored);
  if (result.ec == std::errc::invalid_argument) return false;
  *p = result.ptr;
  return true;
}

// A token for a message: escaped, at most 40 characters.
std::string shown(const char* begin, const char* end) {
  return io_detail::printable(std::string_view(begin, static_cast<size_t>(end - begin)), 40);
}

struct ForwardReference {
  size_t line;
  int64_t index;
};

class ObjParser {
 public:
  ObjParser(const std::string& path, Mesh* mesh) : path_(path), mesh_(mesh) {}

  Status parse(const std::string& text) {
    const char* p = text.data();
    const char* const end = p + text.size();
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) p += 3;  // a UTF-8 byte order mark
    while (p < end) {
      ++line_;
      const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
      if (eol == nullptr) eol = end;
      const char* lineEnd = static_cast<const char*>(std::memchr(p, '#', static_cast<size_t>(eol - p)));
      if (lineEnd == nullptr) lineEnd = eol;
      if (Status s = parseLine(p, lineEnd); !s) return s;
      p = eol + 1;
    }
    return finish();
  }

 private:
  Status error(const std::string& what) const {
    return Status::failure(path_ + ":" + std::to_string(line_) + ": " + what);
  }

  Status parseLine(const char* p, const char* end) {
    const char *keyword, *keywordEnd;
    if (!nextToken(&p, end, &keyword, &keywordEnd) || keywordEnd - keyword != 1) return {};
    if (*keyword == 'v') return parseVertex(p, end);
    if (*keyword == 'f') return parseFace(p, end);
    return {};
  }

  Status parseVertex(const char* p, const char* end) {
    float xyz[3] = {0, 0, 0};
    int count = 0;
    const char *token, *tokenEnd;
    while (nextToken(&p, end, &token, &tokenEnd)) {
      float value = 0;
      // w, or the colour some tools append, is checked like x, y, z and then dropped.
      const std::string why = io_detail::parseFloat(token, tokenEnd, &value);
      if (!why.empty()) return error("vertex coordinate " + why);
      if (count < 3) xyz[count] = value;
      ++count;
    }
    if (count < 3) return error("vertex has " + std::to_string(count) + " coordinates (needs 3)");
    if (mesh_->positions.size() >= UINT32_MAX) return error("too many vertices");
    mesh_->positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    return {};
  }

  Status parseFace(const char* p, const char* end) {
    corners_.clear();
    const int64_t sofar = static_cast<int64_t>(mesh_->positions.size());
    const char *token, *tokenEnd;
    while (nextToken(&p, end, &token, &tokenEnd)) {
      int64_t index = 0;
      const auto result = std::from_chars(token, tokenEnd, index);
      const char* q = result.ptr;
      if (result.ec == std::errc::result_out_of_range)
        return error("face index '" + shown(token, q) + "' is out of range");
      bool formed = result.ec == std::errc();
      if (formed && q != tokenEnd && *q == '/') {  // i/t, i//n, i/t/n
        ++q;
        formed = skipInteger(&q, tokenEnd) || (q != tokenEnd && *q == '/');
        if (formed && q != tokenEnd && *q == '/') {
          ++q;
          formed = skipInteger(&q, tokenEnd);
        }
      }
      if (!formed || q != tokenEnd) return error("malformed face corner '" + shown(token, tokenEnd) + "'");
      if (index == 0) return error("face index 0 is invalid (OBJ indices start at 1)");
      if (index < 0) {
        if (-index > sofar)
          return error("face index " + std::to_string(index) + " is out of range (" +
                       std::to_string(sofar) + " vertices so far)");
        index += sofar;
      } else {
        if (index > sofar) forward_.push_back({line_, index});  // checked at the end
        --index;
      }
      corners_.push_back(static_cast<uint32_t>(std::min<int64_t>(index, UINT32_MAX)));
    }
    if (corners_.size() < 3)
      return error("face has " + std::to_string(corners_.size()) + " corners (needs at least 3)");
    for (size_t i = 1; i + 1 < corners_.size(); ++i)
      mesh_->triangles.push_back({corners_[0], corners_[i], corners_[i + 1]});
    return {};
  }

  Status finish() {
    const int64_t count = static_cast<int64_t>(mesh_->positions.size());
    for (const ForwardReference& ref : forward_) {
      if (ref.index > count) {
        line_ = ref.line;
        return error("face index " + std::to_string(ref.index) + " is out of range (the file has " +
                     std::to_string(count) + " vertices)");
      }
    }
    if (mesh_->positions.empty()) return Status::failure(path_ + ": no vertices");
    if (mesh_->triangles.empty()) return Status::failure(path_ + ": no faces");
    return {};
  }

  const std::string& path_;
  Mesh* mesh_;
  size_t line_ = 0;
  std::vector<uint32_t> corners_;
  std::vector<ForwardReference> forward_;
};

}  // namespace

Status readObj(const std::string& path, Mesh* out) {
  return io_detail::guarded(path, "the OBJ file", [&]() -> Status {
    // OBJ is text: a NUL byte means binary data (a wrong file or a wrong name),
    // found as the file is read.
    const auto text_only = [](const char* data, size_t size, uint64_t offset) -> std::string {
      const void* nul = std::memchr(data, 0, size);
      if (nul == nullptr) return {};
      return "binary data (a NUL byte at offset " +
             std::to_string(offset + static_cast<uint64_t>(static_cast<const char*>(nul) - data)) +
             "): not an OBJ text file";
    };
    std::string text;
    if (Status s = io_detail::readWholeFile(path, &text, text_only); !s) return s;
    Mesh mesh;
    // A rough guess that avoids most regrowth.
    mesh.positions.reserve(text.size() / 80);
    mesh.triangles.reserve(text.size() / 80);
    if (Status s = ObjParser(path, &mesh).parse(text); !s) return s;
    *out = std::move(mesh);
    return Status::success();
  });
}

Status readMesh(const std::string& path, Mesh* out) {
  const std::string extension = io_detail::lowerExtension(path);
  if (extension == ".obj") return readObj(path, out);
  if (extension == ".ply") return readPly(path, out);
  return io_detail::finish(path, Status::failure(path + ": unknown mesh format '" + extension +
                                                 "' (expected .obj or .ply)"));
}

}  // namespace morph
