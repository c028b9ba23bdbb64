// Reading Wavefront OBJ meshes, choosing a reader by extension, and the number
// and extension helpers the readers share (io_detail, declared in detail.h).
//
// The parser reads the whole file into memory and walks it with pointers; it
// keeps `v` positions and `f` corners' vertex indices, checks `vt`, `vn` and
// the corners' other indices, and with an ObjLayout (morph/obj_frame.h) keeps
// the polygons, `vt` values and statements a frame is written with.
#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "morph/io.h"
#include "morph/obj_frame.h"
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

// A token for a message: escaped, at most 40 characters.
std::string shown(const char* begin, const char* end) {
  return io_detail::printable(std::string_view(begin, static_cast<size_t>(end - begin)), 40);
}

// What a face corner's index refers to, for resolving and for messages.
enum class Kind { Vertex, Texcoord, Normal };

struct ForwardReference {
  size_t line;
  int64_t index;
  Kind kind;
};

// "face index" and "vertices" for messages, by Kind.
constexpr const char* kIndexNames[] = {"face index", "texture coordinate index", "normal index"};
constexpr const char* kItemsNames[] = {"vertices", "texture coordinates", "normals"};
const char* indexName(Kind kind) { return kIndexNames[static_cast<int>(kind)]; }
const char* itemsName(Kind kind) { return kItemsNames[static_cast<int>(kind)]; }

// The statements an ObjLayout keeps (morph/obj_frame.h).
bool isKeptStatement(std::string_view keyword) {
  return keyword == "g" || keyword == "o" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib";
}

