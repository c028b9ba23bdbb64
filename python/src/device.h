// python/src/device.h — where a morph.Morph evaluates its frames:
// device="cpu" (the engine's CPU evaluator), "gpu" (the Vulkan compute kernel
// through morph/vk/gpu_frames.h, as `morph run --device gpu`) or "auto" (the
// GPU when a device can be created, else the CPU).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/morph.h"
#include "morph/status.h"
#include "morph/vk/gpu_frames.h"

namespace morph::python {

/// ValueError unless `device` is "cpu", "gpu" or "auto", or when it is "gpu"
/// for a method without a GPU plan (arap). Before any preprocessing.
void checkDevice(const std::string& device, const MethodSpec& method);

class FrameDevice {
 public:
  /// Opens the device for a built Morph (GIL released): "cpu" opens none;
  /// "gpu" fails with "device gpu: WHY"; "auto" falls back to the CPU on
  /// any failure (and for arap), keeping WHY for info(). `validation`
  /// enables the Khronos validation layer on the device.
  Status open(const std::string& device, const Morph& morph, bool validation);

  /// The shape at t into `out` (morph.vertexCount() positions), on the
  /// device chosen; safe from several threads (the GPU's one readback
  /// buffer is taken in turn). On a device error: with "auto", falls back
  /// to the CPU for this and every later frame; with "gpu", fails with
  /// "device gpu: WHY".
  Status frame(const Morph& morph, float t, glm::vec3* out) const;

  /// "gpu" or "cpu": where frames are evaluated now.
  std::string device() const;
  /// report.json's "device" form: "gpu: NAME (DRIVER)", "cpu", or
  /// "cpu (device auto: WHY)" after a fallback.
  std::string info() const;
  /// Validation messages of the device so far (0 on the CPU).
  uint32_t validationMessages() const;

 private:
  std::string requested_ = "cpu";
  mutable std::mutex mutex_;  ///< guards gpu_ and fallback_
  mutable std::unique_ptr<vk::GpuFrames> gpu_;
  mutable std::string fallback_;
  mutable uint32_t messages_ = 0;  ///< of a device given up after a fallback
};

/// Per vertex, the largest |GPU − CPU| a conforming Vulkan implementation may
/// give at t (morph/vk/tolerance.h gpuTolerance of the vertex's record: for
/// keyed, the record of t's segment); 0 at t ≤ 0 and t ≥ 1, where both copy
/// the inputs. For a method with a GPU plan only.
std::vector<double> gpuBounds(const Morph& morph, float t);

}  // namespace morph::python
