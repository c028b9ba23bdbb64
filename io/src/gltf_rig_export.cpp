// A rig and its weights as a glTF asset (morph/gltf_rig.h): each rig target's
// arcs baked as in-between targets (sparse accessors), the weights as an
// animation; and the rig structure it records, for the readers.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "morph/gltf_export.h"
#include "morph/gltf_rig.h"
#include "morph/io.h"
#include "detail.h"
#include "gltf_builder.h"
#include "gltf_rig_layout.h"

namespace morph {
namespace {

using io_detail::GltfBuilder;

// A delta d with fl(base + d) == target where one is near fl(target − base);
// *exact says whether it was found.
float exactDelta(float base, float target, bool* exact) {
  const float d0 = target - base;
  float d = d0;
  for (int step = 0; step < 4 && base + d != target; ++step) {
    d = std::nextafter(d, base + d < target ? std::numeric_limits<float>::infinity()
                                             : -std::numeric_limits<float>::infinity());
  }
  *exact = base + d == target;
  return *exact ? d : d0;
}

double diagonalOf(const Rig& rig) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::vec3& p : rig.neutral) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
  for (const RigTarget& t : rig.targets)
    for (const glm::vec3& p : t.targets) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
  return rig.neutral.empty() ? 0.0 : glm::length(hi - lo);
}

// The target's own plan (its moved vertices only) and the K that meets
// tolerance_abs for it; 1 for a linear rig or a target that moves nothing.
Status inbetweenCount(const Rig& rig, const RigTarget& t, const GltfRigExportOptions& o, double tolerance_abs,
                      GltfExportReport* r) {
  *r = GltfExportReport{};
  r->targets = r->targets_needed = 1;
  if (t.vertices.empty() || rig.method == Evaluation::Linear) return Status::success();
  Plan plan;
  plan.records = t.records;
  plan.axes = t.axes;
  plan.targets = t.targets;
  plan.segments = rig.segments;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (size_t e = 0; e < t.vertices.size(); ++e) {
    const glm::dvec3 p(plan.records[e].origin_angle), q(t.targets[e]);
    lo = glm::min(lo, glm::min(p, q));
    hi = glm::max(hi, glm::max(p, q));
  }
  const double own = glm::length(hi - lo);
  if (!(own > 0.0)) return Status::success();
  GltfExportOptions options;
  options.tolerance = tolerance_abs / own;  // chooseGltfTargetCount measures against its own diagonal
  options.max_targets = o.max_targets;
  options.method = rig.method;
  return chooseGltfTargetCount(plan, options, r);
}

// The sparse in-between accessor: zeros but `values` at `indices_view`'s vertices.
int sparseDeltas(GltfBuilder* b, size_t n, size_t entries, int indices_view, int index_type,
                 const std::vector<glm::vec3>& values) {
  std::vector<double> lo(3, 0.0), hi(3, 0.0);  // zeros wherever the target does not move
  if (entries == n) lo.assign(3, std::numeric_limits<double>::infinity()), hi.assign(3, -lo[0]);
  for (const glm::vec3& v : values)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], double(v[c])), hi[c] = std::max(hi[c], double(v[c]));
  const int values_view = b->view(values.data(), values.size() * sizeof(glm::vec3), 0);
  tinygltf::Accessor a;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = n;
  a.minValues = lo;
  a.maxValues = hi;
  a.sparse.isSparse = true;
  a.sparse.count = int(entries);
  a.sparse.indices.bufferView = indices_view;
  a.sparse.indices.byteOffset = 0;  // tinygltf leaves both offsets uninitialised
  a.sparse.indices.componentType = index_type;
  a.sparse.values.bufferView = values_view;
  a.sparse.values.byteOffset = 0;
  b->model.accessors.push_back(a);
  return int(b->model.accessors.size() - 1);
}

