#pragma once
// Packed particle state: one array per component (struct of arrays), 64-byte aligned, so that a
// sweep reads whole cache lines and a batch can be loaded into SIMD registers. Verlet keeps no
// velocity: it is (x - previous + carry) / dt, where carry is the part of the last substep's
// displacement that rounded positions could not hold (integrate.h).

#include <cstddef>

#include "aligned_array.h"
#include "drape/math.h"

namespace drape {

struct ParticleArrays {
  ParticleArrays() = default;
  explicit ParticleArrays(std::size_t count)
      : x(count),
        y(count),
        z(count),
        previousX(count),
        previousY(count),
        previousZ(count),
        carryX(count),
        carryY(count),
        carryZ(count),
        inverseMass(count),
        baseInverseMass(count) {}

  std::size_t size() const { return x.size(); }

  AlignedArray<float> x, y, z;                          // positions, metres
  AlignedArray<float> previousX, previousY, previousZ;  // positions one substep ago
  AlignedArray<float> carryX, carryY, carryZ;           // displacement below the positions' rounding, metres
  AlignedArray<float> inverseMass;                      // 1/kg; 0 = pinned (never moves)
  AlignedArray<float> baseInverseMass;                  // inverse mass before any drag-pinning
};

// Particle k's position, and where it was one substep ago.
inline Vec3 positionOf(const ParticleArrays& p, std::size_t k) { return {p.x[k], p.y[k], p.z[k]}; }
inline Vec3 previousOf(const ParticleArrays& p, std::size_t k) {
  return {p.previousX[k], p.previousY[k], p.previousZ[k]};
}
// Its displacement over the last substep, x - x_prev + carry (integrate.h): velocity times dt.
inline Vec3 displacementOf(const ParticleArrays& p, std::size_t k) {
  return {(p.x[k] - p.previousX[k]) + p.carryX[k], (p.y[k] - p.previousY[k]) + p.carryY[k],
          (p.z[k] - p.previousZ[k]) + p.carryZ[k]};
}

}  // namespace drape
