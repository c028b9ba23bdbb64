// io/src/gltf_builder.h — appending bufferViews and accessors to a glTF model
// whose binary data is one growing byte vector (private to io/; used by the
// glTF exporters: gltf_export.cpp, gltf_asset.cpp, gltf_rig_export.cpp).
#pragma once

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/status.h"

namespace morph::io_detail {

/// A model being written; what it adds goes to the end of buffer 0 (created
/// when missing), so that accessors can be read at any time.
struct GltfBuilder {
  tinygltf::Model model;

  /// Buffer 0's bytes.
  std::vector<unsigned char>& bytes() {
    if (model.buffers.empty()) model.buffers.emplace_back();
    return model.buffers[0].data;
  }

  /// Appends `size` bytes as a new bufferView of buffer 0, 4-byte aligned
  /// (`target`: 0 for none); returns its index.
  int view(const void* data, size_t size, int target) {
    std::vector<unsigned char>& bytes = this->bytes();
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
    model.bufferViews.push_back(v);
    return int(model.bufferViews.size() - 1);
  }

  /// A dense accessor of `view_index`; returns its index.
  int accessor(int view_index, int component_type, size_t count, int type, std::vector<double> min = {},
               std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view_index;
    a.byteOffset = 0;
    a.componentType = component_type;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }

  /// A VEC3 float vertex attribute (a position, a normal, or a target's
  /// delta) with its min/max.
  int vectors(const std::vector<glm::vec3>& values) {
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -lo[0]);
    for (const glm::vec3& p : values) {
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], double(p[c]));
        hi[c] = std::max(hi[c], double(p[c]));
      }
    }
    const int v = view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    return accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3, lo, hi);
  }

  /// A SCALAR float accessor without a bufferView target (animation input
  /// and output); with min/max when `bounds`.
  int scalars(const std::vector<float>& values, bool bounds) {
    const int v = view(values.data(), values.size() * 4, 0);
    std::vector<double> lo, hi;
    if (bounds && !values.empty()) {
      lo = {double(*std::min_element(values.begin(), values.end()))};
      hi = {double(*std::max_element(values.begin(), values.end()))};
    }
    return accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_SCALAR, lo, hi);
  }

  /// Pads buffer 0 to 4 bytes and clears its URI: the GLB's BIN chunk, or
  /// a data URI in a .gltf.
  void finishBuffer() {
    std::vector<unsigned char>& bytes = this->bytes();
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    model.buffers[0].uri.clear();
  }
};

/// The keyframes of the baked morph's weights animation over `count` targets
/// (the first `first` of `total` targets stay 0): keyframe j at seconds·j/count
/// with weight 1 on baked target j alone (keyframe 0: all 0, the base).
/// Appends the input and output accessors; returns the sampler.
tinygltf::AnimationSampler bakedWeightsSampler(int first, int count, int total, float seconds, GltfBuilder* b);

/// An animation `name` whose one sampler drives the weights of every node
/// in `nodes` (one channel each).
tinygltf::Animation weightsAnimation(const std::string& name, tinygltf::AnimationSampler sampler,
                                     const std::vector<int>& nodes);

/// The model as .gltf (pretty JSON, buffers as data URIs) or .glb bytes,
/// into *contents; images are written as they are (their URI or bufferView).
Status encodeGltf(tinygltf::Model* model, const std::string& extension, const std::string& path,
                  std::string* contents);

/// The triangles as the primitive's indices: UNSIGNED_SHORT below 65535
/// vertices (65535 is the primitive-restart value), else UNSIGNED_INT.
void writeGltfIndices(const std::vector<Triangle>& triangles, size_t n, GltfBuilder* b,
                      tinygltf::Primitive* primitive);

/// "t=0.125": the name of baked target k of count.
std::string bakedTargetName(int k, int count);

}  // namespace morph::io_detail
