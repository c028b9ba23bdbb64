// io/src/ply_body.h — the PLY reader's types (private to ply.cpp): property
// types, the parsed header, and the readers of ascii and binary bodies, which
// hand out one value at a time.
#pragma once

#include <cstdint>
#include <cstring>
#include <charconv>
#include <string>
#include <system_error>
#include <vector>

#include "detail.h"

namespace morph::ply_detail {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

inline bool typeFromName(const std::string& name, Type* type) {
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

inline size_t typeSize(Type type) {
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

inline bool isInteger(Type type) { return type != Type::Float32 && type != Type::Float64; }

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
  // The text of the value read or skipped last.
  const char* valueBegin() const { return token_; }
  const char* valueEnd() const { return tokenEnd_; }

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
    last_ = p_;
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
    last_ = p_;
    p_ += size;
    return true;
  }

  // The bytes of the value read or skipped last.
  const char* valueBegin() const { return reinterpret_cast<const char*>(last_); }
  const char* valueEnd() const { return reinterpret_cast<const char*>(p_); }

  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
  const unsigned char* last_ = nullptr;
  bool bigEndian_;
};

}  // namespace morph::ply_detail
