// morph/plan_report.h — the fields of report.json that the mesh pair and the
// plan decide (no frames, no timings, no inputs), written by one
// implementation for `morph run` / `morph demo` (tools/cli/run_report.cpp)
// and the Python module's Morph.report. Field names and values are
// report.json's (docs/cli.md).
#pragma once

#include <nlohmann/json.hpp>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/straight_paths.h"

namespace morph::tools {

/// Appends, in report.json's order: vertices, triangles,
/// degenerate_triangles, isolated_vertices, duplicate_triangles,
/// non_manifold_edges, missing_normals, closed, boundary_components (the
/// pair's VolumeMeter), volume_initial, volume_target,
/// volume_reference_half, planes (every trial: name, normal, volume_half,
/// deviation, counts), chosen_plane and counts (the parts' when planes are
/// per part or region, else the chosen trial's).
void addPlanFields(const MeshPair& pair, const Morph& morph, nlohmann::ordered_json* report);

/// Appends what the plan has of: per_part_planes, regions (count,
/// per_region), midpoint (the fit and the ARAP statistics) and keyed
/// (segments, key errors, the ARAP statistics).
void addPlanDetails(const MeshPair& pair, const Morph& morph, nlohmann::ordered_json* report);

/// report.json's straight_paths (morph/straight_paths.h): moving, straight,
/// fallback, turn_degrees, cause.
nlohmann::ordered_json straightPathsJson(const StraightPaths& straight);

}  // namespace morph::tools
