// python/src/report.cpp — see report.h. Field names and values as
// tools/cli/run_report.cpp writes them into report.json.
#include "report.h"

#include <pybind11/stl.h>

#include "arrays.h"

namespace morph::python {
namespace {

// radians * 180 / π, multiplied then divided as report.json has it.
double degrees(double radians) { return radians * 180.0 / kPi; }

// A list, as json.load gives report.json's arrays.
py::list vec(const glm::dvec3& v) {
  py::list l;
  l.append(v.x);
  l.append(v.y);
  l.append(v.z);
  return l;
}

py::dict counts(const KindCounts& c, size_t vertices) {
  py::dict d;
  d["directory"] = c.directory;
  d["non_directory"] = vertices - c.directory;
  d["own_circle"] = c.own;
  d["plane_circle"] = c.plane;
  d["plane_circle_fallback"] = c.fallback;
  d["linear"] = c.linear;
  d["unreached"] = c.unreached;
  return d;
}

py::list planes(const PlanReport& report, size_t vertices) {
  py::list list;
  for (const PlaneTrial& trial : report.trials) {
    py::dict d;
    d["name"] = trial.plane.name;
    d["normal"] = vec(trial.plane.normal);
    d["volume_half"] = trial.volume_half;
    d["deviation"] = trial.deviation;
    d["counts"] = counts(trial.counts, vertices);
    list.append(std::move(d));
  }
  return list;
}

// per_part_planes and regions, where the plan has them.
void addGroups(const PlanReport& report, py::dict* out) {
  if (!report.part_planes.empty()) {
    py::list parts;
    for (const PartPlane& pp : report.part_planes) {
      py::dict d;
      d["vertices"] = pp.vertices;
      d["plane"] = report.trials[pp.trial].plane.name;
      d["deviation"] = pp.deviation;
      parts.append(std::move(d));
    }
    (*out)["per_part_planes"] = std::move(parts);
  }
  if (!report.region_planes.empty()) {
    py::list list;
    for (const RegionPlane& rp : report.region_planes) {
      py::dict d;
      d["vertices"] = rp.vertices;
      d["part"] = rp.part;
      d["plane"] = report.trials[rp.trial].plane.name;
      d["deviation"] = rp.deviation;
      d["axis"] = vec(rp.axis);
      d["angle_degrees"] = degrees(rp.angle);
      list.append(std::move(d));
    }
    py::dict regions;
    regions["count"] = report.region_planes.size();
    regions["per_region"] = std::move(list);
    (*out)["regions"] = std::move(regions);
  }
}

// What the ARAP preprocessing found, as report.json gives it.
void addArapStats(const ArapStats& a, py::dict* d) {
  (*d)["arap_components"] = a.components;
  (*d)["arap_linear_vertices"] = a.linear_vertices;
  (*d)["arap_skipped_triangles"] = a.skipped_triangles;
  (*d)["arap_singular_triangles"] = a.singular_triangles;
  (*d)["arap_half_turn_triangles"] = a.half_turns;
  (*d)["arap_max_angle_degrees"] = degrees(a.max_angle);
}

py::dict midpoint(const MeshPair& pair, const MidpointFit& fit) {
  const double diagonal = boundingDiagonal(pair);
  py::dict d;
  d["residual_max"] = fit.residual_max;
  d["residual_mean"] = fit.residual_mean;
  d["residual_max_over_diagonal"] = diagonal > 0.0 ? fit.residual_max / diagonal : 0.0;
  d["clamped"] = fit.clamped;
  addArapStats(fit.arap, &d);
  return d;
}

py::dict keyed(const MeshPair& pair, const KeyedFit& fit) {
  const double diagonal = boundingDiagonal(pair);
  py::dict d;
  d["segments"] = fit.segments;
  d["key_error_max"] = fit.key_error_max;
  d["key_error_max_over_diagonal"] = diagonal > 0.0 ? fit.key_error_max / diagonal : 0.0;
  addArapStats(fit.arap, &d);
  return d;
}

}  // namespace

py::dict planReport(const MeshPair& pair, const Morph& morph, const ReportExtras& extras) {
  const PlanReport& report = morph.plan().report;
  const size_t n = pair.vertexCount();
  const double v0 = report.volume_initial, v1 = report.volume_target;
  const bool grouped = !report.part_planes.empty() || !report.region_planes.empty();
  py::dict d;
  d["method"] = morph.method().name();
  d["normals"] = toString(morph.options().normals);
  d["vertices"] = n;
  d["triangles"] = pair.triangles.size();
  d["degenerate_triangles"] = pair.diagnostics.degenerate_triangles;
  d["isolated_vertices"] = pair.diagnostics.isolated_vertices;
  d["duplicate_triangles"] = pair.diagnostics.duplicate_triangles;
  d["non_manifold_edges"] = pair.diagnostics.non_manifold_edges;
  d["missing_normals"] = report.missing_normals;
  d["closed"] = extras.closed;
  d["boundary_components"] = extras.boundary_components;
  d["volume_initial"] = v0;
  d["volume_target"] = v1;
  d["volume_reference_half"] = 0.5 * (v0 + v1);
  d["planes"] = planes(report, n);
  d["chosen_plane"] = report.chosenTrial().plane.name;
  d["counts"] = counts(grouped ? report.part_counts : report.chosenTrial().counts, n);
  addGroups(report, &d);
  if (report.midpoint.used) d["midpoint"] = midpoint(pair, report.midpoint);
  if (report.keyed.used) d["keyed"] = keyed(pair, report.keyed);
  py::dict timing;
  timing["preprocess"] = extras.preprocess_ms;
  d["timing_ms"] = std::move(timing);
  return d;
}

py::dict qualityDict(QualityMeasures&& m, bool with_reference) {
  py::dict d;
  d["max_volume_deviation"] = m.max_volume_deviation;
  d["max_area_deviation"] = m.max_area_deviation;
  d["max_edge_distortion"] = m.max_edge_distortion;
  d["t"] = ownDoubles(std::move(m.t));
  d["volume"] = ownDoubles(std::move(m.volume));
  d["area"] = ownDoubles(std::move(m.area));
  d["edge_distortion"] = ownDoubles(std::move(m.edge_distortion));
  if (with_reference) {
    d["reference_rms"] = m.reference_rms;
    d["reference_max"] = m.reference_max;
    d["reference_t"] = m.reference_t;
  }
  return d;
}

}  // namespace morph::python
