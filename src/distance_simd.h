#pragma once
// Vector kernels of the rigid distance projection (the common case: compliance 0, exact length). A
// batch's constraints share no particle, so a vector of them can be gathered, projected and scattered
// at once with the same result as one after another.

#include <cstdint>

#include "cloth_topology.h"

namespace drape {

struct RigidArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;
  const std::uint32_t* first;
  const std::uint32_t* second;
  const float* rest;
  float stiffness;
};

// Projects as much of the run as the SIMD level can take in vectors: strided runs with contiguous
// (masked) loads under AVX-512, irregular ones with gathers, whole vectors only. Returns the first
// constraint left for the scalar kernel and raises maxViolation to the largest |l - r| / l seen.
std::uint32_t projectRigidRunSimd(const RigidArrays& arrays, const ConstraintRun& run, float& maxViolation);

}  // namespace drape
