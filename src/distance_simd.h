#pragma once
// Vector kernels of the rigid distance projection (the common case: compliance 0, exact length). A
// batch's constraints share no particle, so a vector of them can be gathered, projected and scattered
// at once with the same result as one after another.

#include <cstdint>

#include "cloth_topology.h"

namespace drape {

// What the rigid kernels read. Each projection computes
//   d = x_second - x_first, l = |d|, r = 1 / (l * (w_first + w_second)), k = (l - rest) * stiffness * r,
//   x_first += w_first * k * d, x_second -= w_second * k * d
// (w: inverse masses, read at the ends) in this order of operations at every SIMD level. One
// division serves both the direction and the split by mass; nothing per constraint is kept (a batch
// has one rest length), which is what keeps a cloth's memory small and its sweep light on memory
// traffic.
struct RigidArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;  // per particle
  const std::uint32_t* first;
  const std::uint32_t* second;
  float rest;  // of every constraint of the batch (a grid's batch links particles the same distance apart)
  float stiffness;
};

// Projects the runs [runs, runs + count), in order: as much of each run as the SIMD level takes in vectors (strided runs with contiguous
// masked loads, irregular ones with gathers), the rest one by one with the scalar kernel, which
// rounds the same way. Returns the largest |l - r| / l met.
float projectRigidRuns(const RigidArrays& arrays, const ConstraintRun* runs, std::uint32_t count);

struct TetherArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;
  const float* anchorX;  // per particle: where its anchor is
  const float* anchorY;
  const float* anchorZ;
  const float* length;  // per particle: the tether's length (infinite: no tether)
};

// Projects the tethers of particles [0, count) in whole vectors; returns the first particle left for
// the scalar kernel and raises overshoot to the largest (d - L) / d met.
std::uint32_t projectTethersSimd(const TetherArrays& arrays, std::uint32_t count, float& overshoot);

}  // namespace drape
