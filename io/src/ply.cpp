// Reading PLY meshes: ascii, binary_little_endian and binary_big_endian.
//
// The header is parsed into elements and properties (ply_body.h); the body is
// then walked element by element, keeping the vertex element's x, y, z and the
// face element's vertex_indices (or vertex_index) list — with an ObjLayout
// also the polygons as listed and the vertices' texture coordinates — and
// skipping everything else.
#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "morph/io.h"
#include "morph/obj_frame.h"
#include "morph/ply_frame.h"
#include "detail.h"
#include "ply_body.h"

namespace morph {
namespace {

using namespace ply_detail;

bool isHeaderBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string> splitHeaderLine(const char* p, const char* end) {
  std::vector<std::string> words;
  while (p != end) {
    while (p != end && isHeaderBlank(*p)) ++p;
    const char* word = p;
    while (p != end && !isHeaderBlank(*p)) ++p;
    if (p != word) words.emplace_back(word, p);
  }
  return words;
}

bool parseCount(const std::string& word, uint64_t* count) {
  const auto result = std::from_chars(word.data(), word.data() + word.size(), *count);
  return result.ec == std::errc() && result.ptr == word.data() + word.size();
}

// The bytes a PLY file starts with: an optional UTF-8 byte order mark, then
// the magic line "ply" (LF or CRLF). Returns the offset of "ply", or npos.
size_t magicOffset(const char* data, size_t size) {
  const size_t start = size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  const size_t n = size - start;
  const char* p = data + start;
  if (n < 4 || std::memcmp(p, "ply", 3) != 0) return std::string::npos;
  if (p[3] == '\n' || (p[3] == '\r' && n > 4 && p[4] == '\n')) return start;
  return std::string::npos;
}

constexpr const char* kNotPly = "not a PLY file";

// A word of the header for a message: escaped, at most 40 characters.
std::string shown(const std::string& word) { return io_detail::printable(word, 40); }

Status parseHeader(const std::string& path, const std::string& text, Header* header) {
  const size_t start = magicOffset(text.data(), text.size());
  if (start == std::string::npos) return Status::failure(path + ": " + kNotPly);
  size_t pos = text.find('\n', start) + 1;
  size_t line = 1;
  bool haveFormat = false;
  for (;;) {
    if (pos >= text.size()) return Status::failure(path + ": truncated header (no end_header line)");
    ++line;
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::vector<std::string> words = splitHeaderLine(text.data() + pos, text.data() + eol);
    const size_t next = std::min(eol + 1, text.size());
    const auto error = [&](const std::string& what) {
      return Status::failure(path + ":" + std::to_string(line) + ": " + what);
    };
    pos = next;
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    const std::string& keyword = words[0];
    if (keyword == "end_header") {
      if (words.size() != 1) return error("unexpected words after end_header");
      if (!haveFormat) return Status::failure(path + ": PLY header has no format line");
      header->bodyOffset = next;
      header->bodyLine = line + 1;
      return Status::success();
    }
    if (keyword == "format") {
      if (words.size() != 3) return error("format line needs a format and a version");
      if (words[1] == "ascii") header->format = Format::Ascii;
      else if (words[1] == "binary_little_endian") header->format = Format::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian") header->format = Format::BinaryBigEndian;
      else return error("unknown format '" + shown(words[1]) + "'");
      haveFormat = true;
    } else if (keyword == "element") {
      Element element;
      if (words.size() != 3 || !parseCount(words[2], &element.count))
        return error("element line needs a name and a count");
      element.name = words[1];
      header->elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header->elements.empty()) return error("property before any element");
      Property property;
      const bool list = words.size() >= 2 && words[1] == "list";
      if (list ? words.size() != 5 : words.size() != 3)
        return error(list ? "list property needs a count type, an item type and a name"
                          : "property needs a type and a name");
      property.list = list;
      if (list && !typeFromName(words[2], &property.countType))
        return error("unknown property type '" + shown(words[2]) + "'");
      if (list && !isInteger(property.countType))
        return error("list count type '" + shown(words[2]) + "' is not an integer type");
      const std::string& typeName = words[list ? 3 : 1];
      if (!typeFromName(typeName, &property.type)) return error("unknown property type '" + shown(typeName) + "'");
      property.name = words.back();
      header->elements.back().properties.push_back(std::move(property));
    } else {
      return error("unknown header line '" + shown(keyword) + "'");
    }
  }
}

// Walks the body, keeping what a Mesh needs.
template <class Body>
class BodyReader {
 public:
  BodyReader(const std::string& path, const Header& header, Body* body, size_t bytesLeft, ObjLayout* layout,
             PlyLayout* ply, const char* base)
      : path_(path), header_(header), body_(body), bytesLeft_(bytesLeft), layout_(layout), ply_(ply), base_(base) {}

