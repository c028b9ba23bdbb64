#include "morph/rig.h"

#include <algorithm>
#include <set>

namespace morph {

size_t Rig::entryCount() const {
  size_t n = 0;
  for (const RigTarget& t : targets) n += t.vertices.size();
  return n;
}

RigTarget sparseTarget(const std::string& name, const Plan& plan, const std::vector<glm::vec3>& neutral) {
  RigTarget t;
  t.name = name;
  if (!plan.report.trials.empty()) t.plane = plan.report.chosenTrial().plane.name;
  for (size_t i = 0; i < plan.vertexCount(); ++i) {
    // Exact inequality (see rig.h): an unmoved vertex has no entry at all.
    if (plan.targets[i] == neutral[i]) continue;
    t.vertices.push_back(uint32_t(i));
    t.records.push_back(plan.records[i]);
    t.axes.push_back(plan.axes[i]);
    t.targets.push_back(plan.targets[i]);
  }
  return t;
}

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
    MeshPair pair;
    if (Status s = validatePair(neutral, target.mesh, &pair); !s) {
      const std::string& m = s.message;
      if (m.rfind("target mesh: ", 0) == 0) return Status::failure(target.name + ": " + m.substr(13));
      return Status::failure(target.name + ": " + m);
    }
    Plan plan;
    if (Status s = buildPlan(pair, options, &plan); !s) return Status::failure(target.name + ": " + s.message);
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

void evaluateRig(const Rig& rig, const float* weights, glm::vec3* out) {
  std::copy(rig.neutral.begin(), rig.neutral.end(), out);
  std::vector<unsigned char> touched(rig.vertexCount(), 0);  // MorphRigSum::any
  const uint32_t method = uint32_t(rig.method);
  forActiveEntries(rig, weights, [&](uint32_t v, size_t k, size_t e) {
    const RigTarget& t = rig.targets[k];
    const glm::vec3 a = gpu::morphRigArc(t.records[e], t.axes[e], t.targets[e], weights[k], method);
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
  const size_t n = rig.vertexCount();
  RigCsr c;
  c.offsets.assign(n + 1, 0);
  for (const RigTarget& t : rig.targets)
    for (uint32_t v : t.vertices) ++c.offsets[v + 1];
  for (size_t v = 0; v < n; ++v) c.offsets[v + 1] += c.offsets[v];
  const size_t entries = c.offsets[n];
  c.entry_targets.resize(entries);
  c.records.resize(entries);
  c.axes.resize(entries);
  c.targets.resize(entries);
  // Targets in ascending order fill each vertex's entries in ascending order.
  std::vector<uint32_t> next(c.offsets.begin(), c.offsets.end() - 1);
  for (size_t k = 0; k < rig.targets.size(); ++k) {
    const RigTarget& t = rig.targets[k];
    for (size_t e = 0; e < t.vertices.size(); ++e) {
      const uint32_t slot = next[t.vertices[e]]++;
      c.entry_targets[slot] = uint32_t(k);
      c.records[slot] = t.records[e];
      c.axes[slot] = t.axes[e];
      c.targets[slot] = t.targets[e];
    }
  }
  return c;
}

}  // namespace morph
