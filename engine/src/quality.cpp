#include "morph/quality.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages/volume.h"

namespace morph {

namespace {
double triangleArea(const std::vector<glm::vec3>& p, const Triangle& t) {
  const glm::dvec3 a(p[t[0]]), b(p[t[1]]), c(p[t[2]]);
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}
}  // namespace

double surfaceArea(const std::vector<glm::vec3>& p, const std::vector<Triangle>& triangles) {
  double area = 0.0;
  for (const Triangle& t : triangles) area += triangleArea(p, t);
  return area;
}

std::vector<std::array<uint32_t, 2>> uniqueEdges(const std::vector<Triangle>& triangles) {
  std::vector<std::array<uint32_t, 2>> edges;
  edges.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

namespace {
double edgeLength(const std::vector<glm::vec3>& p, const std::array<uint32_t, 2>& e) {
  return glm::length(glm::dvec3(p[e[1]]) - glm::dvec3(p[e[0]]));
}
}  // namespace

VolumeMeter::VolumeMeter(const MeshPair& pair)
    : pair_(&pair), boundary_(std::make_shared<const Boundary>(findBoundary(pair.vertexCount(), pair.triangles))) {
  v0_ = cappedVolume(pair.from, pair.triangles, *boundary_);
  v1_ = cappedVolume(pair.to, pair.triangles, *boundary_);
}

double VolumeMeter::volume(const std::vector<glm::vec3>& positions) const {
  return cappedVolume(positions, pair_->triangles, *boundary_);
}

double VolumeMeter::deviation(double t, double volume) const {
  const double scale = std::max(0.5 * (std::abs(v0_) + std::abs(v1_)), 1e-300);
  return std::abs(volume - ((1.0 - t) * v0_ + t * v1_)) / scale;
}

bool VolumeMeter::closed() const { return boundary_->closed(); }
size_t VolumeMeter::boundaryComponents() const { return boundary_->componentCount(); }

QualityMeter::QualityMeter(const MeshPair& pair, const std::vector<glm::vec3>* reference)
    : pair_(pair), reference_(reference), volume_(pair) {
  edges_ = uniqueEdges(pair.triangles);
  length0_.reserve(edges_.size());
  length1_.reserve(edges_.size());
  for (const auto& e : edges_) {
    length0_.push_back(edgeLength(pair.from, e));
    length1_.push_back(edgeLength(pair.to, e));
  }
  area0_.reserve(pair.triangles.size());
  area1_.reserve(pair.triangles.size());
  for (const Triangle& f : pair.triangles) {
    area0_.push_back(triangleArea(pair.from, f));
    area1_.push_back(triangleArea(pair.to, f));
  }
  a0_ = surfaceArea(pair.from, pair.triangles);
  a1_ = surfaceArea(pair.to, pair.triangles);
  diagonal_ = std::max(boundingDiagonal(pair), 1e-300);
}

void QualityMeter::add(double t, const std::vector<glm::vec3>& x, const std::vector<glm::vec3>* path) {
  const double volume = volume_.volume(x);
  const double area = surfaceArea(x, pair_.triangles);
  double sum = 0.0;
  size_t counted = 0;
  for (size_t i = 0; i < edges_.size(); ++i) {
    const double want = (1.0 - t) * length0_[i] + t * length1_[i];
    if (!(want > 0.0)) continue;
    sum += std::abs(edgeLength(x, edges_[i]) - want) / want;
    ++counted;
  }
  const double distortion = counted ? sum / double(counted) : 0.0;
  m_.t.push_back(t);
  m_.volume.push_back(volume);
  m_.area.push_back(area);
  m_.edge_distortion.push_back(distortion);
  const double a_scale = std::max(0.5 * (a0_ + a1_), 1e-300);
  m_.max_volume_deviation = std::max(m_.max_volume_deviation, volume_.deviation(t, volume));
  m_.max_area_deviation = std::max(m_.max_area_deviation, std::abs(area - ((1.0 - t) * a0_ + t * a1_)) / a_scale);
  m_.max_edge_distortion = std::max(m_.max_edge_distortion, distortion);
  size_t collapsed = 0;
  for (size_t f = 0; f < pair_.triangles.size(); ++f) {
    const double want = (1.0 - t) * area0_[f] + t * area1_[f];
    if (want > 0.0 && triangleArea(x, pair_.triangles[f]) < kCollapsedArea * want) ++collapsed;
  }
  m_.max_collapsed = std::max(m_.max_collapsed, collapsed);
  if (path) {
    double sum = 0.0, worst = 0.0;
    for (size_t v = 0; v < x.size(); ++v) {
      const double d = glm::length(glm::dvec3(x[v]) - glm::dvec3((*path)[v]));
      sum += d;
      worst = std::max(worst, d);
    }
    const double mean = sum / double(std::max<size_t>(x.size(), 1)) / diagonal_;
    m_.path_mean.push_back(mean);
    m_.max_path_mean = std::isnan(m_.max_path_mean) ? mean : std::max(m_.max_path_mean, mean);
    m_.max_path_vertex = std::isnan(m_.max_path_vertex) ? worst / diagonal_ : std::max(m_.max_path_vertex, worst / diagonal_);
  }
  if (reference_ && (std::isnan(m_.reference_t) || std::abs(t - 0.5) < std::abs(m_.reference_t - 0.5))) {
    double sq = 0.0, worst = 0.0;
    for (size_t v = 0; v < x.size(); ++v) {
      const double d = glm::length(glm::dvec3(x[v]) - glm::dvec3((*reference_)[v]));
      sq += d * d;
      worst = std::max(worst, d);
    }
    m_.reference_t = t;
    m_.reference_rms = std::sqrt(sq / double(std::max<size_t>(x.size(), 1))) / diagonal_;
    m_.reference_max = worst / diagonal_;
  }
}

}  // namespace morph
