// Reading a morph pair, a rig and its weights from glTF 2.0 (.gltf or .glb)
// with tinygltf; the accessors are read by io/src/gltf_accessor.h.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "morph/io.h"
#include "morph/rig_io.h"
#include "detail.h"
#include "gltf_accessor.h"
#include "gltf_resources.h"
#include "gltf_rig_layout.h"

namespace morph {
namespace {

constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

using io_detail::AccessorReader;

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

// The mesh's target names from extras.targetNames (empty strings where absent).
std::vector<std::string> targetNames(const tinygltf::Mesh& mesh, size_t targetCount) {
  std::vector<std::string> names(targetCount);
  if (!mesh.extras.IsObject() || !mesh.extras.Has("targetNames")) return names;
  const tinygltf::Value& list = mesh.extras.Get("targetNames");
  if (!list.IsArray()) return names;
  for (size_t i = 0; i < targetCount && i < list.ArrayLen(); ++i) {
    const tinygltf::Value& name = list.Get(static_cast<int>(i));
    if (name.IsString()) names[i] = name.Get<std::string>();
  }
  return names;
}

// The target index for `target`: a name first, then a 0-based index.
bool findTarget(const std::vector<std::string>& names, const std::string& target, size_t* index) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (!names[i].empty() && names[i] == target) {
      *index = i;
      return true;
    }
  }
  if (target.empty() || target.size() > 9 ||
      !std::all_of(target.begin(), target.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  *index = std::stoul(target);
  return *index < names.size();
}

// The targets for a message: the first 20, each name escaped and cut.
std::string listTargets(const std::vector<std::string>& names) {
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += ", ";
    if (i == 20) return list + "…";
    list += names[i].empty() ? std::to_string(i) : io_detail::printable(names[i], 40);
  }
  return list;
}

// tinygltf's messages can span lines and end with a period; a Status is one line without.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  const size_t first = text.find_first_not_of(' ');
  const size_t last = text.find_last_not_of(" .");
  if (first == std::string::npos || last == std::string::npos || last < first) return "invalid glTF";
  text = text.substr(first, last - first + 1);
  std::string squeezed;
  for (char c : text)
    if (!(c == ' ' && !squeezed.empty() && squeezed.back() == ' ')) squeezed += c;
  return squeezed;
}

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true;  // images are not needed for geometry
}

// Keeps an image's file bytes as they are (for writing the asset back); one in
// a bufferView stays there.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes != nullptr && size > 0) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
  }
  return true;
}

// The format from the first bytes: GLB's magic, or JSON's opening brace.
std::string checkStart(bool glb, const char* data, size_t size, uint64_t offset) {
  if (offset > 0) return {};
  if (glb) return size >= 4 && std::memcmp(data, "glTF", 4) == 0 ? "" : "is not valid glTF (no GLB magic 'glTF')";
  size_t i = size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  return i < size && data[i] == '{' ? "" : "is not valid glTF (JSON that does not start with '{')";
}

Status loadModelImpl(const std::string& path, tinygltf::Model* model, bool keep_images = false) {
  const std::string extension = io_detail::lowerExtension(path);
  if (extension != ".gltf" && extension != ".glb")
    return Status::failure(path + ": unknown glTF extension '" + extension + "' (expected .gltf or .glb)");
  const bool glb = extension == ".glb";
  uint64_t budget = maxInputBytes();  // the file and the buffers it reads, together
  std::string bytes;
  const auto start = [glb](const char* data, size_t size, uint64_t offset) {
    return checkStart(glb, data, size, offset);
  };
  if (Status s = io_detail::readInput(path, &bytes, &budget, start); !s) return s;
  io_detail::GltfResources resources;
  if (Status s = resources.prepare(path, glb, &bytes, &budget); !s) return s;
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    return Status::failure(path + ": file too large for the glTF reader");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_images ? &keepImageBytes : &skipImage, nullptr);
  loader.SetFsCallbacks(resources.callbacks());
  std::string err, warn;
  bool loaded = false;
  try {
    const auto length = static_cast<unsigned int>(bytes.size());
    loaded = glb ? loader.LoadBinaryFromMemory(model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                               length, resources.folder())
                 : loader.LoadASCIIFromString(model, &err, &warn, bytes.data(), length, resources.folder());
  } catch (const std::bad_alloc&) {
    throw;  // io_detail::guarded reports it
  } catch (const std::length_error&) {
    throw;
  } catch (const std::exception& e) {
    return Status::failure(path + ": is not valid glTF (" + io_detail::printable(oneLine(e.what()), 200) + ")");
  }
  if (!loaded) return Status::failure(path + ": is not valid glTF (" + io_detail::printable(oneLine(err), 200) + ")");
  return Status::success();
}

