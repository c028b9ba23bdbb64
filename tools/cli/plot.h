// tools/cli/plot.h — the volume-over-time chart of `morph plot` and
// `morph demo` (the paper's Fig. 4 for any mesh pair): the capped volume of
// each method's frames, and its chart (drawn by tools/pictures/chart.h).
#pragma once

#include <string>
#include <vector>

#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/status.h"
#include "chart.h"

namespace morph::tools {

/// Capped volumes over t for linear and the circular methods.
struct VolumeCurves {
  std::vector<double> t;
  double volume_initial = 0.0, volume_target = 0.0;
  struct Curve {
    std::string name;             ///< "linear", "paper", "uniform", "axis", "midpoint", "arap"
    std::vector<double> volume;   ///< one per t
    double max_deviation = 0.0;   ///< max |V(t) − lerp(V0, V1, t)| / mean |V|
  };
  std::vector<Curve> curves;      ///< in the order of the methods asked for
  /// The plane the paper's pipeline chose when linear, paper or uniform is
  /// among the methods; else the single trial of the first plan built ("per-vertex
  /// axes", "ARAP midpoint arcs"), or "none" for arap alone.
  std::string plane;
  size_t triangles = 0;
};

/// Evaluates `frames` frames, t = k/(frames − 1), of each of `methods`
/// (morph/morph.h parseMethodList: at least one, no repeats), each from its
/// own Morph (options as given; the method sets the centres), measuring
/// capped volumes. V0 and V1 are the capped volumes of the pair. Fails with
/// one line (preprocessing, frames < 2, no method); an ARAP failure is
/// returned as arap/arap.h words it (see explainArapFailure in tools/run.h).
Status volumeCurves(const MeshPair& pair, const PlanOptions& options, const std::vector<MethodSpec>& methods,
                    int frames, VolumeCurves* out);

/// The volume-over-time chart: y = 100·V(t)/mean(|V0|, |V1|) in %, one
/// series per curve and the reference lerp(V0, V1, t) dashed on top.
PlotChart volumeChart(const VolumeCurves& curves, const std::string& title, int width = 960,
                      int height = 600);

}  // namespace morph::tools
