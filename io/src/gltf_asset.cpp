// glTF in → glTF out (morph/gltf_asset.h exportMorphIntoGltf): the input asset
// with the baked morph added to its morphed mesh, everything else kept.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "morph/gltf_asset.h"
#include "gltf_resources.h"
#include "morph/io.h"
#include "morph/smooth_normals.h"
#include "detail.h"
#include "gltf_accessor.h"
#include "gltf_bake.h"
#include "gltf_builder.h"

namespace morph {
namespace {

using io_detail::GltfBuilder;

// One primitive of the morphed mesh: where its vertices are in the pair, and
// its normals (empty without float NORMALs).
struct Slice {
  size_t offset = 0, count = 0;
  std::vector<glm::vec3> normals;
};

// Reads a float VEC3 accessor into vectors; false when it is not one or fails.
bool readVectors(io_detail::AccessorReader* reader, const tinygltf::Model& model, int index, const std::string& what,
                 std::vector<glm::vec3>* out) {
  if (index < 0 || size_t(index) >= model.accessors.size()) return false;
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != TINYGLTF_TYPE_VEC3) return false;
  std::vector<double> values;
  size_t count = 0;
  if (!reader->read(index, what, &values, &count)) return false;
  out->resize(count);
  for (size_t i = 0; i < count; ++i)
    (*out)[i] = glm::vec3(float(values[3 * i]), float(values[3 * i + 1]), float(values[3 * i + 2]));
  return true;
}

// The mesh's primitives as slices of the pair, checked against it: the same
// positions, bit for bit, in the same order.
Status sliceMesh(const std::string& path, const tinygltf::Model& model, const tinygltf::Mesh& mesh,
                 const MeshPair& pair, std::vector<Slice>* slices) {
  io_detail::AccessorReader reader(model);
  const auto changed = [&](const std::string& why) {
    return Status::failure(path + ": changed since it was read (" + why + ")");
  };
  size_t offset = 0;
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = mesh.primitives[p];
    const auto position = primitive.attributes.find("POSITION");
    std::vector<glm::vec3> positions;
    if (position == primitive.attributes.end() ||
        !readVectors(&reader, model, position->second, "POSITION", &positions))
      return changed("primitive " + std::to_string(p) + " POSITION");
    if (positions.size() > pair.vertexCount() - offset) return changed("more vertices than the pair");
    if (std::memcmp(positions.data(), pair.from.data() + offset, positions.size() * sizeof(glm::vec3)) != 0)
      return changed("primitive " + std::to_string(p) + " has other positions than the pair");
    Slice slice;
    slice.offset = offset;
    slice.count = positions.size();
    const auto normal = primitive.attributes.find("NORMAL");
    if (normal != primitive.attributes.end() &&
        (!readVectors(&reader, model, normal->second, "NORMAL", &slice.normals) ||
         slice.normals.size() != slice.count))
      slice.normals.clear();  // not float VEC3 (e.g. quantized): no NORMAL targets
    offset += slice.count;
    slices->push_back(std::move(slice));
  }
  if (offset != pair.vertexCount()) return changed("fewer vertices than the pair");
  return Status::success();
}

// All buffers into b->bytes (each 16-byte aligned, so every offset keeps its
// alignment), every bufferView pointing there; data-URI images into
// bufferViews of it.
void mergeBuffers(GltfBuilder* b) {
  tinygltf::Model& m = b->model;
  std::vector<size_t> start(m.buffers.size());
  std::vector<unsigned char> bytes;
  for (size_t i = 0; i < m.buffers.size(); ++i) {
    while (bytes.size() % 16 != 0) bytes.push_back(0);
    start[i] = bytes.size();
    bytes.insert(bytes.end(), m.buffers[i].data.begin(), m.buffers[i].data.end());
  }
  for (tinygltf::BufferView& v : m.bufferViews) {
    if (v.buffer >= 0 && size_t(v.buffer) < start.size()) v.byteOffset += start[size_t(v.buffer)];
    v.buffer = 0;
  }
  m.buffers.resize(1);
  m.buffers[0].uri.clear();
  m.buffers[0].data = std::move(bytes);
  for (tinygltf::Image& image : m.images) {
    if (image.bufferView >= 0 || !image.uri.empty() || image.image.empty()) continue;
    image.bufferView = b->view(image.image.data(), image.image.size(), 0);
    if (image.mimeType.empty()) image.mimeType = image.image[0] == 0x89 ? "image/png" : "image/jpeg";
    image.image.clear();
    image.as_is = false;
  }
}

