// examples/morph_draw/renderer.h — the host's own Vulkan, as any renderer has
// it: instance (with validation on request), device, memory, buffers, images,
// the graphics pipeline. Nothing here is morph's but what the device must
// offer it (Vulkan 1.1, a compute queue, VK_KHR_push_descriptor where there
// is one). One translation unit includes it: morph_draw's main.cpp, and
// morph_crowd's, which sets `program` to its name.
#pragma once

#include <volk.h>  // the host's loader; included before morph/vk/embed.h, which links none

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

constexpr uint32_t kWidth = 320, kHeight = 240;  // the offscreen picture
constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_UNORM, kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkMemoryPropertyFlags kDeviceLocal = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
constexpr VkMemoryPropertyFlags kHostVisible =
    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

inline VkInstance instance;
inline VkPhysicalDevice gpu;
inline VkDevice device;
inline std::vector<std::function<void()>> destroy;  // run last to first at the end: children before parents
inline int messages = 0;                            // from the validation layer
inline const char* program = "morph_draw";          // for messages

[[noreturn]] inline void die(const std::string& why) {
  std::fprintf(stderr, "%s: %s\n", program, why.c_str());
  std::exit(1);
}
#define VK(call)                                                                              \
  do {                                                                                        \
    if (VkResult r_ = (call); r_ != VK_SUCCESS) die(#call " returned " + std::to_string(r_)); \
  } while (0)

inline VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  std::fprintf(stderr, "validation: %s\n", data->pMessage);
  ++messages;
  return VK_FALSE;
}

// Vulkan 1.3 for dynamic rendering (the library itself needs 1.1).
inline void createInstance(bool validate) {
  if (volkInitialize() != VK_SUCCESS) die("no Vulkan device: the Vulkan loader is missing");
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, program, 1, nullptr, 0, VK_API_VERSION_1_3};
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
  VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, nullptr, 1, &sync};
  VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT, &features};
  messenger.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  messenger.pfnUserCallback = onMessage;
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, validate ? &messenger : nullptr, 0, &app};
  ci.enabledLayerCount = validate ? 1 : 0;
  ci.enabledExtensionCount = validate ? 2 : 0;
  ci.ppEnabledLayerNames = &layer;
  ci.ppEnabledExtensionNames = extensions;
  const VkResult r = vkCreateInstance(&ci, nullptr, &instance);
  if (r == VK_ERROR_LAYER_NOT_PRESENT) die("--validate: the layer VK_LAYER_KHRONOS_validation is not installed");
  if (r != VK_SUCCESS) die("no Vulkan device: vkCreateInstance returned " + std::to_string(r));
  volkLoadInstance(instance);
  destroy.push_back([] { vkDestroyInstance(instance, nullptr); });
  if (!validate) return;
  static VkDebugUtilsMessengerEXT handle;  // also reports what is left alive at vkDestroyDevice
  messenger.pNext = nullptr;
  VK(vkCreateDebugUtilsMessengerEXT(instance, &messenger, nullptr, &handle));
  destroy.push_back([] { vkDestroyDebugUtilsMessengerEXT(instance, handle, nullptr); });
}

// The first device with Vulkan 1.3 and a queue family for both graphics and
// compute: morph's dispatches and the draw share one command buffer. Returns the
// family. `push_descriptors`: enable VK_KHR_push_descriptor where the device has it.
inline uint32_t createDevice(bool push_descriptors) {
  uint32_t n = 0, family = 0;  // n: devices, then queue families, then extensions
  vkEnumeratePhysicalDevices(instance, &n, nullptr);
  std::vector<VkPhysicalDevice> all(n);
  vkEnumeratePhysicalDevices(instance, &n, all.data());
  const VkQueueFlags both = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (VkPhysicalDevice candidate : all) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(candidate, &p);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &n, families.data());
    for (uint32_t f = 0; f < n && !gpu && p.apiVersion >= VK_API_VERSION_1_3; ++f)
      if ((families[f].queueFlags & both) == both) gpu = candidate, family = f;
  }
  if (!gpu) die("no Vulkan device with Vulkan 1.3 and a graphics + compute queue");
  // VK_KHR_push_descriptor where the device has it: the library then binds the
  // buffers it writes without descriptor sets (else it keeps pools of its own).
  vkEnumerateDeviceExtensionProperties(gpu, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> available(n);
  vkEnumerateDeviceExtensionProperties(gpu, nullptr, &n, available.data());
  const char* push = VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME;
  bool has_push = false;
  for (const VkExtensionProperties& e : available)
    has_push |= push_descriptors && std::strcmp(e.extensionName, push) == 0;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, family, 1, &priority};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  v13.dynamicRendering = VK_TRUE;
  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &v13, 0, 1, &queue, 0, nullptr, has_push ? 1u : 0u,
                        &push};
  VK(vkCreateDevice(gpu, &ci, nullptr, &device));
  volkLoadDevice(device);
  destroy.push_back([] { vkDestroyDevice(device, nullptr); });
  return family;
}

