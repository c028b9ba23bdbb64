// morph/vk/context.h — a standalone Vulkan context for tools and tests.
//
// Creates its own instance, device and queue, headless (no surface). It uses
// volk, so it belongs in executables only: the embeddable library
// (morph/vk/embed.h) never links it.
//
// Device choice: `ContextOptions::device`, else the environment variable
// MORPH_DEVICE, else the first discrete GPU, else the first integrated GPU,
// else the first device whose name contains "llvmpipe" (Mesa's lavapipe, a
// CPU implementation that every CI machine can have), else device 0. A choice
// is a 0-based index or a case-insensitive substring of the name.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

// volk first: it needs Vulkan's header without prototypes.
#include <volk.h>

#include "morph/vk/embed.h"
#include "morph/vk/resources.h"
#include "morph/vk/rig.h"

namespace morph::vk {

struct ContextOptions {
  std::string device;           ///< index or name substring; empty: see above
  bool validation = false;      ///< enable VK_LAYER_KHRONOS_validation
  bool sync_validation = false; ///< … with synchronisation validation
  /// Fault injection for tests of the error paths (empty: the environment
  /// variable MORPH_VK_FAULT, else none): "device-lost" makes every
  /// submitAndWait() report VK_ERROR_DEVICE_LOST without submitting,
  /// "device-lost:N" lets N submissions through first, "no-compute-queue"
  /// hides the compute bit of every queue family. Anything else fails
  /// create() with a message.
  std::string fault;
};

/// The first queue family with VK_QUEUE_COMPUTE_BIT and at least one queue,
/// or −1 when there is none (Context::create then fails with "DEVICE: no queue
/// family supports compute").
int chooseComputeQueueFamily(const std::vector<VkQueueFamilyProperties>& families);

/// A host-visible buffer the context owns (for outputs and readbacks): a
/// Buffer of morph/vk/resources.h, mapped while it lives.
using HostBuffer = Buffer;

class Context {
 public:
  /// Fails with one line: "no Vulkan driver found", "no Vulkan device matches
  /// 'X' (devices: 0 'llvmpipe …', …)", a missing layer or extension.
  static Status create(const ContextOptions& options, std::unique_ptr<Context>* out);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// What morph::vk::Evaluator needs to borrow this context's device.
  EmbedCreateInfo embedInfo() const;

  /// Records with `record` into a fresh command buffer, submits it and waits.
  /// Fails on VK_ERROR_DEVICE_LOST and other errors with one line naming the
  /// device: "llvmpipe (…): the submission failed (VK_ERROR_DEVICE_LOST: the
  /// device was lost)". After a loss the context is unusable: destroy it.
  Status submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  /// Readies a plan (topology, rig) just uploaded for every later submission:
  /// where it is staged, records `evaluator`'s cmdUpload into a command
  /// buffer of its own, submits and waits (as submitAndWait, failing as it
  /// does) and releases the staging buffer; nothing where it was mapped.
  Status finishUpload(const Evaluator& evaluator, GpuPlan* plan);
  Status finishUpload(const Evaluator& evaluator, GpuTopology* topology);
  Status finishUpload(const RigEvaluator& evaluator, GpuRig* rig);

  /// A host-visible, host-coherent buffer, mapped, usable as a storage,
  /// vertex, index or indirect buffer and as a transfer source or destination
  /// (createBuffer and mapBuffer of morph/vk/resources.h; their messages on
  /// failure, *out then left untouched).
  Status createHostBuffer(VkDeviceSize size, HostBuffer* out);
  /// Unmaps and destroys a buffer of createHostBuffer and clears *buffer.
  void destroyHostBuffer(HostBuffer* buffer);

  /// This context's device for the helpers of morph/vk/resources.h: volk's
  /// entry points (the memory and the timestamp ones), the device, no
  /// allocator, the memory types, the device's name. Valid while the context is.
  const ResourceDevice& resources() const { return resources_; }

  const std::string& deviceName() const { return device_name_; }
  std::string driverInfo() const { return driver_info_; }
  /// Validation messages (warnings and errors) seen so far; each is also
  /// printed to stderr.
  uint32_t validationMessages() const { return messages_; }
  /// One message of the debug messenger: the layer's VUID (or the driver's
  /// source location, when a driver reports an error it returns) and text.
  struct Message {
    std::string id, text;
  };
  /// Every message counted by validationMessages(), in order.
  const std::vector<Message>& messageLog() const { return log_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  VkDevice device() const { return device_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkInstance instance() const { return instance_; }
  uint32_t queueFamily() const { return family_; }
  /// Whether the device was created with pipelineStatisticsQuery enabled.
  bool pipelineStatistics() const { return pipeline_statistics_; }

  /// Names and indices of the devices the loader reports, for messages.
  static std::vector<std::string> listDevices();

 private:
  Context() = default;
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT*, void*);
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  ResourceDevice resources_;
  std::string device_name_, driver_info_;
  uint32_t messages_ = 0;
  std::vector<Message> log_;
  bool pipeline_statistics_ = false;
  long lost_after_ = -1;  ///< injected device loss after this many submissions; −1: none
  long submissions_ = 0;
};

}  // namespace morph::vk
