// runReport (tools/run.h): report.json of `morph run` and `morph demo`, from
// the plan's fields (morph/plan_report.h, shared with the Python module) and
// the frames' measures.
#include "morph/plan_report.h"
#include "run.h"

namespace morph::tools {

nlohmann::ordered_json runReport(const MeshPair& pair, const MorphResult& r, int frames,
                                 const nlohmann::ordered_json& inputs) {
  const FrameMeasures& f = r.frames;
  nlohmann::ordered_json volumes = nlohmann::ordered_json::array();
  for (size_t k = 0; k < f.method.t.size(); ++k)
    volumes.push_back({{"t", f.method.t[k]}, {"method", f.method.volume[k]}, {"linear", f.linear.volume[k]}});
  nlohmann::ordered_json report = {
      {"inputs", inputs},
      {"method", r.morph.method().name()},
      {"device", r.device},
      {"normals", toString(r.morph.options().normals)},
      {"frames", frames},
  };
  addPlanFields(pair, r.morph, &report);
  report["volume_per_frame"] = volumes;
  report["straight_paths"] = straightPathsJson(r.straight);
  report["max_volume_deviation"] = {{"method", f.method.max_volume_deviation},
                                    {"linear", f.linear.max_volume_deviation}};
  report["max_edge_distortion"] = {{"method", f.method.max_edge_distortion}, {"linear", f.linear.max_edge_distortion}};
  report["max_area_deviation"] = {{"method", f.method.max_area_deviation}, {"linear", f.linear.max_area_deviation}};
  report["timing_ms"] = {{"preprocess", r.preprocess_ms},
                         {"evaluate_per_frame_mean", f.evaluate_ms_mean},
                         {"evaluate_per_frame_max", f.evaluate_ms_max},
                         {"linear_per_frame_mean", f.linear_ms_mean}};
  addPlanDetails(pair, r.morph, &report);
  if (!r.morph.method().hasGpuPlan()) {
    report["timing_ms"]["arap_solve_per_frame_mean"] = f.evaluate_ms_mean;
    report["timing_ms"]["midpoint_arcs_per_frame_mean"] = f.arcs_ms_mean;
  }
  return report;
}

}  // namespace morph::tools
