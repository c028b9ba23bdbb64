#include "paper/planes.h"

#include <cmath>
#include <cstdlib>

#include <glm/geometric.hpp>

namespace morph {

std::vector<Plane> candidatePlanes(int count) {
  if (count != 3 && count != 9 && count != 12) return {};
  const double h = std::sqrt(0.5);
  std::vector<Plane> planes = {
      {"YOZ", {1, 0, 0}},
      {"XOZ", {0, 1, 0}},
      {"XOY", {0, 0, 1}},
  };
  if (count >= 9) {
    // Each basic plane turned by ±45° about the next axis (x→y→z→x) in it.
    planes.push_back({"XOY+45x", {0, -h, h}});
    planes.push_back({"XOY-45x", {0, h, h}});
    planes.push_back({"XOZ+45z", {-h, h, 0}});
    planes.push_back({"XOZ-45z", {h, h, 0}});
    planes.push_back({"YOZ+45y", {h, 0, -h}});
    planes.push_back({"YOZ-45y", {h, 0, h}});
  }
  if (count >= 12) {
    // Each basic plane turned by 45° about its first axis, then 45° about
    // its second: R_y(45°)·R_x(45°)·z and its cyclic permutations.
    planes.push_back({"XOY+45x+45y", {0.5, -h, 0.5}});
    planes.push_back({"YOZ+45y+45z", {0.5, 0.5, -h}});
    planes.push_back({"XOZ+45z+45x", {-h, 0.5, 0.5}});
  }
  for (Plane& p : planes) p.normal = glm::normalize(p.normal);
  return planes;
}

bool parsePlane(const std::string& text, Plane* out, std::string* error) {
  double v[3];
  const char* s = text.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(s, &end);
    if (end == s) {
      *error = "plane '" + text + "' is not three numbers X,Y,Z";
      return false;
    }
    s = end;
    if (i < 2) {
      if (*s != ',') {
        *error = "plane '" + text + "' is not three numbers X,Y,Z";
        return false;
      }
      ++s;
    }
  }
  if (*s != '\0') {
    *error = "plane '" + text + "' has trailing characters";
    return false;
  }
  glm::dvec3 n(v[0], v[1], v[2]);
  double len = glm::length(n);
  if (!std::isfinite(len) || len == 0.0) {
    *error = "plane '" + text + "' has a zero or non-finite normal";
    return false;
  }
  out->name = "(" + text + ")";
  out->normal = n / len;
  return true;
}

}  // namespace morph
