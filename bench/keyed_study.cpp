// morph_keyed_study: where the keyed arcs' edge-length distortion beyond
// ARAP's comes from on the demo's smooth bends, and what other designs would
// give (issue 12; docs/measurements.md "Keyed arcs against the ARAP path").
// A study program, not a test. For each K it prints, per variant, the quality
// figure of morph/quality.h (the largest over the frames of the mean over the
// edges of |ℓ − lerp(ℓ0, ℓ1, t)| / lerp), its ratio to ARAP's, and the excess
// (the largest over the frames of the mean |ℓ − ℓ_arap| / lerp):
//   keyed     the engine's plan (buildKeyedPlan), evaluated in float
//   circle    ARAP's point moved to its nearest point on the segment's circle:
//             the circle's shape alone, with perfect timing
//   timing    ARAP's own path at the time where ARAP reaches the fraction of
//             the segment that the keyed timing g(s) gives: the timing alone
//   hermite   a design with another evaluation: the cubic Hermite between
//             consecutive keys t = j/(2K), from their positions and ARAP's
//             velocities there (central differences of ARAP, h = 1e-5)
//   circle+2v another: the keyed circle plus s(1−s)(2s−1)·D1 + s(1−s)(1−2s)²·D2
//             (zero at the keys), D1 and D2 fitted to ARAP at s = 1/4 and 3/4
// and the largest distance of a keyed vertex from ARAP's (in % of the diagonal)
// and how many segments turn beyond a half turn.
// Usage: morph_keyed_study tongue|limb [K …]; environment: FRAMES (41), MID
// (the middle key's local time, 0.5) and BOUNDS ("0,0.2,…,1", the segment
// boundaries, uniform by default) change the keyed variants' keys.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "arap/arap.h"
#include "keyed/keyed_plan.h"
#include "morph/evaluate.h"
#include "morph/quality.h"
#include "morph/shapes.h"
#include "stages/circle.h"
#include "stages/volume.h"

using namespace morph;
using glm::dvec3;

namespace {

using Shapes = std::vector<std::vector<dvec3>>;
enum Variant { kArap, kKeyed, kCircle, kTiming, kHermite, kCorrected, kVariants };
const char* const kNames[kVariants] = {"arap", "keyed", "circle", "timing", "hermite", "circle+2v"};

struct Study {
  MeshPair pair;
  ArapInterpolation arap;
  std::vector<std::array<uint32_t, 2>> edges;
  std::vector<double> l0, l1;
  Shapes dense;  // ARAP at t = i/kDense, i = 0 … kDense
  double diagonal = 0.0;
  static constexpr int kDense = 1600;
};

// One vertex's segment in double precision: the circle through its keys.
struct Seg {
  Arc arc;
  dvec3 a, c;
  double f = 0.5;
};

struct Keyed {
  uint32_t segments = 0;
  std::vector<double> bounds;    // K + 1 segment boundaries
  std::vector<Seg> segs;         // segment-major, as in the plan
  Shapes keys, velocity, d1, d2; // per key (2K + 1); per segment (K), for circle+2v
  bool engine = true;            // uniform keys, middle at s = 1/2: the plan's own
  Plan plan;
};

double len(const std::vector<dvec3>& p, const std::array<uint32_t, 2>& e) { return glm::length(p[e[1]] - p[e[0]]); }
double timing(double s, double f) { return s * f / (s * f + (1 - s) * (1 - f)); }
std::vector<dvec3> asDouble(const std::vector<glm::vec3>& p) { return {p.begin(), p.end()}; }

dvec3 segPoint(const Seg& q, double g) {
  if (!q.arc.isArc()) return q.a + g * (q.c - q.a);
  const dvec3 e = q.a - q.arc.centre, n = q.arc.axis;
  const double phi = g * q.arc.theta;
  return q.arc.centre + e * std::cos(phi) + glm::cross(n, e) * std::sin(phi) + n * glm::dot(n, e) * (1 - std::cos(phi));
}

// The fraction of the segment (angle / θ, or along the chord) at x's nearest
// point on the segment's circle (line), on the branch nearest `hint`.
double segFraction(const Seg& q, const dvec3& x, double hint) {
  if (!q.arc.isArc()) {
    const dvec3 d = q.c - q.a;
    const double l2 = glm::dot(d, d);
    return l2 > 0 ? glm::dot(x - q.a, d) / l2 : hint;
  }
  const dvec3 e = q.a - q.arc.centre, y = x - q.arc.centre;
  double ang = std::atan2(glm::dot(q.arc.axis, glm::cross(e, y)), glm::dot(e, y));
  while (ang < hint * q.arc.theta - kPi) ang += 2 * kPi;
  while (ang > hint * q.arc.theta + kPi) ang -= 2 * kPi;
  return ang / q.arc.theta;
}

dvec3 nearestOnSeg(const Seg& q, const dvec3& x) {
  if (!q.arc.isArc()) return segPoint(q, segFraction(q, x, 0.5));
  const dvec3 y = x - q.arc.centre, inplane = y - glm::dot(y, q.arc.axis) * q.arc.axis;
  return q.arc.centre + glm::length(q.a - q.arc.centre) * glm::normalize(inplane);
}

// Catmull–Rom through the dense ARAP samples of vertex v, at time u.
dvec3 denseAt(const Shapes& d, size_t v, double u) {
  const long last = long(d.size()) - 1;
  const double x = u * double(last);
  const long i = std::clamp(long(std::floor(x)), 0L, last - 1);
  const double s = x - double(i);
  auto at = [&](long j) { return d[size_t(std::clamp(j, 0L, last))][v]; };
  const dvec3 p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s * s +
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * s * s * s);
}

