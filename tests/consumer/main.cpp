// A consumer of morph playing a renderer: it owns the Vulkan instance, device,
// queue, command buffer, fence and output buffer, and lends them to
// morph::vk::Evaluator as embed.h describes. It morphs a cube into a turned
// copy of itself, evaluates every method at t = 0, 0.5, 1 on the GPU in one
// submission, and checks the results against morph::evaluate (the CPU
// reference): t = 0.5 within 1e-5 relative, t = 0 and 1 bit for bit. It
// also writes and reads the cube through morph::io.
//
// Exit status: 0 when everything matches, 1 on any failure or mismatch, 77
// (ctest's SKIP_RETURN_CODE) when there is no usable Vulkan device, unless
// the environment variable MORPH_REQUIRE_GPU is set, when that is a failure.
//
// The host links the system loader and calls the vk* prototypes directly, so
// it includes <vulkan/vulkan.h> before morph/vk/embed.h (which would otherwise
// define VK_NO_PROTOTYPES first).
#include <vulkan/vulkan.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "morph/evaluate.h"
#include "morph/mesh.h"
#include "morph/io.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/morph.h"
#include "morph/vk/embed.h"

#ifndef MORPH_CONSUMER_HOW
#define MORPH_CONSUMER_HOW "?"
#endif

namespace {

constexpr int kSkip = 77;
constexpr double kTolerance = 1e-5;         // relative, at t = 0.5
constexpr uint32_t kSentinel = 0x7fbadbadu; // a NaN no evaluation writes

int fail(const std::string& why) {
  std::fprintf(stderr, "morph_consumer (%s): FAIL: %s\n", MORPH_CONSUMER_HOW, why.c_str());
  return 1;
}

int noDevice(const std::string& why) {
  if (std::getenv("MORPH_REQUIRE_GPU")) return fail("MORPH_REQUIRE_GPU is set, but " + why);
  std::printf("morph_consumer (%s): SKIP (no Vulkan device: %s)\n", MORPH_CONSUMER_HOW, why.c_str());
  return kSkip;
}

// What the renderer owns. Destroyed in reverse order of creation.
struct Host {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  std::string name;

