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
#include <sstream>
#include <string>
#include <vector>

#include "morph/gltf_export.h"
#include "morph/io.h"
#include "detail.h"
#include "gltf_targets.h"

namespace morph {
namespace {

constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

const char* const kOriginAngle = "_MORPH_ORIGIN_ANGLE";
const char* const kRadiusAxial = "_MORPH_RADIUS_AXIAL";
const char* const kAxis = "_MORPH_AXIS";
const char* const kTarget = "_MORPH_TARGET";

// ---- writing -------------------------------------------------------------

struct Builder {
  tinygltf::Model model;
  std::vector<unsigned char> bytes;

  // Appends `size` bytes as a new bufferView, 4-byte aligned; returns its index.
  int view(const void* data, size_t size, int target) {
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
    model.bufferViews.push_back(v);
    return int(model.bufferViews.size() - 1);
  }

  int accessor(int view_index, int component_type, size_t count, int type, std::vector<double> min = {},
               std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view_index;
    a.byteOffset = 0;
    a.componentType = component_type;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }

  // A VEC3 float vertex attribute with its min/max.
  int positions(const std::vector<glm::vec3>& values) {
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -lo[0]);
    for (const glm::vec3& p : values) {
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], double(p[c]));
        hi[c] = std::max(hi[c], double(p[c]));
      }
    }
    const int v = view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    return accessor(v, kFloat, values.size(), TINYGLTF_TYPE_VEC3, lo, hi);
  }
};

std::string targetName(int k, int count) {
  char name[32];
  std::snprintf(name, sizeof name, "t=%g", double(k) / double(count));
  return name;
}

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

// The triangles as 16-bit indices below 65535 vertices, else 32-bit.
void writeIndices(const std::vector<Triangle>& triangles, size_t n, Builder* b, tinygltf::Primitive* primitive) {
  if (n < 65535) {  // 65535 is the primitive-restart value: keep it out of 16-bit indices
    std::vector<uint16_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (uint32_t i : t) indices.push_back(uint16_t(i));
    const int v = b->view(indices.data(), indices.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive->indices = b->accessor(v, kUnsignedShort, indices.size(), TINYGLTF_TYPE_SCALAR);
  } else {
    std::vector<uint32_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (uint32_t i : t) indices.push_back(i);
    const int v = b->view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive->indices = b->accessor(v, kUnsignedInt, indices.size(), TINYGLTF_TYPE_SCALAR);
  }
}

// The `_MORPH_*` attributes: the plan itself, for importGltfPlan.
void writePlanAttributes(const Plan& plan, Builder* b, tinygltf::Primitive* primitive) {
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
Status writeTargets(const Plan& plan, int count, Evaluation method, const std::string& path, Builder* b,
                    tinygltf::Primitive* primitive, tinygltf::Value::Array* names) {
  const size_t n = plan.vertexCount();
  std::vector<glm::vec3> delta;
  for (int k = 1; k <= count; ++k) {
    io_detail::gltfTargetDeltas(plan, k, count, method, &delta);
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3& d = delta[i];
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
        return Status::failure(path + ": vertex " + std::to_string(i) + " has a non-finite position at " +
                               targetName(k, count));
    }
    primitive->targets.push_back({{"POSITION", b->positions(delta)}});
    names->push_back(tinygltf::Value(targetName(k, count)));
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

// The animation: keyframe j at seconds·j/K with weight 1 on target j alone.
void addAnimation(int count, float seconds, Builder* b) {
  std::vector<float> times(size_t(count) + 1), weights(size_t(count + 1) * size_t(count), 0.0f);
  for (int j = 0; j <= count; ++j) {
    times[size_t(j)] = j == count ? seconds : float(double(seconds) * j / count);
    if (j > 0) weights[size_t(j) * size_t(count) + size_t(j - 1)] = 1.0f;
  }
  const int input_view = b->view(times.data(), times.size() * 4, 0);
  const int input = b->accessor(input_view, kFloat, times.size(), TINYGLTF_TYPE_SCALAR, {0.0}, {double(seconds)});
  const int output_view = b->view(weights.data(), weights.size() * 4, 0);
  const int output = b->accessor(output_view, kFloat, weights.size(), TINYGLTF_TYPE_SCALAR);
  tinygltf::Animation animation;
  animation.name = "morph";
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  animation.channels.push_back(channel);
  b->model.animations.push_back(animation);
}

// The model as .gltf (pretty JSON) or .glb text, into *contents.
Status encode(tinygltf::Model* m, const std::string& extension, const std::string& path, std::string* contents) {
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  bool written = false;
  try {
    written = writer.WriteGltfSceneToStream(m, stream, /*prettyPrint=*/extension == ".gltf",
                                            /*writeBinary=*/extension == ".glb");
  } catch (const std::exception& e) {
    return Status::failure(path + ": cannot encode glTF (" + std::string(e.what()) + ")");
  }
  if (!written || !stream) return Status::failure(path + ": cannot encode glTF");
  *contents = stream.str();
  return Status::success();
}

}  // namespace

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
  const int count = r.targets;
  // A GLB's length is 32-bit; stay well inside it.
  const double estimate = double(n) * 12.0 * (count + 1) + double(triangles.size()) * 12.0 +
                          (options.plan_attributes ? double(n) * 48.0 : 0.0) + double(count + 1) * (count + 1) * 4.0;
  if (estimate > double(1u << 31))
    return Status::failure(path + ": too large for one glTF buffer (" + std::to_string(count) +
                           " targets of " + std::to_string(n) + " vertices)");

  Builder b;
  tinygltf::Model& m = b.model;
  m.asset.version = "2.0";
  m.asset.generator = "morph (circular-arc mesh morphing)";
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  writeIndices(triangles, n, &b, &primitive);
  std::vector<glm::vec3> base(n);
  for (size_t i = 0; i < n; ++i) base[i] = glm::vec3(plan.records[i].origin_angle);
  primitive.attributes["POSITION"] = b.positions(base);
  if (options.plan_attributes) writePlanAttributes(plan, &b, &primitive);
  tinygltf::Value::Array names;
  if (Status s = writeTargets(plan, count, options.method, path, &b, &primitive, &names); !s) return s;
  addMeshAndScene(std::move(primitive), count, std::move(names), morphInfo(plan, options, count, r), &m);
  addAnimation(count, options.seconds, &b);
  while (b.bytes.size() % 4 != 0) b.bytes.push_back(0);
  tinygltf::Buffer buffer;
  buffer.data = std::move(b.bytes);
  m.buffers.push_back(std::move(buffer));

  std::string contents;
  if (Status s = encode(&m, extension, path, &contents); !s) return s;
  if (Status s = writeFileAtomic(path, contents); !s) return s;
  r.bytes = contents.size();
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