// Rig target k's in-betweens, appended to the primitive; their names.
Status addInbetweens(const Rig& rig, size_t k, int count, GltfBuilder* b, tinygltf::Primitive* primitive,
                     tinygltf::Value::Array* names, size_t* inexact, const std::string& path) {
  const RigTarget& t = rig.targets[k];
  const size_t n = rig.vertexCount(), entries = t.vertices.size();
  int indices_view = -1, index_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (entries > 0) {
    if (n <= 65536) {
      std::vector<uint16_t> indices(t.vertices.begin(), t.vertices.end());
      index_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      indices_view = b->view(indices.data(), indices.size() * 2, 0);
    } else {
      indices_view = b->view(t.vertices.data(), entries * 4, 0);
    }
  }
  std::vector<float> weights(rig.targets.size(), 0.0f);
  std::vector<glm::vec3> shape(n), values(entries);
  for (int j = 1; j <= count; ++j) {
    weights[k] = float(j) / float(count);
    evaluateRig(rig, weights.data(), shape.data());
    for (size_t e = 0; e < entries; ++e) {
      const uint32_t v = t.vertices[e];
      const glm::vec3 base = rig.neutral[v], at = j == count ? t.targets[e] : shape[v];
      for (int c = 0; c < 3; ++c) {
        bool exact = true;
        values[e][c] = j == count ? exactDelta(base[c], at[c], &exact) : at[c] - base[c];
        *inexact += !exact;
      }
      if (!std::isfinite(values[e].x) || !std::isfinite(values[e].y) || !std::isfinite(values[e].z))
        return Status::failure(path + ": target " + t.name + " has a non-finite delta at vertex " + std::to_string(v));
    }
    tinygltf::Value name(j == count ? t.name : t.name + "@" + io_detail::bakedTargetName(j, count).substr(2));
    names->push_back(name);
    if (entries == 0) {  // a target that moves nothing: zeros, no sparse part
      tinygltf::Accessor a;
      a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
      a.type = TINYGLTF_TYPE_VEC3;
      a.count = n;
      a.minValues = a.maxValues = {0.0, 0.0, 0.0};
      b->model.accessors.push_back(a);
      primitive->targets.push_back({{"POSITION", int(b->model.accessors.size() - 1)}});
    } else {
      primitive->targets.push_back({{"POSITION", sparseDeltas(b, n, entries, indices_view, index_type, values)}});
    }
  }
  return Status::success();
}

// One frame's glTF weights: rig weight w of target k as the chord between
// in-betweens ⌊w·M⌋ and ⌊w·M⌋ + 1 (morph/gltf_rig.h).
void frameWeights(const std::vector<float>& w, const std::vector<int>& counts, const std::vector<size_t>& first,
                  float* out) {
  for (size_t k = 0; k < counts.size(); ++k) {
    const double x = w[k];
    const size_t m = size_t(counts[k]);
    if (!(x > 0.0)) continue;
    if (x >= 1.0) {
      out[first[k] + m - 1] = 1.0f;
      continue;
    }
    const double s = x * double(m), j = std::floor(s), f = s - j;
    if (j >= 1.0) out[first[k] + size_t(j) - 1] = float(1.0 - f);
    if (f > 0.0) out[first[k] + size_t(j)] = float(f);
  }
}

// The animation "morph": one LINEAR keyframe per frame of the weights.
void addRigAnimation(const RigWeights& weights, const std::vector<int>& counts, const std::vector<size_t>& first,
                     size_t total, double fps, GltfBuilder* b, GltfRigExportReport* r) {
  const size_t frames = weights.frames.size();
  bool increasing = weights.times.size() == frames;
  for (size_t f = 1; f < frames && increasing; ++f) increasing = weights.times[f] > weights.times[f - 1];
  std::vector<float> times(frames), values(frames * total, 0.0f);
  for (size_t f = 0; f < frames; ++f) {
    times[f] = float(increasing ? weights.times[f] - weights.times[0] : double(f) / fps);
    frameWeights(weights.frames[f], counts, first, values.data() + f * total);
  }
  r->times_from_weights = increasing;
  r->duration = times.back();
  tinygltf::AnimationSampler sampler;
  sampler.input = b->scalars(times, /*bounds=*/true);
  sampler.output = b->scalars(values, /*bounds=*/false);
  sampler.interpolation = "LINEAR";
  b->model.animations.push_back(io_detail::weightsAnimation("morph", std::move(sampler), {0}));
}

