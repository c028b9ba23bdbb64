// ARAP preprocessing at character and scan scale (Google Benchmark; a
// measurement, never a test): ArapInterpolation::create and the shapes of the
// three interior keys t = 1/4, 1/2, 3/4 (the keyed method with K = 2 keys per
// half calls shapes() with the 2K − 1 keys t = j/(2K)).
//
//   build/bench/morph_arap_bench
//
// Meshes: closed capsules bent by 90° of sides·(2·cap + rings − 2) + 2 =
// 10,002, 100,002 and 1,000,002 vertices. One iteration each (the 1M case
// takes seconds); wall time, with the CPU time of the whole process (all its
// threads) beside it; the counters split the wall time into create_s and
// keys_s. BM_KeyedMorph times the whole keyed preprocessing (Morph::create).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <vector>

#include "arap/arap.h"
#include "morph/morph.h"
#include "morph/shapes.h"

namespace {

using namespace morph;

// A bent capsule of `vertices` vertices (10,002, 100,002 or 1,000,002).
const MeshPair& bentCapsule(int vertices) {
  static std::map<int, MeshPair> cache;
  auto it = cache.find(vertices);
  if (it != cache.end()) return it->second;
  int sides, cap, rings;
  if (vertices == 10002) { sides = 50; cap = 20; rings = 162; }          // 50·200 + 2
  else if (vertices == 100002) { sides = 200; cap = 50; rings = 402; }   // 200·500 + 2
  else { sides = 1000; cap = 50; rings = 902; }                           // 1000·1000 + 2
  const Mesh from = capsuleMesh(sides, rings, cap, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  MeshPair pair;
  if (!validatePair(from, to, &pair) || pair.vertexCount() != size_t(vertices)) std::abort();
  return cache.emplace(vertices, std::move(pair)).first->second;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// create + the three keys' shapes, in double precision.
void BM_ArapCreateAndKeys(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  const std::vector<double> keys = {0.25, 0.5, 0.75};
  double create_s = 0.0, keys_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    ArapInterpolation arap;
    if (!ArapInterpolation::create(pair, &arap)) std::abort();
    const auto created = std::chrono::steady_clock::now();
    create_s += secondsSince(start);
    std::vector<std::vector<glm::dvec3>> shapes;
    arap.shapes(keys, &shapes);
    keys_s += secondsSince(created);
    benchmark::DoNotOptimize(shapes.data());
  }
  state.counters["vertices"] = double(pair.vertexCount());
  state.counters["create_s"] = create_s / double(state.iterations());
  state.counters["keys_s"] = keys_s / double(state.iterations());
}
BENCHMARK(BM_ArapCreateAndKeys)
    ->ArgName("vertices")->Arg(10002)->Arg(100002)->Arg(1000002)
    ->Iterations(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The whole keyed preprocessing through the public API (morph::Morph::create:
// ARAP create, the 2K − 1 keys, the arcs, the checks), K = state.range(1).
void BM_KeyedMorph(benchmark::State& state) {
  const MeshPair& pair = bentCapsule(int(state.range(0)));
  MethodSpec method;  // keyed
  PlanOptions options;
  options.segments = uint32_t(state.range(1));
  for (auto _ : state) {
    Morph m;
    if (!Morph::create(pair, method, options, &m)) std::abort();
    benchmark::DoNotOptimize(&m);
  }
  state.counters["vertices"] = double(pair.vertexCount());
}
BENCHMARK(BM_KeyedMorph)
    ->ArgNames({"vertices", "segments"})->Args({10002, 2})->Args({100002, 2})->Args({100002, 4})->Args({100002, 12})
    ->Args({1000002, 2})->Iterations(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
