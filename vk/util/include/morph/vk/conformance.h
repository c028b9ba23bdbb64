// morph/vk/conformance.h — the GPU conformance suite: the compute shader
// against the CPU reference (morph/evaluate.h), on any Vulkan device.
//
// Runs through the public Evaluator API (morph/vk/embed.h) on a standalone
// Context (morph/vk/context.h), so it is compiled into morph_vk_util and
// used by `morph conformance` and tests/vk/conformance_test.cpp.
//
// ## The cases
// - "random": `random_records` random plan records (positions of magnitude
//   10^-4 … 10^4, radii 10^-4 … 10^2 of that, θ over (0, π) with a tenth near 0
//   and a tenth near π, random axes and axial parts, one in eight a straight
//   line), from a portable generator (splitmix64), so a seed gives the same
//   records on every platform;
// - one case per file `cases_dir/*.json` (the edge corpus, tests/cases/): a
//   family of records described by their geometry, packed with morph::packArc
//   (CaseFile below describes the format).
// - keyed plans (Evaluation::Keyed, morph/plan_layout.h "Keyed plans"): the
//   bent capsule's real plans of buildKeyedPlan for K = 1, 2, 3 and 8
//   ("keyed_capsule_K1" …; its 1,298 vertices are not a multiple of 64, so
//   later segments are bound with a skew), and the case files with
//   "segments" (tests/cases/keyed_edges.json: hand-made records at the
//   format's limits); each at the file's times plus the keys j/(2K), the
//   floats either side of every segment boundary, and 64 times spread over
//   (0, 1).
// Each case runs once per method (paper, uniform, linear; keyed plans: keyed
// only) and checks:
// - at every interior t of the case, |GPU − CPU| ≤ vk::gpuTolerance for every
//   vertex (morph/vk/tolerance.h derives it), and a finite CPU reference —
//   except records marked "expect": "nonfinite", whose reference must be
//   non-finite for the arc methods (a documented range limit of the engine;
//   the GPU is not compared there);
// - t = 0 and t = 1: P and P' bit for bit; a keyed plan's segment start
//   (local time 0): the segment's P exactly;
// - every output vec4 has w = 1, and sentinel words before and after the
//   output range are untouched;
// - a second run at each t gives the same bits;
// - no new validation message (when the context has validation on).
// And one case "invocations": COMPUTE_SHADER_INVOCATIONS from a
// pipeline-statistics query around one cmdEvaluate equals the vertex count
// rounded up to the workgroup size (MORPH_WORKGROUP_SIZE), for 0, 1, 63, 64,
// 65, 1000 and `random_records` vertices; reported as skipped (passed, with
// `skipped` set) when the device lacks pipelineStatisticsQuery. (The Vulkan
// spec lets an implementation run more or fewer invocations than dispatched
// where results do not change; a driver that does so fails this check.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/status.h"
#include "morph/vk/context.h"

namespace morph::vk {

/// One row of the report: one case with one method.
struct CaseResult {
  std::string name;    ///< "random", a corpus family (file name without .json), or "invocations"
  std::string method;  ///< "paper", "uniform", "linear" ("-" for invocations)
  size_t vertices = 0;
  double max_error = 0.0;  ///< the largest |GPU − CPU| over vertices and interior t
  double max_ratio = 0.0;  ///< the largest error / bound (the worst vertex's)
  double bound_at_max = 0.0;  ///< the bound of the vertex with the largest ratio
  size_t worst_vertex = 0;    ///< that vertex
  float worst_t = 0.0f;       ///< and its t
  size_t expected_nonfinite = 0;  ///< records marked "expect": "nonfinite" (arc methods)
  bool passed = false;
  bool skipped = false;  ///< not run (see detail); counts as passed
  std::string detail;    ///< what failed (up to a few instances), or what was checked
};

struct ConformanceOptions {
  /// The directory of *.json edge cases; empty: only the random records.
  std::string cases_dir;
  size_t random_records = 100000;
  uint32_t seed = 1;
  /// The bent capsule's keyed plans (an ARAP interpolation and four keyed
  /// plans of 1,298 vertices: a fraction of a second).
  bool keyed_capsules = true;
};

/// Runs every case above on `context`'s device and appends one CaseResult per
/// case and method to `out`. Fails (with one line) only when the suite cannot
/// run: a case file that cannot be read or parsed, no Evaluator on the device,
/// an allocation or submission that fails. A failed check is a result with
/// passed = false, not a failed Status.
Status runConformance(Context& context, const ConformanceOptions& options, std::vector<CaseResult>* out);

/// A case file, as runConformance loads it. The format (JSON):
///   { "family": "theta_tiny",            the case's name (default: the file name)
///     "description": "…",
///     "t": [1e-6, 0.25, 0.5, 0.999999],  interior times, each 0 < t < 1
///     "records": [ {
///       "note": "…",                      what the record is for
///       "P": [x, y, z],                   initial position (rounded to float)
///       "theta": 1e-7 | "pi - 1e-6",      turning angle: a number or an expression
///                                         of numbers, pi, + − * / and ( ); absent
///                                         or 0: a straight line
///       "centre": [x, y, z],              θ > 0: the arc's centre (double), or
///       "e1": [x, y, z],                  the radius vector P − C from P as rounded
///                                         to float (for P that float cannot hold)
///       "axis": [x, y, z],                θ > 0: the rotation axis, perpendicular to
///                                         P − C (normalised here)
///       "axial": h,                       θ > 0: motion along the axis by t = 1 (default 0)
///       "target": [x, y, z],              P'; required for lines, else default: the
///                                         arc's end C + R(axis, θ)(P − C) + h·axis
///       "kind": "own" | "plane" | "fallback",   the axis word's kind bits (default own)
///       "expect": "nonfinite" } ] }       the CPU reference of the arc methods is
///                                         inf/NaN here (a range limit of the engine,
///                                         see morph/vk/tolerance.h): checked, and the
///                                         GPU is not compared at interior t
/// A keyed case (Evaluation::Keyed only) has "segments": K (1 … 8) at the top
/// and K·N records, segment-major (record k·N + v: vertex v's segment k),
/// each with
///       "timing": f,                      0 < f < 1 in float (default 0.5): the
///                                         fraction of the turn at the segment's middle
/// and "theta" in [0, 2π) ("axial" not allowed: a keyed arc has none); a
/// record's "target" (or the arc's end) is its segment's end, and P' of
/// vertex v that of its last segment's record. Keyed arcs are packed as
/// buildKeyedPlan packs them (packArc, then θ and f written in).
/// Arcs are packed by morph::packArc exactly as buildPlan packs them (so a P on
/// the axis, or θ = 0, becomes a line there).
struct CaseFile {
  std::string family;
  bool keyed = false;  ///< "segments" given: plan.segments of them, Evaluation::Keyed
  std::string description;
  std::vector<float> t;                   ///< the interior times to check
  Plan plan;                              ///< records, axis words and targets
  std::vector<std::string> notes;         ///< one per record
  std::vector<uint8_t> expect_nonfinite;  ///< one per record
};

/// Reads one case file (format above); the message names the file and record.
Status loadCaseFile(const std::string& path, CaseFile* out);

}  // namespace morph::vk
