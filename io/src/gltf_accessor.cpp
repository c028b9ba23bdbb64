// io/src/gltf_accessor.cpp — reading glTF accessors with every offset
// checked, sparse accessors applied (io/src/gltf_accessor.h).
#include "gltf_accessor.h"

#include <cstdint>
#include <cstring>

namespace morph::io_detail {
namespace {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Accessors without a bufferView are zeros; refuse absurd counts for them.
constexpr size_t kMaxDatalessCount = size_t{1} << 24;

size_t componentSize(int componentType) {
  switch (componentType) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;  // not a glTF component type
  }
}

size_t componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// One little-endian component as a double (exact for every glTF component type).
double component(const unsigned char* p, int componentType) {
  uint32_t bits = 0;
  const size_t size = componentSize(componentType);
  for (size_t i = size; i-- > 0;) bits = (bits << 8) | p[i];
  switch (componentType) {
    case kByte: return static_cast<int8_t>(bits);
    case kUnsignedByte: return static_cast<uint8_t>(bits);
    case kShort: return static_cast<int16_t>(bits);
    case kUnsignedShort: return static_cast<uint16_t>(bits);
    case kUnsignedInt: return bits;
    default: {
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
  }
}

}  // namespace

bool AccessorReader::read(int index, const std::string& what, std::vector<double>* out, size_t* count) {
  if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
    return fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
  const tinygltf::Accessor& accessor = model_.accessors[static_cast<size_t>(index)];
  name_ = "accessor " + std::to_string(index) + " (" + what + ")";
  const size_t size = componentSize(accessor.componentType);
  const size_t components = componentCount(accessor.type);
  if (size == 0) return fail(name_ + " has component type " + std::to_string(accessor.componentType) +
                             ", which glTF does not allow");
  if (components == 0) return fail(name_ + " has an unknown type");
  const size_t elementSize = size * components;
  *count = accessor.count;
  if (accessor.bufferView < 0) {
    if (accessor.count > kMaxDatalessCount)
      return fail(name_ + " has no bufferView and an implausible count " + std::to_string(accessor.count));
    out->assign(accessor.count * components, 0.0);
  } else {
    const unsigned char* data = nullptr;
    size_t available = 0;
    if (!view(accessor.bufferView, "its bufferView", &data, &available)) return false;
    const size_t viewStride = model_.bufferViews[static_cast<size_t>(accessor.bufferView)].byteStride;
    const size_t stride = viewStride == 0 ? elementSize : viewStride;
    if (stride < elementSize)
      return fail(name_ + " has byteStride " + std::to_string(stride) + ", less than its element size " +
                  std::to_string(elementSize));
    if (!fits(accessor.byteOffset, stride, accessor.count, elementSize, available))
      return fail(name_ + " reads past the end of bufferView " + std::to_string(accessor.bufferView) +
                  " (byteOffset " + std::to_string(accessor.byteOffset) + ", count " +
                  std::to_string(accessor.count) + ", stride " + std::to_string(stride) +
                  ", bufferView byteLength " + std::to_string(available) + ")");
    out->resize(accessor.count * components);
    for (size_t e = 0; e < accessor.count; ++e) {
      const unsigned char* element = data + accessor.byteOffset + e * stride;
      for (size_t c = 0; c < components; ++c)
        (*out)[e * components + c] = component(element + c * size, accessor.componentType);
    }
  }
  return !accessor.sparse.isSparse || applySparse(accessor, components, out);
}

bool AccessorReader::fail(const std::string& message) {
  error_ = message;
  return false;
}

bool AccessorReader::fits(size_t offset, size_t stride, size_t count, size_t elementSize, size_t available) {
  if (count == 0) return offset <= available;
  if (offset > available || elementSize > available - offset) return false;
  const size_t room = available - offset - elementSize;
  return count - 1 <= room / stride;
}

bool AccessorReader::view(int index, const std::string& which, const unsigned char** data, size_t* length) {
  if (index < 0 || static_cast<size_t>(index) >= model_.bufferViews.size())
    return fail(name_ + ": " + which + " " + std::to_string(index) + " does not exist");
  const tinygltf::BufferView& bufferView = model_.bufferViews[static_cast<size_t>(index)];
  if (bufferView.buffer < 0 || static_cast<size_t>(bufferView.buffer) >= model_.buffers.size())
    return fail(name_ + ": bufferView " + std::to_string(index) + " refers to buffer " +
                std::to_string(bufferView.buffer) + ", which does not exist");
  const std::vector<unsigned char>& buffer = model_.buffers[static_cast<size_t>(bufferView.buffer)].data;
  if (bufferView.byteOffset > buffer.size() || bufferView.byteLength > buffer.size() - bufferView.byteOffset)
    return fail(name_ + ": bufferView " + std::to_string(index) + " (byteOffset " +
                std::to_string(bufferView.byteOffset) +
                ", byteLength " + std::to_string(bufferView.byteLength) + ") lies outside buffer " +
                std::to_string(bufferView.buffer) + " (" + std::to_string(buffer.size()) + " bytes)");
  *data = buffer.data() + bufferView.byteOffset;
  *length = bufferView.byteLength;
  return true;
}

bool AccessorReader::applySparse(const tinygltf::Accessor& accessor, size_t components, std::vector<double>* out) {
  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || static_cast<size_t>(sparse.count) > accessor.count)
    return fail(name_ + " has sparse count " + std::to_string(sparse.count) + " (accessor count " +
                std::to_string(accessor.count) + ")");
  const size_t count = static_cast<size_t>(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (indexType != kUnsignedByte && indexType != kUnsignedShort && indexType != kUnsignedInt)
    return fail(name_ + " has sparse indices of component type " + std::to_string(indexType) +
                " (must be unsigned byte, short or int)");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    return fail(name_ + " has a negative sparse byteOffset");
  const unsigned char* indices = nullptr;
  const unsigned char* values = nullptr;
  size_t indicesLength = 0, valuesLength = 0;
  if (!view(sparse.indices.bufferView, "its sparse indices bufferView", &indices, &indicesLength) ||
      !view(sparse.values.bufferView, "its sparse values bufferView", &values, &valuesLength))
    return false;
  const size_t indexSize = componentSize(indexType);
  const size_t size = componentSize(accessor.componentType);
  const size_t elementSize = size * components;
  const size_t indicesOffset = static_cast<size_t>(sparse.indices.byteOffset);
  const size_t valuesOffset = static_cast<size_t>(sparse.values.byteOffset);
  if (!fits(indicesOffset, indexSize, count, indexSize, indicesLength))
    return fail(name_ + ": its sparse indices read past the end of bufferView " +
                std::to_string(sparse.indices.bufferView));
  if (!fits(valuesOffset, elementSize, count, elementSize, valuesLength))
    return fail(name_ + ": its sparse values read past the end of bufferView " +
                std::to_string(sparse.values.bufferView));
  for (size_t k = 0; k < count; ++k) {
    const double target = component(indices + indicesOffset + k * indexSize, indexType);
    if (target >= static_cast<double>(accessor.count))
      return fail(name_ + " has sparse index " + std::to_string(static_cast<uint64_t>(target)) +
                  " out of range (count " + std::to_string(accessor.count) + ")");
    const size_t element = static_cast<size_t>(target);
    for (size_t c = 0; c < components; ++c)
      (*out)[element * components + c] =
          component(values + valuesOffset + k * elementSize + c * size, accessor.componentType);
  }
  return true;
}

}  // namespace morph::io_detail
