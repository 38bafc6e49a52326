#include "triangle_normals.h"

#include <cmath>

#include "drape/simd.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {

void unitNormalsScalar(const CornerPositions& p, const TriangleCorners& t, std::uint32_t begin, std::uint32_t end,
                       float* nx, float* ny, float* nz) {
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t a = t.a[i], b = t.b[i], c = t.c[i];
    const Vec3 e1{p.x[b] - p.x[a], p.y[b] - p.y[a], p.z[b] - p.z[a]};
    const Vec3 e2{p.x[c] - p.x[a], p.y[c] - p.y[a], p.z[c] - p.z[a]};
    const Vec3 n = cross(e1, e2);
    const float length2 = lengthSquared(n);
    const Vec3 unit = length2 > 0.0f ? n * (1.0f / std::sqrt(length2)) : Vec3{};
    nx[i] = unit.x;
    ny[i] = unit.y;
    nz[i] = unit.z;
  }
}

#ifdef DRAPE_X86_64
namespace {

__attribute__((target("avx512f"))) void unitNormalsAvx512(const CornerPositions& p, const TriangleCorners& t,
                                                          std::uint32_t begin, std::uint32_t end, float* nx, float* ny,
                                                          float* nz) {
  std::uint32_t i = begin;
  const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
  for (; i + 16 <= end; i += 16) {
    const __m512i a = _mm512_loadu_si512(t.a + i), b = _mm512_loadu_si512(t.b + i), c = _mm512_loadu_si512(t.c + i);
    const __m512 ax = _mm512_i32gather_ps(a, p.x, 4), ay = _mm512_i32gather_ps(a, p.y, 4),
                 az = _mm512_i32gather_ps(a, p.z, 4);
    const __m512 e1x = _mm512_sub_ps(_mm512_i32gather_ps(b, p.x, 4), ax),
                 e1y = _mm512_sub_ps(_mm512_i32gather_ps(b, p.y, 4), ay),
                 e1z = _mm512_sub_ps(_mm512_i32gather_ps(b, p.z, 4), az);
    const __m512 e2x = _mm512_sub_ps(_mm512_i32gather_ps(c, p.x, 4), ax),
                 e2y = _mm512_sub_ps(_mm512_i32gather_ps(c, p.y, 4), ay),
                 e2z = _mm512_sub_ps(_mm512_i32gather_ps(c, p.z, 4), az);
    const __m512 x = _mm512_sub_ps(_mm512_mul_ps(e1y, e2z), _mm512_mul_ps(e1z, e2y));
    const __m512 y = _mm512_sub_ps(_mm512_mul_ps(e1z, e2x), _mm512_mul_ps(e1x, e2z));
    const __m512 z = _mm512_sub_ps(_mm512_mul_ps(e1x, e2y), _mm512_mul_ps(e1y, e2x));
    const __m512 length2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(x, x), _mm512_mul_ps(y, y)), _mm512_mul_ps(z, z));
    const __mmask16 valid = _mm512_cmp_ps_mask(length2, zero, _CMP_GT_OQ);
    const __m512 inverse = _mm512_maskz_div_ps(valid, one, _mm512_maskz_sqrt_ps(valid, length2));
    _mm512_storeu_ps(nx + i, _mm512_maskz_mul_ps(valid, x, inverse));
    _mm512_storeu_ps(ny + i, _mm512_maskz_mul_ps(valid, y, inverse));
    _mm512_storeu_ps(nz + i, _mm512_maskz_mul_ps(valid, z, inverse));
  }
  _mm256_zeroupper();  // before the portable tail (nearby_filter.cpp says why)
  unitNormalsScalar(p, t, i, end, nx, ny, nz);
}

__attribute__((target("avx2"))) void unitNormalsAvx2(const CornerPositions& p, const TriangleCorners& t,
                                                     std::uint32_t begin, std::uint32_t end, float* nx, float* ny,
                                                     float* nz) {
  std::uint32_t i = begin;
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  for (; i + 8 <= end; i += 8) {
    const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t.a + i));
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t.b + i));
    const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t.c + i));
    const __m256 ax = _mm256_i32gather_ps(p.x, a, 4), ay = _mm256_i32gather_ps(p.y, a, 4),
                 az = _mm256_i32gather_ps(p.z, a, 4);
    const __m256 e1x = _mm256_sub_ps(_mm256_i32gather_ps(p.x, b, 4), ax),
                 e1y = _mm256_sub_ps(_mm256_i32gather_ps(p.y, b, 4), ay),
                 e1z = _mm256_sub_ps(_mm256_i32gather_ps(p.z, b, 4), az);
    const __m256 e2x = _mm256_sub_ps(_mm256_i32gather_ps(p.x, c, 4), ax),
                 e2y = _mm256_sub_ps(_mm256_i32gather_ps(p.y, c, 4), ay),
                 e2z = _mm256_sub_ps(_mm256_i32gather_ps(p.z, c, 4), az);
    const __m256 x = _mm256_sub_ps(_mm256_mul_ps(e1y, e2z), _mm256_mul_ps(e1z, e2y));
    const __m256 y = _mm256_sub_ps(_mm256_mul_ps(e1z, e2x), _mm256_mul_ps(e1x, e2z));
    const __m256 z = _mm256_sub_ps(_mm256_mul_ps(e1x, e2y), _mm256_mul_ps(e1y, e2x));
    const __m256 length2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(x, x), _mm256_mul_ps(y, y)), _mm256_mul_ps(z, z));
    const __m256 valid = _mm256_cmp_ps(length2, zero, _CMP_GT_OQ);
    // Collapsed lanes take the square root of 1 (not of 0, whose quotient would be infinite) and are
    // zeroed after.
    const __m256 inverse = _mm256_div_ps(one, _mm256_sqrt_ps(_mm256_blendv_ps(one, length2, valid)));
    _mm256_storeu_ps(nx + i, _mm256_and_ps(valid, _mm256_mul_ps(x, inverse)));
    _mm256_storeu_ps(ny + i, _mm256_and_ps(valid, _mm256_mul_ps(y, inverse)));
    _mm256_storeu_ps(nz + i, _mm256_and_ps(valid, _mm256_mul_ps(z, inverse)));
  }
  _mm256_zeroupper();
  unitNormalsScalar(p, t, i, end, nx, ny, nz);
}

}  // namespace
#endif

void unitNormals(const CornerPositions& positions, const TriangleCorners& corners, std::uint32_t begin,
                 std::uint32_t end, float* nx, float* ny, float* nz) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return unitNormalsAvx512(positions, corners, begin, end, nx, ny, nz);
    case SimdLevel::Avx2:
      return unitNormalsAvx2(positions, corners, begin, end, nx, ny, nz);
    case SimdLevel::Scalar:
      break;
  }
#endif
  unitNormalsScalar(positions, corners, begin, end, nx, ny, nz);
}

}  // namespace drape
