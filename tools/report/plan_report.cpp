// morph/plan_report.h: report.json's plan fields, as `morph run` has always
// written them.
#include "morph/plan_report.h"

#include "morph/quality.h"

namespace morph::tools {
namespace {

// radians * 180 / π, multiplied then divided as report.json always has.
double degrees(double radians) { return radians * 180.0 / kPi; }

nlohmann::ordered_json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json countsJson(const KindCounts& c, size_t vertices) {
  return {{"directory", c.directory},
          {"non_directory", vertices - c.directory},
          {"own_circle", c.own},
          {"plane_circle", c.plane},
          {"plane_circle_fallback", c.fallback},
          {"linear", c.linear},
          {"unreached", c.unreached}};
}

nlohmann::ordered_json planesJson(const Plan& plan, size_t vertices) {
  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (const PlaneTrial& trial : plan.report.trials) {
    planes.push_back({{"name", trial.plane.name},
                      {"normal", vec(trial.plane.normal)},
                      {"volume_half", trial.volume_half},
                      {"deviation", trial.deviation},
                      {"counts", countsJson(trial.counts, vertices)}});
  }
  return planes;
}

// What the ARAP preprocessing found, after a fit's own fields (midpoint, keyed).
void addArapStats(const ArapStats& a, nlohmann::ordered_json* fit) {
  (*fit)["arap_components"] = a.components;
  (*fit)["arap_linear_vertices"] = a.linear_vertices;
  (*fit)["arap_skipped_triangles"] = a.skipped_triangles;
  (*fit)["arap_singular_triangles"] = a.singular_triangles;
  (*fit)["arap_half_turn_triangles"] = a.half_turns;
  (*fit)["arap_max_angle_degrees"] = degrees(a.max_angle);
}

}  // namespace

void addPlanFields(const MeshPair& pair, const Morph& morph, nlohmann::ordered_json* report) {
  const Plan& plan = morph.plan();
  const VolumeMeter volume(pair);
  const double v0 = plan.report.volume_initial, v1 = plan.report.volume_target;
  const bool grouped = !plan.report.part_planes.empty() || !plan.report.region_planes.empty();
  nlohmann::ordered_json& r = *report;
  r["vertices"] = pair.vertexCount();
  r["triangles"] = pair.triangles.size();
  r["degenerate_triangles"] = pair.diagnostics.degenerate_triangles;
  r["isolated_vertices"] = pair.diagnostics.isolated_vertices;
  r["duplicate_triangles"] = pair.diagnostics.duplicate_triangles;
  r["non_manifold_edges"] = pair.diagnostics.non_manifold_edges;
  r["missing_normals"] = plan.report.missing_normals;
  r["closed"] = volume.closed();
  r["boundary_components"] = volume.boundaryComponents();
  r["volume_initial"] = v0;
  r["volume_target"] = v1;
  r["volume_reference_half"] = 0.5 * (v0 + v1);
  r["planes"] = planesJson(plan, pair.vertexCount());
  r["chosen_plane"] = plan.report.chosenTrial().plane.name;
  r["counts"] = countsJson(grouped ? plan.report.part_counts : plan.report.chosenTrial().counts, pair.vertexCount());
}

nlohmann::ordered_json straightPathsJson(const StraightPaths& straight) {
  return {{"moving", straight.moving},
          {"straight", straight.straight},
          {"fallback", straight.fallback},
          {"turn_degrees", straight.turn_degrees},
          {"cause", toString(straight.cause)}};
}

void addPlanDetails(const MeshPair& pair, const Morph& morph, nlohmann::ordered_json* report) {
  const Plan& plan = morph.plan();
  if (!plan.report.part_planes.empty()) {
    // The packed plan uses these; "chosen_plane" stays the best single plane.
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const PartPlane& pp : plan.report.part_planes)
      parts.push_back({{"vertices", pp.vertices}, {"plane", plan.report.trials[pp.trial].plane.name},
                       {"deviation", pp.deviation}});
    (*report)["per_part_planes"] = std::move(parts);
  }
  if (!plan.report.region_planes.empty()) {
    // As per_part_planes, per region of regions/regions.h.
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const RegionPlane& rp : plan.report.region_planes)
      list.push_back({{"vertices", rp.vertices}, {"part", rp.part}, {"plane", plan.report.trials[rp.trial].plane.name},
                      {"deviation", rp.deviation}, {"axis", vec(rp.axis)},
                      {"angle_degrees", degrees(rp.angle)}});
    (*report)["regions"] = {{"count", plan.report.region_planes.size()}, {"per_region", std::move(list)}};
  }
  if (plan.report.midpoint.used) {
    const double diagonal = boundingDiagonal(pair);
    const MidpointFit& m = plan.report.midpoint;
    (*report)["midpoint"] = {{"residual_max", m.residual_max},
                             {"residual_mean", m.residual_mean},
                             {"residual_max_over_diagonal", diagonal > 0.0 ? m.residual_max / diagonal : 0.0},
                             {"clamped", m.clamped}};
    addArapStats(m.arap, &(*report)["midpoint"]);
  }
  if (plan.report.keyed.used) {
    const double diagonal = boundingDiagonal(pair);
    const KeyedFit& k = plan.report.keyed;
    (*report)["keyed"] = {{"segments", k.segments},
                          {"key_error_max", k.key_error_max},
                          {"key_error_max_over_diagonal", diagonal > 0.0 ? k.key_error_max / diagonal : 0.0},
                          {"chords", k.chords},
                          {"chord_miss_max", k.chord_miss_max}};
    addArapStats(k.arap, &(*report)["keyed"]);
  }
}

}  // namespace morph::tools
