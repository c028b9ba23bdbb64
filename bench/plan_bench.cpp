// Preprocessing and CPU evaluation cost (Google Benchmark; never a timed test).
//
//   build/bench/morph_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Meshes: closed capsules bent by 90° (the paper's "elephant raising its
// trunk" case) of 9,100 triangles (the elephant's count in the paper's
// Table 1) and of 1,000,000 triangles.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "morph/evaluate.h"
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
  const Mesh to = bent(from, 3.14159265358979 / 2, 1.0, 4.0);
  MeshPair pair;
  if (!validatePair(from, to, &pair)) std::abort();
  return cache.emplace(triangles, std::move(pair)).first->second;
}

void BM_Preprocess(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  PlanOptions options;
  options.planes = candidatePlanes(int(state.range(1)));
  for (auto _ : state) {
    Plan plan;
    buildPlan(pair, options, &plan);
    benchmark::DoNotOptimize(plan.records.data());
  }
  state.counters["triangles"] = double(pair.triangles.size());
  state.counters["vertices"] = double(pair.vertexCount());
}
BENCHMARK(BM_Preprocess)
    ->ArgNames({"triangles", "planes"})
    ->Args({9100, 3})->Args({9100, 9})->Args({9100, 12})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Preprocess)
    ->ArgNames({"triangles", "planes"})
    ->Args({1000000, 3})->Args({1000000, 12})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Evaluate(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  static std::map<int, Plan> plans;
  Plan& plan = plans[int(state.range(0))];
  if (plan.records.empty()) {
    PlanOptions options;
    options.planes = candidatePlanes(3);
    buildPlan(pair, options, &plan);
  }
  const Method method = Method(state.range(1));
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

}  // namespace

BENCHMARK_MAIN();
