// arap/polar.cpp — ARAP's step 1: per triangle the map A_f from the initial to
// the target triangle and its polar decomposition A_f = R_f·S_f (arap/arap.h,
// items 1 and 2).
#include <algorithm>

#include "arap/arap_model.h"
#include "stages/parallel.h"

// GCC 12 inlines Eigen's 3×3 JacobiSVD into buildFaces and then warns that
// its singular values may be used uninitialised (they are always computed):
// a false positive, silenced for this file only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace morph::arap_detail {
namespace {

// Sine of the angle between a triangle's edges at or below this: degenerate.
constexpr double kDegenerateSine = 1e-8;

// The affine map W·V⁻¹ of triangle `tri`, the initial one's edges e1, e2 and
// normal nrm (of length nl) given: the columns [e1, e2, n/√|n|] go to the
// target's [e1', e2', n'/√|n'|] (a zero column for a degenerate target).
Mat3 triangleMap(const MeshPair& pair, const Triangle& tri, const Vec3& e1, const Vec3& e2, const Vec3& nrm,
                 double nl) {
  const Vec3 q0 = eig(pair.to[tri[0]]), q1 = eig(pair.to[tri[1]]), q2 = eig(pair.to[tri[2]]);
  const Vec3 g1 = q1 - q0, g2 = q2 - q0, nrm_t = g1.cross(g2);
  const double nlt = nrm_t.norm();
  Mat3 v, w;
  v << e1, e2, nrm / std::sqrt(nl);
  w << g1, g2, (nlt > 0.0 ? Vec3(nrm_t / std::sqrt(nlt)) : Vec3::Zero());
  return w * v.inverse();
}

// The polar decomposition of `a` via its SVD into f->s (S_f) and f->axis,
// f->angle (R_f as the turn of its unit quaternion with w ≥ 0); counts a
// singular map and a half turn.
void polarDecompose(const Mat3& a, Face* f, ArapStats* st) {
  const Eigen::JacobiSVD<Mat3> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 d = Mat3::Identity();
  const double det_uv = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  if (det_uv < 0.0) d(2, 2) = -1.0;
  if (!(a.determinant() > 0.0)) ++st->singular_triangles;
  const Mat3 r = svd.matrixU() * d * svd.matrixV().transpose();
  f->s = svd.matrixV() * d * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
  f->s = 0.5 * (f->s + f->s.transpose());
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double vn = q.vec().norm();
  f->angle = 2.0 * std::atan2(vn, q.w());
  f->axis = vn > 0.0 ? Vec3(q.vec() / vn) : Vec3(0.0, 0.0, 1.0);
  if (f->angle > kPi - kArapHalfTurn) ++st->half_turns;
}

// Triangle ti's weighted face into *f, or false for a degenerate one (counted
// in st->skipped_triangles); keeps the thinnest in *thinnest.
bool buildFace(const MeshPair& pair, size_t ti, Face* f, ArapStats* st, Thinnest* thinnest) {
  const Triangle& tri = pair.triangles[ti];
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
    ++st->skipped_triangles;
    return false;
  }
  const Vec3 p0 = eig(pair.from[tri[0]]), p1 = eig(pair.from[tri[1]]), p2 = eig(pair.from[tri[2]]);
  const Vec3 e1 = p1 - p0, e2 = p2 - p0, nrm = e1.cross(e2);
  const double nl = nrm.norm();
  if (!(nl > kDegenerateSine * e1.norm() * e2.norm())) {
    ++st->skipped_triangles;
    return false;
  }
  // The smallest angle is opposite the shortest edge: its sine is twice the
  // area over the two longer edges.
  const double l[3] = {e1.norm(), e2.norm(), (p2 - p1).norm()};
  const double shortest = std::min({l[0], l[1], l[2]});
  const double sine = nl * shortest / (l[0] * l[1] * l[2]);
  if (sine < thinnest->sine) thinnest->sine = sine, thinnest->triangle = ti;
  std::copy(tri.begin(), tri.end(), f->v);
  f->area = 0.5 * nl;
  // Gradients of the hat functions: ∇φ_i = n × (opposite edge) / |n|², the
  // opposite edge taken counter-clockwise.
  const Vec3 nn = nrm / (nl * nl);
  f->grad[0] = nn.cross(p2 - p1);
  f->grad[1] = nn.cross(p0 - p2);
  f->grad[2] = nn.cross(p1 - p0);
  polarDecompose(triangleMap(pair, tri, e1, e2, nrm, nl), f, st);
  return true;
}

}  // namespace

void buildFaces(const MeshPair& pair, ArapModel* m, Thinnest* thinnest) {
  // Every triangle into its own slot, in chunks on m->threads threads; then
  // the weighted ones moved to the front in triangle order. Per chunk its
  // counts and thinnest triangle, combined in chunk order (the first of equal
  // sines wins, as in one pass).
  constexpr size_t kChunk = 4096;
  const size_t count = pair.triangles.size(), chunks = (count + kChunk - 1) / kChunk;
  m->faces.resize(count);
  std::vector<uint8_t> weighted(count, 0);
  std::vector<ArapStats> chunk_stats(chunks);
  std::vector<Thinnest> chunk_thinnest(chunks);
  detail::ChunkQueue queue(count, kChunk);
  detail::runWorkers(detail::workersFor(m->threads, count, kChunk, 1), [&](unsigned) {
    size_t begin, end;
    while (queue.take(&begin, &end))
      for (size_t ti = begin; ti < end; ++ti)
        weighted[ti] = buildFace(pair, ti, &m->faces[ti], &chunk_stats[begin / kChunk], &chunk_thinnest[begin / kChunk]);
  });
  ArapStats& st = m->stats;
  for (size_t c = 0; c < chunks; ++c) {
    st.skipped_triangles += chunk_stats[c].skipped_triangles;
    st.singular_triangles += chunk_stats[c].singular_triangles;
    st.half_turns += chunk_stats[c].half_turns;
    if (chunk_thinnest[c].sine < thinnest->sine) *thinnest = chunk_thinnest[c];
  }
  size_t kept = 0;
  for (size_t ti = 0; ti < count; ++ti)
    if (weighted[ti]) m->faces[kept++] = m->faces[ti];
  m->faces.resize(kept);
}

}  // namespace morph::arap_detail

#pragma GCC diagnostic pop
