// Contract tests for paper/planes.h: candidatePlanes and parsePlane.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "paper/planes.h"

namespace morph {
namespace {

using V = glm::dvec3;

// Same plane: normals equal up to sign.
bool samePlane(const V& a, const V& b) { return std::abs(glm::dot(a, b)) > 1.0 - 1e-9; }

// Every normal in `want` matches exactly one plane in `got` (as planes).
void expectSamePlaneSet(const std::vector<V>& got, const std::vector<V>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (const V& w : want) {
    int matches = 0;
    for (const V& g : got) matches += samePlane(g, w);
    EXPECT_EQ(matches, 1) << w.x << "," << w.y << "," << w.z;
  }
}

std::vector<V> normalsOf(const std::vector<Plane>& planes, size_t from, size_t to) {
  std::vector<V> out;
  for (size_t i = from; i < to; ++i) out.push_back(planes[i].normal);
  return out;
}

TEST(Planes, Sizes) {
  EXPECT_EQ(candidatePlanes(3).size(), 3u);
  EXPECT_EQ(candidatePlanes(9).size(), 9u);
  EXPECT_EQ(candidatePlanes(12).size(), 12u);
}

TEST(Planes, InvalidCountsGiveNothing) {
  for (int n : {-3, 0, 1, 2, 4, 6, 8, 10, 11, 13, 100}) EXPECT_TRUE(candidatePlanes(n).empty()) << n;
}

TEST(Planes, UnitNormalsDistinctNamed) {
  for (int n : {3, 9, 12}) {
    const auto planes = candidatePlanes(n);
    std::set<std::string> names;
    for (size_t i = 0; i < planes.size(); ++i) {
      EXPECT_NEAR(glm::length(planes[i].normal), 1.0, 1e-12) << n << ":" << i;
      EXPECT_FALSE(planes[i].name.empty());
      names.insert(planes[i].name);
      for (size_t j = 0; j < i; ++j)
        EXPECT_LT(std::abs(glm::dot(planes[i].normal, planes[j].normal)), 1.0 - 1e-9)
            << n << ": planes " << j << " and " << i << " are the same plane";
    }
    EXPECT_EQ(names.size(), planes.size()) << "names repeat in the " << n << "-set";
  }
}

TEST(Planes, Nested) {
  const auto p3 = candidatePlanes(3), p9 = candidatePlanes(9), p12 = candidatePlanes(12);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(p9[i].normal, p3[i].normal) << i;
    EXPECT_EQ(p9[i].name, p3[i].name) << i;
  }
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(p12[i].normal, p9[i].normal) << i;
    EXPECT_EQ(p12[i].name, p9[i].name) << i;
  }
}

TEST(Planes, TheDocumentedNormals) {
  const auto p12 = candidatePlanes(12);
  // 3: YOZ (x), XOZ (y), XOY (z) in that order.
  EXPECT_TRUE(samePlane(p12[0].normal, V(1, 0, 0)));
  EXPECT_TRUE(samePlane(p12[1].normal, V(0, 1, 0)));
  EXPECT_TRUE(samePlane(p12[2].normal, V(0, 0, 1)));
  // 9: plus the six face diagonals.
  const double h = 1.0 / std::sqrt(2.0);
  expectSamePlaneSet(normalsOf(p12, 3, 9), {V(h, h, 0), V(h, -h, 0), V(0, h, h), V(0, h, -h),
                                            V(h, 0, h), V(-h, 0, h)});
  // 12: plus (½, −½√2, ½) and its two cyclic permutations (c,a,b), (b,c,a).
  const double s = std::sqrt(2.0) / 2;
  expectSamePlaneSet(normalsOf(p12, 9, 12),
                     {V(0.5, -s, 0.5), V(0.5, 0.5, -s), V(-s, 0.5, 0.5)});
}

TEST(Planes, ParseGood) {
  Plane p;
  std::string err;
  ASSERT_TRUE(parsePlane("0,0,1", &p, &err)) << err;
  EXPECT_NEAR(glm::length(p.normal - V(0, 0, 1)), 0.0, 1e-12);
  // (3,0,4)/5 = (0.6, 0, 0.8).
  ASSERT_TRUE(parsePlane("3,0,4", &p, &err)) << err;
  EXPECT_NEAR(glm::length(p.normal - V(0.6, 0, 0.8)), 0.0, 1e-12);
  // Negative and fractional components: (−1, 0.5, 0.5)·(1/√1.5).
  ASSERT_TRUE(parsePlane("-1,0.5,0.5", &p, &err)) << err;
  EXPECT_NEAR(glm::length(p.normal - V(-1, 0.5, 0.5) / std::sqrt(1.5)), 0.0, 1e-12);
  EXPECT_FALSE(p.name.empty());
  // Exponent notation and a tiny but non-zero vector.
  ASSERT_TRUE(parsePlane("1e-3,0,0", &p, &err)) << err;
  EXPECT_NEAR(glm::length(p.normal - V(1, 0, 0)), 0.0, 1e-12);
}

TEST(Planes, ParseBad) {
  for (const char* bad : {"0,0,0", "1,2", "a,b,c", "1,2,3x", "nan,0,1", "inf,0,1", "1,2,3,4",
                          "", ",,", "1,,3", "1;2;3"}) {
    Plane p;
    std::string err;
    EXPECT_FALSE(parsePlane(bad, &p, &err)) << "'" << bad << "'";
    EXPECT_FALSE(err.empty()) << "'" << bad << "' fails without saying why";
  }
}

}  // namespace
}  // namespace morph
