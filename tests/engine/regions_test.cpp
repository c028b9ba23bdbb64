// Regions within connected parts and per-region planes (regions/regions.h,
// PlanOptions::region_planes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>

#include "morph/evaluate.h"
#include "morph/quality.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "regions/regions.h"
#include "morph/shapes.h"
#include "stages/topology.h"
#include "stages/volume.h"
#include "support/common.h"

namespace morph {
namespace {

using test::pairOf;

// Rodrigues: v turned by |w| about w/|w|.
glm::dvec3 turn(const glm::dvec3& w, const glm::dvec3& v) {
  const double angle = glm::length(w);
  if (!(angle > 0.0)) return v;
  const glm::dvec3 k = w / angle;
  return v * std::cos(angle) + glm::cross(k, v) * std::sin(angle) + k * glm::dot(k, v) * (1.0 - std::cos(angle));
}

// A capsule along x from 0 to 4 (radius 0.25): the tube the cases turn.
Mesh tubeAlongX() { return rotated(capsuleMesh(16, 41, 6, 0.25, 4.0), {0, 1, 0}, kPi / 2); }

// The tube with its first half (x < 2) turned rigidly by `angle` about the y
// axis through (2, 0, 0) — a turn in the XOZ plane — and its second half by
// `angle` about the z axis through the same point — in the XOY plane —
// joined smoothly over |x − 2| < 0.25: there the rotation vector goes from
// angle·ŷ to angle·ẑ by smoothstep.
Mesh twoTurns(const Mesh& tube, double angle, double band = 0.25) {
  Mesh out = tube;
  const glm::dvec3 centre(2.0, 0.0, 0.0);
  for (glm::vec3& p : out.positions) {
    const double u = std::clamp((double(p.x) - 2.0 + band) / (2.0 * band), 0.0, 1.0);
    const double s = u * u * (3.0 - 2.0 * u);
    const glm::dvec3 w = angle * ((1.0 - s) * glm::dvec3(0, 1, 0) + s * glm::dvec3(0, 0, 1));
    p = glm::vec3(centre + turn(w, glm::dvec3(p) - centre));
  }
  return out;
}

QualityMeasures measure(const MeshPair& pair, const Plan& plan) {
  QualityMeter meter(pair);
  for (int k = 0; k <= 30; ++k) meter.add(k / 30.0, evaluate(plan, float(k) / 30.0f, Evaluation::Uniform));
  return meter.result();
}

bool sameRecords(const Plan& a, const Plan& b) {
  return a.records.size() == b.records.size() &&
         std::memcmp(a.records.data(), b.records.data(), a.records.size() * sizeof(a.records[0])) == 0 &&
         a.axes == b.axes;
}

// One plane, per-part planes and region planes on the same pair: the three
// plans and their measures (31 frames, Evaluation::Uniform).
struct ThreeWays {
  Plan one, per_part, by_region;
  QualityMeasures q_one, q_part, q_region;
};

ThreeWays threeWays(const MeshPair& pair, const std::vector<Plane>& planes) {
  ThreeWays w;
  PlanOptions options;
  options.planes = planes;
  EXPECT_TRUE(buildPlan(pair, options, &w.one).ok());
  options.scope = PlaneScope::Parts;
  EXPECT_TRUE(buildPlan(pair, options, &w.per_part).ok());
  options.scope = PlaneScope::Mesh;
  options.scope = PlaneScope::Regions;
  EXPECT_TRUE(buildPlan(pair, options, &w.by_region).ok());
  w.q_one = measure(pair, w.one);
  w.q_part = measure(pair, w.per_part);
  w.q_region = measure(pair, w.by_region);
  return w;
}

TEST(Regions, TwoTurnedHalvesOfOneTubeChooseTheirOwnPlanes) {
  const Mesh tube = tubeAlongX();
  const double angle = 30.0 * kPi / 180.0;
  const MeshPair pair = pairOf(tube, twoTurns(tube, angle));
  const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
  ASSERT_EQ(regions.parts.parts.size(), 1u);
  ASSERT_EQ(regions.regions.size(), 2u);
  // The first region holds the first half, the second the other half; the
  // joint (|x − 2| < 0.25) is split between them.
  for (size_t v = 0; v < pair.vertexCount(); ++v) {
    const float x = pair.from[v].x;
    if (x < 1.75f) EXPECT_EQ(regions.region_of[v], 0u) << v;
    if (x > 2.25f) EXPECT_EQ(regions.region_of[v], 1u) << v;
  }
  // Each mean axis is its half's, but for the joint's share (within 5°).
  EXPECT_GT(std::abs(regions.regions[0].axis.y), std::cos(5.0 * kPi / 180.0));
  EXPECT_GT(std::abs(regions.regions[1].axis.z), std::cos(5.0 * kPi / 180.0));
  EXPECT_NEAR(regions.regions[0].angle, angle, 0.05 * angle);
  // Every triangle is in one region, and the caps over the border (the same
  // loop, both ways round, from the same centroid) cancel: the regions'
  // capped volumes add up to the closed tube's.
  EXPECT_EQ(regions.regions[0].patch.triangles.size() + regions.regions[1].patch.triangles.size(),
            pair.triangles.size());
  EXPECT_FALSE(regions.regions[0].patch.boundary.closed());
  for (const std::vector<glm::vec3>* shape : {&pair.from, &pair.to}) {
    const double whole = signedVolume(*shape, pair.triangles);
    EXPECT_NEAR(partVolume(regions.regions[0].patch, *shape) + partVolume(regions.regions[1].patch, *shape), whole,
                1e-9 * whole);
  }

  // Among the 3 basic planes each region picks the plane of its own turn.
  const ThreeWays w = threeWays(pair, candidatePlanes(3));
  const Plan& plan = w.by_region;
  ASSERT_EQ(plan.report.region_planes.size(), 2u);
  EXPECT_EQ(plan.report.trials[plan.report.region_planes[0].trial].plane.name, "XOZ");
  EXPECT_EQ(plan.report.trials[plan.report.region_planes[1].trial].plane.name, "XOY");
  EXPECT_EQ(plan.report.region_planes[0].vertices + plan.report.region_planes[1].vertices, pair.vertexCount());
  EXPECT_TRUE(sameRecords(w.one, w.per_part)) << "one part: per-part planes are the one plane";
  EXPECT_LT(w.q_region.max_volume_deviation, w.q_one.max_volume_deviation);
  EXPECT_LT(w.q_region.max_edge_distortion, w.q_one.max_edge_distortion);

  // Away from the joint each half's arcs are those the plain method gives a
  // rigid turn of the whole tube in that half's plane: the same normals, own
  // circles and donors (stealing stays inside the region, which the nearest
  // donors here do not leave).
  for (int half = 0; half < 2; ++half) {
    const glm::dvec3 axis = half == 0 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    PlanOptions options;
    options.planes = {candidatePlanes(3)[half == 0 ? 1 : 2]};
    ASSERT_EQ(options.planes[0].name, half == 0 ? "XOZ" : "XOY");
    Plan rigid;
    ASSERT_TRUE(buildPlan(pairOf(tube, rotated(tube, axis, angle, {2, 0, 0})), options, &rigid).ok());
    size_t compared = 0;
    for (size_t v = 0; v < pair.vertexCount(); ++v) {
      const float x = pair.from[v].x;
      if (half == 0 ? !(x < 1.25f) : !(x > 2.75f)) continue;
      ++compared;
      EXPECT_EQ(std::memcmp(&plan.records[v], &rigid.records[v], sizeof plan.records[v]), 0) << v;
      EXPECT_EQ(plan.axes[v], rigid.axes[v]) << v;
    }
    EXPECT_GT(compared, pair.vertexCount() / 3);
  }
}

// The README's table: one plane, per-part planes and region planes on the
// tube above, turned by 30°, 45° and 60°, with 3 and 12 candidate planes.
// Prints; asserts only what holds for every row (per-part = one plane on one
// part, two regions).
TEST(Regions, TwoTurnedHalvesTable) {
  const Mesh tube = tubeAlongX();
  std::printf("| turn | planes | one plane | per-part planes | region planes (chosen) |\n");
  for (double degrees : {30.0, 45.0, 60.0}) {
    const MeshPair pair = pairOf(tube, twoTurns(tube, degrees * kPi / 180.0));
    for (int count : {3, 12}) {
      const ThreeWays w = threeWays(pair, candidatePlanes(count));
      EXPECT_TRUE(sameRecords(w.one, w.per_part));
      EXPECT_EQ(w.by_region.report.region_planes.size(), 2u);
      std::string chosen;
      for (const RegionPlane& rp : w.by_region.report.region_planes)
        chosen += (chosen.empty() ? "" : ", ") + w.by_region.report.trials[rp.trial].plane.name;
      std::printf("| %.0f° | %d | %.2f %% / %.1f %% (%s) | %.2f %% / %.1f %% | %.2f %% / %.1f %% (%s) |\n", degrees,
                  count, 100 * w.q_one.max_volume_deviation, 100 * w.q_one.max_edge_distortion,
                  w.one.report.chosenTrial().plane.name.c_str(), 100 * w.q_part.max_volume_deviation,
                  100 * w.q_part.max_edge_distortion, 100 * w.q_region.max_volume_deviation,
                  100 * w.q_region.max_edge_distortion, chosen.c_str());
    }
  }
}

TEST(Regions, RigidTurnIsOneRegionAndThePlainPlan) {
  const Mesh capsule = capsuleMesh(16, 24, 6, 0.25, 4.0);
  for (const glm::dvec3& axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 2, 3)}) {
    const MeshPair pair = pairOf(capsule, rotated(capsule, axis, 1.0, {0.3, -0.2, 1.0}));
    const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
    ASSERT_EQ(regions.regions.size(), 1u);
    EXPECT_NEAR(std::abs(glm::dot(regions.regions[0].axis, glm::normalize(axis))), 1.0, 1e-6);
    EXPECT_NEAR(regions.regions[0].angle, 1.0, 1e-6);
    const ThreeWays w = threeWays(pair, candidatePlanes(12));
    ASSERT_EQ(w.by_region.report.region_planes.size(), 1u);
    EXPECT_EQ(w.by_region.report.region_planes[0].trial, w.one.report.chosen);
    EXPECT_TRUE(sameRecords(w.one, w.by_region));
    for (size_t k = 0; k < w.one.report.trials.size(); ++k)
      EXPECT_EQ(w.one.report.trials[k].volume_half, w.by_region.report.trials[k].volume_half) << k;
  }
}

