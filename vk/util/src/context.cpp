// The standalone context: instance, device and queue of its own, via volk.
#include "morph/vk/context.h"

#include <volk.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "driver_files.h"

namespace morph::vk {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool hasLayer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

// The instance, with the validation layer (and synchronisation validation)
// and a debug messenger calling `callback` with `user` when asked; the
// messenger in pNext also catches messages from instance creation. Writes
// *instance as soon as it exists, *messenger when it does.
Status createInstance(const ContextOptions& options, PFN_vkDebugUtilsMessengerCallbackEXT callback, void* user,
                      VkInstance* instance, VkDebugUtilsMessengerEXT* messenger_out) {
  std::vector<const char*> layers, extensions;
  if (options.validation) {
    if (!hasLayer("VK_LAYER_KHRONOS_validation"))
      return Status::failure("the Vulkan validation layer VK_LAYER_KHRONOS_validation is not installed");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (options.sync_validation) extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "morph";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = uint32_t(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = uint32_t(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync;
  VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = callback;
  messenger.pUserData = user;
  if (options.validation) {
    messenger.pNext = options.sync_validation ? &features : nullptr;
    ci.pNext = &messenger;
  }
  const VkResult r = vkCreateInstance(&ci, nullptr, instance);
  if (r != VK_SUCCESS) {
    // The loader's code hides a broken driver file (garbage reads as
    // VK_ERROR_OUT_OF_HOST_MEMORY): name the file and its fault instead.
    if (const std::string problem = driverFileProblem(); !problem.empty())
      return Status::failure("no usable Vulkan driver: " + problem + " (vkCreateInstance: " + resultName(r) + ")");
  }
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    return Status::failure("no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER; install "
                           "mesa-vulkan-drivers for lavapipe, or check VK_DRIVER_FILES / VK_ICD_FILENAMES)");
  if (r != VK_SUCCESS) return Status::failure(std::string("cannot create a Vulkan instance (") + resultName(r) + ")");
  volkLoadInstance(*instance);
  if (options.validation) {
    messenger.pNext = nullptr;
    vkCreateDebugUtilsMessengerEXT(*instance, &messenger, nullptr, messenger_out);
  }
  return Status::success();
}

// The device `option` (else MORPH_DEVICE) names, as context.h describes.
Status chooseDevice(VkInstance instance, const std::string& option, VkPhysicalDevice* out) {
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance, &n, nullptr);
  if (n == 0) return Status::failure("no Vulkan driver found (the loader reports no device; install mesa-vulkan-drivers for lavapipe)");
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(instance, &n, devices.data());
  std::vector<std::string> names(n);
  std::vector<VkPhysicalDeviceType> types(n);
  for (uint32_t i = 0; i < n; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    names[i] = p.deviceName;
    types[i] = p.deviceType;
  }
  std::string want = option;
  if (want.empty()) {
    if (const char* env = std::getenv("MORPH_DEVICE")) want = env;
  }
  int chosen = -1;
  if (want.empty()) {
    // A real GPU first (discrete, then integrated), else lavapipe, else device 0.
    for (VkPhysicalDeviceType type : {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU})
      for (uint32_t i = 0; i < n && chosen < 0; ++i)
        if (types[i] == type) chosen = int(i);
    for (uint32_t i = 0; i < n && chosen < 0; ++i)
      if (lower(names[i]).find("llvmpipe") != std::string::npos) chosen = int(i);
    if (chosen < 0) chosen = 0;
  } else if (std::all_of(want.begin(), want.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
    const unsigned long index = std::strtoul(want.c_str(), nullptr, 10);
    if (index < n) chosen = int(index);
  } else {
    for (uint32_t i = 0; i < n && chosen < 0; ++i)
      if (lower(names[i]).find(lower(want)) != std::string::npos) chosen = int(i);
  }
  if (chosen < 0) {
    std::string list;
    for (uint32_t i = 0; i < n; ++i) list += (i ? ", " : "") + std::to_string(i) + " '" + names[i] + "'";
    return Status::failure("no Vulkan device matches '" + want + "' (devices: " + list + ")");
  }
  *out = devices[chosen];
  return Status::success();
}

// "driverName driverInfo" (Vulkan 1.2 devices), else the driver version.
std::string driverInfoOf(VkPhysicalDevice physical, const VkPhysicalDeviceProperties& properties) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  p2.pNext = &driver;
  if (properties.apiVersion >= VK_API_VERSION_1_2) {
    vkGetPhysicalDeviceProperties2(physical, &p2);
    return std::string(driver.driverName) + " " + driver.driverInfo;
  }
  return "driver version " + std::to_string(properties.driverVersion);
}

// The compute queue family, after the fault injection of `option` (else
// MORPH_VK_FAULT): "no-compute-queue" hides the compute bits, "device-lost"
// and "device-lost:N" set *lost_after.
Status chooseFamily(VkPhysicalDevice physical, const std::string& option, const std::string& device_name,
                    uint32_t* family_out, long* lost_after) {
  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, nullptr);
  std::vector<VkQueueFamilyProperties> fp(families);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, fp.data());
  std::string fault = option;
  if (fault.empty()) {
    if (const char* env = std::getenv("MORPH_VK_FAULT")) fault = env;
  }
  if (fault == "no-compute-queue") {
    for (auto& f : fp) f.queueFlags &= ~VkQueueFlags(VK_QUEUE_COMPUTE_BIT);
  } else if (fault == "device-lost") {
    *lost_after = 0;
  } else if (fault.rfind("device-lost:", 0) == 0 && fault.size() > 12 &&
             std::all_of(fault.begin() + 12, fault.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
    *lost_after = std::strtol(fault.c_str() + 12, nullptr, 10);
  } else if (!fault.empty()) {
    return Status::failure("MORPH_VK_FAULT must be device-lost, device-lost:N or no-compute-queue (got '" + fault + "')");
  }
  const int family = chooseComputeQueueFamily(fp);
  if (family < 0) return Status::failure(device_name + ": no queue family supports compute");
  *family_out = uint32_t(family);
  return Status::success();
}

// The logical device: one queue of `family`, VK_KHR_push_descriptor (which it
// must support) and pipelineStatisticsQuery where supported.
Status createDevice(VkPhysicalDevice physical, uint32_t family, const std::string& device_name, VkDevice* device,
                    bool* pipeline_statistics) {
  uint32_t ext_count = 0;
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &ext_count, nullptr);
  std::vector<VkExtensionProperties> exts(ext_count);
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &ext_count, exts.data());
  const bool push = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
  });
  if (!push) return Status::failure(device_name + ": the device does not support VK_KHR_push_descriptor");
  const char* device_ext = VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  q.queueFamilyIndex = family;
  q.queueCount = 1;
  q.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures supported{}, enabled{};
  vkGetPhysicalDeviceFeatures(physical, &supported);
  enabled.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
  *pipeline_statistics = supported.pipelineStatisticsQuery == VK_TRUE;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &q;
  dci.enabledExtensionCount = 1;
  dci.ppEnabledExtensionNames = &device_ext;
  dci.pEnabledFeatures = &enabled;
  const VkResult r = vkCreateDevice(physical, &dci, nullptr, device);
  if (r != VK_SUCCESS) return Status::failure(device_name + ": cannot create a device (" + resultName(r) + ")");
  return Status::success();
}

}  // namespace

