// The quiet pass's triangle normals (src/triangle_normals.h): every SIMD level gives the scalar
// reference's bytes, whatever the run's length (full lanes and tails), and the normals are the unit
// cross products, zero for collapsed triangles.

#include "triangle_normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "drape/simd.h"

namespace drape {
namespace {

struct Mesh {
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> a, b, c;
};

// count random triangles over 62 random points; every 7th collapsed to a segment, every 11th to a point.
Mesh randomMesh(std::uint32_t count, std::mt19937& random) {
  std::uniform_real_distribution<float> along(-1.0f, 1.0f);
  std::uniform_int_distribution<std::uint32_t> point(0, 61);
  Mesh m;
  for (int k = 0; k < 62; ++k) {
    m.x.push_back(along(random));
    m.y.push_back(along(random));
    m.z.push_back(along(random));
  }
  // 62, 63 and 64: a segment's ends and its middle.
  for (const float along3 : {0.0f, 2.0f, 1.0f}) {
    m.x.push_back(along3);
    m.y.push_back(2.0f * along3);
    m.z.push_back(3.0f * along3);
  }
  for (std::uint32_t t = 0; t < count; ++t) {
    std::uint32_t corner[3] = {point(random), point(random), point(random)};
    if (t % 11 == 3) corner[0] = corner[1] = corner[2] = 5;
    if (t % 7 == 2) corner[0] = 62, corner[1] = 63, corner[2] = 64;
    m.a.push_back(corner[0]);
    m.b.push_back(corner[1]);
    m.c.push_back(corner[2]);
  }
  return m;
}

TEST(TriangleNormals, EveryLevelGivesTheScalarBytes) {
  const SimdLevel widest = detectedSimdLevel();
  std::mt19937 random(5);
  for (const std::uint32_t count : {0u, 1u, 7u, 8u, 15u, 16u, 17u, 31u, 33u, 100u}) {
    const Mesh m = randomMesh(count + 3, random);
    const CornerPositions positions{m.x.data(), m.y.data(), m.z.data()};
    const TriangleCorners corners{m.a.data(), m.b.data(), m.c.data()};
    std::vector<float> rx(count + 3), ry(count + 3), rz(count + 3);
    unitNormalsScalar(positions, corners, 3, count + 3, rx.data(), ry.data(), rz.data());
    for (const SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (setSimdLevel(level) != level) continue;
      std::vector<float> nx(count + 3, 9.0f), ny(count + 3, 9.0f), nz(count + 3, 9.0f);
      unitNormals(positions, corners, 3, count + 3, nx.data(), ny.data(), nz.data());
      for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(nx[i], 9.0f) << "wrote before begin";
      EXPECT_EQ(std::memcmp(nx.data() + 3, rx.data() + 3, count * sizeof(float)), 0) << simdLevelName(level) << count;
      EXPECT_EQ(std::memcmp(ny.data() + 3, ry.data() + 3, count * sizeof(float)), 0) << simdLevelName(level) << count;
      EXPECT_EQ(std::memcmp(nz.data() + 3, rz.data() + 3, count * sizeof(float)), 0) << simdLevelName(level) << count;
    }
  }
  setSimdLevel(widest);
}

TEST(TriangleNormals, AreUnitCrossProductsAndZeroWhereCollapsed) {
  std::mt19937 random(9);
  const Mesh m = randomMesh(200, random);
  std::vector<float> nx(200), ny(200), nz(200);
  unitNormals({m.x.data(), m.y.data(), m.z.data()}, {m.a.data(), m.b.data(), m.c.data()}, 0, 200, nx.data(), ny.data(),
              nz.data());
  for (std::uint32_t t = 0; t < 200; ++t) {
    const double e1[3] = {double(m.x[m.b[t]]) - m.x[m.a[t]], double(m.y[m.b[t]]) - m.y[m.a[t]],
                          double(m.z[m.b[t]]) - m.z[m.a[t]]};
    const double e2[3] = {double(m.x[m.c[t]]) - m.x[m.a[t]], double(m.y[m.c[t]]) - m.y[m.a[t]],
                          double(m.z[m.c[t]]) - m.z[m.a[t]]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length < 1e-6) {
      EXPECT_EQ(nx[t], 0.0f) << t;
      EXPECT_EQ(ny[t], 0.0f) << t;
      EXPECT_EQ(nz[t], 0.0f) << t;
      continue;
    }
    EXPECT_NEAR(nx[t], n[0] / length, 1e-4) << t;
    EXPECT_NEAR(ny[t], n[1] / length, 1e-4) << t;
    EXPECT_NEAR(nz[t], n[2] / length, 1e-4) << t;
  }
}

}  // namespace
}  // namespace drape