// External images' URIs, relative to the asset's folder, made relative to the
// output's folder, so that the output shows its textures wherever it is
// written (the images are neither read nor copied).
void relocateImages(const std::string& asset, const std::string& path, tinygltf::Model* m) {
  const std::string from = io_detail::folderOf(asset), to = io_detail::folderOf(path);
  if (from == to) return;
  for (tinygltf::Image& image : m->images) {
    if (image.uri.empty() || image.uri.compare(0, 5, "data:") == 0) continue;
    image.uri = io_detail::urlEncode(io_detail::relocated(io_detail::urlDecode(image.uri), from, to));
  }
}

// Rotates `n` by the rotation that takes unit `from` to unit `to`.
glm::vec3 turn(const glm::vec3& n, const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 v = glm::cross(from, to);
  const float c = glm::dot(from, to);
  if (1.0f + c < 1e-6f) return to * glm::length(n);  // opposite: no unique rotation
  return n * c + glm::cross(v, n) + v * (glm::dot(v, n) / (1.0f + c));
}

// Appends the K baked targets to every primitive.
Status addTargets(const std::string& path, const MeshPair& pair, const io_detail::MorphBake& bake,
                  const std::vector<Slice>& slices, tinygltf::Mesh* mesh, GltfBuilder* b) {
  const int count = bake.report.targets;
  const bool normals = std::any_of(slices.begin(), slices.end(), [](const Slice& s) { return !s.normals.empty(); });
  const VertexFaces faces = normals ? buildVertexFaces(pair.vertexCount(), pair.triangles) : VertexFaces{};
  std::vector<glm::vec3> n0(normals ? pair.vertexCount() : 0), nk(n0.size());
  if (normals) smoothNormals(pair.from.data(), pair.triangles, faces, n0.data());
  std::vector<glm::vec3> delta(pair.vertexCount()), part;
  for (int k = 1; k <= count; ++k) {
    const std::vector<glm::vec3>& shape = bake.shapes[size_t(k - 1)];
    for (size_t i = 0; i < delta.size(); ++i) delta[i] = shape[i] - pair.from[i];
    if (Status s = io_detail::checkFinite(delta, k, count, path); !s) return s;
    if (normals) smoothNormals(shape.data(), pair.triangles, faces, nk.data());
    for (size_t p = 0; p < slices.size(); ++p) {
      const Slice& slice = slices[p];
      part.assign(delta.begin() + long(slice.offset), delta.begin() + long(slice.offset + slice.count));
      std::map<std::string, int> target{{"POSITION", b->vectors(part)}};
      if (!slice.normals.empty()) {
        for (size_t i = 0; i < slice.count; ++i) {
          const size_t v = slice.offset + i;
          const bool known = glm::dot(n0[v], n0[v]) > 0.5f && glm::dot(nk[v], nk[v]) > 0.5f;
          part[i] = known ? turn(slice.normals[i], n0[v], nk[v]) - slice.normals[i] : glm::vec3(0.0f);
        }
        target["NORMAL"] = b->vectors(part);
      }
      mesh->primitives[p].targets.push_back(std::move(target));
    }
  }
  return Status::success();
}

// Weights in [0, 1] of an animation output, normalized integers decoded.
double weightValue(const tinygltf::Accessor& a, double v) {
  if (!a.normalized) return v;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return v / 255.0;
    case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(v / 127.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return v / 65535.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(v / 32767.0, -1.0);
    default: return v;
  }
}

bool showsMesh(const tinygltf::Model& m, int node, int mesh) {
  return node >= 0 && size_t(node) < m.nodes.size() && m.nodes[size_t(node)].mesh == mesh;
}

// How many accessors and images use bufferView `view`.
int viewUsers(const tinygltf::Model& m, int view) {
  int users = 0;
  for (const tinygltf::Accessor& a : m.accessors)
    users += (a.bufferView == view) + (a.sparse.isSparse && a.sparse.indices.bufferView == view) +
             (a.sparse.isSparse && a.sparse.values.bufferView == view);
  for (const tinygltf::Image& image : m.images) users += image.bufferView == view;
  return users;
}

