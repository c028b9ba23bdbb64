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

#include "draw_frag.h"  // kDrawVert, kDrawFrag: SPIR-V compiled from draw.vert, draw.frag at build time
#include "draw_vert.h"

#include <filesystem>
#include <memory>

#include "morph/io.h"
#include "morph/morph.h"
#include "morph/vk/embed.h"

namespace {

constexpr uint32_t kFrames = 4;  // at t = 0, 1/3, 2/3, 1

// What the draw uses, made once in main.
struct Scene {
  Target target;  // renderer.h: colour + depth attachments and the picture's readback
  VkPipelineLayout layout;
  VkPipeline pipeline;
  glm::mat4 view_proj;
  Buffer positions, normals, indices;
  uint32_t index_count;
};

// The host's part of the frame, after morph's: draw the morphed mesh, copy the
// picture to the readback buffer.
void recordDraw(VkCommandBuffer cmd, const Scene& s) {
  beginDraw(cmd, s.target);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipeline);
  vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof s.view_proj, &s.view_proj);
  const VkBuffer vertex_buffers[2] = {s.positions.buffer, s.normals.buffer};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, vertex_buffers, offsets);
  vkCmdBindIndexBuffer(cmd, s.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, s.index_count, 1, 0, 0, 0);
  endDraw(cmd, s.target);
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
  scene.target = createTarget();
  const VkPushConstantRange camera_range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO, nullptr, 0, 0, nullptr, 1,
                                &camera_range};
  VK(vkCreatePipelineLayout(device, &li, nullptr, &scene.layout));
  destroy.push_back([layout = scene.layout] { vkDestroyPipelineLayout(device, layout, nullptr); });
  // Positions and normals as vertex attributes 0 and 1: morph's vec4 outputs, one binding each.
  const VkVertexInputBindingDescription bindings[2] = {{0, 16, VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {1, 16, VK_VERTEX_INPUT_RATE_VERTEX}};
  const VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                                                           {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 0}};
  const VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO, nullptr,
                                                   0, 2, bindings, 2, attributes};
  scene.pipeline = createPipeline(scene.layout, {kDrawVert, sizeof kDrawVert}, {kDrawFrag, sizeof kDrawFrag}, input);
  glm::vec3 lo(1e30f), hi(-1e30f);  // every frame of the morph fits
  for (const std::vector<glm::vec3>* shape : {&pair.from, &pair.to})
    for (const glm::vec3& p : *shape) lo = glm::min(lo, p), hi = glm::max(hi, p);
  scene.view_proj = camera(lo, hi);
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

  const Frame frame = createFrame(family);  // one command buffer and its fence, re-recorded each frame
  const VkCommandBuffer cmd = frame.cmd;
  std::filesystem::create_directories(out);

  for (uint32_t f = 0; f < kFrames; ++f) {
    // Without push descriptors the library takes this frame's descriptor pools
    // (once the frame that last used them has completed: here, every frame waits).
    evaluator->beginFrame();
    beginCommands(frame);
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
    submitAndWait(queue, frame);
    plan->releaseStaging();  // the command buffer with the copies has completed
    topology->releaseStaging();
    writePng(scene.target, out + "/frame_" + std::to_string(f) + ".png");
  }
  std::printf("morph_draw: %u frames of %zu vertices (%s) on '%s' into %s\n", kFrames, pair.vertexCount(),
              m.method().name(), evaluator->deviceName().c_str(), out.c_str());
  VK(vkDeviceWaitIdle(device));
  for (auto it = destroy.rbegin(); it != destroy.rend(); ++it) (*it)();
  if (messages) die(std::to_string(messages) + " validation messages");
  return 0;
}
