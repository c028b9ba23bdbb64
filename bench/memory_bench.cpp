// Peak memory per vertex of preprocessing and evaluation at 1M vertices
// (Google Benchmark; a measurement, never a test).
//
//   build/bench/morph_memory_bench
//
// Each benchmark runs its phase once, in a child process of its own, on a bent
// closed capsule of 999,002 vertices (2,000,000 triangles). Before the phase
// the kernel's peak-RSS mark is reset (writing 5 to /proc/self/clear_refs,
// Linux ≥ 4.0); after it, peak = VmHWM − VmRSS before the phase: the memory
// the phase needed on top of what was already resident (its inputs).
// `retained` is what stays resident afterwards (the plan, the output).
// Counters are bytes per vertex.
#include <benchmark/benchmark.h>

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "arap/arap.h"
#include "morph/evaluate.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "morph/vk/embed.h"

namespace {

using namespace morph;

// VmRSS or VmHWM of this process in bytes, from /proc/self/status.
double statusBytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::strtod(line.c_str() + std::strlen(key) + 1, nullptr) * 1024.0;
  return -1.0;
}

bool resetPeak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  return bool(out);
}

// Runs `setup` and then `phase` in a child process (fork), so that every
// measurement starts from the same state, unaffected by what earlier
// benchmarks allocated and freed: after `setup`, the peak mark is reset; after
// `phase`, peak = VmHWM − VmRSS before the phase, retained = VmRSS after −
// before. Sets the counters in bytes per vertex (`setup` returns the count).
template <typename Setup, typename Phase>
void measure(benchmark::State& state, Setup&& setup, Phase&& phase) {
  for (auto _ : state) {
    int fds[2];
    if (pipe(fds) != 0) {
      state.SkipWithError("pipe() failed");
      return;
    }
    const pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      double result[4] = {0, 0, 0, 0};  // vertices, peak, retained, ok
      // Every block of 64 KiB or more is mapped on its own and returned on
      // free, and free heap memory is trimmed after the setup, so that the
      // phase cannot reuse resident memory the setup freed and hide its needs.
      mallopt(M_MMAP_THRESHOLD, 1 << 16);
      const size_t vertices = setup();
      malloc_trim(0);
      if (resetPeak()) {
        const double before = statusBytes("VmRSS:");
        const bool ok = phase();
        const double peak = statusBytes("VmHWM:"), after = statusBytes("VmRSS:");
        result[0] = double(vertices);
        result[1] = peak - before;
        result[2] = after - before;
        result[3] = ok ? 1.0 : 0.0;
      }
      if (write(fds[1], result, sizeof result) != ssize_t(sizeof result)) _exit(2);
      _exit(0);
    }
    close(fds[1]);
    double result[4] = {0, 0, 0, 0};
    const bool got = read(fds[0], result, sizeof result) == ssize_t(sizeof result);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!got || result[3] != 1.0) {
      state.SkipWithError("the measured phase failed (no Vulkan device, or /proc/self/clear_refs not writable)");
      return;
    }
    state.counters["peak_B_per_vertex"] = result[1] / result[0];
    state.counters["retained_B_per_vertex"] = result[2] / result[0];
    state.counters["vertices"] = result[0];
  }
}