// One existing weights sampler of the mesh, `added` zeros appended to each
// group of `old` weights (per keyframe; CUBICSPLINE: per tangent and value).
Status extendSampler(const std::string& path, const std::string& where, int old, int added,
                     tinygltf::AnimationSampler* sampler, GltfBuilder* b) {
  const tinygltf::Model& m = b->model;
  io_detail::AccessorReader reader(m);
  std::vector<double> times, values;
  size_t keys = 0, count = 0;
  if (!reader.read(sampler->input, where + " input", &times, &keys) ||
      !reader.read(sampler->output, where + " weights", &values, &count))
    return Status::failure(path + ": " + reader.error());
  const tinygltf::Accessor& output = m.accessors[size_t(sampler->output)];
  const size_t groups = keys * (sampler->interpolation == "CUBICSPLINE" ? 3 : 1);
  if (output.type != TINYGLTF_TYPE_SCALAR || values.size() != groups * size_t(old))
    return Status::failure(path + ": " + where + " has " + std::to_string(values.size()) + " weights, not " +
                           std::to_string(groups) + " × " + std::to_string(old) + " targets");
  std::vector<float> grown;
  grown.reserve(groups * size_t(old + added));
  for (size_t g = 0; g < groups; ++g) {
    for (int k = 0; k < old; ++k) grown.push_back(float(weightValue(output, values[g * size_t(old) + size_t(k)])));
    grown.insert(grown.end(), size_t(added), 0.0f);
  }
  // The grown accessor takes the old one's index (nothing else may use an
  // animation output: it would have the old count), leaving no unused one.
  const int index = sampler->output, old_view = output.bufferView;
  const int added_index = b->scalars(grown, /*bounds=*/false);
  b->model.accessors[size_t(index)] = b->model.accessors[size_t(added_index)];
  b->model.accessors.pop_back();
  if (old_view >= 0 && viewUsers(b->model, old_view) == 0) {  // the same for its bufferView
    b->model.bufferViews[size_t(old_view)] = b->model.bufferViews.back();
    b->model.bufferViews.pop_back();
    b->model.accessors[size_t(index)].bufferView = old_view;
  }
  return Status::success();
}

// Every existing weights animation of nodes showing `mesh`, grown by `added`.
Status extendAnimations(const std::string& path, int mesh, int old, int added, GltfBuilder* b) {
  tinygltf::Model& m = b->model;
  for (size_t a = 0; a < m.animations.size(); ++a) {
    std::vector<bool> grown(m.animations[a].samplers.size(), false);
    const std::string where = "animation " + std::to_string(a);
    for (const tinygltf::AnimationChannel& c : m.animations[a].channels) {
      if (c.target_path != "weights" || !showsMesh(m, c.target_node, mesh) || c.sampler < 0 ||
          size_t(c.sampler) >= grown.size() || grown[size_t(c.sampler)])
        continue;
      grown[size_t(c.sampler)] = true;
      if (Status s = extendSampler(path, where, old, added, &m.animations[a].samplers[size_t(c.sampler)], b); !s)
        return s;
    }
    for (const tinygltf::AnimationChannel& c : m.animations[a].channels)
      if (c.target_path == "weights" && !showsMesh(m, c.target_node, mesh) && c.sampler >= 0 &&
          size_t(c.sampler) < grown.size() && grown[size_t(c.sampler)])
        return Status::failure(path + ": " + where + " animates the weights of mesh " + std::to_string(mesh) +
                               " and of another mesh with one sampler");
  }
  return Status::success();
}