  Status read(Mesh* mesh) {
    const Element* vertex = nullptr;
    for (const Element& element : header_.elements) {
      if (element.name == "vertex") {
        vertex = &element;
        break;
      }
    }
    if (vertex == nullptr || vertex->count == 0) return Status::failure(path_ + ": no vertices");
    if (vertex->count > UINT32_MAX) return Status::failure(path_ + ": too many vertices");
    vertexCount_ = vertex->count;
    bool sawFace = false;
    for (const Element& element : header_.elements) {
      Status s;
      if (&element == vertex) {
        s = readVertices(element, mesh);
      } else if (element.name == "face" && !sawFace) {
        sawFace = true;
        s = readFaces(element, mesh);
      } else {
        s = skipElement(element);
      }
      if (!s) return s;
    }
    if (mesh->triangles.empty()) return Status::failure(path_ + ": no faces");
    if (layout_ != nullptr) {
      layout_->vertex_count = mesh->positions.size();
      if (layout_->texcoord_count > 0) layout_->corner_texcoord = layout_->corner_vertex;  // vt k is vertex k's
    }
    return Status::success();
  }

 private:
  static std::string plural(const Element& element) {
    if (element.name == "vertex") return "vertices";
    if (element.name == "face") return "faces";
    return "'" + shown(element.name) + "' elements";
  }

  Status truncated(const Element& element, uint64_t done) const {
    return Status::failure(path_ + ": truncated: expected " + std::to_string(element.count) + " " +
                           plural(element) + ", file ends after " + std::to_string(done));
  }

  // A read that failed: a malformed ascii token, or the end of the file.
  Status failed(const Element& element, uint64_t done) const {
    return why_.empty() ? truncated(element, done) : Status::failure(why_);
  }

  int property(const Element& element, const char* name) const {
    for (size_t i = 0; i < element.properties.size(); ++i)
      if (element.properties[i].name == name) return static_cast<int>(i);
    return -1;
  }

  // Reads a list's length; false with why_ set for a negative one.
  bool readCount(const Element& element, const Property& property, uint64_t index, uint64_t* count) {
    Value value;
    if (!body_->read(property.countType, &value, &why_)) return false;
    if (value.i < 0) {
      why_ = path_ + ": " + shown(element.name) + " " + std::to_string(index) + " has a negative " +
             shown(property.name) + " length " + std::to_string(value.i);
      return false;
    }
    *count = static_cast<uint64_t>(value.i);
    return true;
  }

  bool skipProperty(const Element& element, const Property& property, uint64_t index) {
    if (!property.list) return body_->skip(property.type, &why_);
    uint64_t count = 0;
    if (!readCount(element, property, index, &count)) return false;
    for (uint64_t k = 0; k < count; ++k)
      if (!body_->skip(property.type, &why_)) return false;
    return true;
  }

  // The vertex element's scalar texture coordinate pair (u v, s t,
  // texture_u texture_v or texture_s texture_t), or -1, -1.
  std::pair<int, int> texcoordProperties(const Element& element) const {
    for (const auto& [u, v] : {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"},
                               std::pair{"texture_s", "texture_t"}}) {
      const int a = property(element, u), b = property(element, v);
      if (a >= 0 && b >= 0 && !element.properties[size_t(a)].list && !element.properties[size_t(b)].list)
        return {a, b};
    }
    return {-1, -1};
  }