Status checkRigExport(const Rig& rig, const RigWeights& weights, const GltfRigExportOptions& o,
                      const std::string& path) {
  const std::string extension = io_detail::lowerExtension(path);
  if (extension != ".gltf" && extension != ".glb")
    return Status::failure(path + ": unknown glTF extension '" + extension + "' (expected .gltf or .glb)");
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance) || o.max_targets < 1 || o.max_targets > kGltfMaxTargets ||
      !(o.fps > 0.0) || !std::isfinite(o.fps))
    return Status::failure(path + ": glTF rig options out of range");
  if (rig.neutral.empty() || rig.triangles.empty()) return Status::failure(path + ": cannot export a rig without triangles");
  if (rig.targets.empty()) return Status::failure(path + ": a rig without targets has no weights to animate");
  if (weights.frames.empty()) return Status::failure(path + ": no frames of weights to animate");
  for (size_t f = 0; f < weights.frames.size(); ++f)
    if (weights.frames[f].size() != rig.targets.size())
      return Status::failure(path + ": frame " + std::to_string(f) + " has " + std::to_string(weights.frames[f].size()) +
                             " weights for " + std::to_string(rig.targets.size()) + " targets");
  return Status::success();
}

// mesh.extras: the names and the rig structure.
tinygltf::Value rigExtras(const Rig& rig, const GltfRigExportOptions& o, const std::vector<int>& counts,
                          const std::vector<size_t>& first, tinygltf::Value::Array names) {
  tinygltf::Value::Array targets;
  for (size_t k = 0; k < rig.targets.size(); ++k) {
    tinygltf::Value::Object t;
    t["name"] = tinygltf::Value(rig.targets[k].name);
    t["first"] = tinygltf::Value(int(first[k]));
    t["count"] = tinygltf::Value(counts[k]);
    targets.push_back(tinygltf::Value(t));
  }
  tinygltf::Value::Object layout;
  layout["method"] = tinygltf::Value(std::string(toString(rig.method)));
  layout["segments"] = tinygltf::Value(int(rig.segments));
  layout["tolerance"] = tinygltf::Value(o.tolerance);
  layout["targets"] = tinygltf::Value(targets);
  tinygltf::Value::Object morph, extras;
  morph["rig"] = tinygltf::Value(layout);
  extras["targetNames"] = tinygltf::Value(std::move(names));
  extras["morph"] = tinygltf::Value(morph);
  return tinygltf::Value(extras);
}

