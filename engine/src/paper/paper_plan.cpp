// The paper's pipeline (paper/paper_plan.h): the shared stage, every
// candidate plane's trial, the choice by volume, and the packing.
#include "paper/paper_plan.h"

#include <algorithm>
#include <cmath>

#include "paper/stage.h"
#include "paper/trial.h"
#include "stages/pack.h"
#include "stages/parallel.h"

namespace morph::paper {
namespace {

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
  plan->report.volume_initial = s.volume_initial;
  plan->report.volume_target = s.volume_target;
  plan->report.missing_normals = s.normals.missing;
}

}  // namespace

Status buildPaperPlan(const MeshPair& pair, const PlanOptions& options, Plan* out) {
  if (options.planes.empty()) return Status::failure("no candidate planes");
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
  plan.report.chosen = 0;
  for (size_t k = 1; k < k_count; ++k)
    if (trials[k].deviation < trials[plan.report.chosen].deviation) plan.report.chosen = k;
  if (options.scope == PlaneScope::Parts || options.scope == PlaneScope::Regions) {
    // Every group its own plane: the paper's criterion on the group alone.
    std::vector<size_t> group_trial(s.groupCount(), 0);
    for (size_t g = 0; g < group_trial.size(); ++g) {
      double deviation = std::abs(s.group_reference[g] - trials[0].part_volume_half[g]);
      for (size_t k = 1; k < k_count; ++k) {
        const double d = std::abs(s.group_reference[g] - trials[k].part_volume_half[g]);
        if (d < deviation) deviation = d, group_trial[g] = k;
      }
      if (options.scope == PlaneScope::Regions) {
        const MeshRegion& region = s.regions.regions[g];
        RegionPlane rp;
        rp.vertices = region.vertices.size();
        rp.part = region.part;
        rp.trial = group_trial[g];
        rp.deviation = deviation;
        rp.axis = region.axis;
        rp.angle = region.angle;
        plan.report.region_planes.push_back(rp);
      } else {
        plan.report.part_planes.push_back(PartPlane{s.parts.parts[g].vertices.size(), group_trial[g], deviation});
      }
    }
    packPerGroup(pair, options, s, group_trial, &plan, &plan.report.part_counts);
  } else {
    packPlan(pair, options, s, options.planes[plan.report.chosen], &plan, &trials[plan.report.chosen].counts);
  }
  plan.report.trials = std::move(trials);
  finish(s, &plan);
  *out = std::move(plan);
  return Status::success();
}

}  // namespace morph::paper
