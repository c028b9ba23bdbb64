// tools/cli/bench_inputs.cpp — `morph bench`: the meshes and rigs it times.
//
// Meshes: closed capsules (morph::capsuleMesh) bent by 90° (morph::bent),
// sized to the requested vertex count within 1 %; the ICT face rig (neutral →
// jawOpen, or with --rig every shape) when the shared data is found. The
// generated rig is described at the top of bench_rig.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/stat.h>

#include "bench.h"
#include "morph/io.h"
#include "morph/rig_io.h"
#include "morph/shapes.h"

namespace morph::tools::bench {
namespace {

bool isFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

Status capsulePair(size_t target, MeshPair* out) {
  const double ideal = std::sqrt(std::max(1.0, double(target) - 2.0) / 2.0);
  int best_sides = 3, best_profile = 2;
  double best_error = 1e300;
  for (int sides = std::max(3, int(ideal * 0.8)); sides <= std::max(4, int(ideal * 1.2) + 1); ++sides) {
    const long long profile = std::max<long long>(2, std::llround((double(target) - 2.0) / sides));
    const double error = std::fabs(2.0 + double(sides) * double(profile) - double(target));
    if (error < best_error) {
      best_error = error;
      best_sides = sides;
      best_profile = int(profile);
    }
  }
  const int cap = std::max(1, best_profile / 20);
  const int rings = best_profile - 2 * cap + 2;
  const Mesh from = capsuleMesh(best_sides, std::max(2, rings), cap, 0.3, 4.0);
  const Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  return validatePair(from, to, out);
}

Plan slicePlan(const Plan& plan, size_t n) {
  Plan p;
  n = std::min(n, plan.vertexCount());
  p.records.assign(plan.records.begin(), plan.records.begin() + n);
  p.axes.assign(plan.axes.begin(), plan.axes.begin() + n);
  p.targets.assign(plan.targets.begin(), plan.targets.begin() + n);
  return p;
}

Plan keyedBenchPlan(const Plan& plan) {
  const size_t n = plan.vertexCount();
  Plan p;
  p.segments = 2;
  p.records.resize(2 * n);
  p.axes.resize(2 * n);
  p.targets.assign(plan.targets.begin(), plan.targets.begin() + n);
  const float timing[2] = {0.5f, 0.25f};
  for (size_t k = 0; k < 2; ++k) {
    for (size_t v = 0; v < n; ++v) {
      gpu::MorphArcRecord r = plan.records[v];
      r.radius_axial.w = timing[k];
      p.records[k * n + v] = r;
      p.axes[k * n + v] = plan.axes[v];
    }
  }
  return p;
}

int findFaceDir(const BenchOptions& o, std::string* face_dir) {
  face_dir->clear();
  if (o.no_face) return 0;
  std::string root = o.data;
  if (root.empty()) {
    const char* env = std::getenv("MORPH_SHARED_DATA");
    root = env && *env ? env : "../shared/data";
  }
  const std::string dir = root + "/ict-facekit";
  if (isFile(dir + "/generic_neutral_mesh.obj") && isFile(dir + "/jawOpen.obj")) {
    *face_dir = dir;
  } else if (!o.data.empty()) {
    std::fprintf(stderr, "morph bench: --data %s: no ict-facekit/generic_neutral_mesh.obj and jawOpen.obj there\n",
                 o.data.c_str());
    return 2;
  } else if (!o.quiet) {
    std::fprintf(stderr, "morph bench: no face rig at %s (set --data or MORPH_SHARED_DATA); skipping it\n", dir.c_str());
  }
  return 0;
}

Status generatedRig(size_t vertices, Rig* out) {
  MeshPair pair;
  if (Status s = capsulePair(vertices, &pair); !s) return s;
  // capsulePair bends its capsule; twist it first so that every vertex moves.
  Mesh from{pair.from, pair.triangles};
  const Mesh to = bent(twisted(from, 1.0, 4.0), kPi / 2, 1.0, 4.0);
  if (Status s = validatePair(from, to, &pair); !s) return s;
  PlanOptions options;
  options.planes = candidatePlanes(3);
  Plan plan;
  if (Status s = buildPlan(pair, options, &plan); !s) return s;
  Rig rig;
  rig.neutral = pair.from;
  rig.triangles = pair.triangles;
  const size_t n = rig.neutral.size(), window = std::max<size_t>(1, n / 10);
  for (size_t k = 0; k < kRigTargets; ++k) {
    RigTarget t;
    t.name = "generated" + std::to_string(k);
    const size_t start = k * n / kRigTargets;
    for (size_t i = 0; i < n; ++i) {
      if ((i + n - start) % n >= window || plan.targets[i] == rig.neutral[i]) continue;
      t.vertices.push_back(uint32_t(i));
      t.records.push_back(plan.records[i]);
      t.axes.push_back(plan.axes[i]);
      t.targets.push_back(plan.targets[i]);
    }
    rig.targets.push_back(std::move(t));
  }
  *out = std::move(rig);
  return Status::success();
}

Status faceRig(const std::string& dir, Rig* out) {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().extension() == ".obj" && entry.path().filename() != "generic_neutral_mesh.obj")
      paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  Mesh neutral;
  std::vector<NamedMesh> targets;
  if (Status s = readRigMeshes(dir + "/generic_neutral_mesh.obj", paths, &neutral, &targets); !s) return s;
  return buildRig(neutral, targets, PlanOptions{}, Evaluation::Uniform, out);
}

std::vector<float> rigWeights(size_t k_count, size_t active, int f) {
  std::vector<float> w(k_count, 0.0f);
  for (size_t j = 0; j < active; ++j) {
    const size_t k = active >= k_count ? j : (size_t(f) + j * k_count / active) % k_count;
    w[k] = 0.05f + 0.9f * float((k + size_t(f)) % 19) / 18.0f;
  }
  return w;
}

}  // namespace morph::tools::bench
