// Reading PLY meshes: ascii, binary_little_endian and binary_big_endian.
//
// The header is parsed into elements and properties; the body is then walked
// element by element, keeping the vertex element's x, y, z and the face
// element's vertex_indices (or vertex_index) list and skipping everything else.
#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "morph/io.h"
#include "detail.h"

namespace morph {
namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool typeFromName(const std::string& name, Type* type) {
  static const struct {
    const char* name;
    Type type;
  } kNames[] = {{"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},
                {"uint8", Type::UInt8},   {"short", Type::Int16},     {"int16", Type::Int16},
                {"ushort", Type::UInt16}, {"uint16", Type::UInt16},   {"int", Type::Int32},
                {"int32", Type::Int32},   {"uint", Type::UInt32},     {"uint32", Type::UInt32},
                {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64},
                {"float64", Type::Float64}};
  for (const auto& entry : kNames) {
    if (name == entry.name) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}

size_t typeSize(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 1;
}

bool isInteger(Type type) { return type != Type::Float32 && type != Type::Float64; }

struct Property {
  std::string name;
  bool list = false;
  Type countType = Type::UInt8;  // lists only
  Type type = Type::Float32;     // the value's, or a list item's
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  size_t bodyOffset = 0;  // first byte after end_header's line
  size_t bodyLine = 0;    // line number of the first body line (ascii)
};

// A value read from the body: integers exactly, floating point as double.
struct Value {
  bool integer = true;
  int64_t i = 0;
  double d = 0;
};

// Reads values one at a time from an ascii body (blank-separated tokens).
class AsciiBody {
 public:
  AsciiBody(const std::string& path, const char* begin, const char* end, size_t line)
      : path_(path), p_(begin), end_(end), line_(line) {}

  // False at the end of the file (*why empty) or on a malformed token (*why set).
  bool read(Type type, Value* out, std::string* why) {
    if (!token()) return false;
    if (isInteger(type)) {
      out->integer = true;
      const auto result = std::from_chars(token_, tokenEnd_, out->i);
      if (result.ec != std::errc() || result.ptr != tokenEnd_) {
        *why = at() + "'" + std::string(token_, tokenEnd_) + "' is not an integer";
        return false;
      }
      return true;
    }
    out->integer = false;
    float value = 0;
    const std::string problem = io_detail::parseFloat(token_, tokenEnd_, &value);
    if (!problem.empty()) {
      *why = at() + "vertex coordinate " + problem;
      return false;
    }
    out->d = value;
    return true;
  }

  bool skip(Type, std::string*) { return token(); }

  // An ascii element is one line: false, with *why set, when more values
  // follow on the line of the element just read (the header's count and the
  // body disagree, or a property is missing from the header).
  bool endElement(const std::string& element, uint64_t index, size_t properties, std::string* why) {
    const char* q = p_;
    while (q != end_ && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
    if (q == end_ || *q == '\n') return true;
    *why = at() + io_detail::printable(element, 40) + " " + std::to_string(index) + " has more values on its line than the header's " +
           std::to_string(properties) + " propert" + (properties == 1 ? "y" : "ies");
    return false;
  }

 private:
  bool token() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
    if (p_ == end_) return false;
    token_ = p_;
    while (p_ != end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '\r' && *p_ != '\n') ++p_;
    tokenEnd_ = p_;
    return true;
  }

  std::string at() const { return path_ + ":" + std::to_string(line_) + ": "; }

  const std::string& path_;
  const char* p_;
  const char* end_;
  size_t line_;
  const char* token_ = nullptr;
  const char* tokenEnd_ = nullptr;
};

// Reads values from a binary body of either byte order.
class BinaryBody {
 public:
  BinaryBody(const unsigned char* begin, const unsigned char* end, bool bigEndian)
      : p_(begin), end_(end), bigEndian_(bigEndian) {}

  bool endElement(const std::string&, uint64_t, size_t, std::string*) { return true; }

  bool read(Type type, Value* out, std::string*) {
    const size_t size = typeSize(type);
    if (static_cast<size_t>(end_ - p_) < size) return false;
    unsigned char bytes[8];
    for (size_t i = 0; i < size; ++i) bytes[i] = p_[bigEndian_ ? size - 1 - i : i];
    p_ += size;
    uint64_t bits = 0;
    for (size_t i = size; i-- > 0;) bits = (bits << 8) | bytes[i];
    out->integer = isInteger(type);
    switch (type) {
      case Type::Int8: out->i = static_cast<int8_t>(bits); break;
      case Type::UInt8: out->i = static_cast<uint8_t>(bits); break;
      case Type::Int16: out->i = static_cast<int16_t>(bits); break;
      case Type::UInt16: out->i = static_cast<uint16_t>(bits); break;
      case Type::Int32: out->i = static_cast<int32_t>(bits); break;
      case Type::UInt32: out->i = static_cast<uint32_t>(bits); break;
      case Type::Float32: {
        const uint32_t bits32 = static_cast<uint32_t>(bits);
        float f;
        std::memcpy(&f, &bits32, sizeof f);
        out->d = f;
        break;
      }
      case Type::Float64: std::memcpy(&out->d, &bits, sizeof out->d); break;
    }
    return true;
  }

  bool skip(Type type, std::string*) {
    const size_t size = typeSize(type);
    if (static_cast<size_t>(end_ - p_) < size) return false;
    p_ += size;
    return true;
  }

  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
  bool bigEndian_;
};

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
  BodyReader(const std::string& path, const Header& header, Body* body, size_t bytesLeft)
      : path_(path), header_(header), body_(body), bytesLeft_(bytesLeft) {}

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

  Status readVertices(const Element& element, Mesh* mesh) {
    const int axes[3] = {property(element, "x"), property(element, "y"), property(element, "z")};
    for (int axis : axes) {
      if (axis < 0) return Status::failure(path_ + ": the vertex element has no x, y and z properties");
      if (element.properties[static_cast<size_t>(axis)].list)
        return Status::failure(path_ + ": vertex property '" +
                               element.properties[static_cast<size_t>(axis)].name + "' is a list");
    }
    mesh->positions.reserve(std::min<uint64_t>(element.count, bytesLeft_ / 3 + 1));
    for (uint64_t v = 0; v < element.count; ++v) {
      float xyz[3] = {0, 0, 0};
      for (size_t i = 0; i < element.properties.size(); ++i) {
        const Property& prop = element.properties[i];
        const int slot = static_cast<int>(std::find(axes, axes + 3, static_cast<int>(i)) - axes);
        if (slot == 3) {
          if (!skipProperty(element, prop, v)) return failed(element, v);
          continue;
        }
        Value value;
        if (!body_->read(prop.type, &value, &why_)) return failed(element, v);
        const double d = value.integer ? static_cast<double>(value.i) : value.d;
        constexpr double kFloatLimit = static_cast<double>(FLT_MAX) + 0x1p103;
        if (!std::isfinite(d) || std::fabs(d) >= kFloatLimit)
          return Status::failure(path_ + ": vertex " + std::to_string(v) +
                                 (std::isfinite(d) ? " has a coordinate out of float range"
                                                   : " has a non-finite coordinate"));
        xyz[slot] = static_cast<float>(d);
      }
      if (!body_->endElement(element.name, v, element.properties.size(), &why_)) return failed(element, v);
      mesh->positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    return Status::success();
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
  uint64_t vertexCount_ = 0;
  std::string why_;
};

}  // namespace

Status readPly(const std::string& path, Mesh* out) {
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
    Status s;
    if (header.format == Format::Ascii) {
      AsciiBody body(path, text.data() + header.bodyOffset, text.data() + text.size(), header.bodyLine);
      s = BodyReader<AsciiBody>(path, header, &body, bytesLeft).read(&mesh);
    } else {
      const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
      BinaryBody body(bytes + header.bodyOffset, bytes + text.size(), header.format == Format::BinaryBigEndian);
      s = BodyReader<BinaryBody>(path, header, &body, bytesLeft).read(&mesh);
    }
    if (!s) return s;
    *out = std::move(mesh);
    return Status::success();
  });
}

}  // namespace morph