class ObjParser {
 public:
  ObjParser(const std::string& path, Mesh* mesh, ObjLayout* layout) : path_(path), mesh_(mesh), layout_(layout) {}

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
    if (!nextToken(&p, end, &keyword, &keywordEnd)) return {};
    const std::string_view word(keyword, static_cast<size_t>(keywordEnd - keyword));
    if (word == "v" || word == "f" || word == "vt" || word == "vn") seen();
    if (word == "v") return parseVertex(p, end);
    if (word == "f") return parseFace(p, end);
    if (word == "vt") return parseTexcoord(p, end);
    if (word == "vn") return parseNormal(p, end);
    if (layout_ != nullptr && isKeptStatement(word)) keepStatement(keyword, end);
    return {};
  }

  // Vertex data or a face: the statements so far are the layout's header.
  void seen() {
    if (layout_ != nullptr && !data_seen_) layout_->header_statements = layout_->statement_offsets.size();
    data_seen_ = true;
  }

  // Checks every token of [p, end) as a finite float (failing with "WHAT
  // 'token' is not …"), handing each to use(position, value, token, end) and
  // counting them in *count.
  template <class Use>
  Status numbers(const char* p, const char* end, const char* what, int* count, Use&& use) {
    const char *token, *tokenEnd;
    while (nextToken(&p, end, &token, &tokenEnd)) {
      float value = 0;
      const std::string why = io_detail::parseFloat(token, tokenEnd, &value);
      if (!why.empty()) return error(std::string(what) + " " + why);
      if (Status s = use(*count, value, token, tokenEnd); !s) return s;
      ++*count;
    }
    return {};
  }

  Status parseVertex(const char* p, const char* end) {
    float xyz[3] = {0, 0, 0}, rgb[3] = {0, 0, 0};
    int count = 0;
    // w, or the colour some tools append, is checked like x, y, z (a colour
    // is kept with a layout).
    Status s = numbers(p, end, "vertex coordinate", &count, [&](int i, float value, const char*, const char*) {
      if (i < 3) xyz[i] = value;
      if (i >= 3 && i < 6) rgb[i - 3] = value;
      return Status::success();
    });
    if (!s) return s;
    if (count < 3) return error("vertex has " + std::to_string(count) + " coordinates (needs 3)");
    if (mesh_->positions.size() >= UINT32_MAX) return error("too many vertices");
    // x y z r g b: a colour, kept while every vertex so far has one.
    if (layout_ != nullptr && count == 6 && layout_->vertex_colours.size() == mesh_->positions.size())
      layout_->vertex_colours.emplace_back(rgb[0], rgb[1], rgb[2]);
    mesh_->positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    return {};
  }

  // `vt u [v [w]]`: checked; kept as written when there is a layout.
  Status parseTexcoord(const char* p, const char* end) {
    int count = 0;
    Status s = numbers(p, end, "texture coordinate", &count, [&](int i, float, const char* token, const char* stop) {
      if (i >= 3) return error("texture coordinate has more than 3 values");
      if (layout_ != nullptr) {
        layout_->texcoord_lines += i == 0 ? "vt " : " ";
        layout_->texcoord_lines.append(token, stop);
      }
      return Status::success();
    });
    if (!s) return s;
    if (count == 0) return error("texture coordinate has no values (needs 1 to 3)");
    if (texcoords_ >= UINT32_MAX - 1) return error("too many texture coordinates");
    ++texcoords_;
    if (layout_ != nullptr) layout_->texcoord_lines += '\n';
    return {};
  }

  // `vn x y z`: checked and counted; a frame gets fresh normals instead.
  Status parseNormal(const char* p, const char* end) {
    int count = 0;
    Status s = numbers(p, end, "normal coordinate", &count,
                       [](int, float, const char*, const char*) { return Status::success(); });
    if (!s) return s;
    if (count != 3) return error("normal has " + std::to_string(count) + " coordinates (needs 3)");
    if (normals_ >= UINT32_MAX - 1) return error("too many normals");
    ++normals_;
    return {};
  }

  // The statement from its keyword to the end of the line (comment and
  // trailing blanks removed), before the next polygon.
  void keepStatement(const char* keyword, const char* end) {
    while (end != keyword && isBlank(end[-1])) --end;
    layout_->statement_offsets.push_back(layout_->statements.size());
    layout_->statement_faces.push_back(static_cast<uint32_t>(layout_->faceCount()));
    layout_->statements.append(keyword, end);
  }

  // One index of a corner: 1-based, or negative counting back from the last
  // item so far; 0-based into *out. A forward reference is checked at the end.
  Status resolve(int64_t index, Kind kind, uint32_t* out) {
    const int64_t sofar = kind == Kind::Vertex    ? static_cast<int64_t>(mesh_->positions.size())
                          : kind == Kind::Texcoord ? static_cast<int64_t>(texcoords_)
                                                   : static_cast<int64_t>(normals_);
    if (index == 0) return error(std::string(indexName(kind)) + " 0 is invalid (OBJ indices start at 1)");
    if (index < 0) {
      if (-index > sofar)
        return error(std::string(indexName(kind)) + " " + std::to_string(index) + " is out of range (" +
                     std::to_string(sofar) + " " + itemsName(kind) + " so far)");
      index += sofar;
    } else {
      if (index > sofar) forward_.push_back({line_, index, kind});  // checked at the end
      --index;
    }
    *out = static_cast<uint32_t>(std::min<int64_t>(index, UINT32_MAX));
    return {};
  }

  // `i`, `i/t`, `i//n` or `i/t/n` into *v, *t, *n (kNone where absent).
  Status parseCorner(const char* token, const char* tokenEnd, uint32_t* v, uint32_t* t, uint32_t* n) {
    int64_t index[3] = {0, 0, 0};
    bool given[3] = {false, false, false};
    int slashes = 0;
    const char* q = token;
    for (int part = 0; part < 3; ++part) {
      if (part > 0) {
        if (q == tokenEnd || *q != '/') break;
        ++q;
        ++slashes;
      }
      const auto result = std::from_chars(q, tokenEnd, index[part]);
      if (result.ec == std::errc::result_out_of_range)
        return error(std::string(indexName(Kind(part))) + " '" + shown(q, result.ptr) + "' is out of range");
      given[part] = result.ec == std::errc();
      q = result.ptr;
    }
    // Every slash is followed by an index, except the first of `i//n`.
    const bool formed = given[0] && q == tokenEnd && (slashes < 1 || given[1] || slashes == 2) &&
                        (slashes < 2 || given[2]);
    if (!formed) return error("malformed face corner '" + shown(token, tokenEnd) + "'");
    *t = *n = ObjLayout::kNone;
    if (Status s = resolve(index[0], Kind::Vertex, v); !s) return s;
    if (given[1]) {
      if (Status s = resolve(index[1], Kind::Texcoord, t); !s) return s;
    }
    if (given[2]) {
      if (Status s = resolve(index[2], Kind::Normal, n); !s) return s;
    }
    return {};
  }

  Status parseFace(const char* p, const char* end) {
    corners_.clear();
    const char *token, *tokenEnd;
    while (nextToken(&p, end, &token, &tokenEnd)) {
      uint32_t v = 0, t = 0, n = 0;
      if (Status s = parseCorner(token, tokenEnd, &v, &t, &n); !s) return s;
      corners_.push_back(v);
      if (layout_ != nullptr) keepCorner(v, t, n);
    }
    if (corners_.size() < 3)
      return error("face has " + std::to_string(corners_.size()) + " corners (needs at least 3)");
    for (size_t i = 1; i + 1 < corners_.size(); ++i)
      mesh_->triangles.push_back({corners_[0], corners_[i], corners_[i + 1]});
    if (layout_ != nullptr) {
      if (layout_->corner_vertex.size() >= UINT32_MAX) return error("too many face corners");
      layout_->face_offsets.push_back(static_cast<uint32_t>(layout_->corner_vertex.size()));
    }
    return {};
  }

  // One corner into the layout; the texture and normal lists start when the
  // first corner has one.
  void keepCorner(uint32_t v, uint32_t t, uint32_t n) {
    ObjLayout& l = *layout_;
    l.corner_vertex.push_back(v);
    if (t != ObjLayout::kNone || !l.corner_texcoord.empty()) {
      if (l.corner_texcoord.empty()) l.corner_texcoord.assign(l.corner_vertex.size() - 1, ObjLayout::kNone);
      l.corner_texcoord.push_back(t);
    }
    if (n != ObjLayout::kNone || !l.corner_has_normal.empty()) {
      if (l.corner_has_normal.empty()) l.corner_has_normal.assign(l.corner_vertex.size() - 1, 0);
      l.corner_has_normal.push_back(n != ObjLayout::kNone ? 1 : 0);
    }
  }

  Status finish() {
    for (const ForwardReference& ref : forward_) {
      const size_t count = ref.kind == Kind::Vertex ? mesh_->positions.size()
                           : ref.kind == Kind::Texcoord ? texcoords_ : normals_;
      if (ref.index > static_cast<int64_t>(count)) {
        line_ = ref.line;
        return error(std::string(indexName(ref.kind)) + " " + std::to_string(ref.index) +
                     " is out of range (the file has " + std::to_string(count) + " " + itemsName(ref.kind) + ")");
      }
    }
    if (mesh_->positions.empty()) return Status::failure(path_ + ": no vertices");
    if (mesh_->triangles.empty()) return Status::failure(path_ + ": no faces");
    if (layout_ != nullptr) {
      if (layout_->vertex_colours.size() != mesh_->positions.size()) layout_->vertex_colours.clear();
      layout_->vertex_count = mesh_->positions.size();
      layout_->texcoord_count = texcoords_;
      layout_->normal_count = normals_;
    }
    return {};
  }

  const std::string& path_;
  Mesh* mesh_;
  ObjLayout* layout_;  // null: positions and triangles only
  size_t line_ = 0;
  size_t texcoords_ = 0, normals_ = 0;
  bool data_seen_ = false;  // a v, vt, vn or f line has been read
  std::vector<uint32_t> corners_;
  std::vector<ForwardReference> forward_;
};

}  // namespace

namespace {

Status readObjInto(const std::string& path, Mesh* out, ObjLayout* layout) {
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
    ObjLayout kept;
    if (Status s = ObjParser(path, &mesh, layout != nullptr ? &kept : nullptr).parse(text); !s) return s;
    *out = std::move(mesh);
    if (layout != nullptr) *layout = std::move(kept);
    return Status::success();
  });
}

}  // namespace

Status readObj(const std::string& path, Mesh* out) { return readObjInto(path, out, nullptr); }

Status readObj(const std::string& path, Mesh* out, ObjLayout* layout) { return readObjInto(path, out, layout); }

Status readMesh(const std::string& path, Mesh* out) {
  const std::string extension = io_detail::lowerExtension(path);
  if (extension == ".obj") return readObj(path, out);
  if (extension == ".ply") return readPly(path, out);
  return io_detail::finish(path, Status::failure(path + ": unknown mesh format '" + extension +
                                                 "' (expected .obj or .ply)"));
}

}  // namespace morph
