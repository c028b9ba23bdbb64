// tools/pictures/raster.cpp — the offscreen surface renderer of `morph render`.
#include "raster.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "morph/vk/context.h"
#include "raster_interface.h"
#include "shaders/raster_frag.h"
#include "shaders/raster_vert.h"

namespace morph::tools {
namespace {

constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_UNORM;

}  // namespace

struct Rasteriser::Impl {
  vk::Context* context = nullptr;
  VkDevice device = VK_NULL_HANDLE;
  int width = 0, height = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;

  struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
  };
  Image colour, depth, resolve;  // resolve: only when multisampled
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkShaderModule vert = VK_NULL_HANDLE, frag = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  vk::HostBuffer readback;

  ~Impl() {
    if (!device) return;
    vkDeviceWaitIdle(device);
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
    if (layout) vkDestroyPipelineLayout(device, layout, nullptr);
    if (vert) vkDestroyShaderModule(device, vert, nullptr);
    if (frag) vkDestroyShaderModule(device, frag, nullptr);
    if (framebuffer) vkDestroyFramebuffer(device, framebuffer, nullptr);
    if (render_pass) vkDestroyRenderPass(device, render_pass, nullptr);
    for (Image* im : {&colour, &depth, &resolve}) destroyImage(im);
    context->destroyHostBuffer(&readback);
  }

  void destroyImage(Image* im) {
    if (im->view) vkDestroyImageView(device, im->view, nullptr);
    if (im->image) vkDestroyImage(device, im->image, nullptr);
    if (im->memory) vkFreeMemory(device, im->memory, nullptr);
    *im = Image{};
  }

  Status fail(const std::string& what, VkResult r) const {
    return Status::failure(context->deviceName() + ": cannot " + what + " (VkResult " + std::to_string(int(r)) + ")");
  }