int chooseComputeQueueFamily(const std::vector<VkQueueFamilyProperties>& families) {
  // A family that computes without graphics is a dedicated (async) compute
  // queue; any compute family will do, the first of those is taken.
  for (size_t i = 0; i < families.size(); ++i)
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && families[i].queueCount > 0) return int(i);
  return -1;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) {
    auto* self = static_cast<Context*>(user);
    ++self->messages_;
    const std::string id = data->pMessageIdName ? data->pMessageIdName : "";
    self->log_.push_back({id, data->pMessage ? data->pMessage : ""});
    std::fprintf(stderr, "vulkan validation: [%s] %s\n", id.c_str(), self->log_.back().text.c_str());
  }
  return VK_FALSE;
}

std::vector<std::string> Context::listDevices() {
  std::vector<std::string> out;
  if (volkInitialize() != VK_SUCCESS) return out;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  VkInstance instance = VK_NULL_HANDLE;
  if (vkCreateInstance(&ci, nullptr, &instance) != VK_SUCCESS) return out;
  volkLoadInstanceOnly(instance);
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance, &n, nullptr);
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(instance, &n, devices.data());
  for (uint32_t i = 0; i < n; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    out.push_back(std::to_string(i) + " '" + p.deviceName + "'");
  }
  vkDestroyInstance(instance, nullptr);
  return out;
}

