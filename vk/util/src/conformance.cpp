// The GPU conformance suite (morph/vk/conformance.h).
// volk first: it declares the vk* entry points this file calls (the context
// loads them), and must come before any other include of vulkan.h.
#include <volk.h>

#include "morph/vk/conformance.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "stages/circle.h"
#include "stages/pack.h"
#include "morph/evaluate.h"
#include "morph/vk/embed.h"
#include "morph/vk/gpu_interface.h"
#include "morph/vk/tolerance.h"

namespace morph::vk {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A NaN pattern no evaluation writes, before and after every output range.
constexpr uint32_t kSentinel = 0x7fbadbadu;
// Sentinel vec4s on each side: 256 bytes, so the output's offset meets any
// minStorageBufferOffsetAlignment (at most 256 by the spec).
constexpr uint32_t kPad = 16;
constexpr uint32_t kOne = 0x3f800000u;  // 1.0f
constexpr size_t kMaxDetails = 5;

const Method kMethods[] = {Method::Paper, Method::Uniform, Method::Linear};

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

// ---- Case files -----------------------------------------------------------

// "pi - 1e-6", "pi/2", "0.5*pi", "(pi - 1e-3)/2": numbers, pi, + - * / ( ).
class Expression {
 public:
  explicit Expression(const std::string& s) : s_(s) {}
  bool parse(double* out) {
    pos_ = 0;
    ok_ = true;
    const double v = sum();
    skip();
    if (!ok_ || pos_ != s_.size()) return false;
    *out = v;
    return true;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (eat('+')) v += product();
      else if (eat('-')) v -= product();
      else return v;
    }
  }
  double product() {
    double v = factor();
    for (;;) {
      if (eat('*')) v *= factor();
      else if (eat('/')) v /= factor();
      else return v;
    }
  }
  double factor() {
    skip();
    if (eat('-')) return -factor();
    if (eat('(')) {
      const double v = sum();
      if (!eat(')')) ok_ = false;
      return v;
    }
    if (s_.compare(pos_, 2, "pi") == 0) {
      pos_ += 2;
      return kPi;
    }
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) {
      ok_ = false;
      return 0.0;
    }
    pos_ += size_t(end - begin);
    return v;
  }
  const std::string& s_;
  size_t pos_ = 0;
  bool ok_ = true;
};

using nlohmann::json;

bool readNumber(const json& j, double* out) {
  if (j.is_number()) {
    *out = j.get<double>();
    return true;
  }
  if (j.is_string()) return Expression(j.get<std::string>()).parse(out);
  return false;
}

bool readVec(const json& j, glm::dvec3* out) {
  if (!j.is_array() || j.size() != 3) return false;
  for (int i = 0; i < 3; ++i)
    if (!readNumber(j[i], &(*out)[i])) return false;
  return true;
}

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) name.resize(name.size() - 5);
  return name;
}

}  // namespace