MeshPair makePair1M() {
  // 2·sides·(2·cap + rings − 2) = 2,000,000 triangles and
  // sides·(2·cap + rings − 3) + 2 = 999,002 vertices.
  const Mesh from = capsuleMesh(1000, 902, 50, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  MeshPair p;
  if (!validatePair(from, to, &p)) std::abort();
  return p;
}

Plan makePlan(const MeshPair& pair) {
  Plan plan;
  PlanOptions options;
  options.planes = candidatePlanes(3);
  if (!buildPlan(pair, options, &plan)) std::abort();
  return plan;
}

void BM_MemoryMeshPair(benchmark::State& state) {
  // The input itself, as validatePair copies it: two position arrays and the
  // triangles (generating the meshes is not measured).
  std::unique_ptr<Mesh> from, to;
  MeshPair pair;
  measure(
      state,
      [&] {
        from = std::make_unique<Mesh>(capsuleMesh(1000, 902, 50, 0.3, 4.0));
        to = std::make_unique<Mesh>(bent(*from, kPi / 2, 1.0, 4.0));
        return from->positions.size();
      },
      [&] { return bool(validatePair(*from, *to, &pair)); });
}

void BM_MemoryPreprocess(benchmark::State& state) {
  MeshPair pair;
  Plan plan;
  measure(
      state, [&] { pair = makePair1M(); return pair.vertexCount(); },
      [&] {
        PlanOptions options;
        options.planes = candidatePlanes(int(state.range(0)));
        return bool(buildPlan(pair, options, &plan));
      });
}

void BM_MemoryArapCreateAndKeys(benchmark::State& state) {
  // ArapInterpolation::create (maps, polar decompositions, the stiffness
  // matrix and its CHOLMOD factor) and the shapes of the keyed method's three
  // interior keys t = 1/4, 1/2, 3/4 (the shapes themselves, 72 bytes per
  // vertex, are retained).
  MeshPair pair;
  ArapInterpolation arap;
  std::vector<std::vector<glm::dvec3>> keys;
  measure(
      state, [&] { pair = makePair1M(); return pair.vertexCount(); },
      [&] {
        if (!ArapInterpolation::create(pair, &arap)) return false;
        arap.shapes({0.25, 0.5, 0.75}, &keys);
        return true;
      });
}

void BM_MemoryKeyedMorph(benchmark::State& state) {
  // The whole keyed preprocessing through the public API (Morph::create with
  // K = state.range(0): 2, and 12, the default): ARAP create, the 2K − 1
  // interior keys, the arcs and the checks; the Morph (its plan of K records
  // per vertex) is retained.
  MeshPair pair;
  Morph m;
  measure(
      state, [&] { pair = makePair1M(); return pair.vertexCount(); },
      [&] {
        PlanOptions options;
        options.segments = uint32_t(state.range(0));
        return bool(Morph::create(pair, MethodSpec{}, options, &m));
      });
}

void BM_MemoryEvaluateCpu(benchmark::State& state) {
  Plan plan;
  std::vector<glm::vec3> out;
  measure(
      state, [&] { plan = makePlan(makePair1M()); return plan.vertexCount(); },
      [&] {
        out.resize(plan.vertexCount());
        evaluate(plan, 0.37f, Evaluation::Uniform, out.data());
        return true;
      });
}

void BM_MemoryGpu(benchmark::State& state) {
  // Uploading the plan and evaluating one frame into a vec4 output buffer on
  // lavapipe, whose device memory is this process's memory (on a discrete GPU
  // it would be video memory). The context exists before the measurement.
  Plan plan;
  std::unique_ptr<vk::Context> context;
  std::unique_ptr<vk::Evaluator> evaluator;
  std::unique_ptr<vk::GpuPlan> gpu_plan;
  vk::HostBuffer output;
  measure(
      state,
      [&] {
        plan = makePlan(makePair1M());
        if (!vk::Context::create({}, &context)) return plan.vertexCount();
        if (!vk::Evaluator::create(context->embedInfo(), &evaluator)) context.reset();
        return plan.vertexCount();
      },
      [&] {
        if (!context) return false;
        Status s = evaluator->upload(plan, &gpu_plan);
        if (s) s = context->finishUpload(*evaluator, gpu_plan.get());
        if (s) s = context->createHostBuffer(plan.vertexCount() * 16, &output);
        if (s) {
          s = context->submitAndWait([&](VkCommandBuffer cmd) {
            evaluator->cmdEvaluate(cmd, *gpu_plan, 0.37f, Evaluation::Uniform, output.buffer, 0);
          });
        }
        return bool(s);
      });
}

BENCHMARK(BM_MemoryMeshPair)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryPreprocess)->ArgNames({"planes"})->Arg(3)->Arg(12)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryArapCreateAndKeys)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryKeyedMorph)->ArgNames({"segments"})->Arg(2)->Arg(12)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryEvaluateCpu)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryGpu)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