  Status createImage(VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits count, VkImageAspectFlags aspect,
                     Image* out) {
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = format;
    ci.extent = {uint32_t(width), uint32_t(height), 1};
    ci.mipLevels = 1;
    ci.arrayLayers = 1;
    ci.samples = count;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = usage;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (VkResult r = vkCreateImage(device, &ci, nullptr, &out->image); r != VK_SUCCESS) return fail("create an image", r);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, out->image, &req);
    // Device-local memory if an allowed type has it, else any allowed type.
    if (Status s = vk::allocateMemory(context->resources(), req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "an image",
                                      &out->memory);
        !s)
      return s;
    vkBindImageMemory(device, out->image, out->memory, 0);
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = out->image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, 1, 0, 1};
    if (VkResult r = vkCreateImageView(device, &vi, nullptr, &out->view); r != VK_SUCCESS)
      return fail("create an image view", r);
    return Status::success();
  }

  Status createRenderPass() {
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    VkAttachmentDescription att[3]{};
    // 0: colour (multisampled, or the image read back), 1: depth, 2: resolve.
    att[0].format = kColourFormat;
    att[0].samples = samples;
    att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[0].storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    att[0].finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    att[1] = att[0];
    att[1].format = depth_format;
    att[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    att[2] = att[0];
    att[2].samples = VK_SAMPLE_COUNT_1_BIT;
    att[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference colour_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkAttachmentReference resolve_ref{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = 1;
    sub.pColorAttachments = &colour_ref;
    sub.pResolveAttachments = msaa ? &resolve_ref : nullptr;
    sub.pDepthStencilAttachment = &depth_ref;
    VkSubpassDependency deps[2]{};
    // In: an earlier render()'s copy and attachment writes finish before this
    // one clears and writes the attachments again.
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                           VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                           VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                            VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                            VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    // Out: the colour writes and the resolve finish before the copy reads the image.
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rp.attachmentCount = msaa ? 3 : 2;
    rp.pAttachments = att;
    rp.subpassCount = 1;
    rp.pSubpasses = &sub;
    rp.dependencyCount = 2;
    rp.pDependencies = deps;
    if (VkResult r = vkCreateRenderPass(device, &rp, nullptr, &render_pass); r != VK_SUCCESS)
      return fail("create a render pass", r);
    VkImageView views[3] = {colour.view, depth.view, resolve.view};
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = render_pass;
    fb.attachmentCount = rp.attachmentCount;
    fb.pAttachments = views;
    fb.width = uint32_t(width);
    fb.height = uint32_t(height);
    fb.layers = 1;
    if (VkResult r = vkCreateFramebuffer(device, &fb, nullptr, &framebuffer); r != VK_SUCCESS)
      return fail("create a framebuffer", r);
    return Status::success();
  }

  Status createPipeline() {
    VkShaderModuleCreateInfo sm{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    sm.codeSize = sizeof kRasterVert;
    sm.pCode = kRasterVert;
    if (VkResult r = vkCreateShaderModule(device, &sm, nullptr, &vert); r != VK_SUCCESS)
      return fail("create the vertex shader", r);
    sm.codeSize = sizeof kRasterFrag;
    sm.pCode = kRasterFrag;
    if (VkResult r = vkCreateShaderModule(device, &sm, nullptr, &frag); r != VK_SUCCESS)
      return fail("create the fragment shader", r);
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(RasterPush)};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &push;
    if (VkResult r = vkCreatePipelineLayout(device, &pl, nullptr, &layout); r != VK_SUCCESS)
      return fail("create a pipeline layout", r);

    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vert;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = frag;
    stages[1].pName = "main";
    VkVertexInputBindingDescription binding{0, MORPH_RASTER_VERTEX_STRIDE, VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attrs[2] = {
        {MORPH_RASTER_LOCATION_POSITION, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
        {MORPH_RASTER_LOCATION_NORMAL, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16}};
    VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vi.vertexBindingDescriptionCount = 1;
    vi.pVertexBindingDescriptions = &binding;
    vi.vertexAttributeDescriptionCount = 2;
    vi.pVertexAttributeDescriptions = attrs;
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = 1;
    vp.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;  // two-sided: open surfaces show their backs
    rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = samples;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = VK_TRUE;
    ds.depthWriteEnable = VK_TRUE;
    ds.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    VkPipelineColorBlendAttachmentState blend{};
    blend.blendEnable = VK_TRUE;  // source-over; opacity 1 replaces
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
    blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                           VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cb.attachmentCount = 1;
    cb.pAttachments = &blend;
    const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dy.dynamicStateCount = 2;
    dy.pDynamicStates = dynamic;
    VkGraphicsPipelineCreateInfo gp{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    gp.stageCount = 2;
    gp.pStages = stages;
    gp.pVertexInputState = &vi;
    gp.pInputAssemblyState = &ia;
    gp.pViewportState = &vp;
    gp.pRasterizationState = &rs;
    gp.pMultisampleState = &ms;
    gp.pDepthStencilState = &ds;
    gp.pColorBlendState = &cb;
    gp.pDynamicState = &dy;
    gp.layout = layout;
    gp.renderPass = render_pass;
    if (VkResult r = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &gp, nullptr, &pipeline); r != VK_SUCCESS)
      return fail("create the surface pipeline", r);
    return Status::success();
  }

  // The steps of render(), defined below it.
  struct Buffers;  // the host-visible vertex and index buffers of one render()
  Status checkDraws(const std::vector<uint32_t>& indices, const std::vector<RasterMesh>& meshes,
                    const std::vector<RasterDraw>& draws, std::vector<VkDeviceSize>* offsets,
                    VkDeviceSize* vertex_bytes) const;
  void clearReadback(const std::array<float, 3>& background);
  void recordRun(VkCommandBuffer cmd, const std::vector<RasterDraw>& draws, size_t first, size_t end,
                 const Buffers& buffers, const VkClearValue* clears) const;
};

Status Rasteriser::create(vk::Context& context, int width, int height, std::unique_ptr<Rasteriser>* out) {
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  if (width < 1 || height < 1 || uint32_t(width) > limits.maxImageDimension2D ||
      uint32_t(height) > limits.maxImageDimension2D)
    return Status::failure(context.deviceName() + ": a " + std::to_string(width) + "x" + std::to_string(height) +
                           " image is beyond the device's limit of " + std::to_string(limits.maxImageDimension2D));
  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &families, nullptr);
  std::vector<VkQueueFamilyProperties> fp(families);
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &families, fp.data());
  if (context.queueFamily() >= families || !(fp[context.queueFamily()].queueFlags & VK_QUEUE_GRAPHICS_BIT))
    return Status::failure(context.deviceName() + ": the context's queue cannot draw (no graphics)");

  std::unique_ptr<Rasteriser> r(new Rasteriser());
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  m.context = &context;
  m.device = context.device();
  m.width = width;
  m.height = height;
  for (VkFormat f : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), f, &p);
    if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
      m.depth_format = f;
      break;
    }
  }
  if (m.depth_format == VK_FORMAT_UNDEFINED)
    return Status::failure(context.deviceName() + ": no depth attachment format");
  const VkSampleCountFlags both = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
  m.samples = (both & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  const bool msaa = m.samples != VK_SAMPLE_COUNT_1_BIT;

  if (Status s = m.createImage(kColourFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (msaa ? 0 : VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                               m.samples, VK_IMAGE_ASPECT_COLOR_BIT, &m.colour);
      !s)
    return s;
  if (Status s = m.createImage(m.depth_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, m.samples,
                               VK_IMAGE_ASPECT_DEPTH_BIT, &m.depth);
      !s)
    return s;
  if (msaa) {
    if (Status s = m.createImage(kColourFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, &m.resolve);
        !s)
      return s;
  }
  if (Status s = m.createRenderPass(); !s) return s;
  if (Status s = m.createPipeline(); !s) return s;
  if (Status s = context.createHostBuffer(VkDeviceSize(width) * height * 4, &m.readback); !s) return s;
  *out = std::move(r);
  return Status::success();
}

Rasteriser::~Rasteriser() = default;
int Rasteriser::width() const { return impl_->width; }
int Rasteriser::height() const { return impl_->height; }
int Rasteriser::samples() const { return int(impl_->samples); }

/// Host-visible: written by render(), read by the draws after the
/// submission; released when render() returns.
struct Rasteriser::Impl::Buffers {
  vk::Context& context;
  vk::HostBuffer vertices, indices;
  std::vector<VkDeviceSize> offsets;  // of each mesh in `vertices`
  uint32_t index_count = 0;
  bool indexed = false;  // any indices
  ~Buffers() {
    context.destroyHostBuffer(&vertices);
    context.destroyHostBuffer(&indices);
  }
};

namespace {

/// Every mesh's positions and normals (8 floats per vertex) at its offset,
/// and the indices.
void uploadMeshes(const std::vector<uint32_t>& indices, const std::vector<RasterMesh>& meshes,
                  const std::vector<VkDeviceSize>& offsets, vk::HostBuffer* vertices, vk::HostBuffer* index_buffer) {
  for (size_t k = 0; k < meshes.size(); ++k) {
    float* f = reinterpret_cast<float*>(static_cast<char*>(vertices->mapped) + offsets[k]);
    const RasterMesh& mesh = meshes[k];
    for (size_t i = 0; i < mesh.positions.size(); ++i, f += 8) {
      const glm::vec3 &p = mesh.positions[i], &n = mesh.normals[i];
      const float value = mesh.values.empty() ? 0.0f : 1.0f + std::clamp(mesh.values[i], 0.0f, 1.0f);
      const float v[8] = {p.x, p.y, p.z, 1.0f, n.x, n.y, n.z, value};
      std::memcpy(f, v, sizeof v);
    }
  }
  if (!indices.empty()) std::memcpy(index_buffer->mapped, indices.data(), indices.size() * 4);
}

/// The end of the run of draws with the same rectangle as draws[first].
size_t runEnd(const std::vector<RasterDraw>& draws, size_t first) {
  const RasterDraw& head = draws[first];
  size_t end = first + 1;
  while (end < draws.size() && draws[end].x == head.x && draws[end].y == head.y &&
         draws[end].width == head.width && draws[end].height == head.height)
    ++end;
  return end;
}

}  // namespace

Status Rasteriser::render(const std::vector<uint32_t>& indices, const std::vector<RasterMesh>& meshes,
                          const std::vector<RasterDraw>& draws, const std::array<float, 3>& background,
                          std::vector<uint8_t>* rgba) {
  Impl& m = *impl_;
  Impl::Buffers buffers{*m.context};
  VkDeviceSize vertex_bytes = 0;
  if (Status s = m.checkDraws(indices, meshes, draws, &buffers.offsets, &vertex_bytes); !s) return s;
  if (Status s = m.context->createHostBuffer(vertex_bytes, &buffers.vertices); !s) return s;
  if (Status s = m.context->createHostBuffer(indices.size() * 4, &buffers.indices); !s) return s;
  buffers.index_count = uint32_t(indices.size());
  buffers.indexed = !indices.empty();
  uploadMeshes(indices, meshes, buffers.offsets, &buffers.vertices, &buffers.indices);
  m.clearReadback(background);
  const Status submitted = m.context->submitAndWait([&](VkCommandBuffer cmd) {
    VkClearValue clears[3]{};
    clears[0].color = {{background[0], background[1], background[2], 0.0f}};
    clears[1].depthStencil = {1.0f, 0};
    for (size_t first = 0; first < draws.size();) {
      const size_t end = runEnd(draws, first);
      m.recordRun(cmd, draws, first, end, buffers, clears);
      first = end;
    }
  });
  if (!submitted) return submitted;
  const size_t bytes = size_t(m.width) * m.height * 4;
  rgba->resize(bytes);
  std::memcpy(rgba->data(), m.readback.mapped, bytes);
  return Status::success();
}

/// render()'s checks of its arguments; the offset of each mesh in the vertex
/// buffer and its size.
Status Rasteriser::Impl::checkDraws(const std::vector<uint32_t>& indices, const std::vector<RasterMesh>& meshes,
                                    const std::vector<RasterDraw>& draws, std::vector<VkDeviceSize>* offsets,
                                    VkDeviceSize* vertex_bytes) const {
  if (indices.size() % 3 != 0) return Status::failure("raster: the index count is not a multiple of 3");
  uint32_t max_index = 0;
  for (uint32_t i : indices) max_index = std::max(max_index, i);
  offsets->assign(meshes.size(), 0);
  *vertex_bytes = 0;
  for (size_t k = 0; k < meshes.size(); ++k) {
    const RasterMesh& mesh = meshes[k];
    if (mesh.normals.size() != mesh.positions.size())
      return Status::failure("raster: mesh " + std::to_string(k) + " has " + std::to_string(mesh.positions.size()) +
                             " positions but " + std::to_string(mesh.normals.size()) + " normals");
    if (!mesh.values.empty() && mesh.values.size() != mesh.positions.size())
      return Status::failure("raster: mesh " + std::to_string(k) + " has " + std::to_string(mesh.positions.size()) +
                             " positions but " + std::to_string(mesh.values.size()) + " values");
    if (!indices.empty() && max_index >= mesh.positions.size())
      return Status::failure("raster: index " + std::to_string(max_index) + " is beyond mesh " + std::to_string(k) +
                             "'s " + std::to_string(mesh.positions.size()) + " vertices");
    (*offsets)[k] = *vertex_bytes;
    *vertex_bytes += VkDeviceSize(mesh.positions.size()) * MORPH_RASTER_VERTEX_STRIDE;
  }
  for (const RasterDraw& d : draws) {
    if (d.mesh >= meshes.size()) return Status::failure("raster: a draw names mesh " + std::to_string(d.mesh));
    if (d.width < 1 || d.height < 1 || d.x < 0 || d.y < 0 || d.x + d.width > width || d.y + d.height > height)
      return Status::failure("raster: a viewport lies outside the image");
  }
  return Status::success();
}

/// Pixels outside every viewport stay background, alpha 0; the GPU copies
/// each pass into its rectangle of the readback buffer.
void Rasteriser::Impl::clearReadback(const std::array<float, 3>& background) {
  uint8_t bg[4];
  for (int c = 0; c < 3; ++c) bg[c] = uint8_t(std::lround(std::clamp(background[c], 0.0f, 1.0f) * 255.0f));
  bg[3] = 0;
  uint8_t* p = static_cast<uint8_t*>(readback.mapped);
  for (size_t i = 0; i < size_t(width) * height; ++i) std::memcpy(p + 4 * i, bg, 4);
}

/// One render pass per run of draws [first, end) with the same rectangle,
/// drawn at the attachments' origin and copied into place: the same draws
/// give the same pixels wherever their rectangle lies (a float viewport
/// offset would round the vertices differently from one place to another).
void Rasteriser::Impl::recordRun(VkCommandBuffer cmd, const std::vector<RasterDraw>& draws, size_t first, size_t end,
                                 const Buffers& buffers, const VkClearValue* clears) const {
  const RasterDraw& head = draws[first];
  const bool indexed = buffers.indexed;
  const VkExtent2D extent{uint32_t(head.width), uint32_t(head.height)};
  VkRenderPassBeginInfo rb{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rb.renderPass = render_pass;
  rb.framebuffer = framebuffer;
  rb.renderArea = {{0, 0}, extent};
  rb.clearValueCount = 2;
  rb.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  if (indexed) vkCmdBindIndexBuffer(cmd, buffers.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  for (size_t i = first; i < end; ++i) {
    const RasterDraw& d = draws[i];
    if (d.clear_depth && i > first) {  // the pass starts with depth cleared
      VkClearAttachment clear{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
      clear.clearValue.depthStencil = {1.0f, 0};
      const VkClearRect rect{scissor, 0, 1};
      vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
    }
    if (!indexed) continue;
    RasterPush push{};
    std::memcpy(push.view_proj, &d.view_proj[0][0], sizeof push.view_proj);
    std::memcpy(push.colour, d.colour.data(), sizeof push.colour);
    push.light[0] = d.light.x, push.light[1] = d.light.y, push.light[2] = d.light.z, push.light[3] = d.ambient;
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    const VkDeviceSize offset = buffers.offsets[d.mesh];
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffers.vertices.buffer, &offset);
    vkCmdDrawIndexed(cmd, buffers.index_count, 1, 0, 0, 0);
  }
  vkCmdEndRenderPass(cmd);
  VkBufferImageCopy copy{};
  copy.bufferOffset = (VkDeviceSize(head.y) * width + head.x) * 4;
  copy.bufferRowLength = uint32_t(width);
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, samples != VK_SAMPLE_COUNT_1_BIT ? resolve.image : colour.image,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &copy);
  // Copies into the same buffer, one after the other (their rows interleave).
  VkMemoryBarrier after_copy{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  after_copy.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  after_copy.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &after_copy, 0, nullptr, 0, nullptr);
}

}  // namespace morph::tools
