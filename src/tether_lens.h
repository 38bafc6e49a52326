#pragma once
// A particle tethered to two pins may be anywhere in the lens where the two balls of its tethers
// overlap. Projecting one tether after the other (alternating projections) converges slowly where
// the lens is thin, as it is near the line between two pinned corners: there a hanging curtain's
// particles sank below their rest positions, by more the finer the cloth, and the neighbours of
// two particles projected in the other order tore apart (133 % stretch at 512 x 512). This projects
// onto the lens itself, the closest point of the intersection, in one step and in no order:
//  - inside both balls: the particle stays;
//  - else its projection onto ball A, if that lies in ball B (a particle inside A counts as its own
//    projection);
//  - else its projection onto ball B, if that lies in ball A;
//  - else the closest point of the circle where the two spheres meet.
// The vector kernels follow the portable one operation by operation, so every level gives the same
// bytes.

#include <cstdint>

namespace drape {

struct LensArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;
  const float* anchorAX;  // per particle: the first tether's anchor and length
  const float* anchorAY;
  const float* anchorAZ;
  const float* lengthA;
  const float* anchorBX;  // per particle: the second tether's anchor and length
  const float* anchorBY;
  const float* anchorBZ;
  const float* lengthB;
};

// Projects particles [begin, end) onto their lenses, one at a time (the portable level).
void projectLensesScalar(const LensArrays& arrays, std::uint32_t begin, std::uint32_t end);

// Projects particles [0, count) in whole vectors at the current SIMD level; returns the first
// particle left for the portable kernel.
std::uint32_t projectLensesSimd(const LensArrays& arrays, std::uint32_t count);

}  // namespace drape
