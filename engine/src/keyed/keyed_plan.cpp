// The keyed arcs (keyed/keyed_plan.h).
#include "keyed/keyed_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages/pack.h"
#include "stages/parallel.h"
#include "stages/volume.h"

namespace morph {
namespace {

// The angle from x to y about the unit normal n, in [0, 2π).
double angleAbout(const glm::dvec3& n, const glm::dvec3& x, const glm::dvec3& y) {
  double a = std::atan2(glm::dot(n, glm::cross(x, y)), glm::dot(x, y));
  if (a < 0.0) a += 2.0 * kPi;
  return a;
}

double clampTiming(double f) { return std::clamp(f, kKeyedTimingMin, 1.0 - kKeyedTimingMin); }

// The distance from x to the segment from p to q.
double toSegment(const glm::dvec3& x, const glm::dvec3& p, const glm::dvec3& q) {
  const glm::dvec3 d = q - p;
  const double d2 = glm::dot(d, d);
  const double s = d2 > 0.0 ? std::clamp(glm::dot(x - p, d) / d2, 0.0, 1.0) : 0.0;
  return glm::length(x - (p + s * d));
}

// How far the arc from a by theta about the unit n round `centre` strays from
// the polyline a → b → c: the largest distance from it of the arc's points at
// the angles theta·i/kKeyedLoopSamples (keyed_plan.h, step 3).
double loopStray(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& centre,
                 const glm::dvec3& n, double theta) {
  const glm::dvec3 e1 = a - centre, e2 = glm::cross(n, e1);
  double worst = 0.0;
  for (int i = 1; i < kKeyedLoopSamples; ++i) {
    const double phi = theta * double(i) / double(kKeyedLoopSamples);
    const glm::dvec3 x = centre + std::cos(phi) * e1 + std::sin(phi) * e2;
    worst = std::max(worst, std::min(toSegment(x, a, b), toSegment(x, b, c)));
  }
  return worst;
}

// The keys X_j, j = 0 … 2K: the pair's own positions at the ends, the ARAP
// solves in between (one multi-column solve of the factorisation,
// ArapInterpolation::shapes, bit for bit shape() at each key).
std::vector<std::vector<glm::dvec3>> solveKeys(const MeshPair& pair, const ArapInterpolation& arap,
                                               uint32_t segments) {
  const uint32_t count = 2 * segments + 1;
  std::vector<double> inner_ts;
  for (uint32_t j = 1; j + 1 < count; ++j) inner_ts.push_back(double(j) / double(count - 1));
  std::vector<std::vector<glm::dvec3>> inner;
  arap.shapes(inner_ts, &inner);
  std::vector<std::vector<glm::dvec3>> keys(count);
  keys.front().assign(pair.from.begin(), pair.from.end());
  keys.back().assign(pair.to.begin(), pair.to.end());
  for (uint32_t j = 1; j + 1 < count; ++j) keys[j] = std::move(inner[j - 1]);
  return keys;
}

// The largest float below 2π, the largest turn a keyed record stores.
const float kBelowTwoPi = 6.28318501f;

// What one worker found: the largest key error, the chords and their misses.
struct FitPart {
  double key_error = 0.0, chord_miss = 0.0;
  size_t chords = 0;
};

// Vertex v's arcs of every segment, packed, and their key errors.
void packVertex(const std::vector<std::vector<glm::dvec3>>& keys, const MeshPair& pair, size_t v, double tiny,
                Plan* plan, FitPart* fit) {
  const size_t n = pair.vertexCount();
  for (uint32_t k = 0; k < plan->segments; ++k) {
    const glm::dvec3& a = keys[2 * k][v];
    const glm::dvec3& b = keys[2 * k + 1][v];
    const glm::dvec3& c = keys[2 * k + 2][v];
    // The start is stored bit for bit as the previous segment's end key
    // rounds (the pair's own floats at the ends).
    const glm::vec3 a_float = k == 0 ? pair.from[v] : glm::vec3(a);
    const glm::vec3 c_float = k + 1 == plan->segments ? pair.to[v] : glm::vec3(c);
    double timing = 0.5;
    bool chord = false;
    Arc arc = keyedArc(glm::dvec3(a_float), b, c, tiny, &timing, &chord);
    gpu::MorphArcRecord& record = plan->records[k * n + v];
    uint32_t& word = plan->axes[k * n + v];
    // packArc stores θ below π; a keyed arc's may be up to 2π (stored below).
    const double theta = arc.theta;
    arc.theta = std::min(theta, kPi);
    packArc(arc, a_float, c_float, gpu::MORPH_KIND_OWN, &record, &word);
    if (gpu::morphKind(word) == gpu::MORPH_KIND_OWN)
      record.origin_angle.w = std::min(float(theta), kBelowTwoPi);
    if (gpu::morphKind(word) == gpu::MORPH_KIND_LINE && arc.isArc()) {
      // packArc found the arc straight in float: time it along the line.
      const glm::dvec3 chord = glm::dvec3(c_float) - glm::dvec3(a_float);
      const double len2 = glm::dot(chord, chord);
      timing = len2 > 0.0 ? clampTiming(glm::dot(b - glm::dvec3(a_float), chord) / len2) : 0.5;
    }
    record.radius_axial.w = float(timing);
    const glm::dvec3 mid(gpu::morphArcKeyed(record, word, 0.5f));
    const glm::dvec3 end(gpu::morphArcKeyed(record, word, 1.0f));
    fit->key_error = std::max(fit->key_error, glm::length(end - glm::dvec3(c_float)));
    if (chord) {
      ++fit->chords;
      fit->chord_miss = std::max(fit->chord_miss, glm::length(mid - b));
    } else {
      fit->key_error = std::max(fit->key_error, glm::length(mid - b));
    }
  }
}

}  // namespace

Arc keyedArc(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double tiny, double* timing, bool* chord) {
  Arc arc;
  if (chord) *chord = false;
  const glm::dvec3 u = b - a, v = c - a;
  const double len2 = glm::dot(v, v);
  *timing = 0.5;
  if (!(std::sqrt(len2) > tiny)) {
    if (!(glm::length(u) > tiny)) {
      arc.linear = LinearReason::Stationary;
      return arc;
    }
    // Out to B and back to A: the circle on the diameter AB, in the plane of
    // AB and the coordinate axis least along it.
    const glm::dvec3 d = glm::normalize(u);
    const glm::dvec3 ad = glm::abs(d);
    const glm::dvec3 e = ad.x <= ad.y && ad.x <= ad.z ? glm::dvec3(1, 0, 0)
                         : ad.y <= ad.z              ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    arc.theta = 2.0 * kPi;
    arc.centre = 0.5 * (a + b);
    arc.axis = glm::normalize(glm::cross(d, e));
    return arc;
  }
  // The line's timing: the fraction of AC covered at B, projected.
  *timing = clampTiming(glm::dot(u, v) / len2);
  const glm::dvec3 w = glm::cross(u, v);
  const double w2 = glm::dot(w, w);
  if (w2 > 0.0) {
    // A, B, C turn positively about n in that order round their circle.
    const glm::dvec3 n = w / std::sqrt(w2);
    const glm::dvec3 centre = a + glm::cross(glm::dot(u, u) * v - len2 * u, w) / (2.0 * w2);
    const glm::dvec3 ea = a - centre;
    const double alpha = angleAbout(n, ea, b - centre), theta = angleAbout(n, ea, c - centre);
    // A loop (beyond a half turn) that strays from the keys' polyline
    // farther than the keys are apart: the chord AC instead (step 3).
    const double spread = std::sqrt(std::max({glm::dot(u, u), len2, glm::dot(c - b, c - b)}));
    const bool loop = theta > kPi && loopStray(a, b, c, centre, n, theta) > spread;
    if (loop && chord) *chord = true;
    if (theta >= 1e-9 && alpha > 0.0 && alpha < theta && !loop) {
      arc.theta = theta;
      arc.centre = centre;
      arc.axis = n;
      *timing = clampTiming(alpha / theta);
      return arc;
    }
  }
  arc.linear = LinearReason::ZeroAngle;
  return arc;
}

Status buildKeyedPlan(const MeshPair& pair, const ArapInterpolation& arap, uint32_t segments, unsigned threads,
                      Plan* out) {
  if (segments < 1 || segments > kMaxKeyedSegments)
    return Status::failure("keyed: " + std::to_string(segments) + " segments is not 1 … " +
                           std::to_string(kMaxKeyedSegments));
  const size_t n = pair.vertexCount();
  if (arap.vertexCount() != n) return Status::failure("arap: the interpolation was built for another mesh pair");
  const std::vector<std::vector<glm::dvec3>> keys = solveKeys(pair, arap, segments);
  const double tiny = 1e-12 * std::max(boundingDiagonal(pair), 1e-300);
  Plan plan;
  plan.segments = segments;
  plan.records.resize(size_t(segments) * n);
  plan.axes.resize(size_t(segments) * n);
  plan.targets = pair.to;
  KeyedFit& fit = plan.report.keyed;
  fit.used = true;
  fit.segments = segments;
  fit.arap = arap.stats();
  // Per vertex in chunks; the maxima and counts combine in worker order.
  constexpr size_t kChunk = 512;
  const unsigned workers = detail::workersFor(threads, n, kChunk, 1);
  std::vector<FitPart> parts(workers);
  detail::ChunkQueue queue(n, kChunk);
  detail::runWorkers(workers, [&](unsigned w) {
    size_t begin = 0, end = 0;
    while (queue.take(&begin, &end))
      for (size_t v = begin; v < end; ++v) packVertex(keys, pair, v, tiny, &plan, &parts[w]);
  });
  for (const FitPart& part : parts) {
    fit.key_error_max = std::max(fit.key_error_max, part.key_error);
    fit.chord_miss_max = std::max(fit.chord_miss_max, part.chord_miss);
    fit.chords += part.chords;
  }
  PlaneTrial trial;
  trial.plane = Plane{"ARAP keyed arcs", glm::dvec3(0.0)};
  for (size_t v = 0; v < n; ++v) {
    bool own = false;  // a vertex counts as own when any of its segments is an arc
    for (uint32_t k = 0; k < segments && !own; ++k) own = gpu::morphKind(plan.axes[k * n + v]) == gpu::MORPH_KIND_OWN;
    ++(own ? trial.counts.own : trial.counts.linear);
  }
  const Boundary boundary = findBoundary(n, pair.triangles);
  finishSingleTrial(pair, boundary, trial, &plan, Evaluation::Keyed);
  *out = std::move(plan);
  return Status::success();
}

Status buildKeyedPlan(const MeshPair& pair, uint32_t segments, unsigned threads, Plan* out) {
  ArapInterpolation arap;
  if (Status s = ArapInterpolation::create(pair, &arap, threads); !s) return s;
  return buildKeyedPlan(pair, arap, segments, threads, out);
}

}  // namespace morph