// Appends one primitive's base and target positions and its triangles.
Status addPrimitive(const std::string& path, const tinygltf::Model& model, AccessorReader* reader,
                    const tinygltf::Primitive& primitive, const std::string& where, size_t chosen, Mesh* base,
                    Mesh* moved) {
  std::string why;
  const auto failure = [&] { return Status::failure(path + ": " + why); };
  const auto readerFailure = [&] { return Status::failure(path + ": " + reader->error()); };
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES)
    return Status::failure(path + ": " + where + " has mode " + std::to_string(primitive.mode) + " (" +
                           modeName(primitive.mode) + "); only TRIANGLES is supported");
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return Status::failure(path + ": " + where + " has no POSITION");

  const auto checkPositions = [&](int index, const std::string& what) -> bool {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return true;  // read() says so
    const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
    if (accessor.componentType == kFloat && accessor.type == TINYGLTF_TYPE_VEC3) return true;
    why = "accessor " + std::to_string(index) + " (" + what + ") must be float VEC3";
    return false;
  };
  std::vector<double> positions, deltas;
  size_t count = 0, deltaCount = 0;
  if (!checkPositions(position->second, where + " POSITION")) return failure();
  if (!reader->read(position->second, where + " POSITION", &positions, &count)) return readerFailure();
  const std::string targetWhere = where + " target " + std::to_string(chosen) + " POSITION";
  const auto delta = primitive.targets[chosen].find("POSITION");
  if (delta == primitive.targets[chosen].end()) {
    deltas.assign(positions.size(), 0.0);  // a target that does not move positions
  } else {
    if (!checkPositions(delta->second, targetWhere)) return failure();
    if (!reader->read(delta->second, targetWhere, &deltas, &deltaCount)) return readerFailure();
    if (deltaCount != count)
      return Status::failure(path + ": " + targetWhere + " has " + std::to_string(deltaCount) +
                             " elements, POSITION has " + std::to_string(count));
  }

  const size_t offset = base->positions.size();
  if (count > UINT32_MAX - offset) return Status::failure(path + ": " + where + " brings too many vertices");
  for (size_t v = 0; v < count; ++v) {
    const glm::vec3 b(static_cast<float>(positions[3 * v]), static_cast<float>(positions[3 * v + 1]),
                      static_cast<float>(positions[3 * v + 2]));
    const glm::vec3 d(static_cast<float>(deltas[3 * v]), static_cast<float>(deltas[3 * v + 1]),
                      static_cast<float>(deltas[3 * v + 2]));
    const glm::vec3 t = b + d;
    for (int c = 0; c < 3; ++c) {
      if (std::isfinite(b[c]) && std::isfinite(t[c])) continue;
      const std::string vertex = path + ": " + where + " vertex " + std::to_string(v);
      if (!std::isfinite(b[c])) return Status::failure(vertex + " has a non-finite base position");
      if (!std::isfinite(d[c])) return Status::failure(vertex + " has a non-finite target delta");
      return Status::failure(vertex + "'s target position (base + delta) overflows the float range");
    }
    base->positions.push_back(b);
    moved->positions.push_back(t);
  }

  std::vector<double> indices;
  size_t indexCount = count;
  if (primitive.indices >= 0) {
    const std::string indicesWhere = where + " indices";
    if (static_cast<size_t>(primitive.indices) < model.accessors.size()) {
      const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(primitive.indices)];
      const int type = accessor.componentType;
      if (accessor.type != TINYGLTF_TYPE_SCALAR ||
          (type != kUnsignedByte && type != kUnsignedShort && type != kUnsignedInt))
        return Status::failure(path + ": accessor " + std::to_string(primitive.indices) + " (" +
                               indicesWhere + ") must be unsigned byte, short or int SCALAR");
    }
    if (!reader->read(primitive.indices, indicesWhere, &indices, &indexCount)) return readerFailure();
  }
  if (indexCount % 3 != 0)
    return Status::failure(path + ": " + where + " has " + std::to_string(indexCount) +
                           (primitive.indices >= 0 ? " indices" : " vertices and no indices") +
                           ", not a multiple of 3");
  for (size_t i = 0; i < indexCount; i += 3) {
    Triangle triangle{};
    for (size_t k = 0; k < 3; ++k) {
      const size_t index = primitive.indices >= 0 ? static_cast<size_t>(indices[i + k]) : i + k;
      if (index >= count)
        return Status::failure(path + ": " + where + " triangle " + std::to_string(i / 3) + " has index " +
                               std::to_string(index) + " out of range (" + std::to_string(count) +
                               " vertices)");
      triangle[k] = static_cast<uint32_t>(offset + index);
    }
    base->triangles.push_back(triangle);
  }
  return Status::success();
}

}  // namespace