  ~Host() {
    if (device) {
      vkDeviceWaitIdle(device);
      if (memory) vkFreeMemory(device, memory, nullptr);
      if (buffer) vkDestroyBuffer(device, buffer, nullptr);
      if (fence) vkDestroyFence(device, fence, nullptr);
      if (pool) vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyDevice(device, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
  }
};

bool hasExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());
  for (const auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

bool computeFamily(VkPhysicalDevice pd, uint32_t* family) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> fams(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, fams.data());
  for (uint32_t i = 0; i < n; ++i)
    if (fams[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
      *family = i;
      return true;
    }
  return false;
}

// Instance and device, the way a renderer would make them. Returns 0 on
// success, else the process's exit status (skip or failure).
int createDevice(Host* h) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "morph_consumer";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  VkResult r = vkCreateInstance(&ici, nullptr, &h->instance);
  if (r != VK_SUCCESS) {
    h->instance = VK_NULL_HANDLE;
    return noDevice("vkCreateInstance returned " + std::to_string(r));
  }
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(h->instance, &n, nullptr);
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(h->instance, &n, devices.data());
  if (n == 0) return noDevice("no physical device");

  // Usable: Vulkan 1.1, VK_KHR_push_descriptor, a compute queue. Prefer lavapipe.
  std::string seen;
  for (VkPhysicalDevice pd : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    uint32_t family = 0;
    const bool usable = p.apiVersion >= VK_API_VERSION_1_1 &&
                        hasExtension(pd, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) &&
                        computeFamily(pd, &family);
    seen += std::string(seen.empty() ? "" : ", ") + "'" + p.deviceName + "'" + (usable ? "" : " (unusable)");
    if (!usable) continue;
    const bool llvmpipe = std::strstr(p.deviceName, "llvmpipe") != nullptr;
    if (!h->physical || llvmpipe) {
      h->physical = pd;
      h->family = family;
      h->name = p.deviceName;
    }
    if (llvmpipe) break;
  }
  if (!h->physical)
    return noDevice("no device with Vulkan 1.1, VK_KHR_push_descriptor and a compute queue (" + seen + ")");

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = h->family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  const char* extensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = 1;
  dci.ppEnabledExtensionNames = extensions;
  r = vkCreateDevice(h->physical, &dci, nullptr, &h->device);
  if (r != VK_SUCCESS) {
    h->device = VK_NULL_HANDLE;
    return fail("vkCreateDevice on '" + h->name + "' returned " + std::to_string(r));
  }
  vkGetDeviceQueue(h->device, h->family, 0, &h->queue);

  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.queueFamilyIndex = h->family;
  if (vkCreateCommandPool(h->device, &pci, nullptr, &h->pool) != VK_SUCCESS) return fail("vkCreateCommandPool");
  VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cai.commandPool = h->pool;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  if (vkAllocateCommandBuffers(h->device, &cai, &h->cmd) != VK_SUCCESS) return fail("vkAllocateCommandBuffers");
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (vkCreateFence(h->device, &fci, nullptr, &h->fence) != VK_SUCCESS) return fail("vkCreateFence");
  return 0;
}

// A host-visible, coherent storage buffer for the outputs, mapped.
int createOutput(Host* h, VkDeviceSize size) {
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = size;
  bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (vkCreateBuffer(h->device, &bci, nullptr, &h->buffer) != VK_SUCCESS) return fail("vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(h->device, h->buffer, &req);
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(h->physical, &mp);
  const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  uint32_t type = UINT32_MAX;
  for (uint32_t i = 0; i < mp.memoryTypeCount && type == UINT32_MAX; ++i)
    if ((req.memoryTypeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want) type = i;
  if (type == UINT32_MAX) return fail("no host-visible coherent memory for the output buffer");
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = type;
  if (vkAllocateMemory(h->device, &mai, nullptr, &h->memory) != VK_SUCCESS) return fail("vkAllocateMemory");
  if (vkBindBufferMemory(h->device, h->buffer, h->memory, 0) != VK_SUCCESS) return fail("vkBindBufferMemory");
  if (vkMapMemory(h->device, h->memory, 0, VK_WHOLE_SIZE, 0, &h->mapped) != VK_SUCCESS) return fail("vkMapMemory");
  return 0;
}

struct Case {
  morph::Evaluation method;
  float t;
};

// A cube of n × n quads per face (two triangles each; the faces share no
// vertices), side 2, centred at the origin: the consumer's own mesh, as a
// host would bring it.
morph::Mesh cubeOf(int n) {
  morph::Mesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      const uint32_t base = uint32_t(m.positions.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          glm::vec3 p;
          p[axis] = side;
          p[(axis + 1) % 3] = -1.0f + 2.0f * float(i) / float(n);
          p[(axis + 2) % 3] = -1.0f + 2.0f * float(j) / float(n);
          m.positions.push_back(p);
        }
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const uint32_t a = base + uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
          if (side > 0) m.triangles.push_back({a, b, d}), m.triangles.push_back({a, d, c});
          else m.triangles.push_back({a, d, b}), m.triangles.push_back({a, c, d});
        }
    }
  }
  return m;
}

// morph::io as a host that loads its meshes would use it: `mesh` written as
// OBJ and read back (9 significant digits round-trip float exactly). Empty
// when it comes back the same, else what went wrong.
std::string ioRoundTrip(const morph::Mesh& mesh) {
  const std::string obj = (std::filesystem::temp_directory_path() /
                           ("morph_consumer_" + std::to_string(::getpid()) + ".obj")).string();
  morph::Mesh back;
  morph::Status io = morph::writeObj(obj, mesh.positions, mesh.triangles, "morph_consumer");
  if (io) io = morph::readMesh(obj, &back);
  std::remove(obj.c_str());
  if (!io) return io.message;
  if (back.positions != mesh.positions || back.triangles != mesh.triangles)
    return "the cube read back differs from the one written";
  return {};
}

// `mesh` turned by `angle` radians about the unit `axis` through the origin.
morph::Mesh turned(const morph::Mesh& mesh, glm::dvec3 axis, double angle) {
  axis = glm::normalize(axis);
  morph::Mesh out = mesh;
  const double c = std::cos(angle), s = std::sin(angle);
  for (glm::vec3& p : out.positions) {
    const glm::dvec3 v(p);  // Rodrigues
    p = glm::vec3(v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c));
  }
  return out;
}

}  // namespace