// ARAP's shapes at ts, with the pair's own positions at 0 and 1.
Shapes shapesAt(const Study& st, const std::vector<double>& ts) {
  std::vector<double> inner;
  for (double t : ts)
    if (t > 0 && t < 1) inner.push_back(t);
  Shapes got, out;
  st.arap.shapes(inner, &got);
  size_t next = 0;
  for (double t : ts)
    out.push_back(t <= 0 ? asDouble(st.pair.from) : t >= 1 ? asDouble(st.pair.to) : std::move(got[next++]));
  return out;
}

bool makeStudy(const std::string& which, Study* st) {
  Mesh from, to;
  if (which == "tongue") {
    from = capsuleMesh(16, 34, 6, 0.3, 3.0);  // as `morph demo` makes them
    to = bent(from, kPi / 2, 0.5, 3.0);
  } else if (which == "limb") {
    from = capsuleMesh(16, 48, 6, 0.25, 4.0);
    to = bent(from, 150.0 * kPi / 180.0, 1.4, 4.0);
  } else {
    return false;
  }
  if (!validatePair(from, to, &st->pair) || !ArapInterpolation::create(st->pair, &st->arap)) return false;
  st->edges = uniqueEdges(st->pair.triangles);
  const std::vector<dvec3> p0 = asDouble(st->pair.from), p1 = asDouble(st->pair.to);
  for (const auto& e : st->edges) st->l0.push_back(len(p0, e)), st->l1.push_back(len(p1, e));
  std::vector<double> ts;
  for (int i = 0; i <= Study::kDense; ++i) ts.push_back(double(i) / Study::kDense);
  st->dense = shapesAt(*st, ts);
  st->diagonal = boundingDiagonal(st->pair);
  return true;
}

