// tools/cli/bench.cpp — `morph bench`: GPU kernel timings against each other and the CPU.
//
// For each mesh size, one run times, on the same device:
//   - the arc kernel (methods uniform and paper, and keyed on the same arcs
//     as a 2-segment keyed plan: keyedBenchPlan), the linear-lerp kernel and a
//     plain copy kernel, by a timestamp query pair around each cmdEvaluate
//     (ticks masked to the queue family's timestampValidBits, × timestampPeriod);
//     one record → submit → wait per frame; `warmup` frames discarded, then
//     `frames` measured;
//   - the CPU reference, morph::evaluate(…, Evaluation::Uniform), by std::chrono
//     (one core);
// and, once, the fixed per-frame overhead: the wall clock of a whole
// record + submit + wait of the arc kernel at 1 and 1,000 vertices.
// Per size also arc-interleaved: the uniform arcs into a vertex buffer of
// stride 32 (float3 positions at byte 0, morph/vk/vertex_layout.h), against
// arc-uniform's vec4. Then the instance kernel: a crowd of --instances
// characters of --instance-vertices each (bench_instances.cpp) in one call,
// against one call per character and one dispatch of all their vertices.
//
// Bytes moved per vertex per frame (the GB/s figures): arc 36 read (the
// 32-byte record + the 4-byte axis word, morph/plan_layout.h) + 16 written;
// lerp 32 + 16; copy 16 + 16; the CPU reference 36 + 12 (it writes vec3).
// GB/s = bytes · vertices / median time. On lavapipe the "GPU" time is CPU
// time: compare the kernels with each other in one run, never with a GPU.
//
// Meshes: closed capsules (morph::capsuleMesh) bent by 90° (morph::bent),
// sized to the requested vertex count within 1 %, plan by morph::buildPlan
// with the default options; plus the ICT face rig (neutral → jawOpen) when the
// shared data is found (--data, else $MORPH_SHARED_DATA, else ../shared/data).
//
// `morph bench --rig` times the rig kernels instead (see bench_rig.cpp).
//
// The output buffer is device-local memory the bench allocates itself (the
// Context's host buffers would put a discrete GPU's writes across the bus).
//
// This file: the command line and the order of the steps; the steps are in
// the files that tools/bench.h lists.
#include <cstdio>
#include <memory>
#include <string>

#include "options.h"
#include "bench.h"
#include "commands.h"
#include "output_commit.h"
#include "interrupt.h"

