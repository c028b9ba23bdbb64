// tools/cli/conformance.cpp — `morph conformance`: the GPU conformance suite
// (morph/vk/conformance.h) against any installed Vulkan driver.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "options.h"
#include "commands.h"
#include "morph/io.h"
#include "morph/vk/conformance.h"
#include "morph/vk/context.h"
#include "output_commit.h"
#include "interrupt.h"

namespace morph::tools {
namespace {

struct ConformanceCli {
  std::string device;
  std::string cases;
  std::string json;
  size_t records = 100000;
  uint32_t seed = 1;
  bool validation = false;
};

// JSON numbers cannot be inf or NaN: such values are written as strings.
nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

/// The files of --cases DIR, which --json must not replace.
std::vector<std::string> caseFiles(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!dir.empty())
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) files.push_back(e.path().string());
  return files;
}

int run(const ConformanceCli& o) {
  InterruptScope interrupt_scope("morph conformance");  // SIGINT/SIGTERM: nothing written (interrupt.h)
  OutputCommit outputs(caseFiles(o.cases));
  std::string json;
  if (!o.json.empty()) {
    if (Status s = outputs.addFile("--json", o.json, &json); !s) {
      std::fprintf(stderr, "morph conformance: %s\n", s.message.c_str());
      return outputs.failureCode();
    }
  }
  vk::ContextOptions options;
  options.device = o.device;
  options.validation = o.validation;
  options.sync_validation = o.validation;
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(options, &context); !s) {
    std::fprintf(stderr, "morph conformance: %s\n", s.message.c_str());
    return 2;
  }
  vk::ConformanceOptions conf;
  conf.cases_dir = o.cases;  // none: the generated records only
  conf.random_records = o.records;
  conf.seed = o.seed;
  if (conf.cases_dir.empty())
    std::fprintf(stderr, "morph conformance: no --cases DIR: generated records only (random records, invocations)\n");
  std::vector<vk::CaseResult> results;
  if (Status s = vk::runConformance(*context, conf, &results); !s) {
    std::fprintf(stderr, "morph conformance: %s\n", s.message.c_str());
    return 2;
  }

  size_t passed = 0, failed = 0;
  std::printf("%-18s %-8s %9s %12s %16s  %s\n", "case", "method", "vertices", "max error", "max error/bound",
              "result");
  for (const vk::CaseResult& r : results) {
    (r.passed ? passed : failed) += 1;
    const char* verdict = r.skipped ? "SKIP" : r.passed ? "PASS" : "FAIL";
    if (r.name == "invocations")
      std::printf("%-18s %-8s %9zu %12s %16s  %s\n", r.name.c_str(), r.method.c_str(), r.vertices, "-", "-", verdict);
    else
      std::printf("%-18s %-8s %9zu %12.3g %16.3g  %s\n", r.name.c_str(), r.method.c_str(), r.vertices, r.max_error,
                  r.max_ratio, verdict);
    if (!r.passed || r.skipped || r.expected_nonfinite || r.name == "invocations")
      std::printf("    %s\n", r.detail.c_str());
  }
  std::printf("device: %s\ndriver: %s\n", context->deviceName().c_str(), context->driverInfo().c_str());
  if (o.validation) std::printf("validation messages: %u\n", context->validationMessages());
  std::printf("%zu passed, %zu failed\n", passed, failed);

  if (!o.json.empty()) {
    nlohmann::json doc;
    const VkPhysicalDeviceProperties& p = context->properties();
    doc["device"] = context->deviceName();
    doc["driver"] = context->driverInfo();
    doc["api_version"] = std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                         std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + "." +
                         std::to_string(VK_API_VERSION_PATCH(p.apiVersion));
    doc["cases_dir"] = conf.cases_dir;
    doc["random_records"] = conf.random_records;
    doc["seed"] = conf.seed;
    doc["validation"] = o.validation;
    doc["validation_messages"] = context->validationMessages();
    doc["passed"] = passed;
    doc["failed"] = failed;
    nlohmann::json cases = nlohmann::json::array();
    for (const vk::CaseResult& r : results) {
      cases.push_back({{"name", r.name},
                       {"method", r.method},
                       {"vertices", r.vertices},
                       {"max_error", number(r.max_error)},
                       {"max_error_over_bound", number(r.max_ratio)},
                       {"bound_at_worst", number(r.bound_at_max)},
                       {"worst_vertex", r.worst_vertex},
                       {"worst_t", r.worst_t},
                       {"expected_nonfinite", r.expected_nonfinite},
                       {"passed", r.passed},
                       {"skipped", r.skipped},
                       {"detail", r.detail}});
    }
    doc["cases"] = cases;
    Status s = writeFileAtomic(json, doc.dump(2) + "\n");
    if (s) s = outputs.commit();
    if (!s) {
      std::fprintf(stderr, "morph conformance: %s\n", outputs.shown(s.message).c_str());
      return 2;
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

void registerConformance(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ConformanceCli>();
  CLI::App* cmd = app.add_subcommand(
      "conformance",
      "check the GPU kernel against the CPU reference on random records and, with --cases DIR, the edge "
      "corpus: per case the max error against the bound of morph/vk/tolerance.h, bit-exact endpoints, "
      "sentinels, repeat runs, invocation counts");
  cmd->add_option("--vk-device", o->device,
                  "Vulkan device: 0-based index or name substring (default: $MORPH_DEVICE, else a discrete GPU, else an "
                  "integrated one, else lavapipe, else 0)");
  cmd->add_option("--cases", o->cases,
                  "directory of *.json edge cases (the source tree's tests/cases); without it only the generated "
                  "cases run: the random records of each method and the invocation counts");
  cmd->add_option("--json", o->json, "also write the results, device and driver to this JSON file")->check(outputExtension(".json", "JSON"));
  cmd->add_option("--records", o->records, "random plan records per method")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random records")->capture_default_str();
  cmd->add_flag("--validation", o->validation,
                "enable VK_LAYER_KHRONOS_validation with synchronisation validation (any message fails the case)");
  cmd->callback([o, exit_code] { *exit_code = run(*o); });
}

}  // namespace morph::tools
