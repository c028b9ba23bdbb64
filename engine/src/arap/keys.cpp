// arap/keys.cpp — the ARAP shapes at interior times: every key's right-hand
// side, one multi-column solve on the one factorisation, and the centroid
// rule (arap/arap.h; ArapInterpolation::shape and shapes both come here).
//
// Bits: a key's right-hand side is summed per row over the row's triangles
// in triangle order (as the scatter over triangles did), its column of the
// solve does not depend on the other columns (SparseFactor::solve), and its
// centroid shift is summed over the triangles in order; so a key's shape is
// the same whatever the threads and whichever keys come with it.
#include <cmath>

#include "arap/arap_model.h"
#include "stages/parallel.h"

namespace morph::arap_detail {
namespace {

constexpr size_t kChunk = 2048;  // triangles or vertices per chunk handed out

// Runs body(i) for i in [0, n) on `workers` threads, in chunks.
template <typename Body>
void forChunks(unsigned workers, size_t n, Body body) {
  detail::ChunkQueue queue(n, kChunk);
  detail::runWorkers(workers, [&](unsigned) {
    size_t begin, end;
    while (queue.take(&begin, &end))
      for (size_t i = begin; i < end; ++i) body(i);
  });
}

// The right-hand sides of the keys `ts`, one row per free vertex in the
// factor's order and three columns per key: row r, key k holds
// Σ_f A_f(t_k)·a_f∇φ_i over the triangles f of r's vertex (corner i), with
// A_f(t)·a∇φ_i = R(tφ)·((1 − t)·a∇φ_i + t·S·a∇φ_i).
std::vector<double> rightHandSides(const ArapModel& m, const std::vector<double>& ts, unsigned threads) {
  const size_t keys = ts.size(), cols = 3 * keys, faces = m.faces.size();
  // Per triangle and key: cos and sin of t·φ_f.
  std::vector<double> cs(2 * keys * faces);
  forChunks(detail::workersFor(threads, faces, kChunk, 1), faces, [&](size_t f) {
    for (size_t k = 0; k < keys; ++k) {
      const double phi = ts[k] * m.faces[f].angle;
      cs[2 * (f * keys + k)] = std::cos(phi);
      cs[2 * (f * keys + k) + 1] = std::sin(phi);
    }
  });
  const std::vector<uint32_t>& position = m.factor.position();
  std::vector<double> y(position.size() * cols, 0.0);
  const size_t n = m.row.size();
  forChunks(detail::workersFor(threads, n, kChunk, 1), n, [&](size_t v) {
    const uint32_t r = m.row[v];
    if (r >= ArapModel::kPinned) return;
    double* yr = y.data() + size_t(position[r]) * cols;
    for (uint32_t p = m.incident_start[v]; p < m.incident_start[v + 1]; ++p) {
      const size_t fi = m.incident[p];
      const Face& f = m.faces[fi];
      const int i = f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
      for (size_t k = 0; k < keys; ++k) {
        const double t = ts[k], c = cs[2 * (fi * keys + k)], s = cs[2 * (fi * keys + k) + 1];
        const Vec3 g = turn(f.axis, c, s, (1.0 - t) * f.agrad(i) + t * f.sagrad(i));
        for (int d = 0; d < 3; ++d) yr[3 * k + size_t(d)] += g[d];
      }
    }
  });
  return y;
}

// Key k's shape from the solved columns x (the factor's order): the solution
// moved per component so that its centroid follows the centroid path, linear
// vertices on their straight lines.
void placeKey(const ArapModel& m, const std::vector<double>& x, size_t cols, size_t k, double t, glm::dvec3* out) {
  const std::vector<uint32_t>& position = m.factor.position();
  auto solved = [&](uint32_t v) -> Vec3 {
    const uint32_t r = m.row[v];
    if (r == ArapModel::kPinned) return Vec3::Zero();
    const double* p = x.data() + size_t(position[r]) * cols + 3 * k;
    return Vec3(p[0], p[1], p[2]);
  };
  std::vector<Vec3> shift(m.stats.components, Vec3::Zero());
  for (const Face& f : m.faces) {
    const uint32_t c = m.component[f.v[0]];
    for (int i = 0; i < 3; ++i) shift[c] += (f.area / 3.0) * solved(f.v[i]);
  }
  for (size_t c = 0; c < shift.size(); ++c) {
    const Vec3 want = screwPoint(m.centroid_path[c], m.centroid_from[c], m.centroid_to[c], t);
    shift[c] = want - shift[c] / m.component_area[c];
  }
  for (uint32_t v = 0; v < m.from.size(); ++v) {
    if (m.row[v] == ArapModel::kLinear) {
      out[v] = (1.0 - t) * glm::dvec3(m.from[v]) + t * glm::dvec3(m.to[v]);
    } else {
      const Vec3 p = solved(v) + shift[m.component[v]];
      out[v] = glm::dvec3(p.x(), p.y(), p.z());
    }
  }
}

}  // namespace

void solveKeys(const ArapModel& m, const std::vector<double>& ts, unsigned threads, glm::dvec3* const* out) {
  if (ts.empty()) return;
  const size_t cols = 3 * ts.size();
  std::vector<double> x = rightHandSides(m, ts, threads);
  m.factor.solve(x.data(), cols);
  detail::ChunkQueue queue(ts.size(), 1);
  detail::runWorkers(detail::workersFor(threads, ts.size(), 1, 1), [&](unsigned) {
    size_t begin, end;
    while (queue.take(&begin, &end))
      for (size_t k = begin; k < end; ++k) placeKey(m, x, cols, k, ts[k], out[k]);
  });
}

}  // namespace morph::arap_detail