Status io_detail::loadGltfModel(const std::string& path, tinygltf::Model* model, bool keep_images) {
  return loadModelImpl(path, model, keep_images);
}

int io_detail::firstMorphMesh(const tinygltf::Model& model) {
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (const tinygltf::Primitive& primitive : model.meshes[m].primitives)
      if (!primitive.targets.empty()) return int(m);
  return -1;
}

namespace {

// The first mesh with morph targets, its name for messages and its target
// names (morph/io.h readGltfPair).
struct MorphMesh {
  const tinygltf::Mesh* mesh = nullptr;
  std::string name;
  std::vector<std::string> targets;
};

Status findMorphMesh(const std::string& path, const tinygltf::Model& model, MorphMesh* out) {
  const int found = io_detail::firstMorphMesh(model);
  if (found < 0) return Status::failure(path + ": no mesh has morph targets");
  const size_t meshIndex = size_t(found);
  out->mesh = &model.meshes[meshIndex];
  const tinygltf::Mesh* mesh = out->mesh;
  out->name = "mesh " + std::to_string(meshIndex) +
              (mesh->name.empty() ? "" : " '" + io_detail::printable(mesh->name, 60) + "'");
  const size_t targetCount = mesh->primitives.front().targets.size();
  for (size_t p = 0; p < mesh->primitives.size(); ++p) {
    if (mesh->primitives[p].targets.size() != targetCount)
      return Status::failure(path + ": " + out->name + " primitive " + std::to_string(p) + " has " +
                             std::to_string(mesh->primitives[p].targets.size()) + " morph targets, primitive 0 has " +
                             std::to_string(targetCount));
  }
  out->targets = targetNames(*mesh, targetCount);
  return Status::success();
}

// Every primitive of the mesh with target `chosen`: the base and moved meshes.
Status readTarget(const std::string& path, const tinygltf::Model& model, const MorphMesh& m, size_t chosen,
                  Mesh* from, Mesh* to) {
  AccessorReader reader(model);
  Mesh base, moved;
  for (size_t p = 0; p < m.mesh->primitives.size(); ++p) {
    const std::string where = m.name + " primitive " + std::to_string(p);
    if (Status s = addPrimitive(path, model, &reader, m.mesh->primitives[p], where, chosen, &base, &moved); !s)
      return s;
  }
  if (base.positions.empty()) return Status::failure(path + ": " + m.name + " has no vertices");
  if (base.triangles.empty()) return Status::failure(path + ": " + m.name + " has no triangles");
  moved.triangles = base.triangles;
  *from = std::move(base);
  *to = std::move(moved);
  return Status::success();
}

}  // namespace

