// The morph command line: wires files → mesh pair → plan → frames.
#include <climits>
#include <cstdint>
#include <cstdio>
#include <map>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "options.h"
#include "morph/io.h"
#include "run.h"

using namespace morph;
using namespace morph::tools;

namespace {

constexpr const char* kExitStatusHelp =
    "Exit status: 0 success; 1 the run failed (bad input, a device error, a write that failed); 2 a usage "
    "error (an unknown or bad option, a missing argument, an output that is an input); 128 + N stopped by "
    "signal N (130 SIGINT, 143 SIGTERM). Reference: docs/cli.md.";

// --max-input-bytes on every subcommand that reads meshes: the readers' input
// limit (morph/io.h setMaxInputBytes), set as soon as it is parsed, before any
// subcommand runs. A value that is not a whole number ≥ 1 is a usage error
// (exit 2).
void addInputLimit(CLI::App& app) {
  for (CLI::App* cmd : app.get_subcommands({})) {
    const std::string name = cmd->get_name();
    if (name != "run" && name != "plot" && name != "render" && name != "quality" && name != "rig" &&
        name != "bench")
      continue;
    cmd->add_option_function<std::string>(
           "--max-input-bytes",
           [name](const std::string& text) {
             uint64_t bytes = 0;
             const bool digits = !text.empty() && text.size() <= 19 &&
                                 text.find_first_not_of("0123456789") == std::string::npos;
             if (digits) bytes = std::stoull(text);
             if (!digits || bytes == 0)
               throw CLI::ValidationError("morph " + name + ": --max-input-bytes must be a whole number of bytes, " +
                                              "at least 1 (got '" + text + "')",
                                          2);
             setMaxInputBytes(bytes);
           },
           "the most bytes read from one input file (a glTF file and its buffers together; default 4 GiB)")
        ->type_name("BYTES")
        ->trigger_on_parse();
  }
}

int morphMain(int argc, char** argv) {
  CLI::App app{"morph: morph one mesh into another along circular arcs (Ilie et al. 2011, and beyond)"};
  app.require_subcommand(1);

  RunOptions run;
  std::string method = defaultMethod().name(), normals = "paper";
  CLI::App* run_cmd = app.add_subcommand("run", "morph FROM into TO and write the frames and report.json");
  run_cmd->add_option("FROM", run.from, "initial mesh (.obj, .ply), or a glTF/GLB file with --target")->required();
  run_cmd->add_option("TO", run.to, "target mesh with FROM's vertices and triangles (.obj, .ply)");
  CLI::Option* run_out = run_cmd->add_option(
      "-o,--output", run.out_dir, "output directory for frame_NNNN.obj and report.json (optional with --gltf)");
  run_cmd->add_option("-n,--frames", run.frames, "number of frames, t = k/(N-1)")
      ->check(intRange(2, INT_MAX))
      ->capture_default_str();
  run_cmd->add_option("--method", method,
                      "keyed (default: arcs along the as-rigid-as-possible path, --segments per vertex, CPU or "
                      "GPU; never tears a character), paper (the paper as written: central projection), uniform "
                      "(the paper's arcs at constant angular speed), linear, axis (each vertex's best-fit "
                      "rotation axis and a screw motion), midpoint (arcs through the as-rigid-as-possible "
                      "t = 0.5 shape), arap (as-rigid-as-possible interpolation, a sparse solve per frame, CPU "
                      "only: the quality reference)")
      ->check(oneOf(methodChoices()))
      ->capture_default_str();
  run_cmd->add_option("--segments", run.segments,
                      "with --method keyed: arc segments per vertex (more follow ARAP closer; each adds 36 bytes "
                      "per vertex to the plan, not to a frame's reads)")
      ->check(intRange(1, int(kMaxKeyedSegments)))
      ->capture_default_str();
  run_cmd->add_option("--planes", run.plane_count, "candidate transformation planes")
      ->check(oneOf({"3", "9", "12"}))
      ->capture_default_str();
  run_cmd->add_option("--plane", run.plane, "one transformation plane by its normal X,Y,Z (overrides --planes)");
  run_cmd->add_flag("--per-part-planes", run.per_part_planes,
                    "beyond the paper: every connected part of the mesh chooses its own plane among the "
                    "candidates, by the paper's t = 0.5 volume criterion applied to that part (paper, uniform)");
  run_cmd->add_flag("--region-planes", run.region_planes,
                    "beyond the paper: every region (connected parts, split where the vertices' best-fit "
                    "rotation axes differ) chooses its own plane by the same criterion applied to that region; "
                    "report.json lists the regions (paper, uniform)");
  run_cmd->add_option("--normals", normals, "vertex normal weighting")
      ->check(oneOf({"paper", "gouraud", "angle", "area"}))
      ->capture_default_str();
  run_cmd->add_option("--target", run.target, "glTF morph target: name (extras.targetNames) or 0-based index");
  run_cmd->add_option("--device", run.device,
                      "where frames are evaluated: cpu (default: the reference, always available, and writing "
                      "the frames costs far more than evaluating them), gpu (the Vulkan compute kernel; "
                      "frames equal the CPU's within the tolerance of morph/vk/tolerance.h; any device error "
                      "fails the run) or auto (gpu when a device works, else the CPU with a one-line notice)")
      ->check(oneOf({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  run_cmd->add_option("--vk-device", run.vk_device,
                      "with --device gpu|auto: Vulkan device index or name substring (default: MORPH_DEVICE, else "
                      "a discrete GPU, else an integrated one, else lavapipe if present, else device 0)");
  run_cmd->add_option("--gltf", run.gltf,
                      "also write a glTF 2.0 asset (.glb or .gltf) that plays the morph in any viewer: the base "
                      "mesh, K in-between shapes as morph targets and a weights animation; from a glTF FROM, that "
                      "asset itself (nodes, materials, skins, animations kept) with the morph added; any method");
  run_cmd->add_option("--gltf-tolerance", run.gltf_tolerance,
                      "with --gltf: largest chord error of the baked arcs, relative to the bounding diagonal "
                      "(chooses K, at most 64)")
      ->capture_default_str();
  run_cmd->add_option("--duration", run.gltf_duration,
                      "with --gltf: the animation's length in seconds (default 2)");
  run_cmd->add_option("--fps", run.gltf_fps,
                      "with --gltf: the animation plays the -n frames at this rate: (N - 1)/FPS seconds");
  run_cmd->add_flag("--gltf-quantize", run.gltf_quantize,
                    "with --gltf from an OBJ or PLY pair: 16-bit positions and targets (KHR_mesh_quantization), "
                    "about a third smaller, each vertex within 2.6e-5 of the box's side");
  run_cmd->add_flag("--gltf-plan", run.gltf_plan,
                    "with --gltf: also store the plan as _MORPH_* vertex attributes (lossless round trip)");
  run_cmd->add_option("--frame-format", run.frame_format,
                      "from: frames in FROM's format (a PLY FROM's frames are copies of it with the morphed "
                      "coordinates and normals, every other property kept; else OBJ frames with FROM's "
                      "polygons, vt, groups and materials); obj: OBJ frames whatever FROM is")
      ->check(oneOf({"from", "obj"}))
      ->capture_default_str();
  run_cmd->add_flag("-q,--quiet", run.quiet, "print nothing on success");

  std::string demo_dir = "morph-demo";
  bool demo_quiet = false;
  CLI::App* demo_cmd = app.add_subcommand("demo", "run linear and circular morphs on generated examples");
  demo_cmd->add_option("-o,--output", demo_dir, "output directory")->capture_default_str();
  demo_cmd->add_flag("-q,--quiet", demo_quiet, "print only the table");

  int exit_code = 0;
  registerBench(app, &exit_code);
  registerConformance(app, &exit_code);
  registerPlot(app, &exit_code);
  registerRender(app, &exit_code);
  registerQuality(app, &exit_code);
  registerRig(app, &exit_code);
  addInputLimit(app);

  // Every subcommand's --help ends with what its exit status means.
  app.footer(kExitStatusHelp);
  for (CLI::App* cmd : app.get_subcommands({})) cmd->footer(kExitStatusHelp);
  app.set_version_flag("--version", std::string("morph ") + MORPH_VERSION, "print the version and exit");

  // A usage error is one line naming the command: "morph run: --method: must
  // be linear, … (got 'x'); see morph run --help".
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    std::string name = "morph";
    for (const CLI::App* sub : a->get_subcommands()) name += " " + sub->get_name();
    return name + ": " + e.what() + "; see " + name + " --help\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and succeed; any other parse error is a
    // usage error: CLI11's message, exit 2 (not CLI11's own codes 101–115).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (run_cmd->parsed()) {
    if (Status s = parseMethod(method, &run.method); !s) {
      std::fprintf(stderr, "morph run: --method: %s\n", s.message.c_str());
      return 2;
    }
    if (!parseNormalWeighting(normals, &run.normals)) {
      std::fprintf(stderr, "morph run: --normals must be paper, gouraud, angle or area (got '%s')\n", normals.c_str());
      return 2;
    }
    run.out_given = run_out->count() > 0;
    return runCommand(run);
  }
  if (demo_cmd->parsed()) return demoCommand(demo_dir, demo_quiet);
  return exit_code;  // a registered subcommand ran in its callback
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return morphMain(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("morph: out of memory\n", stderr);
    return 1;
  }
}