  // The vertex element's scalar red, green and blue, or -1s.
  std::array<int, 3> colourProperties(const Element& element) const {
    const std::array<int, 3> rgb = {property(element, "red"), property(element, "green"), property(element, "blue")};
    for (int c : rgb)
      if (c < 0 || element.properties[size_t(c)].list) return {-1, -1, -1};
    return rgb;
  }

  // A colour channel as OBJ writes it (0–1): 8-bit integers / 255, 16-bit
  // ones / 65535, wider ones / 255, floating point as it is.
  static float colourOf(const Property& prop, double d) {
    if (!isInteger(prop.type)) return static_cast<float>(d);
    return static_cast<float>(d / (typeSize(prop.type) == 1 ? 255.0 : typeSize(prop.type) == 2 ? 65535.0 : 255.0));
  }

  Status readVertices(const Element& element, Mesh* mesh) {
    // x, y, z, then the texture coordinates and the colour, which are checked
    // like them with or without a layout (kept with one).
    const auto [u, v_] = texcoordProperties(element);
    const std::array<int, 3> rgb = colourProperties(element);
    const int slots[8] = {property(element, "x"), property(element, "y"), property(element, "z"), u, v_,
                          rgb[0], rgb[1], rgb[2]};
    for (int k = 0; k < 3; ++k) {
      if (slots[k] < 0) return Status::failure(path_ + ": the vertex element has no x, y and z properties");
      if (element.properties[static_cast<size_t>(slots[k])].list)
        return Status::failure(path_ + ": vertex property '" +
                               element.properties[static_cast<size_t>(slots[k])].name + "' is a list");
    }
    if (u >= 0 && layout_ != nullptr) layout_->texcoord_count = element.count;
    const std::array<int, 3> normal = normalProperties(element);
    if (ply_ != nullptr && !plyUsable(element, slots, normal)) ply_ = nullptr;  // integers: OBJ frames
    if (ply_ != nullptr) {
      ply_->has_normals = normal[0] >= 0;
      ply_->spans.reserve(std::min<uint64_t>(element.count * (ply_->has_normals ? 6 : 3), bytesLeft_ / 2 + 1));
    }
    mesh->positions.reserve(std::min<uint64_t>(element.count, bytesLeft_ / 3 + 1));
    for (uint64_t v = 0; v < element.count; ++v) {
      float kept[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (size_t i = 0; i < element.properties.size(); ++i) {
        const Property& prop = element.properties[i];
        const int slot = static_cast<int>(std::find(slots, slots + 8, static_cast<int>(i)) - slots);
        if (slot == 8) {
          if (!skipProperty(element, prop, v)) return failed(element, v);
          const int n = static_cast<int>(std::find(normal.begin(), normal.end(), static_cast<int>(i)) - normal.begin());
          if (n < 3 && ply_ != nullptr) keepSpan(prop, v, 3 + n);
          continue;
        }
        Value value;
        if (!body_->read(prop.type, &value, &why_)) return failed(element, v);
        if (slot < 3 && ply_ != nullptr) keepSpan(prop, v, slot);
        const double d = value.integer ? static_cast<double>(value.i) : value.d;
        constexpr double kFloatLimit = static_cast<double>(FLT_MAX) + 0x1p103;
        if (!std::isfinite(d) || std::fabs(d) >= kFloatLimit)
          return Status::failure(path_ + ": vertex " + std::to_string(v) +
                                 (std::isfinite(d) ? " has a coordinate out of float range"
                                                   : " has a non-finite coordinate"));
        kept[slot] = slot >= 5 ? colourOf(prop, d) : static_cast<float>(d);
      }
      if (!body_->endElement(element.name, v, element.properties.size(), &why_)) return failed(element, v);
      mesh->positions.emplace_back(kept[0], kept[1], kept[2]);
      if (layout_ != nullptr) keepVertex(kept, u >= 0, rgb[0] >= 0);
    }
    return Status::success();
  }

  // The vertex element's scalar nx, ny and nz, or -1s (also when only some
  // of them are there: such a file's normals are not replaced).
  std::array<int, 3> normalProperties(const Element& element) const {
    const std::array<int, 3> n = {property(element, "nx"), property(element, "ny"), property(element, "nz")};
    for (int c : n)
      if (c < 0 || element.properties[size_t(c)].list) return {-1, -1, -1};
    return n;
  }

  // Whether a frame can be written into the file: x, y, z and any nx, ny,
  // nz are floating point (an integer cannot hold a morphed coordinate).
  static bool plyUsable(const Element& element, const int slots[8], const std::array<int, 3>& normal) {
    for (int k = 0; k < 3; ++k) {
      if (isInteger(element.properties[size_t(slots[k])].type)) return false;
      if (normal[0] >= 0 && isInteger(element.properties[size_t(normal[size_t(k)])].type)) return false;
    }
    return true;
  }

  // Records where the value just read or skipped sits in the file.
  void keepSpan(const Property& prop, uint64_t v, int component) {
    PlyLayout::Span span;
    span.offset = static_cast<uint64_t>(body_->valueBegin() - base_);
    span.length = static_cast<uint32_t>(body_->valueEnd() - body_->valueBegin());
    span.vertex = static_cast<uint32_t>(v);
    span.component = static_cast<uint8_t>(component);
    span.is_double = prop.type == Type::Float64;
    ply_->spans.push_back(span);
  }

  // A vertex's "vt u v" (numbers as writeObj writes them) and colour.
  void keepVertex(const float kept[8], bool texcoord, bool colour) {
    if (texcoord) {
      std::string& lines = layout_->texcoord_lines;
      lines += "vt ";
      io_detail::appendFloat(&lines, kept[3]);
      lines += ' ';
      io_detail::appendFloat(&lines, kept[4]);
      lines += '\n';
    }
    if (colour) layout_->vertex_colours.emplace_back(kept[5], kept[6], kept[7]);
  }

  Status readFaces(const Element& element, Mesh* mesh) {
    int list = property(element, "vertex_indices");
    if (list < 0) list = property(element, "vertex_index");
    if (list < 0) return Status::failure(path_ + ": the face element has no vertex_indices list");
    const Property& indices = element.properties[static_cast<size_t>(list)];
    if (!indices.list || !isInteger(indices.type))
      return Status::failure(path_ + ": face property '" + shown(indices.name) + "' is not a list of integers");
    mesh->triangles.reserve(std::min<uint64_t>(element.count, bytesLeft_ / 4 + 1));
    std::vector<uint32_t> corners;
    for (uint64_t f = 0; f < element.count; ++f) {
      for (size_t i = 0; i < element.properties.size(); ++i) {
        const Property& prop = element.properties[i];
        if (static_cast<int>(i) != list) {
          if (!skipProperty(element, prop, f)) return failed(element, f);
          continue;
        }
        uint64_t count = 0;
        if (!readCount(element, prop, f, &count)) return failed(element, f);
        corners.clear();
        for (uint64_t k = 0; k < count; ++k) {
          Value value;
          if (!body_->read(prop.type, &value, &why_)) return failed(element, f);
          if (value.i < 0)
            return Status::failure(path_ + ": face " + std::to_string(f) + " has negative index " +
                                   std::to_string(value.i));
          if (static_cast<uint64_t>(value.i) >= vertexCount_)
            return Status::failure(path_ + ": face " + std::to_string(f) + " has index " +
                                   std::to_string(value.i) + " out of range (" +
                                   std::to_string(vertexCount_) + " vertices)");
          corners.push_back(static_cast<uint32_t>(value.i));
        }
        if (corners.size() < 3)
          return Status::failure(path_ + ": face " + std::to_string(f) + " has " +
                                 std::to_string(corners.size()) + " corners (needs at least 3)");
        for (size_t k = 1; k + 1 < corners.size(); ++k)
          mesh->triangles.push_back({corners[0], corners[k], corners[k + 1]});
        if (layout_ != nullptr) {  // the polygon as listed
          if (layout_->corner_vertex.size() + corners.size() >= UINT32_MAX)
            return Status::failure(path_ + ": too many face corners");
          layout_->corner_vertex.insert(layout_->corner_vertex.end(), corners.begin(), corners.end());
          layout_->face_offsets.push_back(static_cast<uint32_t>(layout_->corner_vertex.size()));
        }
      }
      if (!body_->endElement(element.name, f, element.properties.size(), &why_)) return failed(element, f);
    }
    return Status::success();
  }

  Status skipElement(const Element& element) {
    if (element.properties.empty()) return Status::success();  // takes no bytes
    for (uint64_t e = 0; e < element.count; ++e)
      for (const Property& prop : element.properties)
        if (!skipProperty(element, prop, e)) return failed(element, e);
    return Status::success();
  }

  const std::string& path_;
  const Header& header_;
  Body* body_;
  size_t bytesLeft_;
  ObjLayout* layout_;  // null: positions and triangles only
  PlyLayout* ply_;     // null, or where x, y, z (nx, ny, nz) sit in the file
  const char* base_;   // the file's first byte, for PlyLayout offsets
  uint64_t vertexCount_ = 0;
  std::string why_;
};

// The first byte after the header's `format` line.
uint64_t afterFormatLine(const std::string& text, const Header& header) {
  size_t pos = 0;
  while (pos < header.bodyOffset) {
    const size_t eol = std::min(text.find('\n', pos), header.bodyOffset - 1);
    size_t word = pos;
    while (word < eol && isHeaderBlank(text[word])) ++word;
    if (text.compare(word, 7, "format ") == 0 || text.compare(word, 7, "format\t") == 0) return eol + 1;
    pos = eol + 1;
  }
  return header.bodyOffset;
}

Status readPlyInto(const std::string& path, Mesh* out, ObjLayout* layout, PlyLayout* ply) {
  return io_detail::guarded(path, "the PLY file", [&]() -> Status {
    const auto magic = [](const char* data, size_t size, uint64_t offset) -> std::string {
      return offset > 0 || magicOffset(data, size) != std::string::npos ? std::string() : kNotPly;
    };
    std::string text;
    if (Status s = io_detail::readWholeFile(path, &text, magic); !s) return s;
    Header header;
    if (Status s = parseHeader(path, text, &header); !s) return s;
    const size_t bytesLeft = text.size() - header.bodyOffset;
    Mesh mesh;
    ObjLayout kept;
    ObjLayout* keep = layout != nullptr ? &kept : nullptr;
    PlyLayout spans;
    PlyLayout* where = ply != nullptr ? &spans : nullptr;
    Status s;
    if (header.format == Format::Ascii) {
      AsciiBody body(path, text.data() + header.bodyOffset, text.data() + text.size(), header.bodyLine);
      s = BodyReader<AsciiBody>(path, header, &body, bytesLeft, keep, where, text.data()).read(&mesh);
    } else {
      const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
      BinaryBody body(bytes + header.bodyOffset, bytes + text.size(), header.format == Format::BinaryBigEndian);
      s = BodyReader<BinaryBody>(path, header, &body, bytesLeft, keep, where, text.data()).read(&mesh);
    }
    if (!s) return s;
    if (ply != nullptr) {
      *ply = PlyLayout{};
      if (spans.spans.size() == mesh.positions.size() * (spans.has_normals ? 6 : 3)) {  // else not usable
        spans.encoding = header.format == Format::Ascii                ? PlyLayout::Encoding::Ascii
                         : header.format == Format::BinaryLittleEndian ? PlyLayout::Encoding::BinaryLittleEndian
                                                                       : PlyLayout::Encoding::BinaryBigEndian;
        spans.comment_offset = afterFormatLine(text, header);
        spans.vertex_count = mesh.positions.size();
        spans.bytes = std::move(text);
        *ply = std::move(spans);
      }
    }
    *out = std::move(mesh);
    if (layout != nullptr) *layout = std::move(kept);
    return Status::success();
  });
}

}  // namespace

Status readPly(const std::string& path, Mesh* out) { return readPlyInto(path, out, nullptr, nullptr); }

Status readPly(const std::string& path, Mesh* out, ObjLayout* layout) {
  return readPlyInto(path, out, layout, nullptr);
}

Status readPly(const std::string& path, Mesh* out, ObjLayout* layout, PlyLayout* ply) {
  return readPlyInto(path, out, layout, ply);
}

}  // namespace morph
