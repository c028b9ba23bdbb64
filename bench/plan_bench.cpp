// Preprocessing and CPU evaluation cost (Google Benchmark; never a timed test).
//
//   build/bench/morph_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Meshes: closed capsules bent by 90° (the paper's "elephant raising its
// trunk" case) of 9,100 triangles (the elephant's count in the paper's
// Table 1) and of 1,000,000 triangles; for ARAP (arap/arap.h) and the arcs
// through its midpoint (arap/midpoint.h), bent capsules of 10,002 and
// 100,002 vertices.
#include <benchmark/benchmark.h>

#include <sys/mman.h>
#include <sys/resource.h>

#include <cmath>
#include <map>

#include "arap/arap.h"
#include "morph/evaluate.h"
#include "arap/midpoint.h"
#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/shapes.h"

namespace {

using namespace morph;

// A capsule has 2·sides·(profile) triangles with profile = 2·cap + rings − 2.
const MeshPair& bentCapsule(int triangles) {
  static std::map<int, MeshPair> cache;
  auto it = cache.find(triangles);
  if (it != cache.end()) return it->second;
  int sides, cap, rings;
  if (triangles == 9100) { sides = 35; cap = 10; rings = 112; }         // 2·35·130
  else { sides = 500; cap = 50; rings = 902; }                           // 2·500·1000
  const Mesh from = capsuleMesh(sides, rings, cap, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  MeshPair pair;
  if (!validatePair(from, to, &pair)) std::abort();
  return cache.emplace(triangles, std::move(pair)).first->second;
}

// Minor page faults of the whole process so far (every thread).
long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

void BM_Preprocess(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  PlanOptions options;
  options.planes = candidatePlanes(int(state.range(1)));
  const long faults_before = minorFaults();
  for (auto _ : state) {
    Plan plan;
    buildPlan(pair, options, &plan);
    benchmark::DoNotOptimize(plan.records.data());
  }
  // First touches of fresh memory: glibc returns the freed plan to the kernel
  // between iterations, so every build faults its pages in again, as a
  // one-off build does (MALLOC_TRIM_THRESHOLD_ large: it keeps them).
  state.counters["page_faults"] = benchmark::Counter(
      double(minorFaults() - faults_before), benchmark::Counter::kAvgIterations);
  state.counters["triangles"] = double(pair.triangles.size());
  state.counters["vertices"] = double(pair.vertexCount());
}
// What one of those page faults costs here: the first write to each page of
// a fresh anonymous mapping (the kernel's fault and zeroing of 4 KiB).
void BM_FreshPageFault(benchmark::State& state) {
  const size_t pages = 4096, page = 4096;
  for (auto _ : state) {
    void* p = mmap(nullptr, pages * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
      state.SkipWithError("mmap failed");
      break;
    }
    volatile char* bytes = static_cast<char*>(p);
    for (size_t i = 0; i < pages; ++i) bytes[i * page] = 1;
    state.PauseTiming();
    munmap(p, pages * page);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(pages));
  state.SetLabel("items = pages");
}
BENCHMARK(BM_FreshPageFault)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Preprocess)
    ->ArgNames({"triangles", "planes"})
    ->Args({9100, 3})->Args({9100, 9})->Args({9100, 12})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Preprocess)
    ->ArgNames({"triangles", "planes"})
    ->Args({1000000, 3})->Args({1000000, 12})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

// The same with region planes (PlanOptions::region_planes): the regions
// (best-fit rotations of every 2-ring, growing, merging), each region's
// volume in every trial and the packing per region.
void BM_PreprocessRegions(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  PlanOptions options;
  options.planes = candidatePlanes(int(state.range(1)));
  options.scope = PlaneScope::Regions;
  size_t regions = 0;
  for (auto _ : state) {
    Plan plan;
    buildPlan(pair, options, &plan);
    regions = plan.report.region_planes.size();
    benchmark::DoNotOptimize(plan.records.data());
  }
  state.counters["regions"] = double(regions);
  state.counters["triangles"] = double(pair.triangles.size());
}
BENCHMARK(BM_PreprocessRegions)
    ->ArgNames({"triangles", "planes"})
    ->Args({9100, 12})
    ->Unit(benchmark::kMillisecond);

