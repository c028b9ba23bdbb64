#include "morph/normals.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace morph {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

bool parseNormalWeighting(const std::string& name, NormalWeighting* out) {
  if (name == "paper") *out = NormalWeighting::Paper;
  else if (name == "gouraud") *out = NormalWeighting::Gouraud;
  else if (name == "angle") *out = NormalWeighting::Angle;
  else if (name == "area") *out = NormalWeighting::Area;
  else return false;
  return true;
}

const char* toString(NormalWeighting weighting) {
  switch (weighting) {
    case NormalWeighting::Paper: return "paper";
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

// Sums weight·normal per vertex and normalises; vertices whose sum is
// negligible against their total weight get zero.
void accumulate(const std::vector<glm::vec3>& positions, const std::vector<Triangle>& triangles,
                const FaceFrames& faces, const std::vector<double>& face_weight,
                const std::vector<double>* area_max, NormalWeighting weighting,
                std::vector<glm::dvec3>* out, size_t* missing_mask_count,
                std::vector<uint8_t>* missing) {
  const size_t n = positions.size();
  std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
  std::vector<double> total(n, 0.0);
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (faces.areas[i] == 0.0) continue;
    const Triangle& t = triangles[i];
    for (int k = 0; k < 3; ++k) {
      uint32_t v = t[k];
      double w = 1.0;
      switch (weighting) {
        case NormalWeighting::Paper:
          w = (faces.areas[i] / (*area_max)[v]) * face_weight[i];
          break;
        case NormalWeighting::Gouraud: w = 1.0; break;
        case NormalWeighting::Angle:
          w = cornerAngle(glm::dvec3(positions[v]), glm::dvec3(positions[t[(k + 1) % 3]]),
                          glm::dvec3(positions[t[(k + 2) % 3]]));
          break;
        case NormalWeighting::Area: w = faces.areas[i]; break;
      }
      sum[v] += w * faces.normals[i];
      total[v] += w;
    }
  }
  out->assign(n, glm::dvec3(0.0));
  for (size_t v = 0; v < n; ++v) {
    double len = glm::length(sum[v]);
    if (total[v] > 0.0 && len > 1e-12 * total[v]) {
      (*out)[v] = sum[v] / len;
    } else if (!(*missing)[v]) {
      (*missing)[v] = 1;
      ++*missing_mask_count;
    }
  }
}

}  // namespace

VertexNormals vertexNormals(const MeshPair& pair, NormalWeighting weighting) {
  const FaceFrames f1 = faceFrames(pair.from, pair.triangles);
  const FaceFrames f2 = faceFrames(pair.to, pair.triangles);
  const size_t n = pair.vertexCount();

  std::vector<double> turn;  // arccos(n_i · n'_i) / π per face
  std::vector<double> amax1, amax2;
  if (weighting == NormalWeighting::Paper) {
    turn.resize(pair.triangles.size());
    for (size_t i = 0; i < turn.size(); ++i) {
      double c = std::clamp(glm::dot(f1.normals[i], f2.normals[i]), -1.0, 1.0);
      // acos loses precision near ±1; the angle from atan2 does not.
      double s = glm::length(glm::cross(f1.normals[i], f2.normals[i]));
      turn[i] = (f1.areas[i] == 0.0 || f2.areas[i] == 0.0) ? 0.0 : std::atan2(s, c) / kPi;
    }
    amax1.assign(n, 0.0);
    amax2.assign(n, 0.0);
    for (size_t i = 0; i < pair.triangles.size(); ++i) {
      for (uint32_t v : pair.triangles[i]) {
        amax1[v] = std::max(amax1[v], f1.areas[i]);
        amax2[v] = std::max(amax2[v], f2.areas[i]);
      }
    }
  }
  VertexNormals out;
  std::vector<uint8_t> missing(n, 0);
  accumulate(pair.from, pair.triangles, f1, turn, &amax1, weighting, &out.initial, &out.missing,
             &missing);
  accumulate(pair.to, pair.triangles, f2, turn, &amax2, weighting, &out.target, &out.missing,
             &missing);
  // A vertex is missing a normal if either shape lacks one; make both zero.
  for (size_t v = 0; v < n; ++v) {
    if (missing[v]) out.initial[v] = out.target[v] = glm::dvec3(0.0);
  }
  return out;
}

}  // namespace morph
