// The GPU conformance suite (morph/vk/conformance.h): random records and the
// case files (read by case_file.cpp) on the device against the CPU reference.
// volk first: it declares the vk* entry points this file calls (the context
// loads them), and must come before any other include of vulkan.h.
#include <volk.h>

#include "morph/vk/conformance.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <glm/geometric.hpp>

#include "conformance_keyed.h"
#include "stages/circle.h"
#include "stages/pack.h"
#include "morph/evaluate.h"
#include "morph/vk/embed.h"
#include "morph/vk/gpu_interface.h"
#include "morph/vk/tolerance.h"

namespace morph::vk {
namespace {

// A NaN pattern no evaluation writes, before and after every output range.
constexpr uint32_t kSentinel = 0x7fbadbadu;
// Sentinel vec4s on each side: 256 bytes, so the output's offset meets any
// minStorageBufferOffsetAlignment (at most 256 by the spec).
constexpr uint32_t kPad = 16;
constexpr uint32_t kOne = 0x3f800000u;  // 1.0f
constexpr size_t kMaxDetails = 5;

const Evaluation kMethods[] = {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear};

// ---- Random records -------------------------------------------------------

// splitmix64: the same numbers on every platform (std::uniform_real_distribution
// is not specified bit for bit).
struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return double(next() >> 11) * 0x1p-53; }  // [0, 1)
  double sym() { return 2.0 * unit() - 1.0; }                 // [-1, 1)
  glm::dvec3 vec() { return glm::dvec3(sym(), sym(), sym()); }
};

Plan randomPlan(size_t n, uint32_t seed) {
  Rng rng{0x6d6f727068ull ^ (uint64_t(seed) << 32)};
  Plan plan;
  plan.records.resize(n);
  plan.axes.resize(n);
  plan.targets.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double scale = std::pow(10.0, -4.0 + 8.0 * rng.unit());
    const glm::vec3 p(rng.vec() * scale);
    Arc arc;
    const double pick = rng.unit();
    arc.theta = pick < 0.1 ? 1e-7 + 1e-3 * rng.unit() : pick < 0.2 ? kPi - 1e-6 - 1e-2 * rng.unit() : kPi * rng.unit();
    glm::dvec3 axis = rng.vec();
    if (glm::length(axis) < 1e-3) axis = glm::dvec3(0, 0, 1);
    arc.axis = glm::normalize(axis);
    glm::dvec3 radial = glm::cross(arc.axis, rng.vec());
    if (glm::length(radial) < 1e-3) radial = glm::cross(arc.axis, glm::dvec3(1, 0, 0)) + glm::dvec3(1e-3);
    radial = glm::normalize(radial - glm::dot(radial, arc.axis) * arc.axis);
    const double r = scale * std::pow(10.0, -4.0 + 6.0 * rng.unit());
    arc.centre = glm::dvec3(p) - r * radial;
    arc.axial = rng.unit() < 0.5 ? 0.0 : r * rng.sym();
    const bool line = rng.unit() < 0.125;
    const glm::dvec3 straight_target = glm::dvec3(p) + rng.vec() * scale;
    if (line) arc.linear = LinearReason::ZeroAngle;
    const glm::vec3 q(arcPointUniform(arc, glm::dvec3(p), straight_target, 1.0));
    plan.targets[i] = q;
    packArc(arc, p, q, arc.isArc() ? gpu::MORPH_KIND_OWN : gpu::MORPH_KIND_LINE, &plan.records[i], &plan.axes[i]);
  }
  return plan;
}

// ---- Running ---------------------------------------------------------------

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// The problems one method's run of a case found: the first kMaxDetails, and
// how many in all.
struct Problems {
  std::vector<std::string> shown;
  size_t count = 0;
  void operator()(const std::string& what) {
    if (shown.size() < kMaxDetails) shown.push_back(what);
    ++count;
  }
};

// One case: its name, plan and interior times, per record its note and
// whether it expects a non-finite CPU reference (either may be null), and
// whether the plan is keyed (evaluated with Evaluation::Keyed alone).
struct Case {
  const std::string& name;
  const Plan& plan;
  const std::vector<float>& ts;
  const std::vector<std::string>* notes;
  const std::vector<uint8_t>* expect_nonfinite;
  bool keyed = false;

  // "vertex i", with the record's note when it has one.
  std::string label(size_t i) const {
    std::string s = "vertex " + std::to_string(i);
    if (notes && !(*notes)[i].empty()) s += " (" + (*notes)[i] + ")";
    return s;
  }
};

