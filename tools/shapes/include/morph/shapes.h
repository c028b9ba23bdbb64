// morph/shapes.h — synthetic mesh pairs made in code, for the demo, tests and
// benchmarks (the project ships no mesh files of its own).
#pragma once

#include <glm/vec3.hpp>

#include "morph/mesh.h"

namespace morph {

/// An axis-aligned cube [-1, 1]^3 with each face split into n × n quads (two
/// triangles each), closed and counter-clockwise seen from outside; shared
/// corner and edge vertices are welded. n ≥ 1: 6n² · 2 triangles.
Mesh cubeMesh(int n);

/// A closed prism along z from 0 to `length` with `sides` vertices per ring on
/// a circle of radius `radius` and `rings` rings (rings ≥ 2, sides ≥ 3), each
/// end capped by a fan from the ring's first vertex. Triangles:
/// 2·sides·(rings − 1) + 2·(sides − 2); rodMesh(4, 10, …) is the paper's
/// 76-triangle rod.
Mesh rodMesh(int sides, int rings, double radius, double length);

/// A closed capsule (cylinder with hemispherical ends) along z, from 0 to
/// `length` between the caps' centres, radius `radius`.
Mesh capsuleMesh(int sides, int rings, int cap_rings, double radius, double length);

/// The same mesh with every position turned by `angle` radians about the axis
/// through `origin` with direction `axis` (normalised here).
Mesh rotated(const Mesh& mesh, const glm::dvec3& axis, double angle,
             const glm::dvec3& origin = glm::dvec3(0.0));

/// A rod-like mesh along z twisted: the point at height z turns about the z
/// axis by angle·z/length.
Mesh twisted(const Mesh& mesh, double angle, double length);

/// A rod-like mesh along z bent in the XOZ plane: the part above z0 is bent on
/// a circle so that its end turns by `angle` about the y axis; below z0 it
/// stays. Lengths along the axis are kept.
Mesh bent(const Mesh& mesh, double angle, double z0, double length);

}  // namespace morph
