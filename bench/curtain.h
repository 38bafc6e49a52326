#pragma once
/// \file curtain.h
/// The "curtain" of issue 4, shared by drape_curtain_bench and drape_bullet_peer so that both
/// programs measure exactly the same cloth: an N x N grid, 2 m x 2 m whatever N (the spacing shrinks
/// as N grows, so every N is the same physical object), hanging in the plane z = 0 from its two top
/// corners, structural + shear (both diagonals of every cell) links, optionally bend (skip-one)
/// links, rigid (stiffness 1, compliance 0), tethers as the library's default, gravity -9.81, one
/// step of 1/60 s with one substep and exactly 10 sweeps (tolerance 0), no damping, wind or ground.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "drape/drape.h"

namespace curtain {

/// Side of the curtain, metres (fixed: a larger N is a finer cloth, not a larger one).
inline constexpr float kSize = 2.0f;
/// Height of the top edge, metres.
inline constexpr float kTop = 2.0f;
/// Total mass of the cloth, kilograms (drape shares it equally between all N * N particles).
inline constexpr float kMass = 1.0f;
/// Relaxation sweeps per step.
inline constexpr int kIterations = 10;
/// Seconds per step.
inline constexpr float kTimestep = 1.0f / 60.0f;
/// Gravity along y, m/s^2.
inline constexpr float kGravity = -9.81f;
/// Steps simulated before timing starts (one second): the curtain falls and swings first, and the
/// timed steps are those of a hanging cloth, as in solver_bench.cpp.
inline constexpr int kSettleSteps = 60;

/// World settings of the curtain: one substep, exactly kIterations sweeps, no ground.
inline drape::WorldDef worldDef(int threads) {
  drape::WorldDef def;
  def.timestep = kTimestep;
  def.solver.substeps = 1;
  def.solver.iterations = kIterations;
  def.solver.tolerance = 0.0f;  // always all sweeps: the cost per constraint is what is measured
  def.gravity = {0.0f, kGravity, 0.0f};
  def.damping = 0.0f;
  def.threads = threads;
  return def;
}

/// The N x N curtain: particle (i, j) at (-1 + 2 i / (N-1), 2 - 2 j / (N-1), 0), pinned at (0, 0) and
/// (N-1, 0). bend adds the skip-one links.
inline drape::ClothDef clothDef(int n, bool bend) {
  drape::ClothDef cloth;
  cloth.origin = {-0.5f * kSize, kTop, 0.0f};
  cloth.axisU = {1.0f, 0.0f, 0.0f};
  cloth.axisV = {0.0f, -1.0f, 0.0f};
  cloth.sizeU = cloth.sizeV = kSize;
  cloth.resolutionU = cloth.resolutionV = n;
  cloth.mass = kMass;
  cloth.pinned = drape::pinnedParticles(drape::PinPattern::FirstRowEnds, n, n);
  cloth.structural = {true, 1.0f, 0.0f};
  cloth.shear = {true, 1.0f, 0.0f};
  cloth.bend = {bend, 1.0f, 0.0f};
  return cloth;
}

/// Distance constraints of a cloth, all families together.
inline int constraintCount(const drape::ClothCounts& counts) {
  int total = 0;
  for (int kind = 0; kind < drape::kConstraintKindCount; ++kind) total += counts.constraints[kind];
  return total;
}

/// Axis-aligned box of a set of points, metres.
struct Box {
  float min[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                  std::numeric_limits<float>::max()};  ///< smallest x, y, z
  float max[3] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
                  std::numeric_limits<float>::lowest()};  ///< largest x, y, z

  /// Grows the box to hold a point.
  void add(float x, float y, float z) {
    const float p[3] = {x, y, z};
    for (int axis = 0; axis < 3; ++axis) {
      min[axis] = std::min(min[axis], p[axis]);
      max[axis] = std::max(max[axis], p[axis]);
    }
  }
};

/// Largest relative stretch |l - r| / r of the structural links of an n x n grid whose particle
/// (i, j) is at index j*n + i and whose rest spacing is spacing; position(k) gives particle k's
/// position as three floats. Computed the same way for both engines, from final positions.
template <typename Position>
float maxStructuralStretch(int n, float spacing, Position position) {
  float worst = 0.0f;
  auto check = [&](int a, int b) {
    const auto pa = position(a);
    const auto pb = position(b);
    const float dx = pb[0] - pa[0], dy = pb[1] - pa[1], dz = pb[2] - pa[2];
    const float length = std::sqrt(dx * dx + dy * dy + dz * dz);
    worst = std::max(worst, std::fabs(length - spacing) / spacing);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      if (i + 1 < n) check(k, k + 1);
      if (j + 1 < n) check(k, k + n);
    }
  }
  return worst;
}

/// Heap bytes in use by the whole process (glibc's mallinfo2: small blocks plus mmap'd ones), or -1
/// where the C library cannot tell. The difference across building an object is what it keeps on
/// the heap: the engines' own buffers, whatever allocator they use on top of malloc.
inline std::int64_t heapBytesInUse() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 info = mallinfo2();
  return static_cast<std::int64_t>(info.uordblks + info.hblkhd);
#else
  return -1;
#endif
}

/// Seconds on a monotonic clock, for timing loops by hand (wall time: several threads may work).
inline double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace curtain
