// The conformance suite (morph/vk/conformance.h) on the edge corpus
// tests/cases/*.json (keyed_edges.json among them), the bent capsule's keyed
// plans and 10^5 random records per method, on lavapipe (or
// MORPH_DEVICE) with the validation layer and synchronisation validation on:
// every case must pass and the layer must stay silent. Without a Vulkan
// device the test skips, unless MORPH_REQUIRE_GPU is set (CI), when it fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "morph/vk/conformance.h"
#include "morph/vk/context.h"

#ifndef MORPH_CASES_DIR
#error "MORPH_CASES_DIR must name tests/cases (tests/vk/CMakeLists.txt defines it)"
#endif

namespace morph {
namespace {

TEST(Conformance, EveryCasePassesOnTheDevice) {
  vk::ContextOptions options;
  options.validation = true;
  options.sync_validation = true;
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(options, &context); !s) {
    if (std::getenv("MORPH_REQUIRE_GPU")) FAIL() << "MORPH_REQUIRE_GPU is set: " << s.message;
    GTEST_SKIP() << "no Vulkan device: " << s.message;
  }
  vk::ConformanceOptions conf;
  conf.cases_dir = MORPH_CASES_DIR;
  std::vector<vk::CaseResult> results;
  const Status s = vk::runConformance(*context, conf, &results);
  ASSERT_TRUE(s.ok()) << s.message;

  // Every family of the corpus is there, each with every method.
  for (const char* family : {"random", "theta_tiny", "theta_near_pi", "zero_radius", "huge_coordinates",
                             "axis_parallel", "linear"}) {
    size_t rows = 0;
    for (const vk::CaseResult& r : results) rows += r.name == family;
    EXPECT_EQ(rows, 3u) << family;
  }
  // The keyed cases, each with the keyed method alone.
  for (const char* family : {"keyed_edges", "keyed_capsule_K1", "keyed_capsule_K2", "keyed_capsule_K3",
                             "keyed_capsule_K8"}) {
    size_t rows = 0;
    for (const vk::CaseResult& r : results) rows += r.name == family && r.method == std::string("keyed");
    EXPECT_EQ(rows, 1u) << family;
  }
  size_t invocations = 0;
  for (const vk::CaseResult& r : results) {
    EXPECT_TRUE(r.passed) << r.name << " / " << r.method << ": " << r.detail;
    if (r.name == "random") {
      EXPECT_GE(r.vertices, 100000u);
    }
    invocations += r.name == "invocations";
    ::testing::Test::RecordProperty(r.name + "_" + r.method + "_max_error_over_bound", std::to_string(r.max_ratio));
    std::printf("%-18s %-8s %7zu  max error %-10.3g max error/bound %-10.3g %s\n", r.name.c_str(), r.method.c_str(),
                r.vertices, r.max_error, r.max_ratio, r.skipped ? "skipped" : r.passed ? "PASS" : "FAIL");
  }
  EXPECT_EQ(invocations, 1u);
  EXPECT_EQ(context->validationMessages(), 0u) << "validation messages (printed above)";
}

}  // namespace
}  // namespace morph
