#pragma once
// Vector kernels of the rigid distance projection (the common case: compliance 0, exact length). A
// batch's constraints share no particle, so a vector of them can be gathered, projected and scattered
// at once with the same result as one after another.

#include <cstdint>

#include "cloth_topology.h"

namespace drape {

// What the rigid kernels read. Each projection computes
//   l = |x_second - x_first|, k = (l - rest) * stiffness / l,
//   x_first += shareFirst * k * d, x_second -= shareSecond * k * d   (d = x_second - x_first)
// in this order of operations at every SIMD level.
struct RigidArrays {
  float* x;
  float* y;
  float* z;
  const float* shareFirst;   // per constraint
  const float* shareSecond;  // per constraint
  const std::uint32_t* first;
  const std::uint32_t* second;
  const float* rest;
  float stiffness;
};

// Projects as much of the run as the SIMD level can take in vectors: strided runs with contiguous
// (masked) loads under AVX-512, irregular ones with gathers, whole vectors only. Returns the first
// constraint left for the scalar kernel and raises maxViolation to the largest |l - r| / l seen.
std::uint32_t projectRigidRunSimd(const RigidArrays& arrays, const ConstraintRun& run, float& maxViolation);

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