// The GPU's vertices at an interior t (`first`, n vec4) against the CPU
// reference with method m: records expected non-finite, non-finite
// references, errors over the bound; r's worst vertex where `compared`. A
// keyed plan is compared with the records of t's segment, and at a segment's
// start (local time 0) the GPU must give the segment's P exactly (as floats:
// P + 0·v may turn −0 into +0).
void compareWithReference(const Case& c, const std::vector<float>& first, float t, Evaluation m, const std::string& at,
                          bool* compared, CaseResult* r, Problems* problem) {
  const Plan& plan = c.plan;
  const size_t n = plan.vertexCount();
  const std::vector<glm::vec3> want = evaluate(plan, t, m);
  const bool keyed = m == Evaluation::Keyed;
  const uint32_t segment = keyed ? gpu::morphKeyedSegment(t, plan.segments) : 0;
  const bool segment_start = keyed && gpu::morphKeyedLocal(t, plan.segments, segment) == 0.0f;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 got(first[4 * i], first[4 * i + 1], first[4 * i + 2]);
    const gpu::MorphArcRecord& record = plan.records[size_t(segment) * n + i];
    const bool expected_nonfinite = c.expect_nonfinite && (*c.expect_nonfinite)[i] && m != Evaluation::Linear &&
                                    record.origin_angle.w > 0.0f;
    if (expected_nonfinite) {
      if (t == c.ts.front()) ++r->expected_nonfinite;
      if (finite(want[i]))
        (*problem)(c.label(i) + at + ": the CPU reference is finite, but the case expects inf/NaN "
                   "(the engine's range grew? drop \"expect\")");
      continue;
    }
    if (!finite(want[i])) {
      (*problem)(c.label(i) + at + ": the CPU reference is not finite");
      continue;
    }
    if (segment_start && !(got == glm::vec3(record.origin_angle)))
      (*problem)(c.label(i) + at + ": at the start of segment " + std::to_string(segment) +
                 " the GPU does not give the segment's P exactly");
    const double err = glm::length(glm::dvec3(got) - glm::dvec3(want[i]));
    const double bound = gpuTolerance(record, plan.targets[i], m, t);
    const double ratio = std::isfinite(err) ? err / bound : std::numeric_limits<double>::infinity();
    if (!*compared || ratio > r->max_ratio) {
      r->max_ratio = ratio;
      r->bound_at_max = bound;
      r->worst_vertex = i;
      r->worst_t = t;
      *compared = true;
    }
    r->max_error = std::max(r->max_error, std::isfinite(err) ? err : std::numeric_limits<double>::infinity());
    if (!(err <= bound))
      (*problem)(c.label(i) + at + ": error " + fmt(err) + " > bound " + fmt(bound) + " (GPU " + fmt(got.x) + ", " +
                 fmt(got.y) + ", " + fmt(got.z) + "; CPU " + fmt(want[i].x) + ", " + fmt(want[i].y) + ", " +
                 fmt(want[i].z) + ")");
  }
}

// The result's detail: the problems shown (and how many more), or what was
// checked when there were none.
std::string summary(const Problems& problem, size_t interior, const CaseResult& r) {
  std::string detail;
  for (const std::string& p : problem.shown) detail += (detail.empty() ? "" : "; ") + p;
  if (problem.count > problem.shown.size())
    detail += "; and " + std::to_string(problem.count - problem.shown.size()) + " more";
  if (r.passed) {
    detail = std::to_string(interior) + " interior t, endpoints, sentinels, repeat runs checked";
    if (r.expected_nonfinite)
      detail += "; " + std::to_string(r.expected_nonfinite) +
                " records outside float's range for the arc: CPU reference inf/NaN as expected, GPU not compared";
  }
  return detail;
}

class Runner {
 public:
  Runner(Context& context, const Evaluator& evaluator) : ctx_(context), ev_(evaluator) {}

  // One case (a plan and its interior times) with every method, or a keyed
  // plan with Evaluation::Keyed.
  Status runCase(const std::string& name, const Plan& plan, const std::vector<float>& ts,
                 const std::vector<std::string>* notes, const std::vector<uint8_t>* expect_nonfinite,
                 std::vector<CaseResult>* out, bool keyed = false) {
    std::unique_ptr<GpuPlan> gp;
    if (Status s = ev_.upload(plan, &gp); !s) return s;
    if (Status s = ctx_.finishUpload(ev_, gp.get()); !s) return s;
    const size_t n = plan.vertexCount();
    HostBuffer buf;
    if (Status s = ctx_.createHostBuffer((n + 2 * kPad) * 16, &buf); !s) return s;
    const Case c{name, plan, ts, notes, expect_nonfinite, keyed};
    Status status;
    if (keyed) status = runMethod(c, Evaluation::Keyed, *gp, buf, out);
    else
      for (Evaluation m : kMethods)
        if (status = runMethod(c, m, *gp, buf, out); !status) break;
    ctx_.destroyHostBuffer(&buf);
    return status;
  }

