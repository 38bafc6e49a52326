#pragma once
// Unit normals of many triangles at once, for self-collision's quiet pass (quiet_patches.h), which
// needs two a triangle every step (where its corners are, and where they are heading). Laid out by
// side and done in SIMD lanes where the machine has them; every level gives the same bytes (the same
// operations in the same order: no fused multiply-add, IEEE square root and division).

#include <cstdint>

#include "drape/math.h"

namespace drape {

// Where the corners are: their coordinates by side (a cloth's particles), and the corners of each
// triangle by place (cornerA[i], cornerB[i], cornerC[i] index those sides).
struct CornerPositions {
  const float *x = nullptr, *y = nullptr, *z = nullptr;
};

struct TriangleCorners {
  const std::uint32_t *a = nullptr, *b = nullptr, *c = nullptr;
};

// Writes the unit normal (b - a) x (c - a) of triangles begin .. end - 1 (zero for one collapsed to a
// segment or a point) to nx[i], ny[i], nz[i].
void unitNormals(const CornerPositions& positions, const TriangleCorners& corners, std::uint32_t begin,
                 std::uint32_t end, float* nx, float* ny, float* nz);

// The same, one triangle at a time (the reference the SIMD levels match; tests call it).
void unitNormalsScalar(const CornerPositions& positions, const TriangleCorners& corners, std::uint32_t begin,
                       std::uint32_t end, float* nx, float* ny, float* nz);

}  // namespace drape