Status loadCaseFile(const std::string& path, CaseFile* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::failure(path + ": cannot read the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  json doc = json::parse(buffer.str(), nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (doc.is_discarded() || !doc.is_object()) return Status::failure(path + ": not a JSON object");
  CaseFile c;
  c.family = doc.value("family", baseName(path));
  c.description = doc.value("description", std::string());
  const json& ts = doc.contains("t") ? doc["t"] : json::array({0.25, 0.5, 0.75});
  if (!ts.is_array() || ts.empty()) return Status::failure(path + ": \"t\" must be a non-empty list of times");
  for (const json& tj : ts) {
    double t = 0.0;
    if (!readNumber(tj, &t) || !(t > 0.0 && t < 1.0) || !(float(t) > 0.0f && float(t) < 1.0f))
      return Status::failure(path + ": every \"t\" must lie strictly between 0 and 1 (in float)");
    c.t.push_back(float(t));
  }
  if (!doc.contains("records") || !doc["records"].is_array() || doc["records"].empty())
    return Status::failure(path + ": \"records\" must be a non-empty list");
  for (const json& rj : doc["records"]) {
    const size_t index = c.plan.records.size();
    const std::string where = path + ": record " + std::to_string(index);
    if (!rj.is_object()) return Status::failure(where + " is not an object");
    glm::dvec3 pd(0.0);
    if (!rj.contains("P") || !readVec(rj["P"], &pd)) return Status::failure(where + ": \"P\" must be [x, y, z]");
    const glm::vec3 p(pd);
    double theta = 0.0;
    if (rj.contains("theta") && !readNumber(rj["theta"], &theta))
      return Status::failure(where + ": \"theta\" must be a number or an expression such as \"pi - 1e-6\"");
    if (!(theta >= 0.0 && theta <= kPi)) return Status::failure(where + ": \"theta\" must be in [0, pi]");
    Arc arc;
    glm::dvec3 target(0.0);
    const bool has_target = rj.contains("target");
    if (has_target && !readVec(rj["target"], &target)) return Status::failure(where + ": \"target\" must be [x, y, z]");
    uint32_t kind = gpu::MORPH_KIND_OWN;
    if (rj.contains("kind")) {
      const std::string k = rj["kind"].is_string() ? rj["kind"].get<std::string>() : std::string();
      if (k == "own") kind = gpu::MORPH_KIND_OWN;
      else if (k == "plane") kind = gpu::MORPH_KIND_PLANE;
      else if (k == "fallback") kind = gpu::MORPH_KIND_FALLBACK;
      else return Status::failure(where + ": \"kind\" must be own, plane or fallback");
    }
    if (theta > 0.0) {
      glm::dvec3 axis(0.0);
      glm::dvec3 e1(0.0);
      if (rj.contains("centre") == rj.contains("e1"))
        return Status::failure(where + ": an arc needs one of \"centre\" and \"e1\"");
      if (rj.contains("centre") && !readVec(rj["centre"], &arc.centre))
        return Status::failure(where + ": \"centre\" must be [x, y, z]");
      if (rj.contains("e1")) {
        if (!readVec(rj["e1"], &e1)) return Status::failure(where + ": \"e1\" must be [x, y, z]");
        arc.centre = glm::dvec3(p) - e1;  // from P as rounded to float
      }
      if (!rj.contains("axis") || !readVec(rj["axis"], &axis) || !(glm::length(axis) > 0.0))
        return Status::failure(where + ": an arc needs a non-zero \"axis\": [x, y, z]");
      arc.axis = glm::normalize(axis);
      arc.theta = theta;
      // The record stores the axis as an angle about e1: it must be
      // perpendicular to P − C (to float's rounding of P).
      const glm::dvec3 radial = glm::dvec3(p) - arc.centre;
      if (std::abs(glm::dot(arc.axis, radial)) > 1e-6 * glm::length(radial))
        return Status::failure(where + ": \"axis\" must be perpendicular to P - centre");
      if (rj.contains("axial") && !readNumber(rj["axial"], &arc.axial))
        return Status::failure(where + ": \"axial\" must be a number");
      if (!has_target) target = arcPointUniform(arc, glm::dvec3(p), glm::dvec3(p), 1.0);
    } else {
      if (!has_target) return Status::failure(where + ": a straight line (theta 0) needs \"target\"");
      arc.linear = LinearReason::ZeroAngle;
    }
    bool expect_nonfinite = false;
    if (rj.contains("expect")) {
      if (rj["expect"] != "nonfinite") return Status::failure(where + ": \"expect\" can only be \"nonfinite\"");
      expect_nonfinite = true;
    }
    const glm::vec3 q(target);
    gpu::MorphArcRecord record;
    uint32_t axis_word = 0;
    packArc(arc, p, q, arc.isArc() ? kind : gpu::MORPH_KIND_LINE, &record, &axis_word);
    c.plan.records.push_back(record);
    c.plan.axes.push_back(axis_word);
    c.plan.targets.push_back(q);
    c.notes.push_back(rj.value("note", std::string()));
    c.expect_nonfinite.push_back(expect_nonfinite ? 1 : 0);
  }
  *out = std::move(c);
  return Status::success();
}

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

class Runner {
 public:
  Runner(Context& context, const Evaluator& evaluator) : ctx_(context), ev_(evaluator) {}

  // One case (a plan and its interior times) with every method.
  Status runCase(const std::string& name, const Plan& plan, const std::vector<float>& ts,
                 const std::vector<std::string>* notes, const std::vector<uint8_t>* expect_nonfinite,
                 std::vector<CaseResult>* out) {
    std::unique_ptr<GpuPlan> gp;
    if (Status s = ev_.upload(plan, &gp); !s) return s;
    const size_t n = plan.vertexCount();
    HostBuffer buf;
    if (Status s = ctx_.createHostBuffer((n + 2 * kPad) * 16, &buf); !s) return s;
    Status status;
    for (Method m : kMethods) {
      const uint32_t messages_before = ctx_.validationMessages();
      CaseResult r;
      r.name = name;
      r.method = toString(m);
      r.vertices = n;
      std::vector<std::string> problems;
      size_t problem_count = 0;
      auto problem = [&](const std::string& what) {
        if (problems.size() < kMaxDetails) problems.push_back(what);
        ++problem_count;
      };
      auto label = [&](size_t i) {
        std::string s = "vertex " + std::to_string(i);
        if (notes && !(*notes)[i].empty()) s += " (" + (*notes)[i] + ")";
        return s;
      };
      std::vector<float> first, second;
      bool compared = false;
      std::vector<float> times = {0.0f, 1.0f};
      times.insert(times.end(), ts.begin(), ts.end());
      for (float t : times) {
        const std::string at = " at t=" + fmt(t);
        if (status = evaluateOnce(*gp, n, t, m, buf, &first, problem, at); !status) break;
        if (status = evaluateOnce(*gp, n, t, m, buf, &second, problem, at); !status) break;
        if (first.size() != second.size() || std::memcmp(first.data(), second.data(), first.size() * 4) != 0) {
          size_t i = 0;
          while (i + 1 < first.size() / 4 && std::memcmp(&first[4 * i], &second[4 * i], 16) == 0) ++i;
          problem("two runs differ" + at + " (first at " + label(i) + ")");
        }
        if (t == 0.0f || t == 1.0f) {
          for (size_t i = 0; i < n; ++i) {
            const void* want = t == 0.0f ? static_cast<const void*>(&plan.records[i].origin_angle)
                                         : static_cast<const void*>(&plan.targets[i]);
            if (std::memcmp(&first[4 * i], want, 12) != 0)
              problem(label(i) + at + " is not " + (t == 0.0f ? "P" : "P'") + " bit for bit");
          }
          continue;
        }
        const std::vector<glm::vec3> want = evaluate(plan, t, m);
        for (size_t i = 0; i < n; ++i) {
          const glm::vec3 got(first[4 * i], first[4 * i + 1], first[4 * i + 2]);
          const bool expected_nonfinite = expect_nonfinite && (*expect_nonfinite)[i] && m != Method::Linear &&
                                          plan.records[i].origin_angle.w > 0.0f;
          if (expected_nonfinite) {
            if (t == ts.front()) ++r.expected_nonfinite;
            if (finite(want[i]))
              problem(label(i) + at + ": the CPU reference is finite, but the case expects inf/NaN "
                      "(the engine's range grew? drop \"expect\")");
            continue;
          }
          if (!finite(want[i])) {
            problem(label(i) + at + ": the CPU reference is not finite");
            continue;
          }
          const double err = glm::length(glm::dvec3(got) - glm::dvec3(want[i]));
          const double bound = gpuTolerance(plan.records[i], plan.targets[i], m, t);
          const double ratio = std::isfinite(err) ? err / bound : std::numeric_limits<double>::infinity();
          if (!compared || ratio > r.max_ratio) {
            r.max_ratio = ratio;
            r.bound_at_max = bound;
            r.worst_vertex = i;
            r.worst_t = t;
            compared = true;
          }
          r.max_error = std::max(r.max_error, std::isfinite(err) ? err : std::numeric_limits<double>::infinity());
          if (!(err <= bound))
            problem(label(i) + at + ": error " + fmt(err) + " > bound " + fmt(bound) + " (GPU " + fmt(got.x) + ", " +
                    fmt(got.y) + ", " + fmt(got.z) + "; CPU " + fmt(want[i].x) + ", " + fmt(want[i].y) + ", " +
                    fmt(want[i].z) + ")");
        }
      }
      if (!status) break;
      const uint32_t new_messages = ctx_.validationMessages() - messages_before;
      if (new_messages) problem(std::to_string(new_messages) + " validation messages (printed on stderr)");
      r.passed = problem_count == 0;
      std::string detail;
      for (const std::string& p : problems) detail += (detail.empty() ? "" : "; ") + p;
      if (problem_count > problems.size())
        detail += "; and " + std::to_string(problem_count - problems.size()) + " more";
      if (r.passed) {
        detail = std::to_string(ts.size()) + " interior t, endpoints, sentinels, repeat runs checked";
        if (r.expected_nonfinite)
          detail += "; " + std::to_string(r.expected_nonfinite) +
                    " records outside float's range for the arc: CPU reference inf/NaN as expected, GPU not compared";
      }
      r.detail = detail;
      out->push_back(r);
    }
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
      HostBuffer buf;
      if (status = ctx_.createHostBuffer(std::max<size_t>(n, 1) * 16, &buf); !status) break;
      status = ctx_.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdResetQueryPool(cmd, pool, 0, 1);
        vkCmdBeginQuery(cmd, pool, 0, 0);
        ev_.cmdEvaluate(cmd, *gp, 0.5f, Method::Uniform, buf.buffer, 0);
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
  // Fills the buffer with sentinels, evaluates into its middle, checks the
  // sentinels and w, and copies the n vec4 out.
  template <typename Problem>
  Status evaluateOnce(const GpuPlan& gp, size_t n, float t, Method m, const HostBuffer& buf, std::vector<float>* out,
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
    if (Status s = runner.runCase(c.family, c.plan, c.t, &c.notes, &c.expect_nonfinite, out); !s) return s;
  }
  return runner.runInvocations(std::max<size_t>(options.random_records, 1), options.seed, out);
}

}  // namespace morph::vk
