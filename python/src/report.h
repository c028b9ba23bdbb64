// python/src/report.h — Morph.report and Morph.quality()'s dict.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/quality.h"

namespace morph::python {

namespace py = pybind11;

/// The plan's part of report.json, from the CLI's own code
/// (morph/plan_report.h), in report.json's order: method, normals, the plan
/// fields (vertices … counts), straight_paths, timing_ms.preprocess, the
/// plan details (per_part_planes, regions, midpoint, keyed where the plan
/// has them). Not the frames' fields (volume_per_frame, …): Morph.quality()
/// measures frames. Needs no GIL.
nlohmann::ordered_json planReport(const MeshPair& pair, const Morph& morph, double preprocess_ms);

/// A JSON document as Python objects, as json.load reads report.json (dicts
/// in the document's order, lists, int, float, bool, str, None).
py::object toPython(const nlohmann::ordered_json& json);

/// QualityMeasures as a dict with `morph quality --json`'s names: t, volume,
/// area, edge_distortion (float64 arrays), the three maxima,
/// max_collapsed_triangles; max_path_mean, max_path_vertex, path_mean when
/// `with_path`; reference_rms, reference_max, reference_t when
/// `with_reference`.
py::dict qualityDict(QualityMeasures&& measures, bool with_reference, bool with_path);

}  // namespace morph::python
