#include "morph/rig.h"

#include <algorithm>
#include <set>

namespace morph {

size_t Rig::entryCount() const {
  size_t n = 0;
  for (const RigTarget& t : targets) n += t.vertices.size();
  return n;
}

namespace {

// Whether record `r` of vertex position `p` is the stationary one (origin P,
// θ = 0, e1 = 0): it evaluates to P at every time, as an unstored vertex does.
bool stationary(const gpu::MorphArcRecord& r, const glm::vec3& p) {
  return glm::vec3(r.origin_angle) == p && r.origin_angle.w == 0.0f && glm::vec3(r.radius_axial) == glm::vec3(0.0f);
}

}  // namespace

RigTarget sparseTarget(const std::string& name, const Plan& plan, const std::vector<glm::vec3>& neutral) {
  RigTarget t;
  t.name = name;
  if (!plan.report.trials.empty()) t.plane = plan.report.chosenTrial().plane.name;
  const size_t n = plan.vertexCount(), segments = plan.segments;
  const bool keyed = plan.report.keyed.used;
  for (size_t i = 0; i < n; ++i) {
    // Exact inequality (see rig.h): an unmoved vertex has no entry at all. A
    // keyed plan's vertex may also move on the way (ARAP) and come back.
    bool moves = plan.targets[i] != neutral[i];
    for (size_t k = 0; keyed && k < segments && !moves; ++k) moves = !stationary(plan.records[k * n + i], neutral[i]);
    if (!moves) continue;
    t.vertices.push_back(uint32_t(i));
    t.targets.push_back(plan.targets[i]);
  }
  const size_t m = t.vertices.size();
  t.records.resize(segments * m);
  t.axes.resize(segments * m);
  for (size_t k = 0; k < segments; ++k)
    for (size_t e = 0; e < m; ++e) {
      t.records[k * m + e] = plan.records[k * n + t.vertices[e]];
      t.axes[k * m + e] = plan.axes[k * n + t.vertices[e]];
    }
  return t;
}

namespace {

// One target's checks and plan, its failure naming it.
Status buildTarget(const Mesh& neutral, const NamedMesh& target, const PlanOptions& options, Plan* plan) {
  MeshPair pair;
  if (Status s = validatePair(neutral, target.mesh, &pair); !s) {
    const std::string& m = s.message;
    if (m.rfind("target mesh: ", 0) == 0) return Status::failure(target.name + ": " + m.substr(13));
    return Status::failure(target.name + ": " + m);
  }
  if (Status s = buildPlan(pair, options, plan); !s) return Status::failure(target.name + ": " + s.message);
  return Status::success();
}

}  // namespace

Status buildRig(const Mesh& neutral, const std::vector<NamedMesh>& targets, const PlanOptions& options,
                Evaluation method, Rig* out) {
  if (Status s = validateMesh(neutral); !s) return Status::failure("neutral mesh: " + s.message);
  Rig rig;
  rig.neutral = neutral.positions;
  rig.triangles = neutral.triangles;
  rig.method = method;
  std::set<std::string> names;
  for (const NamedMesh& target : targets) {
    if (target.name.empty()) return Status::failure("a target has an empty name");
    if (!names.insert(target.name).second) return Status::failure(target.name + ": duplicate target name");
  }
  // One target after the other, each plan on options.threads. Not targets in
  // parallel: two keyed targets' CHOLMOD factorisations at once in one
  // process failed at random ("not positive definite") with the system's
  // OpenBLAS (openblas-serial, not thread-safe) as the BLAS.
  const bool keyed = method == Evaluation::Keyed;
  if (keyed != (options.centres == Centres::ArapKeys))
    return Status::failure("keyed: a rig's Evaluation::Keyed and Centres::ArapKeys go together");
  if (keyed) rig.segments = options.segments;
  for (const NamedMesh& target : targets) {
    Plan plan;
    if (Status s = buildTarget(neutral, target, options, &plan); !s) return s;
    if (plan.segments != rig.segments) return Status::failure(target.name + ": keyed: the plan has other segments");
    rig.targets.push_back(sparseTarget(target.name, plan, rig.neutral));
  }
  *out = std::move(rig);
  return Status::success();
}

namespace {

// Calls add(vertex, target, entry) for every entry of every active target
// (w > 0), targets ascending: per vertex the order of the GPU kernels, which
// go vertex-major (morph/rig_layout.h), so the results are the same bits.
template <class Add>
void forActiveEntries(const Rig& rig, const float* weights, Add add) {
  for (size_t k = 0; k < rig.targets.size(); ++k) {
    if (!(weights[k] > 0.0f)) continue;
    const RigTarget& t = rig.targets[k];
    for (size_t e = 0; e < t.vertices.size(); ++e) add(t.vertices[e], k, e);
  }
}

}  // namespace

void rigFrameWeights(Evaluation method, uint32_t segments, const float* weights, size_t count,
                     gpu::MorphRigWeight* out) {
  for (size_t j = 0; j < count; ++j) out[j] = gpu::morphRigWeight(weights[j], uint32_t(method), segments);
}

void evaluateRig(const Rig& rig, const float* weights, glm::vec3* out) {
  std::copy(rig.neutral.begin(), rig.neutral.end(), out);
  std::vector<unsigned char> touched(rig.vertexCount(), 0);  // MorphRigSum::any
  const uint32_t method = uint32_t(rig.method);
  // Each target's segment and local time, once per frame (morphRigWeight).
  std::vector<gpu::MorphRigWeight> frame(rig.targets.size());
  rigFrameWeights(rig.method, rig.segments, weights, frame.size(), frame.data());
  forActiveEntries(rig, weights, [&](uint32_t v, size_t k, size_t e) {
    const RigTarget& t = rig.targets[k];
    const size_t at = size_t(frame[k].segment) * t.vertices.size() + e;
    const glm::vec3 a = gpu::morphRigArc(t.records[at], t.axes[at], t.targets[e], frame[k], method);
    const gpu::MorphRigSum s = gpu::morphRigAdd(gpu::MorphRigSum{out[v], touched[v] != 0}, rig.neutral[v], a);
    out[v] = s.value;
    touched[v] = 1;
  });
}

std::vector<glm::vec3> evaluateRig(const Rig& rig, const std::vector<float>& weights) {
  std::vector<glm::vec3> out(rig.vertexCount());
  evaluateRig(rig, weights.data(), out.data());
  return out;
}

void evaluateRigLinear(const Rig& rig, const float* weights, glm::vec3* out) {
  std::copy(rig.neutral.begin(), rig.neutral.end(), out);
  forActiveEntries(rig, weights, [&](uint32_t v, size_t k, size_t e) {
    out[v] = gpu::morphRigLinearAdd(out[v], rig.neutral[v], rig.targets[k].targets[e], weights[k]);
  });
}

RigCsr rigVertexMajor(const Rig& rig) {
  const size_t n = rig.vertexCount(), segments = rig.segments;
  RigCsr c;
  c.segments = rig.segments;
  c.offsets.assign(n + 1, 0);
  for (const RigTarget& t : rig.targets)
    for (uint32_t v : t.vertices) ++c.offsets[v + 1];
  for (size_t v = 0; v < n; ++v) c.offsets[v + 1] += c.offsets[v];
  const size_t entries = c.offsets[n];
  c.entry_targets.resize(entries);
  c.records.resize(entries * segments);
  c.axes.resize(entries * segments);
  c.targets.resize(entries);
  // Targets in ascending order fill each vertex's entries in ascending order;
  // an entry's segments go next to each other (morph/rig_layout.h).
  std::vector<uint32_t> next(c.offsets.begin(), c.offsets.end() - 1);
  for (size_t k = 0; k < rig.targets.size(); ++k) {
    const RigTarget& t = rig.targets[k];
    const size_t m = t.vertices.size();
    for (size_t e = 0; e < m; ++e) {
      const size_t slot = next[t.vertices[e]]++;
      c.entry_targets[slot] = uint32_t(k);
      c.targets[slot] = t.targets[e];
      for (size_t s = 0; s < segments; ++s) {
        c.records[slot * segments + s] = t.records[s * m + e];
        c.axes[slot * segments + s] = t.axes[s * m + e];
      }
    }
  }
  return c;
}

}  // namespace morph
