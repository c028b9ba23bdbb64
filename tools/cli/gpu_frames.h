// tools/cli/gpu_frames.h — evaluating frames on a Vulkan device for `morph run
// --device gpu`: the standalone context plays the host of the embeddable
// evaluator, and each frame is read back.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/plan.h"
#include "morph/status.h"

namespace morph::tools {

class GpuFrames {
 public:
  /// Opens the device (`device`: index or name substring, empty for the
  /// default of morph/vk/context.h) and uploads the plan.
  static Status create(const Plan& plan, const std::string& device, std::unique_ptr<GpuFrames>* out);
  ~GpuFrames();
  /// Evaluates at t on the device and copies the positions into `out`
  /// (plan.vertexCount() of them).
  Status evaluate(float t, Evaluation method, glm::vec3* out);
  const std::string& deviceName() const;
  std::string driverInfo() const;

 private:
  GpuFrames() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph::tools
