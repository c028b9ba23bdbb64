// io/src/gltf_quantize.h — KHR_mesh_quantization for the minimal asset
// (morph/gltf_export.h GltfExportOptions::quantize; private to io/, defined in
// gltf_quantize.cpp with meshoptimizer's meshopt_quantizeSnorm).
//
// Every shape is quantised in one frame: n = (x − o)/E per coordinate, o the
// centre of the box of the base and every baked shape, E its largest side
// (× 1.0001, so that a difference of two never leaves [−1, 1]), stored as
// 16-bit snorm q = round(n·32767). POSITION holds the base's q; target k
// holds q(shape_k) − q(base) (SHORT normalized, a difference of two
// quantised shapes, so that base + delta is exactly the quantised shape);
// the node's translation o and uniform scale E map them back. Elements are
// padded to 8 bytes (vertex attributes are 4-byte aligned). Each coordinate
// is then within step/2 of the float shape, step = E/32767: a vertex within
// √3·step/2, which quantizationError returns.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gltf_bake.h"
#include "gltf_builder.h"

namespace morph::io_detail {

/// Writes POSITION and the `count` targets of `deltas` quantised as above
/// into `primitive` (names into *names), and sets *translation, *scale for the
/// node; fails on a non-finite delta.
Status writeQuantizedTargets(const std::vector<glm::vec3>& base, int count, const BakedDeltas& deltas,
                             const std::string& path, GltfBuilder* b, tinygltf::Primitive* primitive,
                             tinygltf::Value::Array* names, std::vector<double>* translation,
                             std::vector<double>* scale, double* error);

}  // namespace morph::io_detail
