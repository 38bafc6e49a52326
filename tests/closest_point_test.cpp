// The closest point of a triangle, which every sphere-cloth contact starts from: against a search
// over the whole triangle, in every region of its plane and for collapsed triangles.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphere_cloth.h"

namespace drape {
namespace {

// The smallest distance from x to the points of a fine barycentric lattice over the triangle (the
// corners and edges included): no point of the triangle is closer than the true closest point, and
// the lattice comes within a 400th of the longest edge of it.
float latticeDistance(Vec3 a, Vec3 b, Vec3 c, Vec3 x) {
  constexpr int kSteps = 400;
  float best = INFINITY;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; i + j <= kSteps; ++j) {
      const float u = static_cast<float>(i) / kSteps, v = static_cast<float>(j) / kSteps;
      best = std::min(best, length(x - (a * (1.0f - u - v) + b * u + c * v)));
    }
  }
  return best;
}

Vec3 randomPoint(std::mt19937& random, float scale) {
  std::uniform_real_distribution<float> along(-scale, scale);
  return {along(random), along(random), along(random)};
}

// The result is a point of the triangle (weights in [0, 1] summing to 1, and the point they pick),
// no further from x than the lattice's closest point.
void expectClosest(Vec3 a, Vec3 b, Vec3 c, Vec3 x) {
  const ClosestPoint closest = closestOnTriangle(a, b, c, x);
  const float* w = closest.weights;
  for (int k = 0; k < 3; ++k) {
    ASSERT_GE(w[k], -1e-6f);
    ASSERT_LE(w[k], 1.0f + 1e-6f);
  }
  ASSERT_NEAR(w[0] + w[1] + w[2], 1.0f, 1e-5f);
  ASSERT_LT(length(closest.point - (a * w[0] + b * w[1] + c * w[2])), 1e-5f);
  EXPECT_LE(length(x - closest.point), latticeDistance(a, b, c, x) + 1e-5f);
}

TEST(ClosestPointOnTriangle, IsTheTrianglesNearestPointFromEveryRegionOfItsPlane) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a = randomPoint(random, 1.0f), b = randomPoint(random, 1.0f), c = randomPoint(random, 1.0f);
    expectClosest(a, b, c, randomPoint(random, 2.0f));
  }
}

TEST(ClosestPointOnTriangle, OfAThinTriangleAndOfOneCollapsedToASegmentOrAPointIsFoundToo) {
  std::mt19937 random(11);
  const Vec3 p{0.3f, -0.2f, 0.5f}, q{1.1f, 0.4f, -0.3f};
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 x = randomPoint(random, 2.0f);
    expectClosest(p, p, p, x);  // a point
    expectClosest(p, p, q, x);  // a segment: two corners coincide,
    expectClosest(p, q, p, x);  // whichever two
    expectClosest(q, p, p, x);
    expectClosest(p, q, p + (q - p) * 0.25f, x);                           // a segment, three distinct corners
    expectClosest(p, q, p + (q - p) * 0.5f + Vec3{0.0f, 1e-4f, 0.0f}, x);  // a sliver
  }
}

}  // namespace
}  // namespace drape
