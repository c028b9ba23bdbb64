// arap/system.cpp — ARAP's step 4: the cotangent stiffness matrix K of the
// initial mesh over the free vertices, and its LDLT factorisation with every
// pivot checked (arap/arap.h, ArapInterpolation::create).
#include <cstdio>

#include "arap/arap_model.h"

namespace morph::arap_detail {

std::vector<Eigen::Triplet<double>> assembleStiffness(const ArapModel& m) {
  // K_ij = Σ_f a_f ∇φ_i·∇φ_j over the free vertices (pinned ones are 0).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * m.faces.size());
  for (const Face& f : m.faces) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t ri = m.row[f.v[i]];
      if (ri == ArapModel::kPinned) continue;
      for (int j = 0; j < 3; ++j) {
        const uint32_t rj = m.row[f.v[j]];
        if (rj == ArapModel::kPinned) continue;
        entries.emplace_back(int(ri), int(rj), f.agrad[i].dot(f.grad[j]));
      }
    }
  }
  return entries;
}

Status factorise(const std::vector<Eigen::Triplet<double>>& entries, uint32_t rows, const Thinnest& thinnest,
                 ArapModel* m) {
  if (rows == 0) return Status::success();
  const size_t n = m->row.size();
  Eigen::SparseMatrix<double> k(rows, rows);
  k.setFromTriplets(entries.begin(), entries.end());
  m->ldlt.compute(k);
  // Eigen's LDLT stops only at a pivot of exactly 0 (those after it are
  // not computed); a negative, infinite or NaN one is as fatal to the
  // solve, so every pivot must be positive and finite.
  Eigen::Index bad = -1;
  const Eigen::VectorXd& pivots = m->ldlt.vectorD();
  for (Eigen::Index i = 0; i < pivots.size() && bad < 0; ++i)
    if (!(pivots(i) > 0.0) || !std::isfinite(pivots(i))) bad = i;
  if (bad < 0 && m->ldlt.info() != Eigen::Success) bad = 0;
  if (bad < 0) return Status::success();
  // The pivot's row in the original order, and its vertex.
  const Eigen::Index r = m->ldlt.permutationPinv().indices()(bad);
  uint32_t vertex = 0;
  while (vertex < n && m->row[vertex] != uint32_t(r)) ++vertex;
  char why[256];
  std::snprintf(why, sizeof why,
                "arap: the system matrix is not positive definite in floating point (the pivot of vertex %u is "
                "not a positive number; the thinnest triangle, %zu, has an angle of sine %.3g)",
                vertex, thinnest.triangle, thinnest.sine);
  return Status::failure(why);
}

}  // namespace morph::arap_detail