inline VkDeviceMemory allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want) {
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(gpu, &mp);
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
    if ((req.memoryTypeBits >> i & 1) && (mp.memoryTypes[i].propertyFlags & want) == want) {
      VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, req.size, i};
      VkDeviceMemory memory;
      VK(vkAllocateMemory(device, &ai, nullptr, &memory));
      destroy.push_back([memory] { vkFreeMemory(device, memory, nullptr); });
      return memory;
    }
  die("no memory type with properties " + std::to_string(want));
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  void* mapped = nullptr;  // host-visible buffers only
};

inline Buffer createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags want) {
  Buffer b;
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, nullptr, 0, size, usage};
  VK(vkCreateBuffer(device, &ci, nullptr, &b.buffer));
  destroy.push_back([buffer = b.buffer] { vkDestroyBuffer(device, buffer, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device, b.buffer, &req);
  const VkDeviceMemory memory = allocate(req, want);
  VK(vkBindBufferMemory(device, b.buffer, memory, 0));
  if (want & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) VK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  return b;
}

// A kWidth × kHeight attachment and its view.
inline VkImageView createImage(VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, VkImage* image) {
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO, nullptr, 0, VK_IMAGE_TYPE_2D, format, {kWidth, kHeight, 1},
                       1, 1, VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_TILING_OPTIMAL, usage};
  VK(vkCreateImage(device, &ci, nullptr, image));
  destroy.push_back([image = *image] { vkDestroyImage(device, image, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, *image, &req);
  VK(vkBindImageMemory(device, *image, allocate(req, kDeviceLocal), 0));
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO, nullptr, 0, *image, VK_IMAGE_VIEW_TYPE_2D, format};
  vi.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view;
  VK(vkCreateImageView(device, &vi, nullptr, &view));
  destroy.push_back([view] { vkDestroyImageView(device, view, nullptr); });
  return view;
}

// SPIR-V words compiled at build time (glslangValidator --vn: an array).
struct Spirv {
  const uint32_t* words;
  size_t bytes;
};

// The triangles of `input`'s vertices, shaded by `vert` and `frag`, depth-tested.
inline VkPipeline createPipeline(VkPipelineLayout layout, Spirv vert, Spirv frag,
                                 const VkPipelineVertexInputStateCreateInfo& input) {
  VkShaderModuleCreateInfo code[2] = {
      {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, nullptr, 0, vert.bytes, vert.words},
      {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, nullptr, 0, frag.bytes, frag.words}};
  VkPipelineShaderStageCreateInfo stages[2] = {};
  for (int i = 0; i < 2; ++i) {
    stages[i] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                 i ? VK_SHADER_STAGE_FRAGMENT_BIT : VK_SHADER_STAGE_VERTEX_BIT, VK_NULL_HANDLE, "main"};
    VK(vkCreateShaderModule(device, &code[i], nullptr, &stages[i].module));
  }
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  const VkViewport viewport{0, 0, float(kWidth), float(kHeight), 0, 1};
  const VkRect2D scissor{{0, 0}, {kWidth, kHeight}};
  VkPipelineViewportStateCreateInfo viewports{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, nullptr, 0,
                                              1, &viewport, 1, &scissor};
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO, nullptr, 0,
                                                   VK_SAMPLE_COUNT_1_BIT};
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO, nullptr, 0,
                                              VK_TRUE, VK_TRUE, VK_COMPARE_OP_LESS};
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blending{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO, nullptr, 0,
                                               VK_FALSE, VK_LOGIC_OP_CLEAR, 1, &blend};
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO, nullptr, 0, 1,
                                          &kColourFormat, kDepthFormat};
  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering, 0, 2, stages, &input,
                                  &assembly, nullptr, &viewports, &raster, &multisample, &depth, &blending};
  ci.layout = layout;
  VkPipeline pipeline;
  VK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline));
  for (const VkPipelineShaderStageCreateInfo& stage : stages) vkDestroyShaderModule(device, stage.module, nullptr);
  destroy.push_back([pipeline] { vkDestroyPipeline(device, pipeline, nullptr); });
  return pipeline;
}

