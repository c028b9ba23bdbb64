// Exporting a plan as a glTF 2.0 asset (morph/gltf_export.h) with tinygltf's
// writer, and reading the plan back from the `_MORPH_*` attributes. How many
// targets it needs is chosen in gltf_targets.cpp.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "morph/gltf_export.h"
#include "morph/io.h"
#include "detail.h"
#include "gltf_bake.h"
#include "gltf_builder.h"
#include "gltf_quantize.h"
#include "gltf_targets.h"

namespace morph {
namespace {

constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

const char* const kOriginAngle = "_MORPH_ORIGIN_ANGLE";
const char* const kRadiusAxial = "_MORPH_RADIUS_AXIAL";
const char* const kAxis = "_MORPH_AXIS";
const char* const kTarget = "_MORPH_TARGET";

// ---- writing -------------------------------------------------------------

tinygltf::Value number(double x) { return tinygltf::Value(x); }

// The checks exportGltf makes before choosing K: the extension, a consistent
// non-empty plan, triangles with indices in range.
Status checkExport(const Plan& plan, const std::vector<Triangle>& triangles, const std::string& path,
                   const std::string& extension) {
  if (extension != ".gltf" && extension != ".glb")
    return Status::failure(path + ": unknown glTF extension '" + extension + "' (expected .gltf or .glb)");
  const size_t n = plan.vertexCount();
  if (n == 0 || plan.targets.size() != n || plan.axes.size() != n * std::max<size_t>(plan.segments, 1) ||
      plan.records.size() != plan.axes.size())
    return Status::failure(path + ": cannot export an empty or inconsistent plan");
  if (triangles.empty()) return Status::failure(path + ": cannot export a mesh without triangles");
  if (n > UINT32_MAX) return Status::failure(path + ": too many vertices for glTF");
  for (size_t i = 0; i < triangles.size(); ++i) {
    for (uint32_t index : triangles[i]) {
      if (index >= n)
        return Status::failure(path + ": cannot write triangle " + std::to_string(i) + ": index " +
                               std::to_string(index) + " is out of range (" + std::to_string(n) + " vertices)");
    }
  }
  return Status::success();
}

// The `_MORPH_*` attributes: the plan itself, for importGltfPlan.
void writePlanAttributes(const Plan& plan, io_detail::GltfBuilder* b, tinygltf::Primitive* primitive) {
  const size_t n = plan.vertexCount();
  std::vector<glm::vec4> origin(n), radius(n);
  std::vector<uint16_t> axis(2 * n);
  for (size_t i = 0; i < n; ++i) {
    origin[i] = plan.records[i].origin_angle;
    radius[i] = plan.records[i].radius_axial;
    axis[2 * i] = uint16_t(plan.axes[i] & 0xffffu);
    axis[2 * i + 1] = uint16_t(plan.axes[i] >> 16);
  }
  int v = b->view(origin.data(), n * sizeof(glm::vec4), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive->attributes[kOriginAngle] = b->accessor(v, kFloat, n, TINYGLTF_TYPE_VEC4);
  v = b->view(radius.data(), n * sizeof(glm::vec4), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive->attributes[kRadiusAxial] = b->accessor(v, kFloat, n, TINYGLTF_TYPE_VEC4);
  v = b->view(axis.data(), axis.size() * 2, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive->attributes[kAxis] = b->accessor(v, kUnsignedShort, n, TINYGLTF_TYPE_VEC2);
  v = b->view(plan.targets.data(), n * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive->attributes[kTarget] = b->accessor(v, kFloat, n, TINYGLTF_TYPE_VEC3);
}

// The K morph targets (the deltas at t = k/K) and their names; fails on a
// non-finite position.
Status writeTargets(int count, const io_detail::BakedDeltas& deltas, const std::string& path,
                    io_detail::GltfBuilder* b, tinygltf::Primitive* primitive, tinygltf::Value::Array* names) {
  std::vector<glm::vec3> delta;
  for (int k = 1; k <= count; ++k) {
    deltas(k, &delta);
    if (Status s = io_detail::checkFinite(delta, k, count, path); !s) return s;
    primitive->targets.push_back({{"POSITION", b->vectors(delta)}});
    names->push_back(tinygltf::Value(io_detail::bakedTargetName(k, count)));
  }
  return Status::success();
}

// The mesh's extras.morph: how it was made, for readers and importGltfPlan.
tinygltf::Value::Object morphInfo(const Plan& plan, const GltfExportOptions& options, int count,
                                  const GltfExportReport& r) {
  tinygltf::Value::Object info;
  info["method"] = tinygltf::Value(std::string(toString(options.method)));
  info["targets"] = tinygltf::Value(count);
  info["tolerance"] = number(options.tolerance);
  info["chord_error_bound"] = number(r.bound_error);
  info["volume_initial"] = number(plan.report.volume_initial);
  info["volume_target"] = number(plan.report.volume_target);
  info["missing_normals"] = number(double(plan.report.missing_normals));
  if (!plan.report.trials.empty() && plan.report.chosen < plan.report.trials.size()) {
    const Plane& plane = plan.report.chosenTrial().plane;
    info["plane"] = tinygltf::Value(plane.name);
    info["plane_normal"] = tinygltf::Value(
        tinygltf::Value::Array{number(plane.normal.x), number(plane.normal.y), number(plane.normal.z)});
  }
  return info;
}

// The mesh "morph" (the primitive, zero weights, the extras), its node and the
// scene showing it.
void addMeshAndScene(tinygltf::Primitive primitive, int count, tinygltf::Value::Array names,
                     tinygltf::Value::Object info, tinygltf::Model* m) {
  tinygltf::Mesh mesh;
  mesh.name = "morph";
  mesh.primitives.push_back(primitive);
  mesh.weights.assign(size_t(count), 0.0);
  tinygltf::Value::Object extras;
  extras["targetNames"] = tinygltf::Value(names);
  extras["morph"] = tinygltf::Value(info);
  mesh.extras = tinygltf::Value(extras);
  m->meshes.push_back(mesh);

  tinygltf::Node node;
  node.name = "morph";
  node.mesh = 0;
  m->nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  m->scenes.push_back(scene);
  m->defaultScene = 0;
}

// The animation "morph" of node 0's weights (gltf_builder.h).
void addAnimation(int count, float seconds, io_detail::GltfBuilder* b) {
  b->model.animations.push_back(
      io_detail::weightsAnimation("morph", io_detail::bakedWeightsSampler(0, count, count, seconds, b), {0}));
}

}  // namespace

Status io_detail::writeMinimalGltf(const std::vector<glm::vec3>& base, const std::vector<Triangle>& triangles,
                                  const BakedDeltas& deltas, tinygltf::Value::Object info, const Plan* plan,
                                  const GltfExportOptions& options, const std::string& path, GltfExportReport* r) {
  const std::string extension = io_detail::lowerExtension(path);
  const size_t n = base.size();
  const int count = r->targets;
  // A GLB's length is 32-bit; stay well inside it.
  const double estimate = double(n) * 12.0 * (count + 1) + double(triangles.size()) * 12.0 +
                          (plan != nullptr ? double(n) * 48.0 : 0.0) + double(count + 1) * (count + 1) * 4.0;
  if (estimate > double(1u << 31))
    return Status::failure(path + ": too large for one glTF buffer (" + std::to_string(count) +
                           " targets of " + std::to_string(n) + " vertices)");

  io_detail::GltfBuilder b;
  tinygltf::Model& m = b.model;
  m.asset.version = "2.0";
  m.asset.generator = "morph (circular-arc mesh morphing)";
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  io_detail::writeGltfIndices(triangles, n, &b, &primitive);
  if (plan != nullptr) writePlanAttributes(*plan, &b, &primitive);
  tinygltf::Value::Array names;
  std::vector<double> translation, scale;
  if (options.quantize) {
    if (Status s = io_detail::writeQuantizedTargets(base, count, deltas, path, &b, &primitive, &names, &translation,
                                                    &scale, &r->quantization_error);
        !s)
      return s;
    m.extensionsUsed.push_back("KHR_mesh_quantization");
    m.extensionsRequired.push_back("KHR_mesh_quantization");
    info["quantization_error"] = tinygltf::Value(r->quantization_error);
  } else {
    primitive.attributes["POSITION"] = b.vectors(base);
    if (Status s = writeTargets(count, deltas, path, &b, &primitive, &names); !s) return s;
  }
  addMeshAndScene(std::move(primitive), count, std::move(names), std::move(info), &m);
  m.nodes[0].translation = translation;
  m.nodes[0].scale = scale;
  addAnimation(count, options.seconds, &b);
  b.finishBuffer();

  std::string contents;
  if (Status s = io_detail::encodeGltf(&m, extension, path, &contents); !s) return s;
  if (Status s = writeFileAtomic(path, contents); !s) return s;
  r->bytes = contents.size();
  return Status::success();
}

Status exportGltf(const Plan& plan, const std::vector<Triangle>& triangles, const GltfExportOptions& options,
                  const std::string& path, GltfExportReport* report) {
  const std::string extension = io_detail::lowerExtension(path);
  if (Status s = checkExport(plan, triangles, path, extension); !s) return s;
  if (options.plan_attributes && plan.segments > 1)
    return Status::failure(path + ": the plan attributes hold one record per vertex, a keyed plan has " +
                           std::to_string(plan.segments) + " (bake it without them)");
  const size_t n = plan.vertexCount();
  GltfExportReport r;
  if (Status s = chooseGltfTargetCount(plan, options, &r); !s) return Status::failure(path + ": " + s.message);
  std::vector<glm::vec3> base(n);
  for (size_t i = 0; i < n; ++i) base[i] = glm::vec3(plan.records[i].origin_angle);
  const io_detail::BakedDeltas deltas = [&](int k, std::vector<glm::vec3>* delta) {
    io_detail::gltfTargetDeltas(plan, k, r.targets, options.method, delta);
  };
  if (Status s = io_detail::writeMinimalGltf(base, triangles, deltas, morphInfo(plan, options, r.targets, r),
                                             options.plan_attributes ? &plan : nullptr, options, path, &r);
      !s)
    return s;
  if (report != nullptr) *report = r;
  return Status::success();
}

namespace {

// ---- reading the plan back -------------------------------------------------

// The bytes of a dense accessor of exactly this component type and type, every
// offset checked. `what` names it in messages.
Status denseAccessor(const std::string& path, const tinygltf::Model& model, int index, int component_type,
                     int type, size_t components, size_t component_size, const std::string& what,
                     std::vector<unsigned char>* out, size_t* count) {
  const auto bad = [&](const std::string& why) {
    return Status::failure(path + ": " + what + " (accessor " + std::to_string(index) + ") " + why);
  };
  if (index < 0 || size_t(index) >= model.accessors.size()) return bad("does not exist");
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  if (a.componentType != component_type || a.type != type || a.normalized) return bad("has the wrong type");
  if (a.sparse.isSparse) return bad("is sparse");
  if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size()) return bad("has no bufferView");
  const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
  if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size()) return bad("has no buffer");
  const std::vector<unsigned char>& buffer = model.buffers[size_t(v.buffer)].data;
  const size_t element = components * component_size;
  const size_t stride = v.byteStride == 0 ? element : v.byteStride;
  if (stride < element) return bad("has a byteStride below its element size");
  if (v.byteOffset > buffer.size() || v.byteLength > buffer.size() - v.byteOffset)
    return bad("has a bufferView outside its buffer");
  if (a.count > 0) {
    if (a.byteOffset > v.byteLength || element > v.byteLength - a.byteOffset ||
        (a.count - 1) > (v.byteLength - a.byteOffset - element) / stride)
      return bad("reads past the end of its bufferView");
  }
  out->resize(a.count * element);
  const unsigned char* base = buffer.data() + v.byteOffset + a.byteOffset;
  for (size_t e = 0; e < a.count; ++e) std::memcpy(out->data() + e * element, base + e * stride, element);
  *count = a.count;
  return Status::success();
}

Status importPlan(const std::string& path, Plan* out) {
  tinygltf::Model model;
  if (Status s = io_detail::loadGltfModel(path, &model); !s) return s;
  const tinygltf::Mesh* mesh = nullptr;
  for (const tinygltf::Mesh& candidate : model.meshes) {
    if (!candidate.primitives.empty() && candidate.primitives.front().attributes.count(kOriginAngle)) {
      mesh = &candidate;
      break;
    }
  }
  if (mesh == nullptr) return Status::failure(path + ": no mesh has the plan attributes (" + kOriginAngle + ")");
  const auto& attributes = mesh->primitives.front().attributes;
  for (const char* name : {kRadiusAxial, kAxis, kTarget})
    if (!attributes.count(name)) return Status::failure(path + ": the plan attribute " + name + " is missing");

  std::vector<unsigned char> origin, radius, axis, target;
  size_t n = 0, n_radius = 0, n_axis = 0, n_target = 0;
  if (Status s = denseAccessor(path, model, attributes.at(kOriginAngle), kFloat, TINYGLTF_TYPE_VEC4, 4, 4,
                               kOriginAngle, &origin, &n);
      !s)
    return s;
  if (Status s = denseAccessor(path, model, attributes.at(kRadiusAxial), kFloat, TINYGLTF_TYPE_VEC4, 4, 4,
                               kRadiusAxial, &radius, &n_radius);
      !s)
    return s;
  if (Status s = denseAccessor(path, model, attributes.at(kAxis), kUnsignedShort, TINYGLTF_TYPE_VEC2, 2, 2, kAxis,
                               &axis, &n_axis);
      !s)
    return s;
  if (Status s = denseAccessor(path, model, attributes.at(kTarget), kFloat, TINYGLTF_TYPE_VEC3, 3, 4, kTarget,
                               &target, &n_target);
      !s)
    return s;
  if (n == 0 || n_radius != n || n_axis != n || n_target != n)
    return Status::failure(path + ": the plan attributes have different counts (" + std::to_string(n) + ", " +
                           std::to_string(n_radius) + ", " + std::to_string(n_axis) + ", " +
                           std::to_string(n_target) + ")");

  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets.resize(n);
  // Little-endian on every platform glTF names; so is this build's float layout.
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(&plan.records[i].origin_angle, origin.data() + 16 * i, 16);
    std::memcpy(&plan.records[i].radius_axial, radius.data() + 16 * i, 16);
    std::memcpy(&plan.targets[i], target.data() + 12 * i, 12);
    const uint32_t lo = uint32_t(axis[4 * i]) | uint32_t(axis[4 * i + 1]) << 8;
    const uint32_t hi = uint32_t(axis[4 * i + 2]) | uint32_t(axis[4 * i + 3]) << 8;
    plan.axes[i] = lo | hi << 16;
  }

  PlaneTrial trial;
  trial.plane.name = "unknown";
  trial.plane.normal = glm::dvec3(0.0);
  if (mesh->extras.IsObject() && mesh->extras.Has("morph")) {
    const tinygltf::Value& info = mesh->extras.Get("morph");
    const auto numberAt = [&](const char* key, double* value) {
      if (info.IsObject() && info.Has(key) && info.Get(key).IsNumber()) *value = info.Get(key).GetNumberAsDouble();
    };
    numberAt("volume_initial", &plan.report.volume_initial);
    numberAt("volume_target", &plan.report.volume_target);
    double missing = 0.0;
    numberAt("missing_normals", &missing);
    plan.report.missing_normals = missing > 0.0 ? size_t(missing) : 0;
    if (info.IsObject() && info.Has("plane") && info.Get("plane").IsString())
      trial.plane.name = info.Get("plane").Get<std::string>();
    if (info.IsObject() && info.Has("plane_normal")) {
      const tinygltf::Value& normal = info.Get("plane_normal");
      if (normal.IsArray() && normal.ArrayLen() == 3) {
        for (int c = 0; c < 3; ++c)
          if (normal.Get(c).IsNumber()) trial.plane.normal[c] = normal.Get(c).GetNumberAsDouble();
      }
    }
  }
  plan.report.trials.push_back(trial);
  plan.report.chosen = 0;
  *out = std::move(plan);
  return Status::success();
}

}  // namespace

Status importGltfPlan(const std::string& path, Plan* out) {
  return io_detail::guarded(path, "the glTF file", [&] { return importPlan(path, out); });
}

}  // namespace morph
