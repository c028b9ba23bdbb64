// The standalone context: instance, device and queue of its own, via volk.
#include "morph/vk/context.h"

#include <volk.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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
  messenger.pfnUserCallback = &Context::onMessage;
  messenger.pUserData = c.get();
  if (options.validation) {
    // The messenger in pNext also catches messages from instance creation.
    messenger.pNext = options.sync_validation ? &features : nullptr;
    ci.pNext = &messenger;
  }
  VkResult r = vkCreateInstance(&ci, nullptr, &c->instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    return Status::failure("no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER; install "
                           "mesa-vulkan-drivers for lavapipe, or check VK_DRIVER_FILES / VK_ICD_FILENAMES)");
  if (r != VK_SUCCESS) return Status::failure(std::string("cannot create a Vulkan instance (") + resultName(r) + ")");
  volkLoadInstance(c->instance_);
  if (options.validation) {
    messenger.pNext = nullptr;
    vkCreateDebugUtilsMessengerEXT(c->instance_, &messenger, nullptr, &c->messenger_);
  }

  uint32_t n = 0;
  vkEnumeratePhysicalDevices(c->instance_, &n, nullptr);
  if (n == 0) return Status::failure("no Vulkan driver found (the loader reports no device; install mesa-vulkan-drivers for lavapipe)");
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(c->instance_, &n, devices.data());
  std::vector<std::string> names(n);
  for (uint32_t i = 0; i < n; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    names[i] = p.deviceName;
  }
  std::string want = options.device;
  if (want.empty()) {
    if (const char* env = std::getenv("MORPH_DEVICE")) want = env;
  }
  int chosen = -1;
  if (want.empty()) {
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
  c->physical_ = devices[chosen];
  vkGetPhysicalDeviceProperties(c->physical_, &c->properties_);
  vkGetPhysicalDeviceMemoryProperties(c->physical_, &c->resources_.memory);
  c->device_name_ = c->properties_.deviceName;
  {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    p2.pNext = &driver;
    if (c->properties_.apiVersion >= VK_API_VERSION_1_2) {
      vkGetPhysicalDeviceProperties2(c->physical_, &p2);
      c->driver_info_ = std::string(driver.driverName) + " " + driver.driverInfo;
    } else {
      c->driver_info_ = "driver version " + std::to_string(c->properties_.driverVersion);
    }
  }

  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(c->physical_, &families, nullptr);
  std::vector<VkQueueFamilyProperties> fp(families);
  vkGetPhysicalDeviceQueueFamilyProperties(c->physical_, &families, fp.data());
  std::string fault = options.fault;
  if (fault.empty()) {
    if (const char* env = std::getenv("MORPH_VK_FAULT")) fault = env;
  }
  if (fault == "no-compute-queue") {
    for (auto& f : fp) f.queueFlags &= ~VkQueueFlags(VK_QUEUE_COMPUTE_BIT);
  } else if (fault == "device-lost") {
    c->lost_after_ = 0;
  } else if (fault.rfind("device-lost:", 0) == 0 && fault.size() > 12 &&
             std::all_of(fault.begin() + 12, fault.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
    c->lost_after_ = std::strtol(fault.c_str() + 12, nullptr, 10);
  } else if (!fault.empty()) {
    return Status::failure("MORPH_VK_FAULT must be device-lost, device-lost:N or no-compute-queue (got '" + fault + "')");
  }
  const int family = chooseComputeQueueFamily(fp);
  if (family < 0) return Status::failure(c->device_name_ + ": no queue family supports compute");
  c->family_ = uint32_t(family);

  uint32_t ext_count = 0;
  vkEnumerateDeviceExtensionProperties(c->physical_, nullptr, &ext_count, nullptr);
  std::vector<VkExtensionProperties> exts(ext_count);
  vkEnumerateDeviceExtensionProperties(c->physical_, nullptr, &ext_count, exts.data());
  const bool push = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
  });
  if (!push) return Status::failure(c->device_name_ + ": the device does not support VK_KHR_push_descriptor");
  const char* device_ext = VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  q.queueFamilyIndex = c->family_;
  q.queueCount = 1;
  q.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures supported{}, enabled{};
  vkGetPhysicalDeviceFeatures(c->physical_, &supported);
  enabled.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
  c->pipeline_statistics_ = supported.pipelineStatisticsQuery == VK_TRUE;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &q;
  dci.enabledExtensionCount = 1;
  dci.ppEnabledExtensionNames = &device_ext;
  dci.pEnabledFeatures = &enabled;
  r = vkCreateDevice(c->physical_, &dci, nullptr, &c->device_);
  if (r != VK_SUCCESS) return Status::failure(c->device_name_ + ": cannot create a device (" + resultName(r) + ")");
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
  r = vkCreateCommandPool(c->device_, &pool, nullptr, &c->pool_);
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

Status Context::createHostBuffer(VkDeviceSize size, HostBuffer* out) {
  BufferRequest request;
  request.size = size;
  request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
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
