#pragma once
// The kernels of the distance projection, scalar and vector, for each link law. A batch's
// constraints share no particle, so a vector of them can be loaded, projected and stored at once
// with the same result as one after another.

#include <cstdint>

#include "cloth_topology.h"

namespace drape {

// How a batch's links are projected.
enum class LinkLaw : std::uint8_t {
  Rigid,              // Jakobsen's stick: the exact length, the violation removed (times stiffness)
  SqrtApproximation,  // Jakobsen's l ~ (l^2 + r^2) / 2r: no square root
  Compliant,          // XPBD (Macklin et al. 2016): compliance / dt^2 softens the link
};

// What the kernels read. Each projection of a link from a to b computes
//   d = x_b - x_a
//   scale, violation = l, l - rest             (Rigid, Compliant; l = |d|)
//                    = l^2 + rest^2, l^2 - rest^2  (SqrtApproximation)
//   weight = w_a + w_b (+ alphaTilde for Compliant; w: inverse masses, read at the ends)
//   r = 1 / (scale * weight), skipped unless scale * weight > 0 (coincident or pinned ends)
//   k = (violation (+ alphaTilde * lambda for Compliant)) * stiffness * r
//   lambda -= k * scale (Compliant)
//   x_a += w_a * k * d, x_b -= w_b * k * d
// and measures |violation| * r * weight (about |l - rest| / l), in this order of operations at every
// SIMD level. The Compliant step is XPBD's dlambda = -(C + alphaTilde lambda) / (w_a + w_b + alphaTilde)
// with C = l - rest; the square-root approximation is Jakobsen's r^2 / (l^2 + r^2) - 1/2 split by
// mass. One division serves both the direction and the split by mass; nothing per constraint is
// kept but the multipliers of compliant cloths (a grid's batch has one rest length), which is what keeps
// a cloth's memory small and its sweep light on memory traffic; a mesh's links have one each.
struct LinkArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;  // per particle
  const std::uint32_t* first;
  const std::uint32_t* second;
  float* lambda;        // XPBD multipliers, one per constraint (Compliant only)
  const float* restOf;  // rest length of each constraint (a mesh's links), or null: `rest` for all
  float rest;           // of every constraint of the batch (a grid's batch links particles the same distance apart)
  float stiffness;
  float alphaTilde;  // compliance / dt^2 (Compliant only)
};

// Projects the runs [runs, runs + count) by one law, in order: as much of each run as the SIMD level
// takes in vectors (strided runs with contiguous masked loads, irregular ones with gathers), the
// rest one by one with the scalar kernel, which rounds the same way. Returns the largest violation
// measured.
float projectLinkRuns(const LinkArrays& arrays, LinkLaw law, const ConstraintRun* runs, std::uint32_t count);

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
