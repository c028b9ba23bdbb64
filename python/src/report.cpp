// python/src/report.cpp — see report.h. The report's fields come from
// morph/plan_report.h, the code that writes report.json.
#include "report.h"

#include "arrays.h"
#include "morph/plan_report.h"

namespace morph::python {

nlohmann::ordered_json planReport(const MeshPair& pair, const Morph& morph, double preprocess_ms) {
  nlohmann::ordered_json report = {{"method", morph.method().name()}, {"normals", toString(morph.options().normals)}};
  tools::addPlanFields(pair, morph, &report);
  report["straight_paths"] = tools::straightPathsJson(straightPaths(pair, morph));
  report["timing_ms"] = {{"preprocess", preprocess_ms}};  // where report.json has its timings
  tools::addPlanDetails(pair, morph, &report);
  return report;
}

py::object toPython(const nlohmann::ordered_json& json) {
  // json.loads of the text report.json holds: the same values as json.load.
  return py::module_::import("json").attr("loads")(json.dump());
}

py::dict qualityDict(QualityMeasures&& m, bool with_reference, bool with_path) {
  py::dict d;
  d["max_volume_deviation"] = m.max_volume_deviation;
  d["max_area_deviation"] = m.max_area_deviation;
  d["max_edge_distortion"] = m.max_edge_distortion;
  d["max_collapsed_triangles"] = m.max_collapsed;
  d["t"] = ownDoubles(std::move(m.t));
  d["volume"] = ownDoubles(std::move(m.volume));
  d["area"] = ownDoubles(std::move(m.area));
  d["edge_distortion"] = ownDoubles(std::move(m.edge_distortion));
  if (with_path) {
    d["max_path_mean"] = m.max_path_mean;
    d["max_path_vertex"] = m.max_path_vertex;
    d["path_mean"] = ownDoubles(std::move(m.path_mean));
  }
  if (with_reference) {
    d["reference_rms"] = m.reference_rms;
    d["reference_max"] = m.reference_max;
    d["reference_t"] = m.reference_t;
  }
  return d;
}

}  // namespace morph::python