// The keyed variants' segments: keys at the boundaries and at `mid` of each
// segment, f such that g(mid) is the middle key's fraction.
void buildSegments(const Study& st, uint32_t K, const std::vector<double>& b, double mid, Keyed* out) {
  const size_t n = st.pair.vertexCount();
  out->segments = K;
  out->bounds = b;
  std::vector<double> kts;
  for (uint32_t k = 0; k < K; ++k) kts.insert(kts.end(), {b[k], b[k] + mid * (b[k + 1] - b[k])});
  kts.push_back(1.0);
  out->keys = shapesAt(st, kts);
  out->segs.resize(K * n);
  const double tiny = 1e-12 * st.diagonal;
  for (uint32_t k = 0; k < K; ++k)
    for (size_t v = 0; v < n; ++v) {
      Seg& q = out->segs[k * n + v];
      q.a = out->keys[2 * k][v];
      q.c = out->keys[2 * k + 2][v];
      q.arc = keyedArc(q.a, out->keys[2 * k + 1][v], q.c, tiny, &q.f);
      const double gm = q.f;  // the fraction at `mid`
      q.f = std::clamp(gm * (1 - mid) / (mid * (1 - gm) + gm * (1 - mid)), kKeyedTimingMin, 1 - kKeyedTimingMin);
    }
  // The designs' data: ARAP's velocity at every key, ARAP at s = 1/4, 3/4.
  constexpr double h = 1e-5;
  std::vector<double> vts;
  for (size_t j = 0; j < kts.size(); ++j) {
    const double t = kts[j];
    vts.insert(vts.end(), j == 0 ? std::initializer_list<double>{h, 2 * h}
                          : j + 1 == kts.size() ? std::initializer_list<double>{1 - h, 1 - 2 * h}
                                                : std::initializer_list<double>{t - h, t + h});
  }
  const Shapes vs = shapesAt(st, vts);
  out->velocity.assign(kts.size(), std::vector<dvec3>(n));
  for (size_t j = 0; j < kts.size(); ++j)
    for (size_t v = 0; v < n; ++v) {
      const dvec3 x = out->keys[j][v], a = vs[2 * j][v], c = vs[2 * j + 1][v];
      out->velocity[j][v] = j == 0 ? (-3.0 * x + 4.0 * a - c) / (2 * h)
                            : j + 1 == kts.size() ? (3.0 * x - 4.0 * a + c) / (2 * h) : (c - a) / (2 * h);
    }
  std::vector<double> qts;
  for (uint32_t k = 0; k < K; ++k) qts.insert(qts.end(), {b[k] + 0.25 * (b[k + 1] - b[k]), b[k] + 0.75 * (b[k + 1] - b[k])});
  const Shapes qs = shapesAt(st, qts);
  out->d1.assign(K, std::vector<dvec3>(n));
  out->d2.assign(K, std::vector<dvec3>(n));
  for (uint32_t k = 0; k < K; ++k)
    for (size_t v = 0; v < n; ++v) {
      const Seg& q = out->segs[k * n + v];
      const dvec3 r1 = qs[2 * k][v] - segPoint(q, timing(0.25, q.f)), r3 = qs[2 * k + 1][v] - segPoint(q, timing(0.75, q.f));
      out->d1[k][v] = (r3 - r1) * (16.0 / 3.0);
      out->d2[k][v] = (r3 + r1) * (32.0 / 3.0);
    }
}

// ARAP's own path at the time in segment k where ARAP reaches fraction gs of
// the segment's circle (the first crossing among the dense samples).
dvec3 timingOnly(const Study& st, const Keyed& ky, uint32_t k, size_t v, double gs) {
  const Seg& q = ky.segs[k * st.pair.vertexCount() + v];
  const int i0 = int(std::lround(ky.bounds[k] * Study::kDense)), i1 = int(std::lround(ky.bounds[k + 1] * Study::kDense));
  double prev = 0.0, tau = ky.bounds[k + 1];
  for (int i = i0 + 1; i <= i1; ++i) {
    const double frac = segFraction(q, st.dense[size_t(i)][v], double(i - i0) / double(i1 - i0));
    if (frac >= gs) {
      tau = (double(i - 1) + (frac > prev ? (gs - prev) / (frac - prev) : 1.0)) / Study::kDense;
      break;
    }
    prev = frac;
  }
  return denseAt(st.dense, v, tau);
}

// Every variant's frame at t (ys[kArap] is ARAP's).
void variantsAt(const Study& st, const Keyed& ky, float tf, bool end, std::vector<dvec3>* ys) {
  const size_t n = st.pair.vertexCount();
  const double t = double(tf);
  ys[kArap].resize(n);
  st.arap.shape(t, ys[kArap].data());
  const std::vector<double>& b = ky.bounds;
  uint32_t k = 0;
  while (k + 1 < ky.segments && t >= b[k + 1]) ++k;
  const double s = std::min((t - b[k]) / (b[k + 1] - b[k]), 1.0);
  for (int m = 1; m < kVariants; ++m) ys[m].resize(n);
  if (ky.engine) ys[kKeyed] = asDouble(evaluate(ky.plan, tf, Evaluation::Keyed));
  for (size_t v = 0; v < n; ++v) {
    const Seg& q = ky.segs[k * n + v];
    const dvec3 x = ys[kArap][v];
    const double gs = timing(s, q.f);
    if (!ky.engine) ys[kKeyed][v] = segPoint(q, gs);
    ys[kCircle][v] = end ? x : nearestOnSeg(q, x);
    ys[kTiming][v] = end ? x : timingOnly(st, ky, k, v, gs);
    const size_t j = 2 * k + (s >= 0.5 ? 1 : 0);  // the Hermite's half segment
    const double dt = 0.5 * (b[k + 1] - b[k]), u = s >= 0.5 ? 2 * s - 1 : 2 * s;
    ys[kHermite][v] = (2 * u * u * u - 3 * u * u + 1) * ky.keys[j][v] + (u * u * u - 2 * u * u + u) * dt * ky.velocity[j][v] +
                      (-2 * u * u * u + 3 * u * u) * ky.keys[j + 1][v] + (u * u * u - u * u) * dt * ky.velocity[j + 1][v];
    ys[kCorrected][v] = segPoint(q, gs) + s * (1 - s) * (2 * s - 1) * ky.d1[k][v] +
                        s * (1 - s) * (1 - 2 * s) * (1 - 2 * s) * ky.d2[k][v];
  }
}