Status Context::create(const ContextOptions& options, std::unique_ptr<Context>* out) {
  if (volkInitialize() != VK_SUCCESS) return Status::failure("no Vulkan driver found (the Vulkan loader is missing)");
  std::unique_ptr<Context> c(new Context());
  // Each step writes the handles it makes into *c at once: on a later
  // failure, ~Context destroys them.
  if (Status s = createInstance(options, &Context::onMessage, c.get(), &c->instance_, &c->messenger_); !s) return s;
  if (Status s = chooseDevice(c->instance_, options.device, &c->physical_); !s) return s;
  vkGetPhysicalDeviceProperties(c->physical_, &c->properties_);
  vkGetPhysicalDeviceMemoryProperties(c->physical_, &c->resources_.memory);
  c->device_name_ = c->properties_.deviceName;
  c->driver_info_ = driverInfoOf(c->physical_, c->properties_);
  if (Status s = chooseFamily(c->physical_, options.fault, c->device_name_, &c->family_, &c->lost_after_); !s)
    return s;
  if (Status s = createDevice(c->physical_, c->family_, c->device_name_, &c->device_, &c->pipeline_statistics_); !s)
    return s;
  volkLoadDevice(c->device_);
  c->resources_.device = c->device_;
  c->resources_.name = c->device_name_;
#define MORPH_FROM_VOLK(name) c->resources_.fn.name = ::name;
  MORPH_VK_MEMORY_FUNCTIONS(MORPH_FROM_VOLK)
  MORPH_VK_TIMESTAMP_FUNCTIONS(MORPH_FROM_VOLK)
#undef MORPH_FROM_VOLK
  vkGetDeviceQueue(c->device_, c->family_, 0, &c->queue_);
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = c->family_;
  const VkResult r = vkCreateCommandPool(c->device_, &pool, nullptr, &c->pool_);
  if (r != VK_SUCCESS) return Status::failure(c->device_name_ + ": cannot create a command pool (" + resultName(r) + ")");
  *out = std::move(c);
  return Status::success();
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

EmbedCreateInfo Context::embedInfo() const {
  EmbedCreateInfo info;
  info.instance = instance_;
  info.physical_device = physical_;
  info.device = device_;
  info.queue_family = family_;
  info.get_instance_proc_addr = vkGetInstanceProcAddr;
  return info;
}

Status Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  a.commandPool = pool_;
  a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  a.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkResult r = vkAllocateCommandBuffers(device_, &a, &cmd);
  if (r != VK_SUCCESS) return Status::failure(device_name_ + ": cannot allocate a command buffer (" + resultName(r) + ")");
  VkCommandBufferBeginInfo b{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  b.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cmd, &b);
  record(cmd);
  r = vkEndCommandBuffer(cmd);
  VkFence fence = VK_NULL_HANDLE;
  if (r == VK_SUCCESS) {
    VkFenceCreateInfo f{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    r = vkCreateFence(device_, &f, nullptr, &fence);
  }
  if (r == VK_SUCCESS && lost_after_ >= 0 && submissions_++ >= lost_after_) {
    r = VK_ERROR_DEVICE_LOST;  // injected (MORPH_VK_FAULT): nothing is submitted
  } else if (r == VK_SUCCESS) {
    VkSubmitInfo s{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    s.commandBufferCount = 1;
    s.pCommandBuffers = &cmd;
    r = vkQueueSubmit(queue_, 1, &s, fence);
  }
  if (r == VK_SUCCESS) r = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
  if (fence) vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
  if (r != VK_SUCCESS) return Status::failure(device_name_ + ": the submission failed (" + resultName(r) + ")");
  return Status::success();
}

namespace {
template <typename Uploader, typename Gpu>
Status finish(Context& context, const Uploader& uploader, Gpu* gpu) {
  if (!gpu->staged()) return Status::success();
  Status s = context.submitAndWait([&](VkCommandBuffer cmd) { uploader.cmdUpload(cmd, *gpu); });
  if (s) gpu->releaseStaging();
  return s;
}
}  // namespace

Status Context::finishUpload(const Evaluator& evaluator, GpuPlan* plan) { return finish(*this, evaluator, plan); }
Status Context::finishUpload(const Evaluator& evaluator, GpuTopology* topology) {
  return finish(*this, evaluator, topology);
}
Status Context::finishUpload(const RigEvaluator& evaluator, GpuRig* rig) { return finish(*this, evaluator, rig); }

Status Context::createHostBuffer(VkDeviceSize size, HostBuffer* out) {
  BufferRequest request;
  request.size = size;
  request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  request.required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  request.what = "a host buffer";
  HostBuffer b;
  if (Status s = createBuffer(resources_, request, &b); !s) return s;
  if (Status s = mapBuffer(resources_, request.what, &b); !s) {
    destroyBuffer(resources_, &b);
    return s;
  }
  *out = b;
  return Status::success();
}

void Context::destroyHostBuffer(HostBuffer* b) { destroyBuffer(resources_, b); }

}  // namespace morph::vk
