// Distances from a segment (src/segment_distance.h), which self-collision's candidates are swept
// with: against dense samples along the segments, for random and for degenerate cases.

#include "segment_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphere_cloth.h"

namespace drape {
namespace {

constexpr int kSamples = 1000;

Vec3 randomPoint(std::mt19937& random) {
  std::uniform_real_distribution<float> along(-1.0f, 1.0f);
  return {along(random), along(random), along(random)};
}

// The least distance from the points p0 + (p1 - p0) k / kSamples to the triangle: no more than the
// true distance plus half a sample's spacing, and no less than the true distance.
float sampledSegmentTriangle(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1) {
  float best = INFINITY;
  for (int k = 0; k <= kSamples; ++k) {
    const Vec3 x = p0 + (p1 - p0) * (static_cast<float>(k) / kSamples);
    best = std::min(best, length(closestOnTriangle(a, b, c, x).point - x));
  }
  return best;
}

TEST(SegmentDistance, SegmentToTriangleMatchesSamplesAlongTheSegment) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 a = randomPoint(random), b = randomPoint(random), c = randomPoint(random), p0 = randomPoint(random);
    Vec3 p1 = randomPoint(random);
    if (trial % 5 == 0) p1 = p0 + (p1 - p0) * 0.01f;  // short: nearly a point
    const float exact = std::sqrt(segmentTriangleDistanceSquared(a, b, c, p0, p1));
    const float sampled = sampledSegmentTriangle(a, b, c, p0, p1);
    EXPECT_LE(exact, sampled + 1e-5f) << trial;
    EXPECT_GE(exact, sampled - 0.5f * length(p1 - p0) / kSamples - 1e-5f) << trial;
  }
}

// The early-stopping test gives the exact distance's answer for every bound, in random cases and
// where the segment passes through, ends near, or is nearest at an edge.
TEST(SegmentDistance, WithinTellsWhatTheDistanceTells) {
  std::mt19937 random(13);
  std::uniform_real_distribution<float> bound(0.0f, 1.5f);
  int within = 0, beyond = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 a = randomPoint(random), b = randomPoint(random), c = randomPoint(random), p0 = randomPoint(random);
    Vec3 p1 = randomPoint(random);
    if (trial % 5 == 0) p1 = p0 + (p1 - p0) * 0.01f;
    const float distance2 = segmentTriangleDistanceSquared(a, b, c, p0, p1);
    const float start2 = lengthSquared(closestOnTriangle(a, b, c, p0).point - p0);
    const float r = bound(random);
    const bool expected = distance2 <= r * r;
    EXPECT_EQ(isSegmentWithin(a, b, c, p0, p1, r * r, start2), expected) << trial;
    (expected ? within : beyond) += 1;
  }
  EXPECT_GT(within, 1000);  // both answers were tested often
  EXPECT_GT(beyond, 1000);
}

TEST(SegmentDistance, ASegmentThroughTheFaceIsAtNoDistance) {
  const Vec3 a{0.0f, 0.0f, 0.0f}, b{1.0f, 0.0f, 0.0f}, c{0.0f, 1.0f, 0.0f};
  EXPECT_EQ(segmentTriangleDistanceSquared(a, b, c, {0.2f, 0.2f, -1.0f}, {0.2f, 0.2f, 1.0f}), 0.0f);
  // Past the face's edge, it passes at the distance to the edge; a point sits at its own distance.
  EXPECT_NEAR(segmentTriangleDistanceSquared(a, b, c, {0.5f, -0.3f, -1.0f}, {0.5f, -0.3f, 1.0f}), 0.09f, 1e-6f);
  EXPECT_NEAR(segmentTriangleDistanceSquared(a, b, c, {0.2f, 0.2f, 0.5f}, {0.2f, 0.2f, 0.5f}), 0.25f, 1e-6f);
  // In the triangle's plane, across it.
  EXPECT_EQ(segmentTriangleDistanceSquared(a, b, c, {-1.0f, 0.3f, 0.0f}, {2.0f, 0.3f, 0.0f}), 0.0f);
}

TEST(SegmentDistance, BetweenSegmentsMatchesSamplesOfBoth) {
  std::mt19937 random(11);
  constexpr int kSteps = 300;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 p0 = randomPoint(random), q0 = randomPoint(random);
    Vec3 p1 = randomPoint(random), q1 = randomPoint(random);
    if (trial % 4 == 0) p1 = p0;              // a point and a segment
    if (trial % 7 == 0) q1 = q0 + (p1 - p0);  // parallel
    float sampled = INFINITY;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; j <= kSteps; ++j) {
        const float s = static_cast<float>(i) / kSteps, t = static_cast<float>(j) / kSteps;
        sampled = std::min(sampled, length(p0 + (p1 - p0) * s - (q0 + (q1 - q0) * t)));
      }
    }
    const float exact = std::sqrt(segmentsDistanceSquared(p0, p1, q0, q1));
    const float spacing = (length(p1 - p0) + length(q1 - q0)) / kSteps;
    EXPECT_LE(exact, sampled + 1e-5f) << trial;
    EXPECT_GE(exact, sampled - spacing - 1e-5f) << trial;
  }
  EXPECT_EQ(segmentsDistanceSquared({1.0f, 2.0f, 3.0f}, {1.0f, 2.0f, 3.0f}, {1.0f, 2.0f, 4.0f}, {1.0f, 2.0f, 4.0f}),
            1.0f);
}

}  // namespace
}  // namespace drape
