#include "morph/shapes.h"

#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

namespace morph {
namespace {

// A closed surface of revolution about z: profile (ρ, z) points strictly
// between two poles, each ring `sides` vertices; poles closed by fans.
Mesh revolve(const std::vector<std::pair<double, double>>& profile, double z_bottom, double z_top,
             int sides) {
  Mesh m;
  m.positions.push_back(glm::vec3(0.0f, 0.0f, float(z_bottom)));
  for (const auto& [rho, z] : profile) {
    for (int i = 0; i < sides; ++i) {
      double phi = 2.0 * kPi * i / sides;
      m.positions.push_back(glm::vec3(float(rho * std::cos(phi)), float(rho * std::sin(phi)), float(z)));
    }
  }
  const uint32_t top = uint32_t(m.positions.size());
  m.positions.push_back(glm::vec3(0.0f, 0.0f, float(z_top)));
  auto ring = [&](size_t j, int i) { return uint32_t(1 + j * sides + (i % sides)); };
  for (int i = 0; i < sides; ++i) m.triangles.push_back({0u, ring(0, i + 1), ring(0, i)});
  for (size_t j = 0; j + 1 < profile.size(); ++j) {
    for (int i = 0; i < sides; ++i) {
      m.triangles.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)});
    }
  }
  const size_t last = profile.size() - 1;
  for (int i = 0; i < sides; ++i) m.triangles.push_back({top, ring(last, i), ring(last, i + 1)});
  return m;
}

}  // namespace

Mesh cubeMesh(int n) {
  if (n < 1) n = 1;
  Mesh m;
  std::map<std::tuple<float, float, float>, uint32_t> index;
  std::vector<float> c(n + 1);
  for (int k = 0; k <= n; ++k) c[k] = float(2.0 * k / n - 1.0);
  // Outward normal axis, sign, and tangents (a, b) with a × b = normal.
  struct Face { int axis; float sign; int a, b; };
  const Face faces[6] = {{0, 1, 1, 2}, {0, -1, 2, 1}, {1, 1, 2, 0},
                         {1, -1, 0, 2}, {2, 1, 0, 1}, {2, -1, 1, 0}};
  for (const Face& f : faces) {
    std::vector<uint32_t> grid((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        float p[3];
        p[f.axis] = f.sign;
        p[f.a] = c[i];
        p[f.b] = c[j];
        auto key = std::make_tuple(p[0], p[1], p[2]);
        auto it = index.find(key);
        if (it == index.end()) {
          it = index.emplace(key, uint32_t(m.positions.size())).first;
          m.positions.push_back(glm::vec3(p[0], p[1], p[2]));
        }
        grid[j * (n + 1) + i] = it->second;
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        uint32_t v00 = grid[j * (n + 1) + i], v10 = grid[j * (n + 1) + i + 1];
        uint32_t v01 = grid[(j + 1) * (n + 1) + i], v11 = grid[(j + 1) * (n + 1) + i + 1];
        m.triangles.push_back({v00, v10, v11});
        m.triangles.push_back({v00, v11, v01});
      }
    }
  }
  return m;
}

Mesh rodMesh(int sides, int rings, double radius, double length) {
  if (sides < 3) sides = 3;
  if (rings < 2) rings = 2;
  Mesh m;
  for (int j = 0; j < rings; ++j) {
    double z = length * j / (rings - 1);
    for (int i = 0; i < sides; ++i) {
      double phi = 2.0 * kPi * i / sides + kPi / sides;
      m.positions.push_back(
          glm::vec3(float(radius * std::cos(phi)), float(radius * std::sin(phi)), float(z)));
    }
  }
  auto v = [&](int j, int i) { return uint32_t(j * sides + (i % sides)); };
  for (int j = 0; j + 1 < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      m.triangles.push_back({v(j, i), v(j, i + 1), v(j + 1, i + 1)});
      m.triangles.push_back({v(j, i), v(j + 1, i + 1), v(j + 1, i)});
    }
  }
  for (int i = 1; i + 1 < sides; ++i) {
    m.triangles.push_back({v(0, 0), v(0, i + 1), v(0, i)});
    m.triangles.push_back({v(rings - 1, 0), v(rings - 1, i), v(rings - 1, i + 1)});
  }
  return m;
}

Mesh capsuleMesh(int sides, int rings, int cap_rings, double radius, double length) {
  if (sides < 3) sides = 3;
  if (rings < 2) rings = 2;
  if (cap_rings < 1) cap_rings = 1;
  std::vector<std::pair<double, double>> profile;
  for (int k = 1; k <= cap_rings; ++k) {
    double b = -0.5 * kPi + 0.5 * kPi * k / cap_rings;
    profile.push_back({radius * std::cos(b), radius * std::sin(b)});
  }
  for (int j = 1; j + 1 < rings; ++j) profile.push_back({radius, length * j / (rings - 1)});
  for (int k = 0; k < cap_rings; ++k) {
    double b = 0.5 * kPi * k / cap_rings;
    profile.push_back({radius * std::cos(b), length + radius * std::sin(b)});
  }
  return revolve(profile, -radius, length + radius, sides);
}

Mesh rotated(const Mesh& mesh, const glm::dvec3& axis, double angle, const glm::dvec3& origin) {
  const glm::dvec3 k = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle);
  Mesh out = mesh;
  for (glm::vec3& p : out.positions) {
    glm::dvec3 v = glm::dvec3(p) - origin;
    v = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
    p = glm::vec3(v + origin);
  }
  return out;
}

Mesh twisted(const Mesh& mesh, double angle, double length) {
  Mesh out = mesh;
  for (glm::vec3& p : out.positions) {
    double a = angle * double(p.z) / length;
    double c = std::cos(a), s = std::sin(a);
    p = glm::vec3(float(c * p.x - s * p.y), float(s * p.x + c * p.y), p.z);
  }
  return out;
}

Mesh bent(const Mesh& mesh, double angle, double z0, double length) {
  Mesh out = mesh;
  if (angle == 0.0) return out;
  const double span = length - z0;
  const double r = span / angle;  // radius of the bent centre line
  for (glm::vec3& p : out.positions) {
    double s = double(p.z) - z0;
    if (s <= 0.0) continue;
    double extra = s > span ? s - span : 0.0;
    double phi = (s > span ? span : s) / r;
    double x = p.x;
    double nx = r - (r - x) * std::cos(phi) + extra * std::sin(phi);
    double nz = z0 + (r - x) * std::sin(phi) + extra * std::cos(phi);
    p = glm::vec3(float(nx), p.y, float(nz));
  }
  return out;
}

}  // namespace morph