namespace morph::tools {
namespace {

using namespace bench;

// The outputs of this run (--json, --csv): messages name them as given.
const OutputCommit* g_outputs = nullptr;

int fail(const Status& s, int code = 1) {
  std::fprintf(stderr, "morph bench: %s\n", g_outputs ? g_outputs->shown(s.message).c_str() : s.message.c_str());
  return code;
}

// 0, or 2 after one line on stderr when an option is out of its range.
int checkOptions(const BenchOptions& o) {
  if (o.frames < 1) {
    std::fprintf(stderr, "morph bench: --frames must be at least 1 (got %d)\n", o.frames);
    return 2;
  }
  if (o.warmup < 0) {
    std::fprintf(stderr, "morph bench: --warmup must not be negative (got %d)\n", o.warmup);
    return 2;
  }
  if (o.instances > 100000) {
    std::fprintf(stderr, "morph bench: --instances must be between 0 and 100000 (got %zu)\n", o.instances);
    return 2;
  }
  for (size_t n : o.instance_vertices)
    if (n < 1 || n > 1000000) {
      std::fprintf(stderr, "morph bench: --instance-vertices must be between 1 and 1000000 (got %zu)\n", n);
      return 2;
    }
  for (size_t n : o.sizes)
    if (n < 1 || n > 500000000) {
      std::fprintf(stderr, "morph bench: --sizes must be between 1 and 500000000 vertices (got %zu)\n", n);
      return 2;
    }
  return 0;
}

// The rig kernels: run, print, write the JSON.
int rigs(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
         const std::string& face_dir) {
  std::vector<RigCase> cases;
  if (Status s = runRigBench(o, c, e, timer, face_dir, &cases); !s) return fail(s);
  if (!o.quiet) printRigs(o, *c, cases);
  if (!o.json.empty())
    if (Status s = writeRigsJson(o, *c, cases); !s) return fail(s);
  return 0;
}

// The plan kernels: run, print, write the JSON and the CSV.
int plans(const BenchOptions& o, vk::Context* c, const vk::Evaluator& e, TimestampTimer* timer,
          const std::string& face_dir) {
  PlanBench b;
  if (Status s = runPlanBench(o, c, e, timer, face_dir, &b); !s) return fail(s);
  if (!o.quiet) printPlans(o, b);
  if (!o.json.empty())
    if (Status s = writePlansJson(o, b); !s) return fail(s);
  if (!o.csv.empty())
    if (Status s = writePlansCsv(o, b); !s) return fail(s);
  return 0;
}

// The whole bench; the reports go to o.json and o.csv, staging paths.
int benchInto(const BenchOptions& o) {
  vk::ContextOptions co;
  co.device = o.device;  // validation stays off: it would be timed too
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(co, &context); !s) {
    std::fprintf(stderr, "morph bench: no Vulkan device: %s\n", s.message.c_str());
    return 1;
  }
  std::unique_ptr<vk::Evaluator> evaluator;
  if (Status s = vk::Evaluator::create(context->embedInfo(), &evaluator); !s) return fail(s);
  TimestampTimer timer(context.get());
  if (Status s = timer.create(); !s) return fail(s);
  // The face rig, if the shared data is there.
  std::string face_dir;
  if (int code = findFaceDir(o, &face_dir)) return code;
  if (o.rig) return rigs(o, context.get(), *evaluator, &timer, face_dir);
  return plans(o, context.get(), *evaluator, &timer, face_dir);
}

int run(const BenchOptions& o) {
  InterruptScope interrupt_scope("morph bench");  // SIGINT/SIGTERM: nothing written (interrupt.h)
  if (int code = checkOptions(o)) return code;
  OutputCommit outputs;
  BenchOptions staged = o;
  for (auto [option, path] : {std::pair{"--json", &staged.json}, std::pair{"--csv", &staged.csv}}) {
    if (path->empty()) continue;
    if (Status s = outputs.addFile(option, *path, path); !s) return fail(s, outputs.failureCode());
  }
  g_outputs = &outputs;
  int code = benchInto(staged);
  if (code == 0) {
    if (Status s = outputs.commit(); !s) code = fail(s);
  }
  g_outputs = nullptr;
  return code;
}

}  // namespace

void registerBench(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "time the arc kernel against the lerp and copy kernels and the CPU reference (GPU timestamps; "
      "on lavapipe the GPU time is CPU time)");
  cmd->add_option("--vk-device", o->device,
                  "Vulkan device: 0-based index or name substring (default: $MORPH_DEVICE, else a discrete GPU, else an "
                  "integrated one, else lavapipe, else 0)");
  cmd->add_option("--sizes", o->sizes, "vertex counts of the generated bent capsules")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "measured frames per kernel and size")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "warm-up frames discarded before measuring")->capture_default_str();
  cmd->add_option("--json", o->json, "write everything (device, sizes, stats, per-frame samples) to this JSON file")->check(outputExtension(".json", "JSON"));
  cmd->add_option("--csv", o->csv, "write one row per (size, kernel) to this CSV file")->check(outputExtension(".csv", "CSV"));
  cmd->add_option("--data", o->data,
                  "shared data folder holding ict-facekit/ (default: $MORPH_SHARED_DATA, else ../shared/data)");
  cmd->add_flag("--no-face", o->no_face, "skip the ICT face rig (neutral -> jawOpen)");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success (use with --json or --csv)");
  cmd->add_flag("--rig", o->rig,
                "time the rig kernels instead (morph/vk/rig.h): arc against linear rig, 55 targets at the face "
                "rig's size (the ICT face kit if found) and at --rig-vertices");
  cmd->add_option("--rig-vertices", o->rig_vertices, "with --rig: vertices of the generated rig")->capture_default_str();
  cmd->add_option("--instances", o->instances,
                  "characters of the instance kernel's crowd, each at its own t, in one call (0: skip it)")
      ->capture_default_str();
  cmd->add_option("--instance-vertices", o->instance_vertices, "vertices of each character of the crowd")
      ->delimiter(',')
      ->capture_default_str();
  cmd->callback([o, exit_code] { *exit_code = run(*o); });
}

}  // namespace morph::tools
