// runReport (tools/run.h): report.json of `morph run` and `morph demo`, from
// the plan's report and the frames' measures.
#include <cmath>

#include "morph/quality.h"
#include "run.h"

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

// The plans of parts and regions, the midpoint and keyed fits: what the plan has of them.
void addPlanDetails(const MeshPair& pair, const Plan& plan, nlohmann::ordered_json* report) {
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
    const ArapStats& a = plan.report.midpoint.arap;
    (*report)["midpoint"] = {{"residual_max", plan.report.midpoint.residual_max},
                             {"residual_mean", plan.report.midpoint.residual_mean},
                             {"residual_max_over_diagonal", diagonal > 0.0 ? plan.report.midpoint.residual_max / diagonal : 0.0},
                             {"clamped", plan.report.midpoint.clamped}};
    addArapStats(a, &(*report)["midpoint"]);
  }
  if (plan.report.keyed.used) {
    const double diagonal = boundingDiagonal(pair);
    const KeyedFit& k = plan.report.keyed;
    (*report)["keyed"] = {{"segments", k.segments},
                          {"key_error_max", k.key_error_max},
                          {"key_error_max_over_diagonal", diagonal > 0.0 ? k.key_error_max / diagonal : 0.0}};
    addArapStats(k.arap, &(*report)["keyed"]);
  }
}

}  // namespace

nlohmann::ordered_json runReport(const MeshPair& pair, const MorphResult& r, int frames,
                                 const nlohmann::ordered_json& inputs) {
  const Plan& plan = r.morph.plan();
  const FrameMeasures& f = r.frames;
  const VolumeMeter volume(pair);
  const double v0 = plan.report.volume_initial, v1 = plan.report.volume_target;
  nlohmann::ordered_json volumes = nlohmann::ordered_json::array();
  for (size_t k = 0; k < f.method.t.size(); ++k)
    volumes.push_back({{"t", f.method.t[k]}, {"method", f.method.volume[k]}, {"linear", f.linear.volume[k]}});
  const bool grouped = !plan.report.part_planes.empty() || !plan.report.region_planes.empty();
  nlohmann::ordered_json report = {
      {"inputs", inputs},
      {"method", r.morph.method().name()},
      {"device", r.device},
      {"normals", toString(r.morph.options().normals)},
      {"frames", frames},
      {"vertices", pair.vertexCount()},
      {"triangles", pair.triangles.size()},
      {"degenerate_triangles", pair.diagnostics.degenerate_triangles},
      {"isolated_vertices", pair.diagnostics.isolated_vertices},
      {"duplicate_triangles", pair.diagnostics.duplicate_triangles},
      {"non_manifold_edges", pair.diagnostics.non_manifold_edges},
      {"missing_normals", plan.report.missing_normals},
      {"closed", volume.closed()},
      {"boundary_components", volume.boundaryComponents()},
      {"volume_initial", v0},
      {"volume_target", v1},
      {"volume_reference_half", 0.5 * (v0 + v1)},
      {"planes", planesJson(plan, pair.vertexCount())},
      {"chosen_plane", plan.report.chosenTrial().plane.name},
      {"counts", countsJson(grouped ? plan.report.part_counts : plan.report.chosenTrial().counts, pair.vertexCount())},
      {"volume_per_frame", volumes},
      {"straight_paths",
       {{"moving", r.straight.moving},
        {"straight", r.straight.straight},
        {"fallback", r.straight.fallback},
        {"turn_degrees", r.straight.turn_degrees},
        {"cause", toString(r.straight.cause)}}},
      {"max_volume_deviation", {{"method", f.method.max_volume_deviation}, {"linear", f.linear.max_volume_deviation}}},
      {"max_edge_distortion", {{"method", f.method.max_edge_distortion}, {"linear", f.linear.max_edge_distortion}}},
      {"max_area_deviation", {{"method", f.method.max_area_deviation}, {"linear", f.linear.max_area_deviation}}},
      {"timing_ms",
       {{"preprocess", r.preprocess_ms},
        {"evaluate_per_frame_mean", f.evaluate_ms_mean},
        {"evaluate_per_frame_max", f.evaluate_ms_max},
        {"linear_per_frame_mean", f.linear_ms_mean}}},
  };
  addPlanDetails(pair, plan, &report);
  if (!r.morph.method().hasGpuPlan()) {
    report["timing_ms"]["arap_solve_per_frame_mean"] = f.evaluate_ms_mean;
    report["timing_ms"]["midpoint_arcs_per_frame_mean"] = f.arcs_ms_mean;
  }
  return report;
}

}  // namespace morph::tools
