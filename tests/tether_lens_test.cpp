// The lens projection of a particle tethered to two pins (src/tether_lens.h): it lands in both
// balls, no point of the lens is closer, and every SIMD level gives the portable kernel's bytes.

#include "tether_lens.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "drape/math.h"
#include "drape/simd.h"

namespace drape {
namespace {

// Particles and two anchors each, as the kernels read them.
struct Lenses {
  std::vector<float> x, y, z, inverseMass, ax, ay, az, ra, bx, by, bz, rb;

  explicit Lenses(std::size_t count) {
    for (std::vector<float>* v : {&x, &y, &z, &inverseMass, &ax, &ay, &az, &ra, &bx, &by, &bz, &rb}) v->resize(count);
  }
  LensArrays arrays() {
    return {x.data(),  y.data(),  z.data(),  inverseMass.data(), ax.data(), ay.data(),
            az.data(), ra.data(), bx.data(), by.data(),          bz.data(), rb.data()};
  }
  Vec3 particle(std::size_t k) const { return {x[k], y[k], z[k]}; }
  Vec3 a(std::size_t k) const { return {ax[k], ay[k], az[k]}; }
  Vec3 b(std::size_t k) const { return {bx[k], by[k], bz[k]}; }
};

// Random lenses of every kind (thick, thin as near the line between two corners, one ball inside
// the other) and particles inside, near and far outside them.
Lenses randomLenses(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), share(0.0f, 1.0f);
  Lenses lenses(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 a{unit(random), unit(random), unit(random)};
    const Vec3 b{unit(random), unit(random), unit(random)};
    const float d = length(b - a);
    // A point between them sets both radii, so the lens is never empty; thin when it is near the axis.
    const Vec3 onAxis = a + (b - a) * share(random);
    const Vec3 rest = onAxis + Vec3{unit(random), unit(random), unit(random)} * (d * std::pow(share(random), 3.0f));
    lenses.ax[k] = a.x, lenses.ay[k] = a.y, lenses.az[k] = a.z;
    lenses.bx[k] = b.x, lenses.by[k] = b.y, lenses.bz[k] = b.z;
    lenses.ra[k] = length(rest - a) * (1.0f + 0.5f * share(random) * share(random));
    lenses.rb[k] = length(rest - b);
    const Vec3 p = rest + Vec3{unit(random), unit(random), unit(random)} * (2.0f * share(random));
    lenses.x[k] = p.x, lenses.y[k] = p.y, lenses.z[k] = p.z;
    lenses.inverseMass[k] = k % 17 == 0 ? 0.0f : 1.0f;  // a few pinned: they must not move
  }
  return lenses;
}

TEST(TetherLens, TheProjectionIsInBothBallsAndNoPointOfTheLensIsCloser) {
  const std::size_t count = 2000;
  const Lenses before = randomLenses(count, 7);
  Lenses after = before;
  LensArrays arrays = after.arrays();
  projectLensesScalar(arrays, 0, static_cast<std::uint32_t>(count));
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 p = before.particle(k), q = after.particle(k);
    if (before.inverseMass[k] == 0.0f) {
      EXPECT_EQ(q, p) << k;
      continue;
    }
    // In both balls, to float rounding of lengths near 1 m.
    const float slack = 2e-6f;
    ASSERT_LE(length(q - before.a(k)), before.ra[k] + slack) << k;
    ASSERT_LE(length(q - before.b(k)), before.rb[k] + slack) << k;
    // Closest: no sampled point of the lens near q is nearer to p (the lens is convex, so a local
    // check around q suffices; samples in a ball of 0.05 m around it).
    const float distance = length(p - q);
    for (int sample = 0; sample < 200; ++sample) {
      const Vec3 y = q + Vec3{unit(random), unit(random), unit(random)} * 0.05f;
      if (length(y - before.a(k)) > before.ra[k] || length(y - before.b(k)) > before.rb[k]) continue;
      ASSERT_GE(length(p - y), distance - slack) << k;
    }
  }
}

TEST(TetherLens, EverySimdLevelGivesThePortableKernelsBytes) {
  const std::size_t count = 1003;  // not a whole number of vectors
  const Lenses start = randomLenses(count, 3);
  Lenses portable = start;
  LensArrays portableArrays = portable.arrays();
  projectLensesScalar(portableArrays, 0, static_cast<std::uint32_t>(count));
  const SimdLevel detected = detectedSimdLevel();
  for (const SimdLevel level : {SimdLevel::Avx2, SimdLevel::Avx512}) {
    if (static_cast<int>(level) > static_cast<int>(detected)) continue;  // not on this processor
    ASSERT_EQ(setSimdLevel(level), level);
    Lenses vector = start;
    LensArrays arrays = vector.arrays();
    const std::uint32_t left = projectLensesSimd(arrays, static_cast<std::uint32_t>(count));
    projectLensesScalar(arrays, left, static_cast<std::uint32_t>(count));
    EXPECT_GT(left, 0u) << simdLevelName(level);
    for (const auto& [mine, theirs] :
         {std::pair{&vector.x, &portable.x}, {&vector.y, &portable.y}, {&vector.z, &portable.z}}) {
      EXPECT_EQ(std::memcmp(mine->data(), theirs->data(), count * sizeof(float)), 0) << simdLevelName(level);
    }
  }
  setSimdLevel(detected);
}

}  // namespace
}  // namespace drape