void BM_Evaluate(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  static std::map<int, Plan> plans;
  Plan& plan = plans[int(state.range(0))];
  if (plan.records.empty()) {
    PlanOptions options;
    options.planes = candidatePlanes(3);
    buildPlan(pair, options, &plan);
  }
  const Evaluation method = Evaluation(state.range(1));
  std::vector<glm::vec3> out(plan.vertexCount());
  float t = 0.37f;
  for (auto _ : state) {
    evaluate(plan, t, method, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(plan.vertexCount()));
  state.SetLabel(toString(method));
}
BENCHMARK(BM_Evaluate)
    ->ArgNames({"triangles", "method"})
    ->Args({9100, 0})->Args({9100, 1})->Args({9100, 2})
    ->Args({1000000, 0})->Args({1000000, 1})->Args({1000000, 2})
    ->Unit(benchmark::kMicrosecond);

// A bent capsule of sides·(2·cap + rings − 2) + 2 vertices: 10,002 or 100,002.
const MeshPair& bentCapsuleVertices(int vertices) {
  static std::map<int, MeshPair> cache;
  auto it = cache.find(vertices);
  if (it != cache.end()) return it->second;
  int sides, cap, rings;
  if (vertices == 10002) { sides = 50; cap = 20; rings = 162; }   // 50·200 + 2
  else { sides = 200; cap = 50; rings = 402; }                     // 200·500 + 2
  const Mesh from = capsuleMesh(sides, rings, cap, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  MeshPair pair;
  if (!validatePair(from, to, &pair) || pair.vertexCount() != size_t(vertices)) std::abort();
  return cache.emplace(vertices, std::move(pair)).first->second;
}

// The midpoint method's whole preprocessing: per-triangle maps and polar
// decompositions, the sparse Cholesky factorisation, the one t = 0.5 solve,
// the arcs and the plan's volume check.
void BM_MidpointPreprocess(benchmark::State& state) {
  const MeshPair& pair = bentCapsuleVertices(int(state.range(0)));
  for (auto _ : state) {
    ArapInterpolation arap;
    if (!ArapInterpolation::create(pair, &arap)) std::abort();
    Plan plan;
    buildMidpointPlan(pair, arap, &plan);
    benchmark::DoNotOptimize(plan.records.data());
  }
  state.counters["vertices"] = double(pair.vertexCount());
}
BENCHMARK(BM_MidpointPreprocess)->ArgName("vertices")->Arg(10002)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MidpointPreprocess)->ArgName("vertices")->Arg(100002)->Unit(benchmark::kMillisecond)->Iterations(2);

// The factorisation alone (ArapInterpolation::create).
void BM_ArapFactorise(benchmark::State& state) {
  const MeshPair& pair = bentCapsuleVertices(int(state.range(0)));
  for (auto _ : state) {
    ArapInterpolation arap;
    if (!ArapInterpolation::create(pair, &arap)) std::abort();
    benchmark::DoNotOptimize(&arap);
  }
  state.counters["vertices"] = double(pair.vertexCount());
}
BENCHMARK(BM_ArapFactorise)->ArgName("vertices")->Arg(10002)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArapFactorise)->ArgName("vertices")->Arg(100002)->Unit(benchmark::kMillisecond)->Iterations(2);

// One frame: `--method arap` (right-hand side + triangular solves, to float)
// against the CPU evaluation of the midpoint arcs (the same as the GPU kernel
// runs) on the same mesh; arg 1: 0 = ARAP solve, 1 = midpoint arcs.
void BM_MidpointFrame(benchmark::State& state) {
  const MeshPair& pair = bentCapsuleVertices(int(state.range(0)));
  static std::map<int, std::pair<ArapInterpolation, Plan>> built;
  auto& [arap, plan] = built[int(state.range(0))];
  if (plan.records.empty()) {
    if (!ArapInterpolation::create(pair, &arap)) std::abort();
    buildMidpointPlan(pair, arap, &plan);
  }
  const bool solve = state.range(1) == 0;
  std::vector<glm::vec3> out(pair.vertexCount());
  for (auto _ : state) {
    if (solve) arap.shape(0.37, out.data());
    else evaluate(plan, 0.37f, Evaluation::Uniform, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(pair.vertexCount()));
  state.SetLabel(solve ? "arap solve" : "midpoint arcs");
}
BENCHMARK(BM_MidpointFrame)
    ->ArgNames({"vertices", "solve0_arcs1"})
    ->Args({10002, 0})->Args({10002, 1})->Args({100002, 0})->Args({100002, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
