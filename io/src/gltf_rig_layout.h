// io/src/gltf_rig_layout.h — the rig structure a glTF written by
// exportRigGltf (morph/gltf_rig.h) records in mesh.extras.morph.rig, for the
// readers (private to io/; defined in gltf_rig_export.cpp).
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "morph/status.h"

namespace morph::io_detail {

/// Rig target k: its in-betweens are the mesh's targets first … first + count − 1.
struct GltfRigLayout {
  struct Target {
    std::string name;
    size_t first = 0, count = 0;
  };
  std::vector<Target> targets;
};

/// Reads mesh.extras.morph.rig into *out and sets *present; without one,
/// *present is false and the mesh is an ordinary glTF rig. Fails with a
/// message (without the path) when it is there but malformed: not an array of
/// {name, first, count}, or in-betweens that do not tile the mesh's
/// `target_count` targets in order.
Status readGltfRigLayout(const tinygltf::Mesh& mesh, size_t target_count, bool* present, GltfRigLayout* out);

}  // namespace morph::io_detail
