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