// Names, weights and extras of the mesh and its nodes for `added` new targets
// after `old`.
void nameTargets(int mesh_index, int old, const io_detail::MorphBake& bake, tinygltf::Value::Object info,
                 tinygltf::Model* m) {
  const int added = bake.report.targets;
  tinygltf::Mesh& mesh = m->meshes[size_t(mesh_index)];
  if (!mesh.weights.empty()) mesh.weights.resize(size_t(old + added), 0.0);
  for (tinygltf::Node& node : m->nodes)
    if (node.mesh == mesh_index && !node.weights.empty()) node.weights.resize(size_t(old + added), 0.0);
  tinygltf::Value::Object extras = mesh.extras.IsObject() ? mesh.extras.Get<tinygltf::Value::Object>()
                                                          : tinygltf::Value::Object{};
  tinygltf::Value::Array names;
  if (extras.count("targetNames") && extras["targetNames"].IsArray())
    names = extras["targetNames"].Get<tinygltf::Value::Array>();
  for (int k = int(names.size()); k < old; ++k) names.push_back(tinygltf::Value(std::to_string(k)));
  names.resize(size_t(old));
  for (int k = 1; k <= added; ++k) names.push_back(tinygltf::Value("morph " + io_detail::bakedTargetName(k, added)));
  extras["targetNames"] = tinygltf::Value(names);
  info["first_target"] = tinygltf::Value(old);
  extras["morph"] = tinygltf::Value(info);
  mesh.extras = tinygltf::Value(extras);
}

// The animation "morph": every node showing the mesh, the baked targets in turn.
Status addMorphAnimation(const std::string& path, int mesh, int old, int added, float seconds, GltfBuilder* b) {
  std::vector<int> nodes;
  for (size_t n = 0; n < b->model.nodes.size(); ++n)
    if (b->model.nodes[n].mesh == mesh) nodes.push_back(int(n));
  if (nodes.empty())
    return Status::failure(path + ": mesh " + std::to_string(mesh) + " (the morphed one) is shown by no node");
  b->model.animations.push_back(
      io_detail::weightsAnimation("morph", io_detail::bakedWeightsSampler(old, added, old + added, seconds, b), nodes));
  return Status::success();
}

Status exportInto(const Morph& morph, const MeshPair& pair, const std::string& asset, const GltfExportOptions& options,
                  const std::string& path, GltfExportReport* report) {
  const std::string extension = io_detail::lowerExtension(path);
  if (extension != ".gltf" && extension != ".glb")
    return Status::failure(path + ": unknown glTF extension '" + extension + "' (expected .gltf or .glb)");
  if (options.plan_attributes || options.quantize)
    return Status::failure(path + ": the plan attributes and quantisation are written into a minimal asset only (not "
                           "into " + asset + ")");
  GltfBuilder b;
  if (Status s = io_detail::loadGltfModel(asset, &b.model, /*keep_images=*/true); !s) return s;
  const int mesh_index = io_detail::firstMorphMesh(b.model);
  if (mesh_index < 0) return Status::failure(asset + ": changed since it was read (no mesh has morph targets)");
  std::vector<Slice> slices;
  if (Status s = sliceMesh(asset, b.model, b.model.meshes[size_t(mesh_index)], pair, &slices); !s) return s;
  const int old = int(b.model.meshes[size_t(mesh_index)].primitives.front().targets.size());
  io_detail::MorphBake bake;
  if (Status s = io_detail::bakeMorph(morph, pair, options, &bake); !s) return Status::failure(path + ": " + s.message);
  const int added = bake.report.targets;
  mergeBuffers(&b);
  relocateImages(asset, path, &b.model);
  if (Status s = addTargets(path, pair, bake, slices, &b.model.meshes[size_t(mesh_index)], &b); !s) return s;
  if (Status s = extendAnimations(asset, mesh_index, old, added, &b); !s) return s;
  if (Status s = addMorphAnimation(asset, mesh_index, old, added, options.seconds, &b); !s) return s;
  nameTargets(mesh_index, old, bake, io_detail::bakeInfo(morph, options, bake.report), &b.model);
  if (double(b.bytes().size()) > double(1u << 31)) return Status::failure(path + ": too large for one glTF buffer");
  b.finishBuffer();
  std::string contents;
  if (Status s = io_detail::encodeGltf(&b.model, extension, path, &contents); !s) return s;
  if (Status s = writeFileAtomic(path, contents); !s) return s;
  bake.report.bytes = contents.size();
  if (report != nullptr) *report = bake.report;
  return Status::success();
}

}  // namespace

Status exportMorphIntoGltf(const Morph& morph, const MeshPair& pair, const std::string& asset,
                           const GltfExportOptions& options, const std::string& path, GltfExportReport* report) {
  return io_detail::guarded(path, "the glTF file", [&] { return exportInto(morph, pair, asset, options, path, report); });
}

}  // namespace morph
