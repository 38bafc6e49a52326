#pragma once
// The distance projection on interleaved particles: particle k's x, y, z and inverse mass side by
// side in floats 4k .. 4k + 3 of one array. An irregular mesh's links join particles in no pattern
// a strided load can follow, and gathering the separate position arrays costs a load per component
// and end (on the CPUs measured, vector gathers are slower than scalar loads); interleaved, each end
// is one 16-byte load, and a vector of links is put in lanes by a 4 x 4 transpose. The projection is
// the same arithmetic in the same order (link_lanes.h), so the bytes do not depend on the layout.

#include <cstdint>

#include "distance_simd.h"
#include "particles.h"

namespace drape {

// Copies particles [begin, end) into the interleaved array (16-byte aligned, 4 floats a particle).
void interleaveParticles(const ParticleArrays& particles, float* interleaved, std::uint32_t begin, std::uint32_t end);

// Copies the positions of particles [begin, end) back from the interleaved array.
void deinterleavePositions(const float* interleaved, ParticleArrays& particles, std::uint32_t begin, std::uint32_t end);

// Projects constraints [begin, end) of one batch (no two share a particle) by one law on
// interleaved particles: as many as fit in vectors at the SIMD level, the rest one by one. links
// gives the constraints' ends, rest lengths (restOf, one per constraint), multipliers and the law's
// constants; its position arrays are not read. Returns the largest violation measured.
float projectInterleavedLinks(const LinkArrays& links, float* interleaved, LinkLaw law, std::uint32_t begin,
                              std::uint32_t end);

}  // namespace drape
