// One candidate plane of the paper's pipeline (paper/trial.h).
#include "paper/trial.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "morph/plan_layout.h"

namespace morph::paper {
namespace {

// Classifies the vertices for one plane: directory flags and nearest donors.
NearestSource donorsFor(const MeshPair& pair, const PlanOptions& options, const Stage& s,
                        const glm::dvec3& u, std::vector<uint8_t>* directory) {
  const size_t n = pair.vertexCount();
  const double sin_limit = std::sin(options.directory_angle);
  directory->assign(n, 0);
  for (size_t v = 0; v < n; ++v) {
    const glm::dvec3& n1 = s.normals.initial[v];
    (*directory)[v] = glm::dot(n1, n1) > 0.0 && std::abs(glm::dot(n1, u)) <= sin_limit;
  }
  return nearestSources(s.steal(), *directory, &pair.from);
}

}  // namespace

Donors findDonors(const MeshPair& pair, const PlanOptions& options, const Stage& s,
                  const glm::dvec3& u) {
  Donors d;
  d.nearest = donorsFor(pair, options, s, u, &d.directory);
  return d;
}

// Vertex v's arc for the plane with unit normal u, in double precision, and
// its kind; counts the directory and unreached vertices.
Arc planeArc(const MeshPair& pair, const Stage& s, const glm::dvec3& u, const Donors& donors,
             size_t v, KindCounts* counts, uint32_t* kind) {
  Arc arc;
  *kind = gpu::MORPH_KIND_LINE;
  if (donors.directory[v]) {
    ++counts->directory;
    arc = s.own[v];
    if (arc.isArc()) *kind = gpu::MORPH_KIND_OWN;
  } else if (donors.nearest.source[v] == NearestSource::kNoSource) {
    ++counts->unreached;
    arc.linear = LinearReason::ZeroAngle;
  } else {
    const Arc& donor = s.own[donors.nearest.source[v]];
    const double theta = donor.isArc() ? donor.theta : 0.0;
    const double sense = donor.isArc() && glm::dot(donor.axis, u) < 0.0 ? -1.0 : 1.0;
    const bool has_own = s.own[v].isArc();
    arc = planeCircle(glm::dvec3(pair.from[v]), glm::dvec3(pair.to[v]), u, theta,
                      has_own ? &s.own[v].centre : nullptr, sense, s.tiny);
    if (arc.isArc()) *kind = has_own ? gpu::MORPH_KIND_PLANE : gpu::MORPH_KIND_FALLBACK;
  }
  return arc;
}

void addCounts(const KindCounts& add, KindCounts* to) {
  to->own += add.own;
  to->plane += add.plane;
  to->fallback += add.fallback;
  to->linear += add.linear;
  to->directory += add.directory;
  to->unreached += add.unreached;
}

void countKind(uint32_t kind, KindCounts* counts) {
  if (kind == gpu::MORPH_KIND_LINE) ++counts->linear;
  else if (kind == gpu::MORPH_KIND_OWN) ++counts->own;
  else if (kind == gpu::MORPH_KIND_PLANE) ++counts->plane;
  else ++counts->fallback;
}

// One candidate's t = 0.5 shape and counts, straight from the geometry of
// planeCircle without building arcs: the centre C± = M ± |CM|·ŝ with
// ŝ = (u × d'')/|d''|; C+ is nearer the own centre O when (O − M)·ŝ ≥ 0; the
// arc's midpoint lies opposite C at distance r − |CM| = (|d''|/2)·tan(θ/4)
// from M. packPlan builds the same arcs with planeCircle; a test checks that
// the packed plan's t = 0.5 volume equals the one recorded here.
PlaneTrial tryPlane(const MeshPair& pair, const PlanOptions& options, const Stage& s,
                    const Plane& plane) {
  PlaneTrial trial;
  trial.plane = plane;
  const glm::dvec3 u = plane.normal;
  std::vector<uint8_t> directory;
  const NearestSource nearest = donorsFor(pair, options, s, u, &directory);
  const size_t n = pair.vertexCount();
  std::vector<glm::vec3> half(n);
  KindCounts& c = trial.counts;
  for (size_t v = 0; v < n; ++v) {
    const glm::dvec3 p(pair.from[v]), q(pair.to[v]);
    glm::dvec3 h = 0.5 * (p + q);
    if (directory[v]) {
      ++c.directory;
      h = glm::dvec3(s.own_half[v]);
      ++(s.own[v].isArc() ? c.own : c.linear);
    } else if (nearest.source[v] == NearestSource::kNoSource) {
      ++c.unreached;
      ++c.linear;
    } else {
      const uint32_t donor = nearest.source[v];
      const glm::dvec3 d = q - p;
      const double along = glm::dot(d, u);
      const glm::dvec3 dpp = d - along * u;
      const double chord = glm::length(dpp);
      if (!s.own[donor].isArc() || !(chord > s.tiny)) {
        ++c.linear;
      } else {
        const glm::dvec3 side = glm::cross(u, dpp) / chord;
        const glm::dvec3 mid = p + 0.5 * dpp;
        bool plus;
        if (s.own[v].isArc()) {
          plus = glm::dot(s.own[v].centre - mid, side) >= 0.0;
          ++c.plane;
        } else {
          plus = !(glm::dot(s.own[donor].axis, u) < 0.0);
          ++c.fallback;
        }
        const double bulge = 0.5 * chord * s.own_tan_quarter[donor];
        h = mid + (plus ? -bulge : bulge) * side + (0.5 * along) * u;
      }
    }
    half[v] = glm::vec3(h);
  }
  trial.volume_half = cappedVolume(half, pair.triangles, s.boundary, s.apex);
  trial.deviation = std::abs(0.5 * (s.volume_initial + s.volume_target) - trial.volume_half);
  for (size_t g = 0; g < s.groupCount(); ++g) trial.part_volume_half.push_back(partVolume(s.group(g), half));
  return trial;
}

}  // namespace morph::paper