namespace {

Status readPair(const std::string& path, const std::string& target, Mesh* from, Mesh* to) {
  tinygltf::Model model;
  if (Status s = loadModelImpl(path, &model); !s) return s;
  MorphMesh m;
  if (Status s = findMorphMesh(path, model, &m); !s) return s;
  size_t chosen = 0;
  if (!findTarget(m.targets, target, &chosen))
    return Status::failure(path + ": no morph target '" + io_detail::printable(target, 60) +
                           "' (targets: " + listTargets(m.targets) + ")");
  return readTarget(path, model, m, chosen, from, to);
}

Status readRig(const std::string& path, Mesh* neutral, std::vector<NamedMesh>* targets) {
  tinygltf::Model model;
  if (Status s = loadModelImpl(path, &model); !s) return s;
  MorphMesh m;
  if (Status s = findMorphMesh(path, model, &m); !s) return s;
  // A file of exportRigGltf (morph/gltf_rig.h): the rig's targets are the
  // last in-between of each.
  bool layered = false;
  io_detail::GltfRigLayout layout;
  if (Status s = io_detail::readGltfRigLayout(*m.mesh, m.targets.size(), &layered, &layout); !s)
    return Status::failure(path + ": " + m.name + " " + s.message);
  Mesh base;
  std::vector<NamedMesh> list;
  for (size_t k = 0; k < (layered ? layout.targets.size() : m.targets.size()); ++k) {
    NamedMesh t;
    const size_t index = layered ? layout.targets[k].first + layout.targets[k].count - 1 : k;
    t.name = layered ? layout.targets[k].name : m.targets[k].empty() ? std::to_string(k) : m.targets[k];
    if (Status s = readTarget(path, model, m, index, &base, &t.mesh); !s) return s;
    list.push_back(std::move(t));
  }
  *neutral = std::move(base);
  *targets = std::move(list);
  return Status::success();
}

// The rig weights of one keyframe of an exportRigGltf file: target k's is
// Σ_j (j/M)·u_j over its M in-betweens' weights u_j, at most 1.
std::vector<float> rigWeights(const std::vector<float>& u, const io_detail::GltfRigLayout& layout) {
  std::vector<float> w;
  for (const io_detail::GltfRigLayout::Target& t : layout.targets) {
    double sum = 0.0;
    for (size_t j = 1; j <= t.count; ++j) sum += double(j) / double(t.count) * u[t.first + j - 1];
    w.push_back(float(std::min(sum, 1.0)));
  }
  return w;
}

Status readWeightsAnimation(const std::string& path, RigWeights* out) {
  tinygltf::Model model;
  if (Status s = loadModelImpl(path, &model); !s) return s;
  MorphMesh m;
  if (Status s = findMorphMesh(path, model, &m); !s) return s;
  const int mesh_index = int(m.mesh - model.meshes.data());
  // The first channel, in file order, that animates the weights of a node
  // showing this mesh.
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& animation = model.animations[a];
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      if (channel.target_path != "weights" || channel.target_node < 0 ||
          size_t(channel.target_node) >= model.nodes.size() || model.nodes[size_t(channel.target_node)].mesh != mesh_index)
        continue;
      const std::string where = "animation " + std::to_string(a);
      if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size())
        return Status::failure(path + ": " + where + " has a channel with sampler " + std::to_string(channel.sampler) +
                               ", which does not exist");
      const tinygltf::AnimationSampler& sampler = animation.samplers[size_t(channel.sampler)];
      const bool cubic = sampler.interpolation == "CUBICSPLINE";
      AccessorReader reader(model);
      std::vector<double> times, values;
      size_t keys = 0, count = 0;
      if (!reader.read(sampler.input, where + " input", &times, &keys) ||
          !reader.read(sampler.output, where + " weights", &values, &count))
        return Status::failure(path + ": " + reader.error());
      if (model.accessors[size_t(sampler.output)].componentType != kFloat)
        return Status::failure(path + ": " + where + " weights must be float (normalized integers are not supported)");
      const size_t k_count = m.targets.size(), per_key = (cubic ? 3 : 1) * k_count;
      if (keys == 0 || values.size() != keys * per_key)
        return Status::failure(path + ": " + where + " has " + std::to_string(values.size()) + " weights for " +
                               std::to_string(keys) + " keyframes of " + std::to_string(k_count) + " targets");
      bool layered = false;
      io_detail::GltfRigLayout layout;
      if (Status s = io_detail::readGltfRigLayout(*m.mesh, k_count, &layered, &layout); !s)
        return Status::failure(path + ": " + m.name + " " + s.message);
      RigWeights w;
      for (size_t f = 0; f < keys; ++f) {
        std::vector<float> frame(k_count);
        for (size_t k = 0; k < k_count; ++k) {
          // CUBICSPLINE keeps (in-tangent, value, out-tangent) per keyframe.
          const double v = values[f * per_key + (cubic ? k_count : 0) + k];
          if (!(v >= 0.0 && v <= 1.0))
            return Status::failure(path + ": " + where + " keyframe " + std::to_string(f) + ": weight " +
                                   std::to_string(v) + " of target " + std::to_string(k) + " is outside [0, 1]");
          frame[k] = float(v);
        }
        if (layered) frame = rigWeights(frame, layout);
        w.frames.push_back(std::move(frame));
      }
      // The keyframes' times, from the first, where they are what glTF
      // requires (finite, increasing; else the frames are just in order).
      bool ordered = true;
      for (size_t f = 0; f < keys && ordered; ++f) ordered = std::isfinite(times[f]) && (f == 0 || times[f] > times[f - 1]);
      if (ordered) {
        for (size_t f = 0; f < keys; ++f) w.times.push_back(times[f] - times[0]);
        w.time_column = where + " input";
      }
      *out = std::move(w);
      return Status::success();
    }
  }
  return Status::failure(path + ": no animation of the weights of " + m.name);
}

}  // namespace

Status readGltfPair(const std::string& path, const std::string& target, Mesh* from, Mesh* to) {
  return io_detail::guarded(path, "the glTF file", [&] { return readPair(path, target, from, to); });
}

Status readGltfRig(const std::string& path, Mesh* neutral, std::vector<NamedMesh>* targets) {
  return io_detail::guarded(path, "the glTF file", [&] { return readRig(path, neutral, targets); });
}

Status readGltfRigWeights(const std::string& path, RigWeights* out) {
  return io_detail::guarded(path, "the glTF file", [&] { return readWeightsAnimation(path, out); });
}

}  // namespace morph
