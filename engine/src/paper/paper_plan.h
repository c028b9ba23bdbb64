// paper/paper_plan.h — the paper's pipeline (its section 3, as
// ../shared/paper/NOTES.md reads it), Centres::Planes:
//  1. vertex normals n1, n2 (stages/normals.h) and every vertex's own circle
//     (stages/circle.h) — these do not depend on the plane, so they are
//     computed once, not once per candidate (paper/stage.h);
//  2. for each candidate transformation plane (paper/planes.h, paper/trial.h):
//     - directory vertices: those with a normal n1 at angle α ≤ 1° to the plane
//       (|n1·u| ≤ sin 1°). They keep their own circle (or move linearly if they
//       have none, which means θ_d = 0);
//     - every other vertex steals θ from its nearest directory vertex in edge
//       hops (multi-source BFS; ties go to the nearest in space among the
//       donors of the neighbours one hop nearer, then the smaller index;
//       stages/topology.h) and gets the plane-specific circle
//       (stages/circle.h planeCircle): centre in the plane through P parallel
//       to the transformation plane, the candidate nearer its own centre, or —
//       when it has no own centre — the one that turns the same way about u as
//       its donor;
//     - a vertex that no directory vertex reaches (a part with none) moves
//       linearly, and so does one whose stolen θ is 0;
//     - the shape at t = 0.5 and its volume (stages/volume.h cappedVolume);
//  3. the plane whose t = 0.5 volume is closest to (V_initial + V_final)/2
//     wins (eq. 20–21); ties go to the earlier candidate. With PlaneScope
//     Parts or Regions every part or region chooses so on its own.
// Cost: O(V + T) per candidate; no neighbour lists beyond one CSR adjacency.
#pragma once

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph::paper {

/// The plan of the paper's pipeline (options.centres is not read). Fails on
/// an empty plane list.
Status buildPaperPlan(const MeshPair& pair, const PlanOptions& options, Plan* out);

}  // namespace morph::paper
