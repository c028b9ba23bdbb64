#include "morph/plan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/parts.h"
#include "morph/midpoint.h"
#include "morph/regions.h"
#include "morph/topology.h"
#include "morph/vertex_axis.h"
#include "morph/volume.h"
#include "parallel.h"

namespace morph {

const char* toString(Method method) {
  switch (method) {
    case Method::Paper: return "paper";
    case Method::Uniform: return "uniform";
    case Method::Linear: return "linear";
  }
  return "?";
}

void finishSingleTrial(const MeshPair& pair, const Boundary& boundary, PlaneTrial trial, Plan* plan) {
  plan->volume_initial = cappedVolume(pair.from, pair.triangles, boundary);
  plan->volume_target = cappedVolume(pair.to, pair.triangles, boundary);
  trial.volume_half = cappedVolume(evaluate(*plan, 0.5f, Method::Uniform), pair.triangles, boundary);
  trial.deviation = std::abs(0.5 * (plan->volume_initial + plan->volume_target) - trial.volume_half);
  plan->trials = {trial};
  plan->chosen = 0;
}

void packArc(const Arc& arc, const glm::vec3& p, const glm::vec3& p_target, uint32_t kind,
             gpu::MorphArcRecord* record, uint32_t* axis_word) {
  constexpr float kBelowPi = 3.14159250f;  // the largest float below π
  record->origin_angle = glm::vec4(p, 0.0f);
  const glm::vec3 straight = glm::vec3(glm::dvec3(p_target) - glm::dvec3(p));
  auto packLine = [&] {
    record->origin_angle.w = 0.0f;
    record->radius_axial = glm::vec4(straight, 0.0f);
    *axis_word = gpu::MORPH_KIND_LINE << gpu::MORPH_KIND_SHIFT;
  };
  if (!arc.isArc()) return packLine();
  const float theta = std::min(float(arc.theta), kBelowPi);
  // The float evaluation squares |e1|: outside [2^-60, 2^60] that leaves
  // float's normal range (and a GPU may flush denormals to zero, which Vulkan
  // allows), so such an arc — a radius below 1e-18 moves the vertex by less
  // than that, one above 1e18 is straight to float precision at any sensible
  // size — is packed as a line. Components below 2^-60 of the radius are
  // zeroed for the same reason (a denormal e1.z would pick the other branch
  // of the basis on such a GPU).
  const glm::dvec3 e1d = glm::dvec3(p) - arc.centre;
  const double radius = glm::length(e1d);
  if (!(theta > 0.0f) || !(radius >= 0x1p-60) || !(radius <= 0x1p60)) return packLine();
  glm::vec3 e1 = glm::vec3(e1d);
  for (int k = 0; k < 3; ++k)
    if (std::abs(double(e1[k])) < 0x1p-60 * radius) e1[k] = 0.0f;
  // ψ: the axis in the basis the decoder builds from the stored (float) e1.
  const glm::dvec3 n = glm::normalize(glm::dvec3(e1));
  const double sgn = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (sgn + n.z);
  const double b = n.x * n.y * a;
  const glm::dvec3 b1(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  const glm::dvec3 b2(b, sgn + n.y * n.y * a, -n.y);
  // ψ is the angle of the axis in (b1, b2): cos ψ = w·b1, sin ψ = w·b2. The
  // code is tan(ψ/4) in [−1, 1], by half angles without trigonometry:
  // T = tan(ψ/2) = sin ψ/(1 + cos ψ), tan(ψ/4) = T/(1 + sqrt(1 + T²)); at ψ = ±π
  // it is ±1, and 1 is the same axis as −1 (code 0).
  const double x = glm::dot(arc.axis, b1), y = glm::dot(arc.axis, b2);
  const double norm = std::sqrt(x * x + y * y);
  const double cos_psi = x / norm, sin_psi = y / norm;
  double quarter_tan = -1.0;
  if (1.0 + cos_psi > 1e-300) {
    const double half_tan = sin_psi / (1.0 + cos_psi);
    quarter_tan = half_tan / (1.0 + std::sqrt(1.0 + half_tan * half_tan));
  }
  const uint32_t q = uint32_t(std::llround((quarter_tan + 1.0) * 8388608.0)) & gpu::MORPH_AXIS_MASK;
  record->origin_angle.w = theta;
  record->radius_axial = glm::vec4(e1, float(arc.axial));
  *axis_word = q | (kind << gpu::MORPH_KIND_SHIFT);
}

namespace {

// The t = 0.5 point of an arc without trigonometry: the arc's midpoint lies on
// the bisector of the radius vectors to P and to P'' (θ < π), plus half the
// axial motion. Central projection and constant speed agree there.
glm::dvec3 halfwayPoint(const Arc& arc, const glm::dvec3& p, const glm::dvec3& q) {
  if (!arc.isArc()) return 0.5 * (p + q);
  const glm::dvec3 e1 = p - arc.centre;
  const glm::dvec3 e1pp = (q - arc.axial * arc.axis) - arc.centre;
  const glm::dvec3 bisector = e1 + e1pp;
  const double len = glm::length(bisector);
  const glm::dvec3 axial = (0.5 * arc.axial) * arc.axis;
  if (!(len > 0.0)) return arcPointUniform(arc, p, q, 0.5);
  return arc.centre + (glm::length(e1) / len) * bisector + axial;
}

// What every candidate plane shares: computed once.
struct Stage {
  VertexNormals normals;
  std::vector<Arc> own;
  // The own arc's t = 0.5 point (chord midpoint if none), rounded to float
  // as the trials' t = 0.5 shapes are.
  std::vector<glm::vec3> own_half;
  std::vector<double> own_tan_quarter;   // tan(θ/4) of the own arc, 0 if none
  Adjacency adjacency;
  Boundary boundary;
  double tiny = 0.0;
  double volume_initial = 0.0, volume_target = 0.0;
  glm::dvec3 apex{0.0};  // the initial shape's mean position, for trial volumes
  // PlanOptions::per_part_planes: the parts; region_planes: the regions.
  // Each is a group that chooses its own plane.
  MeshParts parts;
  MeshRegions regions;
  std::vector<double> group_reference;  // (V0 + V1)/2 of each group
  // region_planes with regions inside parts: the adjacency without the edges
  // between regions, for θ stealing (empty: steal over `adjacency`).
  Adjacency within;

  const Adjacency& steal() const { return within.offsets.empty() ? adjacency : within; }
  size_t groupCount() const { return regions.regions.empty() ? parts.parts.size() : regions.regions.size(); }
  const MeshPart& group(size_t g) const {
    return regions.regions.empty() ? parts.parts[g] : regions.regions[g].patch;
  }
  const std::vector<uint32_t>& groupOf() const {
    return regions.regions.empty() ? parts.part_of : regions.region_of;
  }
};

Stage makeStage(const MeshPair& pair, const PlanOptions& options) {
  Stage s;
  const size_t n = pair.vertexCount();
  s.tiny = 1e-12 * std::max(boundingDiagonal(pair), 1e-300);
  for (const glm::vec3& p : pair.from) s.apex += glm::dvec3(p);
  s.apex /= double(std::max<size_t>(n, 1));
  // Two chains: normals → own circles, and adjacency → boundary → end
  // volumes. Worker 0 allocates the own-circle arrays (on this VM's kind of
  // machine the first touch of fresh pages costs as much as the arithmetic)
  // and computes the normals while worker 1 computes the topology; then every
  // worker takes chunks of the own circles (each vertex's own, so the result
  // does not depend on who computed it).
  auto topology = [&] {
    s.adjacency = buildAdjacency(n, pair.triangles);
    s.boundary = findBoundary(s.adjacency, pair.triangles);
    s.volume_initial = cappedVolume(pair.from, pair.triangles, s.boundary);
    s.volume_target = cappedVolume(pair.to, pair.triangles, s.boundary);
  };
  constexpr size_t kChunk = 512;
  detail::ChunkQueue circles(n, kChunk);
  auto ownCircles = [&] {
    size_t begin, end;
    while (circles.take(&begin, &end)) {
      for (size_t v = begin; v < end; ++v) {
        const glm::dvec3 p(pair.from[v]), q(pair.to[v]);
        s.own[v] = ownCircle(p, q, s.normals.initial[v], s.normals.target[v], s.tiny);
        s.own_half[v] = glm::vec3(halfwayPoint(s.own[v], p, q));
        s.own_tan_quarter[v] = s.own[v].isArc() ? std::tan(0.25 * s.own[v].theta) : 0.0;
      }
    }
  };
  const unsigned workers = detail::workersFor(options.threads, n, kChunk, 2);
  detail::Countdown normals_ready(1);
  detail::runWorkers(workers, [&](unsigned w) {
    if (w == 0) {
      s.own.resize(n);
      s.own_half.resize(n);
      s.own_tan_quarter.resize(n);
      s.normals = vertexNormals(pair, options.normals);
      normals_ready.arrive();
      if (workers == 1) topology();
    } else if (w == 1) {
      topology();
    }
    normals_ready.wait();
    ownCircles();
  });
  if (options.per_part_planes) s.parts = findParts(n, pair.triangles);
  if (options.region_planes) {
    s.regions = findRegions(pair, s.adjacency, options.regions, options.threads);
    if (s.regions.regions.size() > s.regions.parts.parts.size())
      s.within = adjacencyWithin(s.adjacency, s.regions.region_of);
  }
  for (size_t g = 0; g < s.groupCount(); ++g)
    s.group_reference.push_back(0.5 * (partVolume(s.group(g), pair.from) + partVolume(s.group(g), pair.to)));
  return s;
}

// Frees what only the own circles and the trials read, before the plan's
// arrays are allocated: they then reuse that memory instead of touching fresh
// pages (a page fault costs as much as many vertices' arithmetic on some
// machines; morph_bench's page_faults counter).
void releaseTrialData(Stage* s) {
  std::vector<glm::dvec3>().swap(s->normals.target);
  std::vector<glm::vec3>().swap(s->own_half);
  std::vector<double>().swap(s->own_tan_quarter);
}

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

// One plane's donors: directory flags and each vertex's nearest source.
struct Donors {
  std::vector<uint8_t> directory;
  NearestSource nearest;
};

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

// Packs the winning plane's arcs. A vertex whose arc does not survive packing
// (θ or the radius rounding to zero in float) becomes a line and is counted so.
// Worker 0 allocates the plan's arrays while worker 1 finds the donors; then
// all pack chunks of vertices, each counting its own and the counts summed.
void packPlan(const MeshPair& pair, const PlanOptions& options, const Stage& s, const Plane& plane,
              Plan* plan, KindCounts* counts) {
  const size_t n = pair.vertexCount();
  constexpr size_t kChunk = 512;
  const unsigned workers = detail::workersFor(options.threads, n, kChunk, 2);
  Donors donors;
  detail::Countdown ready(2);
  detail::ChunkQueue chunks(n, kChunk);
  std::vector<KindCounts> packed(workers);
  detail::runWorkers(workers, [&](unsigned w) {
    if (w == 0) {
      plan->records.resize(n);
      plan->axes.resize(n);
      plan->targets = pair.to;
      ready.arrive();
    }
    if (w == 1 || (w == 0 && workers == 1)) {
      donors = findDonors(pair, options, s, plane.normal);
      ready.arrive();
    }
    ready.wait();
    size_t begin, end;
    while (chunks.take(&begin, &end)) {
      for (size_t v = begin; v < end; ++v) {
        uint32_t kind;
        const Arc arc = planeArc(pair, s, plane.normal, donors, v, &packed[w], &kind);
        packArc(arc, pair.from[v], pair.to[v], kind, &plan->records[v], &plan->axes[v]);
        countKind(gpu::morphKind(plan->axes[v]), &packed[w]);
      }
    }
  });
  *counts = KindCounts{};
  for (const KindCounts& c : packed) addCounts(c, counts);
}

// Packs each group's arcs (part or region) from the trial of the plane it
// chose (group_trial[g]), one pass per distinct plane.
void packPerGroup(const MeshPair& pair, const PlanOptions& options, const Stage& s,
                  const std::vector<size_t>& group_trial, Plan* plan, KindCounts* counts) {
  const size_t n = pair.vertexCount();
  plan->records.resize(n);
  plan->axes.resize(n);
  KindCounts packed;
  std::vector<size_t> planes(group_trial);
  std::sort(planes.begin(), planes.end());
  planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
  for (size_t k : planes) {
    const glm::dvec3 u = options.planes[k].normal;
    const Donors donors = findDonors(pair, options, s, u);
    for (size_t v = 0; v < n; ++v) {
      if (group_trial[s.groupOf()[v]] != k) continue;  // neither counted nor packed
      uint32_t kind;
      const Arc arc = planeArc(pair, s, u, donors, v, &packed, &kind);
      packArc(arc, pair.from[v], pair.to[v], kind, &plan->records[v], &plan->axes[v]);
      countKind(gpu::morphKind(plan->axes[v]), &packed);
    }
  }
  plan->targets = pair.to;
  *counts = packed;
}

void finish(const Stage& s, Plan* plan) {
  plan->volume_initial = s.volume_initial;
  plan->volume_target = s.volume_target;
  plan->missing_normals = s.normals.missing;
}

}  // namespace

Status buildPlanForPlane(const MeshPair& pair, const PlanOptions& options, const Plane& plane,
                         Plan* out) {
  PlanOptions one = options;
  one.planes = {plane};
  return buildPlan(pair, one, out);
}

Status buildPlan(const MeshPair& pair, const PlanOptions& options, Plan* out) {
  if (options.centres == Centres::VertexAxis) return buildVertexAxisPlan(pair, out);
  if (options.centres == Centres::ArapMidpoint) return buildMidpointPlan(pair, out);
  if (options.planes.empty()) return Status::failure("no candidate planes");
  if (options.per_part_planes && options.region_planes)
    return Status::failure("per-part planes and region planes are exclusive (regions never span parts)");
  Stage s = makeStage(pair, options);
  const size_t k_count = options.planes.size();
  std::vector<PlaneTrial> trials(k_count);
  // Candidates are independent: try them on all cores. Each thread takes
  // every stride-th plane; the result does not depend on the thread count.
  const unsigned threads = unsigned(std::min<size_t>(k_count, detail::threadCount(options.threads)));
  detail::runWorkers(threads, [&](unsigned first) {
    for (size_t k = first; k < k_count; k += threads)
      trials[k] = tryPlane(pair, options, s, options.planes[k]);
  });

  releaseTrialData(&s);
  Plan plan;
  plan.chosen = 0;
  for (size_t k = 1; k < k_count; ++k)
    if (trials[k].deviation < trials[plan.chosen].deviation) plan.chosen = k;
  if (options.per_part_planes || options.region_planes) {
    // Every group its own plane: the paper's criterion on the group alone.
    std::vector<size_t> group_trial(s.groupCount(), 0);
    for (size_t g = 0; g < group_trial.size(); ++g) {
      double deviation = std::abs(s.group_reference[g] - trials[0].part_volume_half[g]);
      for (size_t k = 1; k < k_count; ++k) {
        const double d = std::abs(s.group_reference[g] - trials[k].part_volume_half[g]);
        if (d < deviation) deviation = d, group_trial[g] = k;
      }
      if (options.region_planes) {
        const MeshRegion& region = s.regions.regions[g];
        RegionPlane rp;
        rp.vertices = region.vertices.size();
        rp.part = region.part;
        rp.trial = group_trial[g];
        rp.deviation = deviation;
        rp.axis = region.axis;
        rp.angle = region.angle;
        plan.region_planes.push_back(rp);
      } else {
        plan.part_planes.push_back(PartPlane{s.parts.parts[g].vertices.size(), group_trial[g], deviation});
      }
    }
    packPerGroup(pair, options, s, group_trial, &plan, &plan.part_counts);
  } else {
    packPlan(pair, options, s, options.planes[plan.chosen], &plan, &trials[plan.chosen].counts);
  }
  plan.trials = std::move(trials);
  finish(s, &plan);
  *out = std::move(plan);
  return Status::success();
}

}  // namespace morph
