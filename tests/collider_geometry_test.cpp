// The collider shapes' nearest surface points against brute force: the point is on the surface,
// nothing of the surface is nearer, the distance is signed (negative inside) and the normal points
// from the point to the query; and the mesh BVH finds what a search of every triangle finds.

#include "colliders/collider_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "colliders/triangle_bvh.h"
#include "sphere_cloth.h"

namespace drape {
namespace {

Vec3 randomPoint(std::mt19937& random, float extent) {
  std::uniform_real_distribution<float> d(-extent, extent);
  return {d(random), d(random), d(random)};
}

// Signed distances of the analytic shapes, written independently of the library's code.
float boxDistance(Vec3 p, Vec3 h) {
  const Vec3 d{std::fabs(p.x) - h.x, std::fabs(p.y) - h.y, std::fabs(p.z) - h.z};
  const Vec3 outside{std::fmax(d.x, 0.0f), std::fmax(d.y, 0.0f), std::fmax(d.z, 0.0f)};
  return length(outside) + std::fmin(std::fmax(d.x, std::fmax(d.y, d.z)), 0.0f);
}
float capsuleDistance(Vec3 p, float r, float h) { return length(p - Vec3{0, std::fmax(-h, std::fmin(p.y, h)), 0}) - r; }

void expectConsistent(const SurfacePoint& s, Vec3 query, float trueDistance, float tolerance) {
  EXPECT_NEAR(s.distance, trueDistance, tolerance);
  EXPECT_NEAR(length(s.normal), 1.0f, 1e-5f);
  // The query lies along the normal from the point, at the signed distance.
  EXPECT_LT(length(s.point + s.normal * s.distance - query), tolerance);
}

TEST(ColliderGeometry, ShapesFindTheirNearestSurfacePointAndItsSignedDistance) {
  std::mt19937 random(7);
  const auto sphere = makeGeometry(SphereShape{0.7f});
  const auto capsule = makeGeometry(CapsuleShape{0.3f, 0.5f});
  const Vec3 half{0.5f, 0.2f, 0.8f};
  const auto box = makeGeometry(BoxShape{half});
  const auto plane = makeGeometry(PlaneShape{});
  for (int k = 0; k < 2000; ++k) {
    const Vec3 q = randomPoint(random, 1.5f);
    SurfacePoint s;
    ASSERT_TRUE(sphere->nearestSurface(q, 10.0f, s));
    expectConsistent(s, q, length(q) - 0.7f, 1e-5f);
    ASSERT_TRUE(capsule->nearestSurface(q, 10.0f, s));
    expectConsistent(s, q, capsuleDistance(q, 0.3f, 0.5f), 1e-5f);
    EXPECT_NEAR(capsuleDistance(s.point, 0.3f, 0.5f), 0.0f, 1e-5f);
    ASSERT_TRUE(box->nearestSurface(q, 10.0f, s));
    expectConsistent(s, q, boxDistance(q, half), 1e-5f);
    EXPECT_NEAR(boxDistance(s.point, half), 0.0f, 1e-5f);
    ASSERT_TRUE(plane->nearestSurface(q, 10.0f, s));
    expectConsistent(s, q, q.y, 1e-6f);
    // Beyond reach there is no answer; within it there is.
    const float distance = boxDistance(q, half);
    EXPECT_EQ(box->nearestSurface(q, distance + 1e-3f, s), true);
    if (distance > 1e-3f) {
      EXPECT_EQ(box->nearestSurface(q, distance - 1e-3f, s), false);
    }
  }
  // Bounds hold the shapes.
  EXPECT_EQ(box->bounds().max, half);
  EXPECT_EQ(capsule->bounds().max, (Vec3{0.3f, 0.8f, 0.3f}));
}

TEST(ColliderGeometry, TheMeshBvhFindsTheNearestOfAllTriangles) {
  std::mt19937 random(11);
  for (int triangles : {1, 5, 64, 1000}) {
    std::vector<Vec3> vertices;
    std::vector<std::uint32_t> indices;
    for (int t = 0; t < triangles; ++t) {
      const Vec3 centre = randomPoint(random, 2.0f);
      for (int c = 0; c < 3; ++c) {
        vertices.push_back(centre + randomPoint(random, 0.3f));
        indices.push_back(static_cast<std::uint32_t>(vertices.size() - 1));
      }
    }
    const TriangleBvh bvh(vertices, indices);
    for (int k = 0; k < 300; ++k) {
      const Vec3 q = randomPoint(random, 3.0f);
      float brute = INFINITY;
      for (int t = 0; t < triangles; ++t) {
        const ClosestPoint c = closestOnTriangle(vertices[3 * t], vertices[3 * t + 1], vertices[3 * t + 2], q);
        brute = std::fmin(brute, length(c.point - q));
      }
      Vec3 point, normal;
      const float found = bvh.nearest(q, 100.0f, point, normal);
      ASSERT_NEAR(found, brute, 1e-5f) << triangles << " triangles";
      EXPECT_NEAR(length(point - q), found, 1e-5f);
      // A reach shorter than the nearest finds nothing.
      if (brute > 1e-3f) {
        EXPECT_LT(bvh.nearest(q, brute - 1e-3f, point, normal), 0.0f);
      }
    }
  }
}

TEST(ColliderGeometry, AThinMeshIsAShellOnBothSides) {
  TriangleMeshShape quad;
  quad.vertices = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  quad.triangles = {0, 1, 2, 0, 2, 3};
  quad.thickness = 0.05f;
  const auto mesh = makeGeometry(quad);
  SurfacePoint s;
  ASSERT_TRUE(mesh->nearestSurface({0.2f, 0.3f, 0.1f}, 1.0f, s));
  EXPECT_NEAR(s.distance, 0.25f, 1e-6f);
  EXPECT_LT(length(s.normal - Vec3{0, 1, 0}), 1e-5f);
  ASSERT_TRUE(mesh->nearestSurface({0.2f, -0.3f, 0.1f}, 1.0f, s));
  EXPECT_NEAR(s.distance, 0.25f, 1e-6f);
  EXPECT_LT(length(s.normal - Vec3{0, -1, 0}), 1e-5f);
  // Inside the shell, out the side it is on.
  ASSERT_TRUE(mesh->nearestSurface({0.2f, -0.01f, 0.1f}, 1.0f, s));
  EXPECT_NEAR(s.distance, -0.04f, 1e-6f);
  EXPECT_LT(length(s.normal - Vec3{0, -1, 0}), 1e-5f);
}

}  // namespace
}  // namespace drape
