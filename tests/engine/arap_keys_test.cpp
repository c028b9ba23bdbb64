// ARAP at several keys at once and on several threads (arap/arap.h:
// ArapInterpolation::shapes, create's threads): the batch solve against the
// one-key solve, and every thread count against one thread, bit for bit. The
// meshes are large enough (over 8,192 triangles and vertices) that every
// per-triangle and per-vertex stage is split into at least two chunks, so
// that two threads do share the work.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "arap/arap.h"
#include "morph/morph.h"
#include "morph/shapes.h"
#include "support/common.h"

namespace morph {
namespace {

// A capsule of 64·(2·16 + 100 − 2) + 2 = 8,322 vertices and 16,640
// triangles, bent by 90° above z = 1, with a turned copy of a small cube as a
// second component: two components, a bend and a rigid turn.
MeshPair bentCapsuleAndCube() {
  Mesh from = capsuleMesh(64, 100, 16, 0.3, 4.0);
  Mesh to = bent(from, kPi / 2, 1.0, 4.0);
  const Mesh cube = cubeMesh(3);
  const Mesh turned = rotated(cube, glm::dvec3(1, 2, 3), 1.0);
  const uint32_t base = uint32_t(from.positions.size());
  for (size_t v = 0; v < cube.positions.size(); ++v) {
    from.positions.push_back(cube.positions[v] + glm::vec3(3, 0, 0));
    to.positions.push_back(turned.positions[v] + glm::vec3(3, 0, 0));
  }
  for (const Triangle& t : cube.triangles) {
    from.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return test::pairOf(from, to);
}

bool sameBits(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::dvec3)) == 0;
}

// shapes() builds every key's right-hand side and solves them in one
// multi-column pass; shape(t) solves one key. The results must be the same
// bits: a key's column does not depend on the others (and endpoints are the
// pair's positions).
TEST(ArapKeys, ShapesEqualShapeBitForBit) {
  const MeshPair pair = bentCapsuleAndCube();
  ArapInterpolation arap;
  ASSERT_TRUE(ArapInterpolation::create(pair, &arap, 2).ok());
  ASSERT_EQ(arap.stats().components, 2u);
  const std::vector<double> ts = {0.25, 0.5, 0.75, 0.0, 1.0, 0.37, 1.0 / 6.0};
  std::vector<std::vector<glm::dvec3>> keys;
  arap.shapes(ts, &keys);
  ASSERT_EQ(keys.size(), ts.size());
  std::vector<glm::dvec3> one(pair.vertexCount());
  for (size_t k = 0; k < ts.size(); ++k) {
    arap.shape(ts[k], one.data());
    EXPECT_TRUE(sameBits(keys[k], one)) << "t = " << ts[k];
  }
  // The keys differ from each other (the comparison above is not vacuous).
  EXPECT_FALSE(sameBits(keys[0], keys[1]));
  std::vector<std::vector<glm::dvec3>> single;
  arap.shapes({0.5}, &single);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_TRUE(sameBits(single[0], keys[1]));
  std::vector<std::vector<glm::dvec3>> none = {{glm::dvec3(1.0)}};
  arap.shapes({}, &none);
  EXPECT_TRUE(none.empty());
}

// The same interpolation created twice and with 1, 2 and 3 threads: the
// same stats and the same shapes, bit for bit (the stages split per triangle,
// per column and per vertex combine in a fixed order; the factorisation is
// single-threaded).
TEST(ArapKeys, BitIdenticalForEveryThreadCount) {
  const MeshPair pair = bentCapsuleAndCube();
  const std::vector<double> ts = {0.25, 0.5, 0.75};
  std::vector<std::vector<glm::dvec3>> first;
  std::vector<glm::dvec3> first_frame(pair.vertexCount());
  for (unsigned threads : {1u, 2u, 2u, 3u}) {
    ArapInterpolation arap;
    ASSERT_TRUE(ArapInterpolation::create(pair, &arap, threads).ok());
    std::vector<std::vector<glm::dvec3>> keys;
    arap.shapes(ts, &keys);
    std::vector<glm::dvec3> frame(pair.vertexCount());
    arap.shape(0.37, frame.data());
    if (first.empty()) {
      first = keys;
      first_frame = frame;
      continue;
    }
    for (size_t k = 0; k < ts.size(); ++k) EXPECT_TRUE(sameBits(keys[k], first[k])) << threads << " threads";
    EXPECT_TRUE(sameBits(frame, first_frame)) << threads << " threads";
  }
}

// Through Morph, as the CLI runs it: the arap plan (the midpoint arcs through
// the t = 0.5 shape) and a frame with PlanOptions::threads 1 and 2.
TEST(ArapKeys, MorphPlanBitIdenticalForThreadsOneAndTwo) {
  const MeshPair pair = bentCapsuleAndCube();
  MethodSpec method;
  ASSERT_TRUE(parseMethod("arap", &method).ok());
  std::vector<Plan> plans;
  std::vector<std::vector<glm::vec3>> frames;
  for (unsigned threads : {1u, 2u}) {
    PlanOptions options;
    options.threads = threads;
    Morph morph;
    ASSERT_TRUE(Morph::create(pair, method, options, &morph).ok());
    plans.push_back(morph.plan());
    frames.push_back(morph.frame(0.37f));
  }
  ASSERT_EQ(plans[0].records.size(), plans[1].records.size());
  EXPECT_EQ(0, std::memcmp(plans[0].records.data(), plans[1].records.data(),
                           plans[0].records.size() * sizeof(plans[0].records[0])));
  EXPECT_EQ(plans[0].axes, plans[1].axes);
  EXPECT_EQ(0, std::memcmp(frames[0].data(), frames[1].data(), frames[0].size() * sizeof(glm::vec3)));
}

}  // namespace
}  // namespace morph

namespace morph {
namespace {

// Several factorisations at once in one process (Python releases the GIL
// while a Morph is created; a rig builds many targets): each must succeed
// and give the bits of a factorisation made alone. The system's BLAS need
// not be safe for concurrent calls (Debian's serial OpenBLAS is built without
// locking), which once made such runs fail at random with "not positive
// definite".
TEST(ArapKeys, ConcurrentFactorisationsSucceedAndAgree) {
  const MeshPair pair = bentCapsuleAndCube();
  ArapInterpolation alone;
  ASSERT_TRUE(ArapInterpolation::create(pair, &alone, 1).ok());
  std::vector<glm::dvec3> want(pair.vertexCount());
  alone.shape(0.5, want.data());
  for (int round = 0; round < 3; ++round) {
    constexpr int kThreads = 4;
    std::vector<std::string> failures(kThreads);
    std::vector<std::vector<glm::dvec3>> got(kThreads, std::vector<glm::dvec3>(pair.vertexCount()));
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k)
      threads.emplace_back([&, k] {
        ArapInterpolation arap;
        const Status s = ArapInterpolation::create(pair, &arap, 1);
        if (!s) failures[size_t(k)] = s.message;
        else arap.shape(0.5, got[size_t(k)].data());
      });
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < kThreads; ++k) {
      EXPECT_EQ(failures[size_t(k)], "") << "round " << round << ", thread " << k;
      if (failures[size_t(k)].empty()) EXPECT_TRUE(sameBits(got[size_t(k)], want)) << "round " << round << ", thread " << k;
    }
  }
}

}  // namespace
}  // namespace morph
