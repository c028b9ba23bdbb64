// io/src/gltf_accessor.h — reading glTF accessors (private to io/; defined in
// gltf_accessor.cpp). tinygltf parses the JSON and loads the buffers;
// everything about accessors is done here: bounds checks against the
// bufferView and the buffer, byteStride, and sparse accessors (which tinygltf
// parses but does not apply).
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <vector>

namespace morph::io_detail {

/// Reads accessors with every offset checked; messages name the accessor.
class AccessorReader {
 public:
  explicit AccessorReader(const tinygltf::Model& model) : model_(model) {}

  /// Why the last read() failed.
  const std::string& error() const { return error_; }

  /// Decodes accessor `index` (sparse values applied) into out: count × components.
  /// `what` says what it is for ("mesh 0 primitive 1 POSITION"). On false, error() says why.
  bool read(int index, const std::string& what, std::vector<double>* out, size_t* count);

 private:
  bool fail(const std::string& message);
  // True when offset + stride × (count − 1) + elementSize ≤ available, without overflow.
  static bool fits(size_t offset, size_t stride, size_t count, size_t elementSize, size_t available);
  // The bytes of bufferView `index`, checked against its buffer.
  bool view(int index, const std::string& which, const unsigned char** data, size_t* length);
  bool applySparse(const tinygltf::Accessor& accessor, size_t components, std::vector<double>* out);

  const tinygltf::Model& model_;
  std::string name_;   // the accessor being read, for messages
  std::string error_;
};

}  // namespace morph::io_detail
