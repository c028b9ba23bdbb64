// python/src/report.h — Morph.report and Morph.quality()'s dict.
#pragma once

#include <pybind11/pybind11.h>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/quality.h"

namespace morph::python {

namespace py = pybind11;

/// What the report says beyond the plan: found once, when the Morph is made.
struct ReportExtras {
  bool closed = false;             ///< VolumeMeter::closed()
  size_t boundary_components = 0;  ///< VolumeMeter::boundaryComponents()
  double preprocess_ms = 0.0;      ///< Morph::create's wall time
};

/// The plan's part of report.json (tools/cli/run_report.cpp), with its field
/// names: method, normals, vertices, triangles, the pair's diagnostics,
/// missing_normals, closed, boundary_components, the volumes, planes (every
/// trial: name, normal, volume_half, deviation, counts), chosen_plane, counts,
/// per_part_planes / regions / midpoint where the plan has them, and
/// timing_ms.preprocess. Not the frames' fields (volume_per_frame, …):
/// Morph.quality() measures frames.
py::dict planReport(const MeshPair& pair, const Morph& morph, const ReportExtras& extras);

/// QualityMeasures as a dict: t, volume, area, edge_distortion (float64
/// arrays), the three maxima, and reference_rms, reference_max, reference_t
/// when `with_reference`.
py::dict qualityDict(QualityMeasures&& measures, bool with_reference);

}  // namespace morph::python