int main() {
  // The CPU side: a cube (8 × 8 quads per face) and the same cube turned by
  // 1.2 rad about a tilted axis; the plan; the reference positions.
  const morph::Mesh from = cubeOf(8);
  const morph::Mesh to = turned(from, glm::dvec3(0.3, 0.4, 1.0), 1.2);
  if (std::string why = ioRoundTrip(from); !why.empty()) return fail("morph::io: " + why);
  morph::MeshPair pair;
  morph::Status s = morph::validatePair(from, to, &pair);
  if (!s) return fail("validatePair: " + s.message);
  morph::Plan plan;
  s = morph::buildPlan(pair, morph::PlanOptions{}, &plan);
  if (!s) return fail("buildPlan: " + s.message);
  const size_t n = plan.vertexCount();

  const std::vector<Case> cases = {
      {morph::Evaluation::Uniform, 0.0f}, {morph::Evaluation::Uniform, 0.5f}, {morph::Evaluation::Uniform, 1.0f},
      {morph::Evaluation::Projection, 0.0f},   {morph::Evaluation::Projection, 0.5f},   {morph::Evaluation::Projection, 1.0f},
      {morph::Evaluation::Linear, 0.0f},  {morph::Evaluation::Linear, 0.5f},  {morph::Evaluation::Linear, 1.0f},
  };

  // The host side. `host` outlives the evaluator, which outlives the plan.
  Host host;
  if (int rc = createDevice(&host)) return rc;
  const VkDeviceSize stride = VkDeviceSize(n) * 16;  // vec4 per vertex
  if (int rc = createOutput(&host, stride * cases.size())) return rc;
  uint32_t* words = static_cast<uint32_t*>(host.mapped);
  std::fill(words, words + n * 4 * cases.size(), kSentinel);

  morph::vk::EmbedCreateInfo info{};
  info.instance = host.instance;
  info.physical_device = host.physical;
  info.device = host.device;
  info.queue_family = host.family;
  info.get_instance_proc_addr = vkGetInstanceProcAddr;
  std::unique_ptr<morph::vk::Evaluator> evaluator;
  s = morph::vk::Evaluator::create(info, &evaluator);
  if (!s) return fail("Evaluator::create: " + s.message);
  std::unique_ptr<morph::vk::GpuPlan> gpu_plan;
  s = evaluator->upload(plan, &gpu_plan);
  if (!s) return fail("Evaluator::upload: " + s.message);

  // One command buffer of the host's, one submission, the host's fence.
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (vkBeginCommandBuffer(host.cmd, &begin) != VK_SUCCESS) return fail("vkBeginCommandBuffer");
  evaluator->cmdUpload(host.cmd, *gpu_plan);  // the staged copy (a discrete GPU); nothing when mapped
  for (size_t c = 0; c < cases.size(); ++c)
    evaluator->cmdEvaluate(host.cmd, *gpu_plan, cases[c].t, cases[c].method, host.buffer, stride * c);
  if (vkEndCommandBuffer(host.cmd) != VK_SUCCESS) return fail("vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &host.cmd;
  if (vkQueueSubmit(host.queue, 1, &submit, host.fence) != VK_SUCCESS) return fail("vkQueueSubmit");
  const VkResult waited = vkWaitForFences(host.device, 1, &host.fence, VK_TRUE, 60ull * 1000 * 1000 * 1000);
  if (waited != VK_SUCCESS) return fail("vkWaitForFences returned " + std::to_string(waited));
  gpu_plan->releaseStaging();  // the command buffer with cmdUpload has completed

  // Read back (coherent memory, made host-visible by cmdEvaluate's barrier).
  size_t mismatches = 0;
  double worst = 0.0;
  for (size_t c = 0; c < cases.size(); ++c) {
    const std::vector<glm::vec3> ref = morph::evaluate(plan, cases[c].t, cases[c].method);
    const uint32_t* w = words + c * n * 4;
    const bool exact = cases[c].t == 0.0f || cases[c].t == 1.0f;
    for (size_t v = 0; v < n; ++v) {
      float g[4];
      std::memcpy(g, w + 4 * v, sizeof g);
      bool ok = g[3] == 1.0f;
      if (exact) {
        ok = ok && std::memcmp(g, &ref[v], 3 * sizeof(float)) == 0;
      } else {
        double scale = 1e-30, diff = 0.0;
        for (int k = 0; k < 3; ++k) {
          scale = std::max(scale, std::fabs(double(ref[v][k])));
          diff = std::max(diff, std::fabs(double(g[k]) - double(ref[v][k])));
        }
        const double err = g[0] == g[0] && g[1] == g[1] && g[2] == g[2] ? diff / scale : NAN;
        ok = ok && err <= kTolerance;  // false for NaN (an unwritten sentinel)
        if (!std::isnan(err)) worst = std::max(worst, err);
      }
      if (!ok && ++mismatches <= 5)
        std::fprintf(stderr, "mismatch: %s t=%g vertex %zu: gpu (%.9g %.9g %.9g %.9g) cpu (%.9g %.9g %.9g)\n",
                     morph::toString(cases[c].method), double(cases[c].t), v, g[0], g[1], g[2], g[3],
                     ref[v].x, ref[v].y, ref[v].z);
    }
  }
  if (mismatches)
    return fail(std::to_string(mismatches) + " mismatching vertices on '" + evaluator->deviceName() + "'");
  std::printf("morph_consumer (%s): OK on '%s': %zu vertices, %zu evaluations; t=0.5 max rel. error %.2g "
              "(<= %g), t=0/1 bit-exact\n",
              MORPH_CONSUMER_HOW, evaluator->deviceName().c_str(), n, cases.size(), worst, kTolerance);
  return 0;
}