  // COMPUTE_SHADER_INVOCATIONS around one cmdEvaluate, for several sizes.
  Status runInvocations(size_t large, uint32_t seed, std::vector<CaseResult>* out) {
    CaseResult r;
    r.name = "invocations";
    r.method = "-";
    if (!ctx_.pipelineStatistics()) {
      r.passed = true;
      r.skipped = true;
      r.detail = "skipped (device lacks pipelineStatisticsQuery)";
      out->push_back(r);
      return Status::success();
    }
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    qi.queryCount = 1;
    qi.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (vkCreateQueryPool(ctx_.device(), &qi, nullptr, &pool) != VK_SUCCESS)
      return Status::failure(ctx_.deviceName() + ": cannot create a pipeline-statistics query pool");
    const uint32_t messages_before = ctx_.validationMessages();
    Status status;
    std::string detail;
    bool passed = true;
    std::vector<size_t> sizes = {0, 1, 63, 64, 65, 1000};
    if (std::find(sizes.begin(), sizes.end(), large) == sizes.end()) sizes.push_back(large);
    for (size_t n : sizes) {
      const Plan plan = randomPlan(n, seed + uint32_t(n));
      std::unique_ptr<GpuPlan> gp;
      if (status = ev_.upload(plan, &gp); !status) break;
      if (status = ctx_.finishUpload(ev_, gp.get()); !status) break;
      HostBuffer buf;
      if (status = ctx_.createHostBuffer(std::max<size_t>(n, 1) * 16, &buf); !status) break;
      status = ctx_.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdResetQueryPool(cmd, pool, 0, 1);
        vkCmdBeginQuery(cmd, pool, 0, 0);
        ev_.cmdEvaluate(cmd, *gp, 0.5f, Evaluation::Uniform, buf.buffer, 0);
        vkCmdEndQuery(cmd, pool, 0);
      });
      ctx_.destroyHostBuffer(&buf);
      if (!status) break;
      uint64_t got = 0;
      const VkResult res = vkGetQueryPoolResults(ctx_.device(), pool, 0, 1, sizeof got, &got, sizeof got,
                                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
      if (res != VK_SUCCESS) {
        status = Status::failure(ctx_.deviceName() + ": cannot read the pipeline-statistics query");
        break;
      }
      const uint64_t want = (uint64_t(n) + MORPH_WORKGROUP_SIZE - 1) / MORPH_WORKGROUP_SIZE * MORPH_WORKGROUP_SIZE;
      if (got != want) passed = false;
      detail += (detail.empty() ? "" : ", ") + std::to_string(n) + " → " + std::to_string(got) +
                (got == want ? "" : " (want " + std::to_string(want) + ")");
      r.vertices = std::max(r.vertices, n);
    }
    vkDestroyQueryPool(ctx_.device(), pool, nullptr);
    if (!status) return status;
    const uint32_t new_messages = ctx_.validationMessages() - messages_before;
    if (new_messages) {
      passed = false;
      detail += "; " + std::to_string(new_messages) + " validation messages (printed on stderr)";
    }
    r.passed = passed;
    r.detail = "invocations for vertices: " + detail;
    out->push_back(r);
    return Status::success();
  }

 private:
  // One case with method m: at t = 0, 1 and every interior t, two runs that
  // must agree bit for bit, the endpoints P and P' bit for bit, the interior
  // against the CPU reference; appends the result (none when a run fails).
  Status runMethod(const Case& c, Evaluation m, const GpuPlan& gp, const HostBuffer& buf, std::vector<CaseResult>* out) {
    const Plan& plan = c.plan;
    const size_t n = plan.vertexCount();
    const uint32_t messages_before = ctx_.validationMessages();
    CaseResult r;
    r.name = c.name;
    r.method = toString(m);
    r.vertices = n;
    Problems problem;
    std::vector<float> first, second;
    bool compared = false;
    std::vector<float> times = {0.0f, 1.0f};
    times.insert(times.end(), c.ts.begin(), c.ts.end());
    for (float t : times) {
      const std::string at = " at t=" + fmt(t);
      if (Status s = evaluateOnce(gp, n, t, m, buf, &first, problem, at); !s) return s;
      if (Status s = evaluateOnce(gp, n, t, m, buf, &second, problem, at); !s) return s;
      if (first.size() != second.size() || std::memcmp(first.data(), second.data(), first.size() * 4) != 0) {
        size_t i = 0;
        while (i + 1 < first.size() / 4 && std::memcmp(&first[4 * i], &second[4 * i], 16) == 0) ++i;
        problem("two runs differ" + at + " (first at " + c.label(i) + ")");
      }
      if (t == 0.0f || t == 1.0f) {
        for (size_t i = 0; i < n; ++i) {
          const void* want = t == 0.0f ? static_cast<const void*>(&plan.records[i].origin_angle)
                                       : static_cast<const void*>(&plan.targets[i]);
          if (std::memcmp(&first[4 * i], want, 12) != 0)
            problem(c.label(i) + at + " is not " + (t == 0.0f ? "P" : "P'") + " bit for bit");
        }
        continue;
      }
      compareWithReference(c, first, t, m, at, &compared, &r, &problem);
    }
    const uint32_t new_messages = ctx_.validationMessages() - messages_before;
    if (new_messages) problem(std::to_string(new_messages) + " validation messages (printed on stderr)");
    r.passed = problem.count == 0;
    r.detail = summary(problem, c.ts.size(), r);
    out->push_back(r);
    return Status::success();
  }

  // Fills the buffer with sentinels, evaluates into its middle, checks the
  // sentinels and w, and copies the n vec4 out.
  template <typename Problem>
  Status evaluateOnce(const GpuPlan& gp, size_t n, float t, Evaluation m, const HostBuffer& buf, std::vector<float>* out,
                      Problem& problem, const std::string& at) {
    uint32_t* w = static_cast<uint32_t*>(buf.mapped);
    const size_t words = (n + 2 * kPad) * 4;
    std::fill(w, w + words, kSentinel);
    if (Status s = ctx_.submitAndWait(
            [&](VkCommandBuffer cmd) { ev_.cmdEvaluate(cmd, gp, t, m, buf.buffer, VkDeviceSize(kPad) * 16); });
        !s)
      return s;
    for (size_t i = 0; i < kPad * 4; ++i) {
      if (w[i] != kSentinel) {
        problem("sentinel word " + std::to_string(kPad * 4 - i) + " before the output was written" + at);
        break;
      }
    }
    for (size_t i = 0; i < kPad * 4; ++i) {
      if (w[words - kPad * 4 + i] != kSentinel) {
        problem("sentinel word " + std::to_string(i) + " after the output was written" + at);
        break;
      }
    }
    const uint32_t* o = w + kPad * 4;
    for (size_t i = 0; i < n; ++i) {
      if (o[4 * i + 3] != kOne) {
        problem("vertex " + std::to_string(i) + at + ": w is not 1" +
                (o[4 * i + 3] == kSentinel ? " (not written)" : ""));
        break;
      }
    }
    out->resize(n * 4);
    if (n) std::memcpy(out->data(), o, n * 16);
    return Status::success();
  }

  Context& ctx_;
  const Evaluator& ev_;
};

}  // namespace

