// tests/support/common.cpp — see common.h.
#include "support/common.h"

#include <cstdlib>

#include <gtest/gtest.h>

#ifndef MORPH_SHARED_DATA_DIR
#error "MORPH_SHARED_DATA_DIR must name ../shared/data (tests/support/CMakeLists.txt defines it)"
#endif

namespace morph::test {

MeshPair pairOf(const Mesh& a, const Mesh& b) {
  MeshPair pair;
  Status s = validatePair(a, b, &pair);
  EXPECT_TRUE(s.ok()) << s.message;
  return pair;
}

Plan planOf(const MeshPair& pair, int planes) {
  PlanOptions options;
  options.planes = candidatePlanes(planes);
  Plan plan;
  Status s = buildPlan(pair, options, &plan);
  EXPECT_TRUE(s.ok()) << s.message;
  return plan;
}

void expectVecNear(const glm::dvec3& got, const glm::dvec3& want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

std::string sharedDataDir() {
  if (const char* env = std::getenv("MORPH_SHARED_DATA")) return env;
  return MORPH_SHARED_DATA_DIR;
}

}  // namespace morph::test
