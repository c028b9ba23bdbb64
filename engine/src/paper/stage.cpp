// The shared stage of the paper's pipeline (paper/stage.h).
#include "paper/stage.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages/parallel.h"

namespace morph::paper {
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

}  // namespace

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
  if (options.scope == PlaneScope::Parts) s.parts = findParts(n, pair.triangles);
  if (options.scope == PlaneScope::Regions) {
    s.regions = findRegions(pair, s.adjacency, options.regions, options.threads);
    if (s.regions.regions.size() > s.regions.parts.parts.size())
      s.within = adjacencyWithin(s.adjacency, s.regions.region_of);
  }
  for (size_t g = 0; g < s.groupCount(); ++g)
    s.group_reference.push_back(0.5 * (partVolume(s.group(g), pair.from) + partVolume(s.group(g), pair.to)));
  return s;
}

void releaseTrialData(Stage* s) {
  std::vector<glm::dvec3>().swap(s->normals.target);
  std::vector<glm::vec3>().swap(s->own_half);
  std::vector<double>().swap(s->own_tan_quarter);
}

}  // namespace morph::paper
