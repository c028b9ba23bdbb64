// examples/morph_draw/main.cpp — embedding morph in a renderer, as a program to
// copy from. The host (this file) owns the Vulkan instance, device, queue,
// buffers, images and graphics pipeline, and lends its device to
// morph::vk::Evaluator. Each frame goes into ONE command buffer: the morph at
// t and the smooth normals (the library's compute dispatches, barriers
// included), then a lit draw of the result into an offscreen colour + depth
// image, copied to host memory and written as DIR/frame_N.png.
//
//   morph_draw [--validate] [--no-push-descriptors] [--staged-upload] [-o DIR] [FROM TO]
//   (default: the two arms beside this file; DIR: the current folder)
//
// --validate: the Khronos validation layer with synchronisation validation; any
// message it prints makes the exit status 1. --no-push-descriptors: the
// library's descriptor-set path, as on a device without VK_KHR_push_descriptor.
// --staged-upload: plans copied by cmdUpload from a staging buffer, as on a
// discrete GPU, also where device-local memory is mapped (lavapipe, integrated).
// Bad input: one line, exit 1; usage errors exit 2.
#include "renderer.h"

#include <filesystem>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include "morph/io.h"
#include "morph/morph.h"
#include "morph/vk/embed.h"

namespace {

constexpr uint32_t kFrames = 4;  // at t = 0, 1/3, 2/3, 1

// What the draw uses, made once in main.
struct Scene {
  VkImage colour, depth;
  VkImageView colour_view, depth_view;
  VkPipelineLayout layout;
  VkPipeline pipeline;
  glm::mat4 view_proj;
  Buffer positions, normals, indices, readback;
  uint32_t index_count;
};

// The host's part of the frame, after morph's: draw the morphed mesh, copy the
// picture to `readback`.
void recordDraw(VkCommandBuffer cmd, const Scene& s) {
  // Last frame's copy and depth writes are done before this frame overwrites the attachments
  // (UNDEFINED: their old contents are dropped). Needed as soon as frames overlap.
  imageBarrier(cmd, s.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
               VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
               VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const VkPipelineStageFlags tests =
      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags depth_access =
      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  imageBarrier(cmd, s.depth, VK_IMAGE_ASPECT_DEPTH_BIT, tests, depth_access, tests, depth_access,
               VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, s.colour_view,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colour.clearValue.color = {{0.1f, 0.1f, 0.12f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, s.depth_view,
                                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO, nullptr, 0, {{0, 0}, {kWidth, kHeight}}, 1, 0, 1,
                            &colour, &depth};
  vkCmdBeginRendering(cmd, &rendering);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipeline);
  vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof s.view_proj, &s.view_proj);
  const VkBuffer vertex_buffers[2] = {s.positions.buffer, s.normals.buffer};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, vertex_buffers, offsets);
  vkCmdBindIndexBuffer(cmd, s.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, s.index_count, 1, 0, 0, 0);
  vkCmdEndRendering(cmd);
  // The picture to the host: rendering's writes before the copy, the copy before the host reads.
  imageBarrier(cmd, s.colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy region{0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {kWidth, kHeight, 1}};
  vkCmdCopyImageToBuffer(cmd, s.colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback.buffer, 1, &region);
  VkBufferMemoryBarrier to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                                VK_ACCESS_HOST_READ_BIT, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                s.readback.buffer, 0, VK_WHOLE_SIZE};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &to_host, 0,
                       nullptr);
}

// A camera that sees both meshes whole: every frame of the morph fits.
glm::mat4 camera(const morph::MeshPair& pair) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const std::vector<glm::vec3>* shape : {&pair.from, &pair.to})
    for (const glm::vec3& p : *shape) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);
  glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(40.0f), float(kWidth) / kHeight, 0.1f * radius, 10.0f * radius);
  proj[1][1] = -proj[1][1];  // Vulkan's y points down
  return proj * glm::lookAtRH(centre + 2.6f * radius * glm::normalize(glm::vec3(0.2f, 0.4f, 1.0f)), centre, {0, 1, 0});
}

