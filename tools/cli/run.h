// tools/cli/run.h — `morph run` and the pipeline it shares with `morph demo`:
// mesh pair → plan → frames + report.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morph/morph.h"
#include "morph/obj_frame.h"
#include "morph/ply_frame.h"
#include "morph/straight_paths.h"
#include "morph/quality.h"
#include "morph/status.h"

namespace morph::tools {

/// Options of `morph run` (defaults are the command line's defaults).
struct RunOptions {
  std::string from, to;     ///< input files; `to` empty for a glTF with `target`
  std::string target;       ///< glTF morph target name or index
  std::string out_dir;
  bool out_given = false;   ///< -o was on the command line (it may be omitted when --gltf is given)
  int frames = 30;
  MethodSpec method = defaultMethod();
  int plane_count = 12;     ///< used when `plane` is empty
  std::string plane;        ///< "X,Y,Z": one given plane instead of candidates
  NormalWeighting normals = NormalWeighting::AreaTurn;
  bool quiet = false;
  /// `--frame-format`: "from" (a PLY FROM's frames are PLY files, copies of
  /// it; any other FROM's are OBJ) or "obj" (OBJ frames whatever FROM is).
  std::string frame_format = "from";
  /// Where frames are evaluated: "cpu" (the reference; the default), "gpu"
  /// (any device error fails the run) or "auto" (the GPU when it works, else
  /// the CPU after a one-line notice on stderr).
  std::string device = "cpu";
  /// With "gpu": which Vulkan device (index or name substring; empty: the
  /// default of morph/vk/context.h, lavapipe if present).
  std::string vk_device;
  /// `--gltf OUT.glb|OUT.gltf`: also bake the morph into a glTF asset
  /// (morph/gltf_export.h); empty: none.
  std::string gltf;
  /// `--gltf-tolerance`: chord error relative to the bounding diagonal.
  double gltf_tolerance = 1e-3;
  /// `--duration SECONDS`: the glTF animation's length (0: not given).
  double gltf_duration = 0.0;
  /// `--fps F`: the glTF animation plays the N frames at F per second, its
  /// length (N − 1)/F (0: not given; neither: 2 s).
  double gltf_fps = 0.0;
  /// `--gltf-quantize`: KHR_mesh_quantization (GltfExportOptions::quantize).
  bool gltf_quantize = false;
  /// `--gltf-plan`: also store the plan as `_MORPH_*` vertex attributes.
  bool gltf_plan = false;
  /// `--per-part-planes`: every connected part its own plane
  /// (PlanOptions::per_part_planes; paper, uniform and linear only).
  bool per_part_planes = false;
  /// `--region-planes`: every region (regions/regions.h) its own plane
  /// (PlanOptions::region_planes; paper, uniform and linear only).
  bool region_planes = false;
  /// `--segments K`: arc segments per vertex (PlanOptions::segments; keyed only).
  int segments = int(PlanOptions{}.segments);
};

/// --segments: K in 1 … kMaxKeyedSegments (16) into plan_options->segments; fails with a one-line
/// message naming the option.
Status segmentsOption(int segments, PlanOptions* plan_options);

/// The numbers of one morph's frames, as written to report.json.
struct FrameMeasures {
  /// The frames' shape (morph/quality.h: volume, area and edge-length
  /// curves and their maxima over t) with the method, and with linear
  /// interpolation of the same pair for comparison.
  QualityMeasures method, linear;
  double evaluate_ms_mean = 0.0, evaluate_ms_max = 0.0, linear_ms_mean = 0.0;
  /// --method arap: the CPU evaluation of its midpoint plan, per frame.
  double arcs_ms_mean = 0.0;
};

/// One morph as morphPair ran it.
struct MorphResult {
  Morph morph;
  double preprocess_ms = 0.0;
  FrameMeasures frames;
  std::string device;  ///< report.json's "device": "cpu", "gpu: NAME (DRIVER)", "cpu (--device auto: WHY)"
  StraightPaths straight;  ///< vertices sent along straight lines, and why (morph/straight_paths.h)
  nlohmann::ordered_json report;
};

/// report.json of one run: the inputs, the plan's report (planes, counts,
/// volumes, regions, midpoint fit) and the frames' measures — the one
/// function that writes it.
nlohmann::ordered_json runReport(const MeshPair& pair, const MorphResult& result, int frames,
                                 const nlohmann::ordered_json& inputs);

/// Where morphPair writes frame_NNNN.obj and report.json: into `staged`, a
/// staging folder of an OutputCommit (output_commit.h) that the caller
/// commits as `shown`, the name that messages and progress use. Both empty:
/// nowhere. With a `layout` (FROM's OBJ or PLY structure) the frames are written in
/// it (writeObjFrame, with fresh smooth normals when it has normals), else
/// as triangles (writeObj). With a usable `ply` (FROM is a PLY whose
/// coordinates are floating point) the frames are frame_NNNN.ply, copies of
/// FROM with new coordinates and normals (writePlyFrame), and `layout` is
/// not used.
struct FrameFolder {
  std::string staged, shown;
  const ObjLayout* layout = nullptr;
  const PlyLayout* ply = nullptr;
};

/// Builds the Morph and evaluates `frames` frames with its method and linear,
/// measuring volumes and times; writes frame_NNNN.obj files of the method and
/// report.json into `out` (created if needed) unless it is empty.
/// `device` is "cpu", "gpu" or "auto" (see RunOptions::device; `vk_device`
/// picks the Vulkan device). Fails with "interrupted by SIGINT …" when a
/// signal arrives inside an InterruptScope (tools/interrupt.h).
/// `before_commit`, when given, runs after the frames and the report are built
/// and before report.json is written; it may add to the report, and its
/// failure fails the whole run (the caller then commits nothing). --method arap (CPU only: fails on "gpu"
/// before any work) takes the frames from the ARAP solve and also times the
/// arc evaluation of its midpoint plan per frame, for comparison.
using BeforeCommit = std::function<Status(const Morph& morph, nlohmann::ordered_json* report)>;
Status morphPair(const MeshPair& pair, const PlanOptions& plan_options, const MethodSpec& method, int frames,
                 const FrameFolder& out, nlohmann::ordered_json inputs, MorphResult* result,
                 const std::string& device = "cpu", const std::string& vk_device = {},
                 const BeforeCommit& before_commit = {});

/// readMesh, or with `layout` not null readObj or readPly that keep the
/// file's structure there (morph/obj_frame.h), by extension.
Status readMeshWithLayout(const std::string& path, Mesh* mesh, ObjLayout* layout, PlyLayout* ply = nullptr);

/// What frames written in `layout` keep (report.json's frame_structure):
/// polygons, corners, texcoords, normals, group/usemtl/smoothing statements.
nlohmann::ordered_json objStructureJson(const ObjLayout& layout);
/// The same for frames written into FROM's PLY (morph/ply_frame.h).
nlohmann::ordered_json plyStructureJson(const PlyLayout& ply);

/// Loads the inputs named in `options` into a validated pair. Error messages
/// name the file (or both files for a mismatch between them). With `layout`,
/// an OBJ or PLY FROM's structure goes there (morph/obj_frame.h); it is left
/// empty (no faces) for a glTF input.
Status loadPair(const RunOptions& options, MeshPair* pair, ObjLayout* layout = nullptr, PlyLayout* ply = nullptr);

/// A failure of ARAP's preprocessing (arap/arap.h, messages "arap: …"),
/// which --method arap and --method midpoint (arcs through ARAP's t = 0.5
/// shape) both start with, as the user reads it: one line naming `from` (the
/// system matrix is built from the initial mesh's triangles alone), what is
/// wrong, and the methods that solve no system. Any other status is returned
/// unchanged. The command stays a hard error: a reference that silently
/// became another method would not be one.
Status explainArapFailure(const Status& status, const std::string& from);

/// The whole `morph run`; returns the process exit code, printing errors.
int runCommand(const RunOptions& options);

/// `morph demo`: generated cases, linear and circular, a table on stdout.
int demoCommand(const std::string& out_dir, bool quiet);

}  // namespace morph::tools