TEST(Regions, ABendIsOneRegion) {
  // A capsule bent by 90° in XOZ beyond z = 1: every turning vertex turns
  // about y; the straight part below z = 1 hardly turns (neutral) and joins.
  const Mesh capsule = capsuleMesh(16, 40, 6, 0.25, 4.0);
  const MeshPair pair = pairOf(capsule, bent(capsule, kPi / 2, 1.0, 4.0));
  const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
  ASSERT_EQ(regions.regions.size(), 1u);
  EXPECT_GT(std::abs(regions.regions[0].axis.y), std::cos(1.0 * kPi / 180.0));
}

TEST(Regions, TheThresholdsDoWhatTheySay) {
  const Mesh tube = tubeAlongX();
  const MeshPair pair = pairOf(tube, twoTurns(tube, 30.0 * kPi / 180.0));
  const Adjacency adj = buildAdjacency(pair.vertexCount(), pair.triangles);
  // Every axis line is within 90° of every other: one region.
  RegionOptions wide;
  wide.axis_angle = kPi / 2;
  EXPECT_EQ(findRegions(pair, adj, wide).regions.size(), 1u);
  // Without merging the joint keeps the regions the seeds grew: the axis goes
  // from y to z (90°) through the joint, so with 30° at least three.
  RegionOptions keep;
  keep.min_fraction = 0.0;
  const MeshRegions unmerged = findRegions(pair, adj, keep);
  ASSERT_GE(unmerged.regions.size(), 3u);
  // Merged (10 %), each small region went wholly into one of its neighbours,
  // and what is left is two regions of at least 10 % each.
  const MeshRegions merged = findRegions(pair, adj);
  ASSERT_EQ(merged.regions.size(), 2u);
  for (const MeshRegion& r : merged.regions) EXPECT_GE(double(r.vertices.size()), 0.1 * double(pair.vertexCount()));
  for (const MeshRegion& r : unmerged.regions) {
    const uint32_t into = merged.region_of[r.vertices.front()];
    for (uint32_t v : r.vertices) EXPECT_EQ(merged.region_of[v], into) << v;
  }
}