// A layout transition of `image` with its execution and memory dependency.
inline void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags src_stage,
                         VkAccessFlags src, VkPipelineStageFlags dst_stage, VkAccessFlags dst, VkImageLayout from,
                         VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER, nullptr, src, dst, from, to,
                         VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, image, {aspect, 0, 1, 0, 1}};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}


// The offscreen picture: colour and depth attachments, and a host-visible
// buffer the colour is copied into.
struct Target {
  VkImage colour, depth;
  VkImageView colour_view, depth_view;
  Buffer readback;
};

inline Target createTarget() {
  Target t;
  t.readback = createBuffer(4 * kWidth * kHeight, VK_BUFFER_USAGE_TRANSFER_DST_BIT, kHostVisible);
  t.colour_view = createImage(kColourFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT, &t.colour);
  t.depth_view = createImage(kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                             &t.depth);
  return t;
}

// The attachments ready, then vkCmdBeginRendering (cleared).
inline void beginDraw(VkCommandBuffer cmd, const Target& t) {
  // Last frame's copy and depth writes are done before this frame overwrites the attachments
  // (UNDEFINED: their old contents are dropped). Needed as soon as frames overlap.
  imageBarrier(cmd, t.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
               VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
               VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const VkPipelineStageFlags tests =
      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags depth_access =
      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  imageBarrier(cmd, t.depth, VK_IMAGE_ASPECT_DEPTH_BIT, tests, depth_access, tests, depth_access,
               VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, t.colour_view,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colour.clearValue.color = {{0.1f, 0.1f, 0.12f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, t.depth_view,
                                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO, nullptr, 0, {{0, 0}, {kWidth, kHeight}}, 1, 0, 1,
                            &colour, &depth};
  vkCmdBeginRendering(cmd, &rendering);
}

// vkCmdEndRendering, then the picture to the readback buffer: rendering's
// writes before the copy, the copy before the host reads.
inline void endDraw(VkCommandBuffer cmd, const Target& t) {
  vkCmdEndRendering(cmd);
  imageBarrier(cmd, t.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy region{0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {kWidth, kHeight, 1}};
  vkCmdCopyImageToBuffer(cmd, t.colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback.buffer, 1, &region);
  VkBufferMemoryBarrier to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                                VK_ACCESS_HOST_READ_BIT, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                t.readback.buffer, 0, VK_WHOLE_SIZE};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &to_host, 0,
                       nullptr);
}

// The picture as PNG, once the command buffer with endDraw has completed.
inline void writePng(const Target& t, const std::string& path) {
  if (!stbi_write_png(path.c_str(), kWidth, kHeight, 4, t.readback.mapped, 4 * kWidth)) die("cannot write " + path);
}

// A perspective camera that sees the box [lo, hi] whole, from above and in front.
inline glm::mat4 camera(glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);
  glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(40.0f), float(kWidth) / kHeight, 0.1f * radius, 10.0f * radius);
  proj[1][1] = -proj[1][1];  // Vulkan's y points down
  return proj * glm::lookAtRH(centre + 2.6f * radius * glm::normalize(glm::vec3(0.2f, 0.4f, 1.0f)), centre, {0, 1, 0});
}

// The frame's one primary command buffer and the fence of its submission.
struct Frame {
  VkCommandBuffer cmd;
  VkFence fence;
};

inline Frame createFrame(uint32_t family) {
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr,
                             VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT, family};
  VkCommandPool pool;
  VK(vkCreateCommandPool(device, &pi, nullptr, &pool));
  destroy.push_back([pool] { vkDestroyCommandPool(device, pool, nullptr); });
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool,
                                 VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  Frame f;
  VK(vkAllocateCommandBuffers(device, &ai, &f.cmd));
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK(vkCreateFence(device, &fi, nullptr, &f.fence));
  destroy.push_back([fence = f.fence] { vkDestroyFence(device, fence, nullptr); });
  return f;
}

inline void beginCommands(const Frame& f) {
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                 VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK(vkBeginCommandBuffer(f.cmd, &begin));
}

// Submits the recorded frame and waits for it: the example reads every picture back.
inline void submitAndWait(VkQueue queue, const Frame& f) {
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO, nullptr, 0, nullptr, nullptr, 1, &f.cmd};
  VK(vkQueueSubmit(queue, 1, &submit, f.fence));
  VK(vkWaitForFences(device, 1, &f.fence, VK_TRUE, UINT64_MAX));
  VK(vkResetFences(device, 1, &f.fence));
}
