// The first few preprocessing builds in a fresh process, timed one by one:
// what a tool that plans once pays, page faults for fresh memory included
// (morph_bench's BM_Preprocess measures the steady state of many builds).
//
//   build/bench/morph_first_builds [BUILDS]
//
// The mesh is BM_Preprocess's 9,100-triangle bent capsule, 12 planes.
// Prints one line per build: wall time and minor page faults.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "morph/morph.h"
#include "morph/plan.h"
#include "morph/shapes.h"

namespace {

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace morph;
  const int builds = argc > 1 ? std::atoi(argv[1]) : 3;
  const Mesh from = capsuleMesh(35, 112, 10, 0.3, 4.0);  // 2·35·130 = 9,100 triangles
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  MeshPair pair;
  if (Status s = validatePair(from, to, &pair); !s) {
    std::fprintf(stderr, "morph_first_builds: %s\n", s.message.c_str());
    return 1;
  }
  PlanOptions options;
  options.planes = candidatePlanes(12);
  for (int i = 0; i < builds; ++i) {
    const long faults = minorFaults();
    const auto start = std::chrono::steady_clock::now();
    Plan plan;
    if (Status s = buildPlan(pair, options, &plan); !s) {
      std::fprintf(stderr, "morph_first_builds: %s\n", s.message.c_str());
      return 1;
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("build %d: %.2f ms, %ld page faults\n", i + 1, ms, minorFaults() - faults);
  }
  return 0;
}