// The host's buffers: morph writes positions and normals (storage) that the
// draw reads (vertex). The indices are written once through a mapping (a
// renderer would stage them into device-local memory like everything else).
Scene createScene(const morph::MeshPair& pair) {
  Scene scene;
  const VkDeviceSize bytes = 16 * pair.vertexCount();  // vec4 per vertex
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  scene.positions = createBuffer(bytes, usage, kDeviceLocal);
  scene.normals = createBuffer(bytes, usage, kDeviceLocal);
  scene.index_count = uint32_t(3 * pair.triangles.size());
  scene.indices = createBuffer(4 * scene.index_count, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, kHostVisible);
  std::memcpy(scene.indices.mapped, pair.triangles.data(), 4 * scene.index_count);
  scene.readback = createBuffer(4 * kWidth * kHeight, VK_BUFFER_USAGE_TRANSFER_DST_BIT, kHostVisible);
  scene.colour_view = createImage(kColourFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, &scene.colour);
  scene.depth_view = createImage(kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                                 &scene.depth);
  const VkPushConstantRange camera_range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO, nullptr, 0, 0, nullptr, 1,
                                &camera_range};
  VK(vkCreatePipelineLayout(device, &li, nullptr, &scene.layout));
  destroy.push_back([layout = scene.layout] { vkDestroyPipelineLayout(device, layout, nullptr); });
  scene.pipeline = createPipeline(scene.layout);
  scene.view_proj = camera(pair);
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  bool validate = false, push = true, staged = false;
  std::string out = ".", paths[2] = {MORPH_DRAW_FROM, MORPH_DRAW_TO};
  int given = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--validate") validate = true;
    else if (arg == "--no-push-descriptors") push = false;
    else if (arg == "--staged-upload") staged = true;
    else if (arg == "-o" && i + 1 < argc) out = argv[++i];
    else if (arg[0] != '-' && given < 2) paths[given++] = arg;
    else given = 3;
  }
  if (given % 2) {
    std::fprintf(stderr,
                 "usage: morph_draw [--validate] [--no-push-descriptors] [--staged-upload] [-o DIR] [FROM TO]\n");
    return 2;
  }

  // Once, on the CPU: the meshes, their pair (same vertices, same triangles), the
  // morph's preprocessing. m.plan() is what the GPU evaluates.
  morph::Mesh from, to;
  morph::MeshPair pair;
  morph::Morph m;
  morph::Status s = morph::readMesh(paths[0], &from);
  if (s) s = morph::readMesh(paths[1], &to);
  if (s) s = morph::validatePair(from, to, &pair);
  if (s) s = morph::Morph::create(pair, morph::defaultMethod(), {}, &m);
  if (!s) die(s.message);

  createInstance(validate);
  const uint32_t family = createDevice(push);
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  // Lend the device. The library loads its own function pointers from these
  // handles; it never submits or waits. Lifetimes: the plans go before the
  // evaluator, the evaluator before the device (`destroy` runs this lambda
  // before vkDestroyDevice, pushed earlier), and nothing goes while in use.
  morph::vk::EmbedCreateInfo info{};
  info.instance = instance;
  info.physical_device = gpu;
  info.device = device;
  info.queue_family = family;
  info.get_instance_proc_addr = vkGetInstanceProcAddr;
  info.staged_upload = staged;
  std::unique_ptr<morph::vk::Evaluator> evaluator;
  std::unique_ptr<morph::vk::GpuPlan> plan;
  std::unique_ptr<morph::vk::GpuTopology> topology;  // the triangles, for the normals pass
  destroy.push_back([&] { topology.reset(), plan.reset(), evaluator.reset(); });
  s = morph::vk::Evaluator::create(info, &evaluator);
  if (s) s = evaluator->upload(m.plan(), &plan);  // device-local; no commands
  if (s) s = evaluator->uploadTopology(pair.vertexCount(), pair.triangles, &topology);
  if (!s) die(s.message);

  const Scene scene = createScene(pair);

  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr,
                             VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT, family};
  VkCommandPool pool;
  VK(vkCreateCommandPool(device, &pi, nullptr, &pool));
  destroy.push_back([pool] { vkDestroyCommandPool(device, pool, nullptr); });
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool,
                                 VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  VkCommandBuffer cmd;
  VK(vkAllocateCommandBuffers(device, &ai, &cmd));
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK(vkCreateFence(device, &fi, nullptr, &fence));
  destroy.push_back([fence] { vkDestroyFence(device, fence, nullptr); });
  std::filesystem::create_directories(out);

  for (uint32_t f = 0; f < kFrames; ++f) {
    // Without push descriptors the library takes this frame's descriptor pools
    // (once the frame that last used them has completed: here, every frame waits).
    evaluator->beginFrame();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                   VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK(vkBeginCommandBuffer(cmd, &begin));
    // A discrete GPU's staged copies, until released; nothing on the mapped path.
    evaluator->cmdUpload(cmd, *plan);
    evaluator->cmdUpload(cmd, *topology);
    // The morph at t, then the normals of that shape. Each call records its own
    // barriers: before, on last frame's vertex reads of the buffer it writes;
    // after, so that the draw's vertex fetch (and cmdNormals) reads the result.
    const float t = float(f) / float(kFrames - 1);
    evaluator->cmdEvaluate(cmd, *plan, t, m.evaluation(), scene.positions.buffer, 0);
    evaluator->cmdNormals(cmd, *topology, scene.positions.buffer, 0, scene.normals.buffer, 0);
    // The library records outside render passes (dynamic rendering's too): its
    // calls come before the draw's vkCmdBeginRendering.
    recordDraw(cmd, scene);
    VK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO, nullptr, 0, nullptr, nullptr, 1, &cmd};
    VK(vkQueueSubmit(queue, 1, &submit, fence));
    VK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    VK(vkResetFences(device, 1, &fence));
    plan->releaseStaging();  // the command buffer with the copies has completed
    topology->releaseStaging();
    const std::string png = out + "/frame_" + std::to_string(f) + ".png";
    if (!stbi_write_png(png.c_str(), kWidth, kHeight, 4, scene.readback.mapped, 4 * kWidth))
      die("cannot write " + png);
  }
  std::printf("morph_draw: %u frames of %zu vertices (%s) on '%s' into %s\n", kFrames, pair.vertexCount(),
              m.method().name(), evaluator->deviceName().c_str(), out.c_str());
  VK(vkDeviceWaitIdle(device));
  for (auto it = destroy.rbegin(); it != destroy.rend(); ++it) (*it)();
  if (messages) die(std::to_string(messages) + " validation messages");
  return 0;
}
