// python/src/device.h — where a morph.Morph or morph.Rig evaluates its
// frames: device="cpu" (the engine's CPU evaluator), "gpu" (the Vulkan
// compute kernels through morph/vk/gpu_frames.h, as `morph run --device gpu`
// and `morph rig --device gpu`) or "auto" (the GPU when a device can be
// created, else the CPU).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/morph.h"
#include "morph/rig.h"
#include "morph/status.h"
#include "morph/vk/gpu_frames.h"

namespace morph::python {

/// ValueError "device must be cpu, gpu or auto (got 'X')" for any other name.
void checkDeviceName(const std::string& device);

/// checkDeviceName, and a ValueError for "gpu" with a method that has no GPU
/// plan (arap). Before any preprocessing.
void checkDevice(const std::string& device, const MethodSpec& method);

/// The device of one Morph (Gpu = vk::GpuFrames) or Rig (vk::GpuRigFrames).
/// Every member may be called from several threads (the GPU's one readback
/// buffer is taken in turn); none needs the GIL.
template <class Gpu>
class FrameDevice {
 public:
  using Create = std::function<Status(std::unique_ptr<Gpu>*)>;

  /// For "gpu" and "auto", opens the GPU with `create`: its failure is
  /// "device gpu: WHY" with "gpu", and with "auto" the CPU, WHY kept for
  /// info(). "cpu" calls nothing.
  Status open(const std::string& device, const Create& create) {
    std::lock_guard<std::mutex> lock(mutex_);
    requested_ = device;
    if (device == "cpu") return Status::success();
    if (Status s = create(&gpu_); !s) {
      gpu_.reset();
      if (device == "gpu") return Status::failure("device gpu: " + s.message);
      fallback_ = s.message;
    }
    return Status::success();
  }

  /// One frame: `on_gpu` with the GPU when there is one, else `on_cpu`. A
  /// GPU failure is "device gpu: WHY" with "gpu"; with "auto" this and every
  /// later frame go to the CPU.
  Status frame(const std::function<Status(Gpu&)>& on_gpu, const std::function<void()>& on_cpu) const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (gpu_) {
        const Status s = on_gpu(*gpu_);
        if (s) return s;
        if (requested_ == "gpu") return Status::failure("device gpu: " + s.message);
        messages_ = gpu_->validationMessages();
        gpu_.reset();
        fallback_ = s.message;
      }
    }
    on_cpu();
    return Status::success();
  }

  /// "gpu" or "cpu": where frames are evaluated now.
  std::string device() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return gpu_ ? "gpu" : "cpu";
  }
  /// report.json's "device" form: "gpu: NAME (DRIVER)", "cpu", or
  /// "cpu (device auto: WHY)" after a fallback.
  std::string info() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (gpu_) return "gpu: " + gpu_->deviceName() + " (" + gpu_->driverInfo() + ")";
    return fallback_.empty() ? std::string("cpu") : "cpu (device auto: " + fallback_ + ")";
  }
  /// Validation messages of the device so far (0 on the CPU).
  uint32_t validationMessages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return gpu_ ? gpu_->validationMessages() : messages_;
  }

 private:
  std::string requested_ = "cpu";
  mutable std::mutex mutex_;  ///< guards everything below
  mutable std::unique_ptr<Gpu> gpu_;
  mutable std::string fallback_;
  mutable uint32_t messages_ = 0;  ///< of a device given up after a fallback
};

/// The ContextOptions of the keywords: the default device (MORPH_DEVICE),
/// validation with synchronisation validation when asked.
vk::ContextOptions contextOptions(bool validation);

/// Per vertex, the largest |GPU − CPU| a conforming Vulkan implementation may
/// give at t (morph/vk/tolerance.h gpuTolerance of the vertex's record: for
/// keyed, the record of t's segment); 0 at t ≤ 0 and t ≥ 1, where both copy
/// the inputs. For a method with a GPU plan only.
std::vector<double> gpuBounds(const Morph& morph, float t);

/// Per vertex, the largest |GPU − CPU| of the rig's arc kernel for `weights`
/// (morph/vk/rig_tolerance.h gpuRigTolerance).
std::vector<double> gpuRigBounds(const Rig& rig, const std::vector<float>& weights);

}  // namespace morph::python
