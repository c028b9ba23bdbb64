// The pieces the glTF exporters share (io/src/gltf_builder.h): the baked
// morph's weights animation, the target names, and encoding a model.
#include "gltf_builder.h"

#include <cstdio>
#include <exception>
#include <sstream>

namespace morph::io_detail {
namespace {

// Images are written as they are: their URI, or their bufferView.
bool keepImage(const std::string*, const std::string*, const tinygltf::Image*, bool, std::string*, void*) {
  return false;
}

}  // namespace

void writeGltfIndices(const std::vector<Triangle>& triangles, size_t n, GltfBuilder* b, tinygltf::Primitive* primitive) {
  if (n < 65535) {  // 65535 is the primitive-restart value: keep it out of 16-bit indices
    std::vector<uint16_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (uint32_t i : t) indices.push_back(uint16_t(i));
    const int v = b->view(indices.data(), indices.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive->indices = b->accessor(v, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, indices.size(), TINYGLTF_TYPE_SCALAR);
  } else {
    std::vector<uint32_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (uint32_t i : t) indices.push_back(i);
    const int v = b->view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive->indices = b->accessor(v, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);
  }
}

std::string bakedTargetName(int k, int count) {
  char name[32];
  std::snprintf(name, sizeof name, "t=%g", double(k) / double(count));
  return name;
}

tinygltf::AnimationSampler bakedWeightsSampler(int first, int count, int total, float seconds, GltfBuilder* b) {
  std::vector<float> times(size_t(count) + 1), weights(size_t(count + 1) * size_t(total), 0.0f);
  for (int j = 0; j <= count; ++j) {
    times[size_t(j)] = j == count ? seconds : float(double(seconds) * j / count);
    if (j > 0) weights[size_t(j) * size_t(total) + size_t(first + j - 1)] = 1.0f;
  }
  tinygltf::AnimationSampler sampler;
  sampler.input = b->scalars(times, /*bounds=*/true);
  sampler.output = b->scalars(weights, /*bounds=*/false);
  sampler.interpolation = "LINEAR";
  return sampler;
}

tinygltf::Animation weightsAnimation(const std::string& name, tinygltf::AnimationSampler sampler,
                                     const std::vector<int>& nodes) {
  tinygltf::Animation animation;
  animation.name = name;
  animation.samplers.push_back(std::move(sampler));
  for (int node : nodes) {
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = node;
    channel.target_path = "weights";
    animation.channels.push_back(channel);
  }
  return animation;
}

Status encodeGltf(tinygltf::Model* m, const std::string& extension, const std::string& path, std::string* contents) {
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(&keepImage, nullptr);
  bool written = false;
  try {
    written = writer.WriteGltfSceneToStream(m, stream, /*prettyPrint=*/extension == ".gltf",
                                            /*writeBinary=*/extension == ".glb");
  } catch (const std::exception& e) {
    return Status::failure(path + ": cannot encode glTF (" + std::string(e.what()) + ")");
  }
  if (!written || !stream) return Status::failure(path + ": cannot encode glTF");
  *contents = stream.str();
  return Status::success();
}

}  // namespace morph::io_detail
