#include "axis/vertex_axis.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

#include "stages/circle.h"
#include "regions/parts.h"
#include "stages/topology.h"
#include "stages/pack.h"
#include "stages/volume.h"
#include "stages/parallel.h"

namespace morph {
namespace {


// Axis and angle of a rotation matrix; near π the antisymmetric part vanishes
// and the axis comes from the symmetric part R + Rᵀ = 2cosθ·I + 2(1 − cosθ)·wwᵀ.
// *half_turn: the turn is π to the precision of float input (2 sinθ below
// kHalfTurnSine: within 5e-5 rad of π, where the fit's sinθ·w is rounding of
// the positions, about 1e-7 relative), so the sense of the axis is arbitrary
// (orientHalfTurns sets it). Taking the other sense there moves a vertex at
// most 5e-5 of its radius off the exact path.
constexpr double kHalfTurnSine = 1e-4;

bool axisAngle(const Eigen::Matrix3d& r, glm::dvec3* axis, double* angle, bool* half_turn) {
  const glm::dvec3 v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sinθ·w
  const double s2 = glm::length(v), c2 = r.trace() - 1.0;                       // 2 sinθ, 2 cosθ
  *angle = std::atan2(s2, c2);
  if (*angle < 1e-9) return false;
  if (*angle < kPi - 1e-3) {
    *axis = v / s2;
    return true;
  }
  const double cos_t = 0.5 * c2;
  Eigen::Matrix3d b = 0.5 * (r + r.transpose());
  b.diagonal().array() -= cos_t;  // (1 − cosθ)·wwᵀ
  int k = 0;
  b.diagonal().maxCoeff(&k);
  glm::dvec3 w(b(0, k), b(1, k), b(2, k));
  const double len = glm::length(w);
  if (!(len > 0.0)) return false;
  w /= len;
  if (glm::dot(w, v) < 0.0) w = -w;  // the sense sinθ·w still carries
  *axis = w;
  *half_turn = s2 < kHalfTurnSine;
  return true;
}

// Gives every half turn of a connected part one sense (axis/vertex_axis.h):
// the part's first half-turn vertex's axis w, pointed (rule (a) of
// arap/arap.h) from the plane through the part's area-weighted surface
// centroid perpendicular to w towards the part's first vertex at least 1e-4
// of its radius off that plane, else (a flat part in that plane) so that its
// largest coordinate is positive; each half-turn vertex's axis is then the
// one of ±axis within 90° of w.
void orientHalfTurns(const MeshPair& pair, std::vector<VertexRotation>* rotations) {
  if (std::none_of(rotations->begin(), rotations->end(), [](const VertexRotation& r) { return r.half_turn; })) return;
  const MeshParts parts = findParts(pair.vertexCount(), pair.triangles);
  for (const MeshPart& part : parts.parts) {
    glm::dvec3 w(0.0);
    for (uint32_t v : part.vertices)
      if ((*rotations)[v].half_turn) {
        w = (*rotations)[v].axis;
        break;
      }
    if (glm::dot(w, w) == 0.0) continue;
    glm::dvec3 centroid(0.0);
    double area = 0.0;
    for (const Triangle& t : part.triangles) {
      const glm::dvec3 a(pair.from[part.vertices[t[0]]]), b(pair.from[part.vertices[t[1]]]),
          c(pair.from[part.vertices[t[2]]]);
      const double weight = 0.5 * glm::length(glm::cross(b - a, c - a));
      centroid += weight * (a + b + c) / 3.0;
      area += weight;
    }
    if (area > 0.0) centroid /= area;
    else centroid = glm::dvec3(pair.from[part.vertices[0]]);
    double radius = 0.0;
    for (uint32_t v : part.vertices) radius = std::max(radius, glm::length(glm::dvec3(pair.from[v]) - centroid));
    bool decided = false;
    for (uint32_t v : part.vertices) {
      const double off = glm::dot(w, glm::dvec3(pair.from[v]) - centroid);
      if (std::abs(off) >= 1e-4 * radius && off != 0.0) {
        if (off < 0.0) w = -w;
        decided = true;
        break;
      }
    }
    if (!decided) {
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(w[i]) > std::abs(w[k])) k = i;
      if (w[k] < 0.0) w = -w;
    }
    for (uint32_t v : part.vertices) {
      VertexRotation& r = (*rotations)[v];
      if (r.half_turn && glm::dot(r.axis, w) < 0.0) r.axis = -r.axis;
    }
  }
}

// Vertex v's rotation; `ring` and `mark` are scratch (mark: n entries, never
// equal to v before the call).
VertexRotation bestFitRotation(const MeshPair& pair, const Adjacency& adj, uint32_t v, std::vector<uint32_t>* ring,
                               std::vector<uint32_t>* mark) {
  ring->clear();
  auto add = [&](uint32_t x) {
    if ((*mark)[x] != v) {
      (*mark)[x] = v;
      ring->push_back(x);
    }
  };
  add(v);
  for (uint32_t i = adj.offsets[v]; i < adj.offsets[v + 1]; ++i) {
    const uint32_t a = adj.neighbours[i];
    add(a);
    for (uint32_t j = adj.offsets[a]; j < adj.offsets[a + 1]; ++j) add(adj.neighbours[j]);
  }
  VertexRotation rot;
  if (ring->size() < 3) return rot;
  glm::dvec3 ca(0.0), cb(0.0);
  for (uint32_t x : *ring) {
    ca += glm::dvec3(pair.from[x]);
    cb += glm::dvec3(pair.to[x]);
  }
  ca /= double(ring->size());
  cb /= double(ring->size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (uint32_t x : *ring) {
    const glm::dvec3 a = glm::dvec3(pair.from[x]) - ca, b = glm::dvec3(pair.to[x]) - cb;
    h += Eigen::Vector3d(a.x, a.y, a.z) * Eigen::Vector3d(b.x, b.y, b.z).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  // A rotation is determined when the neighbourhood spans a plane.
  if (!(sigma(1) > 1e-12 * std::max(sigma(0), 1e-300))) return rot;
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  rot.turns = axisAngle(r, &rot.axis, &rot.angle, &rot.half_turn);
  if (!rot.turns) rot = VertexRotation{};
  return rot;
}

}  // namespace

std::vector<VertexRotation> vertexRotations(const MeshPair& pair, const Adjacency& adj, unsigned threads) {
  const size_t n = pair.vertexCount();
  std::vector<VertexRotation> out(n);
  constexpr size_t kChunk = 512;
  detail::ChunkQueue chunks(n, kChunk);
  detail::runWorkers(detail::workersFor(threads, n, kChunk, 1), [&](unsigned) {
    std::vector<uint32_t> ring;   // the neighbourhood of one vertex
    std::vector<uint32_t> mark(n, UINT32_MAX);
    size_t begin, end;
    while (chunks.take(&begin, &end)) {
      for (uint32_t v = uint32_t(begin); v < end; ++v) out[v] = bestFitRotation(pair, adj, v, &ring, &mark);
    }
  });
  return out;
}

Status buildVertexAxisPlan(const MeshPair& pair, Plan* out) {
  const size_t n = pair.vertexCount();
  const Adjacency adj = buildAdjacency(n, pair.triangles);
  const double tiny = 1e-12 * std::max(boundingDiagonal(pair), 1e-300);
  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets = pair.to;
  PlaneTrial trial;
  trial.plane = Plane{"per-vertex axes", glm::dvec3(0.0)};
  std::vector<VertexRotation> rotations = vertexRotations(pair, adj);
  orientHalfTurns(pair, &rotations);
  for (uint32_t v = 0; v < n; ++v) {
    const glm::dvec3 p(pair.from[v]), q(pair.to[v]);
    Arc arc;
    arc.linear = LinearReason::ZeroAngle;
    const VertexRotation& rot = rotations[v];
    if (rot.turns) arc = planeCircle(p, q, rot.axis, rot.angle, nullptr, 1.0, tiny);
    packArc(arc, pair.from[v], pair.to[v], gpu::MORPH_KIND_OWN, &plan.records[v], &plan.axes[v]);
    if (gpu::morphKind(plan.axes[v]) == gpu::MORPH_KIND_OWN) ++trial.counts.own;
    else ++trial.counts.linear;
  }
  const Boundary boundary = findBoundary(adj, pair.triangles);
  finishSingleTrial(pair, boundary, trial, &plan);
  *out = std::move(plan);
  return Status::success();
}

}  // namespace morph