void studyK(const Study& st, uint32_t K, int frames) {
  Keyed ky;
  std::vector<double> b;
  for (uint32_t k = 0; k <= K; ++k) b.push_back(double(k) / K);
  if (const char* e = std::getenv("BOUNDS")) {
    b.clear();
    for (const char* c = e; *c;) {
      char* next = nullptr;
      b.push_back(std::strtod(c, &next));
      c = *next == ',' ? next + 1 : next;
    }
    if (b.size() != K + 1) return (void)std::printf("K = %u: BOUNDS needs %u values\n", K, K + 1);
  }
  const double mid = std::getenv("MID") ? std::atof(std::getenv("MID")) : 0.5;
  ky.engine = !std::getenv("BOUNDS") && mid == 0.5;
  if (ky.engine && !buildKeyedPlan(st.pair, st.arap, K, 0, &ky.plan)) return (void)std::printf("K = %u: no plan\n", K);
  buildSegments(st, K, b, mid, &ky);
  double fig[kVariants] = {0}, excess[kVariants] = {0}, worst_vertex = 0.0;
  std::vector<dvec3> ys[kVariants];
  for (int fr = 0; fr < frames; ++fr) {
    const float tf = float(fr) / float(frames - 1);
    const double t = double(tf);
    variantsAt(st, ky, tf, fr == 0 || fr + 1 == frames, ys);
    for (size_t v = 0; v < ys[kKeyed].size(); ++v) worst_vertex = std::max(worst_vertex, glm::length(ys[kKeyed][v] - ys[kArap][v]));
    for (int m = 0; m < kVariants; ++m) {
      double a = 0, e = 0;
      size_t counted = 0;
      for (size_t i = 0; i < st.edges.size(); ++i) {
        const double want = (1 - t) * st.l0[i] + t * st.l1[i];
        if (!(want > 0)) continue;
        const double l = len(ys[m], st.edges[i]);
        a += std::abs(l - want) / want;
        e += std::abs(l - len(ys[kArap], st.edges[i])) / want;
        ++counted;
      }
      fig[m] = std::max(fig[m], a / double(counted));
      excess[m] = std::max(excess[m], e / double(counted));
    }
  }
  size_t loops = 0;
  for (const Seg& q : ky.segs) loops += q.arc.isArc() && q.arc.theta > kPi ? 1 : 0;
  std::printf("K = %u (%d frames%s): %zu of %zu segments beyond a half turn; keyed's largest vertex distance %.4f %%\n",
              K, frames, ky.engine ? "" : ", keys moved", loops, ky.segs.size(), 100 * worst_vertex / st.diagonal);
  for (int m = 0; m < kVariants; ++m)
    std::printf("  %-10s edges %.4f %% (%.2f x arap)  excess %.4f %%\n", kNames[m], 100 * fig[m], fig[m] / fig[kArap],
                100 * excess[m]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "limb";
  Study st;
  if (!makeStudy(which, &st)) {
    std::fprintf(stderr, "usage: morph_keyed_study tongue|limb [K …]\n");
    return 2;
  }
  std::vector<uint32_t> ks;
  for (int i = 2; i < argc; ++i) ks.push_back(uint32_t(std::atoi(argv[i])));
  if (ks.empty()) ks = {2, 4, 8};
  const int frames = std::getenv("FRAMES") ? std::max(2, std::atoi(std::getenv("FRAMES"))) : 41;
  std::printf("%s: %zu vertices, %zu edges\n", which.c_str(), st.pair.vertexCount(), st.edges.size());
  for (uint32_t K : ks) studyK(st, K, frames);
  return 0;
}