Status exportRig(const Rig& rig, const RigWeights& weights, const GltfRigExportOptions& o, const std::string& path,
                 GltfRigExportReport* report) {
  if (Status s = checkRigExport(rig, weights, o, path); !s) return s;
  GltfRigExportReport r;
  r.diagonal = diagonalOf(rig);
  r.tolerance_abs = o.tolerance * r.diagonal;
  std::vector<size_t> first;
  for (const RigTarget& t : rig.targets) {
    GltfExportReport chosen;
    if (Status s = inbetweenCount(rig, t, o, r.tolerance_abs, &chosen); !s) return Status::failure(path + ": " + s.message);
    first.push_back(r.targets);
    r.inbetweens.push_back(chosen.targets);
    r.targets += size_t(chosen.targets);
    r.capped = r.capped || chosen.capped;
    r.chord_error = std::max(r.chord_error, chosen.measured_error * (chosen.diagonal > 0.0 ? 1.0 : 0.0));
  }
  GltfBuilder b;
  b.model.asset.version = "2.0";
  b.model.asset.generator = "morph (circular-arc mesh morphing)";
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  io_detail::writeGltfIndices(rig.triangles, rig.vertexCount(), &b, &primitive);
  primitive.attributes["POSITION"] = b.vectors(rig.neutral);
  tinygltf::Value::Array names;
  for (size_t k = 0; k < rig.targets.size(); ++k)
    if (Status s = addInbetweens(rig, k, r.inbetweens[k], &b, &primitive, &names, &r.inexact, path); !s) return s;
  tinygltf::Mesh mesh;
  mesh.name = "rig";
  mesh.primitives.push_back(std::move(primitive));
  mesh.weights.assign(r.targets, 0.0);
  mesh.extras = rigExtras(rig, o, r.inbetweens, first, std::move(names));
  b.model.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = "rig";
  node.mesh = 0;
  b.model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  b.model.scenes.push_back(scene);
  b.model.defaultScene = 0;
  addRigAnimation(weights, r.inbetweens, first, r.targets, o.fps, &b, &r);
  if (double(b.bytes().size()) > double(1u << 31)) return Status::failure(path + ": too large for one glTF buffer");
  b.finishBuffer();
  std::string contents;
  if (Status s = io_detail::encodeGltf(&b.model, io_detail::lowerExtension(path), path, &contents); !s) return s;
  if (Status s = writeFileAtomic(path, contents); !s) return s;
  r.bytes = contents.size();
  if (report != nullptr) *report = std::move(r);
  return Status::success();
}

}  // namespace

Status exportRigGltf(const Rig& rig, const RigWeights& weights, const GltfRigExportOptions& options,
                     const std::string& path, GltfRigExportReport* report) {
  return io_detail::guarded(path, "the glTF file", [&] { return exportRig(rig, weights, options, path, report); });
}

Status io_detail::readGltfRigLayout(const tinygltf::Mesh& mesh, size_t target_count, bool* present,
                                    GltfRigLayout* out) {
  *present = false;
  if (!mesh.extras.IsObject() || !mesh.extras.Has("morph")) return Status::success();
  const tinygltf::Value& info = mesh.extras.Get("morph");
  if (!info.IsObject() || !info.Has("rig")) return Status::success();
  *present = true;
  const tinygltf::Value& rig = info.Get("rig");
  const auto bad = [](const std::string& why) { return Status::failure("extras.morph.rig " + why); };
  if (!rig.IsObject() || !rig.Has("targets") || !rig.Get("targets").IsArray()) return bad("has no targets array");
  const tinygltf::Value& targets = rig.Get("targets");
  GltfRigLayout layout;
  size_t next = 0;
  for (size_t k = 0; k < targets.ArrayLen(); ++k) {
    const tinygltf::Value& t = targets.Get(int(k));
    if (!t.IsObject() || !t.Has("name") || !t.Get("name").IsString() || !t.Has("first") || !t.Get("first").IsNumber() ||
        !t.Has("count") || !t.Get("count").IsNumber())
      return bad("target " + std::to_string(k) + " is not {name, first, count}");
    const double first = t.Get("first").GetNumberAsDouble(), count = t.Get("count").GetNumberAsDouble();
    if (first != double(next) || !(count >= 1.0) || count > double(target_count - next) || count != std::floor(count))
      return bad("target " + std::to_string(k) + ": in-betweens " + std::to_string(first) + " + " +
                 std::to_string(count) + " do not follow the previous ones within " + std::to_string(target_count) +
                 " targets");
    layout.targets.push_back({t.Get("name").Get<std::string>(), next, size_t(count)});
    next += size_t(count);
  }
  if (next != target_count)
    return bad("covers " + std::to_string(next) + " of the mesh's " + std::to_string(target_count) + " targets");
  *out = std::move(layout);
  return Status::success();
}

}  // namespace morph