TEST(Regions, NeverSpanParts) {
  // Two tubes side by side, each with its halves turned in different planes:
  // four regions, two per part.
  const Mesh tube = tubeAlongX();
  Mesh from = tube, to = twoTurns(tube, 60.0 * kPi / 180.0);
  const uint32_t base = uint32_t(tube.positions.size());
  const Mesh other_to = twoTurns(tube, -45.0 * kPi / 180.0);
  for (size_t i = 0; i < tube.positions.size(); ++i) {
    from.positions.push_back(tube.positions[i] + glm::vec3(0, 3, 0));
    to.positions.push_back(other_to.positions[i] + glm::vec3(0, 3, 0));
  }
  for (Triangle t : tube.triangles) {
    from.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  const MeshPair pair = pairOf(from, to);
  const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
  ASSERT_EQ(regions.parts.parts.size(), 2u);
  EXPECT_EQ(regions.regions.size(), 4u);
  for (const MeshRegion& r : regions.regions)
    for (uint32_t v : r.vertices) EXPECT_EQ(regions.parts.part_of[v], r.part) << v;
  for (const Triangle& t : pair.triangles)
    EXPECT_EQ(regions.parts.part_of[t[0]], regions.parts.part_of[t[1]]);
  PlanOptions options;
  options.scope = PlaneScope::Regions;
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
  ASSERT_EQ(plan.report.region_planes.size(), regions.regions.size());
  for (size_t r = 0; r < regions.regions.size(); ++r) EXPECT_EQ(plan.report.region_planes[r].part, regions.regions[r].part);
}

TEST(Regions, StealingStaysInsideRegions) {
  // adjacencyWithin drops exactly the edges between regions.
  const Mesh tube = tubeAlongX();
  const MeshPair pair = pairOf(tube, twoTurns(tube, 60.0 * kPi / 180.0));
  const Adjacency adj = buildAdjacency(pair.vertexCount(), pair.triangles);
  const MeshRegions regions = findRegions(pair, adj);
  const Adjacency within = adjacencyWithin(adj, regions.region_of);
  size_t cross = 0;
  for (size_t v = 0; v < pair.vertexCount(); ++v)
    for (uint32_t i = adj.offsets[v]; i < adj.offsets[v + 1]; ++i)
      cross += regions.region_of[adj.neighbours[i]] != regions.region_of[v];
  EXPECT_GT(cross, 0u);
  EXPECT_EQ(within.neighbours.size() + cross, adj.neighbours.size());
  for (size_t v = 0; v < pair.vertexCount(); ++v)
    for (uint32_t i = within.offsets[v]; i < within.offsets[v + 1]; ++i)
      EXPECT_EQ(regions.region_of[within.neighbours[i]], regions.region_of[v]);
  // Every stolen θ (plane circles) is the own θ of a directory vertex of the
  // same region under that region's plane (the own circles it packed).
  PlanOptions options;
  options.scope = PlaneScope::Regions;
  Plan plan;
  ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
  std::vector<std::vector<float>> own(regions.regions.size());
  for (size_t v = 0; v < pair.vertexCount(); ++v)
    if (gpu::morphKind(plan.axes[v]) == gpu::MORPH_KIND_OWN)
      own[regions.region_of[v]].push_back(plan.records[v].origin_angle.w);
  size_t stolen = 0;
  for (size_t v = 0; v < pair.vertexCount(); ++v) {
    const uint32_t kind = gpu::morphKind(plan.axes[v]);
    if (kind != gpu::MORPH_KIND_PLANE && kind != gpu::MORPH_KIND_FALLBACK) continue;
    ++stolen;
    const std::vector<float>& mine = own[regions.region_of[v]];
    EXPECT_NE(std::find(mine.begin(), mine.end(), plan.records[v].origin_angle.w), mine.end()) << v;
  }
  EXPECT_GT(stolen, pair.vertexCount() / 2);
}

TEST(Regions, SameRecordsForEveryThreadCount) {
  const Mesh tube = tubeAlongX();
  const MeshPair pair = pairOf(tube, twoTurns(tube, 60.0 * kPi / 180.0));
  PlanOptions options;
  options.scope = PlaneScope::Regions;
  Plan first;
  options.threads = 1;
  ASSERT_TRUE(buildPlan(pair, options, &first).ok());
  for (unsigned threads : {2u, 5u}) {
    options.threads = threads;
    Plan plan;
    ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
    EXPECT_TRUE(sameRecords(first, plan)) << threads;
    ASSERT_EQ(plan.report.region_planes.size(), first.report.region_planes.size());
    for (size_t r = 0; r < plan.report.region_planes.size(); ++r) {
      EXPECT_EQ(plan.report.region_planes[r].trial, first.report.region_planes[r].trial);
      EXPECT_EQ(plan.report.region_planes[r].deviation, first.report.region_planes[r].deviation);
    }
  }
}

TEST(Regions, DegenerateInput) {
  // No vertex moves: every vertex is neutral, one region per part, every arc
  // a line, the plain plan's records.
  Mesh two = cubeMesh(2);
  const Mesh cube = cubeMesh(2);
  const uint32_t base = uint32_t(cube.positions.size());
  for (const glm::vec3& p : cube.positions) two.positions.push_back(p + glm::vec3(5, 0, 0));
  for (Triangle t : cube.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  {
    const MeshPair pair = pairOf(two, two);
    const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
    ASSERT_EQ(regions.regions.size(), 2u);
    EXPECT_EQ(regions.regions[0].angle, 0.0);
    EXPECT_EQ(regions.regions[1].vertices.front(), base);
    PlanOptions options;
    Plan plain, by_region;
    ASSERT_TRUE(buildPlan(pair, options, &plain).ok());
    options.scope = PlaneScope::Regions;
    ASSERT_TRUE(buildPlan(pair, options, &by_region).ok());
    EXPECT_TRUE(sameRecords(plain, by_region));
    EXPECT_EQ(by_region.report.part_counts.linear, pair.vertexCount());
  }
  // Moved, with noise of 1e-6 in every coordinate (a file's rounding): the
  // 2-rings turn by far less than min_angle, so each part is still one region.
  {
    Mesh noisy = two;
    for (size_t i = 0; i < noisy.positions.size(); ++i)
      noisy.positions[i] += glm::vec3(1, 2, 3) + 1e-6f * glm::vec3(float(i % 3) - 1, float(i % 5) - 2, float(i % 7) - 3);
    const MeshPair pair = pairOf(two, noisy);
    const Adjacency adj = buildAdjacency(pair.vertexCount(), pair.triangles);
    EXPECT_EQ(findRegions(pair, adj).regions.size(), 2u);
    RegionOptions no_floor;
    no_floor.min_angle = 0.0;
    EXPECT_GT(findRegions(pair, adj, no_floor).regions.size(), 2u) << "without the floor the noise makes regions";
  }
  // A single triangle, moved and turned: three vertices, one region; and an
  // isolated fourth vertex is a region of its own.
  Mesh tri;
  tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  Mesh moved_tri = rotated(tri, {0, 0, 1}, 0.5);
  for (int with_isolated = 0; with_isolated < 2; ++with_isolated) {
    if (with_isolated) {
      tri.positions.push_back({3, 3, 3});
      moved_tri.positions.push_back({3, 3, 4});
    }
    const MeshPair pair = pairOf(tri, moved_tri);
    const MeshRegions regions = findRegions(pair, buildAdjacency(pair.vertexCount(), pair.triangles));
    ASSERT_EQ(regions.regions.size(), size_t(1 + with_isolated));
    EXPECT_EQ(regions.regions[0].vertices.size(), 3u);
    EXPECT_EQ(regions.regions[0].patch.triangles.size(), 1u);
    PlanOptions options;
    options.scope = PlaneScope::Regions;
    Plan plan;
    ASSERT_TRUE(buildPlan(pair, options, &plan).ok());
    EXPECT_EQ(plan.report.region_planes.size(), regions.regions.size());
    EXPECT_EQ(evaluate(plan, 1.0f, Evaluation::Uniform), pair.to);
  }
}

}  // namespace
}  // namespace morph
