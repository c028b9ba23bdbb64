#include "stages/normals.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace morph {
namespace {
}

bool parseNormalWeighting(const std::string& name, NormalWeighting* out) {
  if (name == "paper") *out = NormalWeighting::AreaTurn;
  else if (name == "gouraud") *out = NormalWeighting::Gouraud;
  else if (name == "angle") *out = NormalWeighting::Angle;
  else if (name == "area") *out = NormalWeighting::Area;
  else return false;
  return true;
}

const char* toString(NormalWeighting weighting) {
  switch (weighting) {
    case NormalWeighting::AreaTurn: return "paper";
    case NormalWeighting::Gouraud: return "gouraud";
    case NormalWeighting::Angle: return "angle";
    case NormalWeighting::Area: return "area";
  }
  return "?";
}

FaceFrames faceFrames(const std::vector<glm::vec3>& positions,
                      const std::vector<Triangle>& triangles) {
  FaceFrames f;
  f.normals.resize(triangles.size());
  f.areas.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    glm::dvec3 a(positions[t[0]]), b(positions[t[1]]), c(positions[t[2]]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    double len = glm::length(n);
    f.areas[i] = len;
    f.normals[i] = len > 0.0 ? n / len : glm::dvec3(0.0);
  }
  return f;
}

namespace {

double cornerAngle(const glm::dvec3& at, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 u = b - at, v = c - at;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// Normalises each sum; a sum that is negligible against its vertex's total
// weight (or has none) marks the vertex as missing.
void finishNormals(std::vector<glm::dvec3>* sums, const std::vector<double>& total,
                   std::vector<uint8_t>* missing) {
  for (size_t v = 0; v < sums->size(); ++v) {
    glm::dvec3& n = (*sums)[v];
    const double len = glm::length(n);
    if (total[v] > 0.0 && len > 1e-12 * total[v]) n /= len;
    else (*missing)[v] = 1;
  }
}

}  // namespace

VertexNormals vertexNormals(const MeshPair& pair, NormalWeighting weighting) {
  // One pass over the triangles. With c = (T2−T1)×(T3−T1) the face normal is
  // c/|c| and the area |c|/2, so the paper's weight times the normal,
  // (A_i/A_max)·(turn_i)·n_i, is turn_i·c_i/(2·A_max): A_max is the same for all
  // of a vertex's faces and cancels when the sum is normalised (it would only
  // matter for the sum's length, which is not used).
  const size_t n = pair.vertexCount();
  VertexNormals out;
  out.initial.assign(n, glm::dvec3(0.0));
  out.target.assign(n, glm::dvec3(0.0));
  std::vector<double> total1(n, 0.0), total2(n, 0.0);
  for (const Triangle& t : pair.triangles) {
    const glm::dvec3 a(pair.from[t[0]]), b(pair.from[t[1]]), c(pair.from[t[2]]);
    const glm::dvec3 a2(pair.to[t[0]]), b2(pair.to[t[1]]), c2(pair.to[t[2]]);
    const glm::dvec3 n1 = glm::cross(b - a, c - a), n2 = glm::cross(b2 - a2, c2 - a2);
    const double l1 = glm::length(n1), l2 = glm::length(n2);
    switch (weighting) {
      case NormalWeighting::AreaTurn: {
        if (l1 == 0.0 || l2 == 0.0) break;
        // arccos(n·n')/π, from atan2 (precise near 0 and π; scale-free).
        const double turn = std::atan2(glm::length(glm::cross(n1, n2)), glm::dot(n1, n2)) / kPi;
        for (uint32_t v : t) {
          out.initial[v] += turn * n1;
          out.target[v] += turn * n2;
          total1[v] += turn * l1;
          total2[v] += turn * l2;
        }
        break;
      }
      case NormalWeighting::Area:
        for (uint32_t v : t) {
          out.initial[v] += n1;
          out.target[v] += n2;
          total1[v] += l1;
          total2[v] += l2;
        }
        break;
      case NormalWeighting::Gouraud:
        for (uint32_t v : t) {
          if (l1 > 0.0) { out.initial[v] += n1 / l1; total1[v] += 1.0; }
          if (l2 > 0.0) { out.target[v] += n2 / l2; total2[v] += 1.0; }
        }
        break;
      case NormalWeighting::Angle:
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = t[k], p = t[(k + 1) % 3], q = t[(k + 2) % 3];
          if (l1 > 0.0) {
            const double w = cornerAngle(glm::dvec3(pair.from[v]), glm::dvec3(pair.from[p]), glm::dvec3(pair.from[q]));
            out.initial[v] += (w / l1) * n1;
            total1[v] += w;
          }
          if (l2 > 0.0) {
            const double w = cornerAngle(glm::dvec3(pair.to[v]), glm::dvec3(pair.to[p]), glm::dvec3(pair.to[q]));
            out.target[v] += (w / l2) * n2;
            total2[v] += w;
          }
        }
        break;
    }
  }
  std::vector<uint8_t> missing(n, 0);
  finishNormals(&out.initial, total1, &missing);
  finishNormals(&out.target, total2, &missing);
  // A vertex is missing a normal if either shape lacks one; make both zero.
  for (size_t v = 0; v < n; ++v) {
    if (missing[v]) {
      out.initial[v] = out.target[v] = glm::dvec3(0.0);
      ++out.missing;
    }
  }
  return out;
}

}  // namespace morph