Status runConformance(Context& context, const ConformanceOptions& options, std::vector<CaseResult>* out) {
  std::unique_ptr<Evaluator> evaluator;
  if (Status s = Evaluator::create(context.embedInfo(), &evaluator); !s) return s;
  Runner runner(context, *evaluator);

  std::vector<std::string> files;
  if (!options.cases_dir.empty()) {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(options.cases_dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".json" && it->is_regular_file()) files.push_back(it->path().string());
    if (ec) return Status::failure(options.cases_dir + ": cannot list the case directory (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    if (files.empty()) return Status::failure(options.cases_dir + ": no *.json case files");
  }

  if (options.random_records) {
    const Plan plan = randomPlan(options.random_records, options.seed);
    const std::vector<float> ts = {0x1p-24f, 0.001f, 0.25f, 0.5f, 0.8f, 0.999f, 0x1.fffffep-1f};
    if (Status s = runner.runCase("random", plan, ts, nullptr, nullptr, out); !s) return s;
  }
  for (const std::string& path : files) {
    CaseFile c;
    if (Status s = loadCaseFile(path, &c); !s) return s;
    const std::vector<float> ts = c.keyed ? detail::keyedTimes(c.plan.segments, c.t) : c.t;
    if (Status s = runner.runCase(c.family, c.plan, ts, &c.notes, &c.expect_nonfinite, out, c.keyed); !s) return s;
  }
  if (options.keyed_capsules) {
    std::vector<detail::KeyedPlanCase> keyed;
    if (Status s = detail::keyedCapsuleCases(&keyed); !s) return s;
    for (const detail::KeyedPlanCase& k : keyed) {
      const std::vector<float> ts = detail::keyedTimes(k.plan.segments, {});
      if (Status s = runner.runCase(k.name, k.plan, ts, nullptr, nullptr, out, true); !s) return s;
    }
  }
  return runner.runInvocations(std::max<size_t>(options.random_records, 1), options.seed, out);
}

}  // namespace morph::vk
