#include "nearby_filter.h"

#include "drape/simd.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {
namespace {

// Whether nearby particle n passes: its box overlaps, and it is of another cloth or no corner of the
// triangle lies within the rest gap of it.
bool passes(const NearbyParticles& p, const NearbyQuery& q, std::uint32_t n) {
  const bool overlaps = (p.minX[n] <= q.box.max.x) & (p.maxX[n] >= q.box.min.x) & (p.minY[n] <= q.box.max.y) &
                        (p.maxY[n] >= q.box.min.y) & (p.minZ[n] <= q.box.max.z) & (p.maxZ[n] >= q.box.min.z);
  bool near = false;
  for (const Vec3& corner : q.rest) {
    const float dx = corner.x - p.restX[n], dy = corner.y - p.restY[n], dz = corner.z - p.restZ[n];
    near = near | ((dx * dx + dy * dy) + dz * dz < q.restGap2);
  }
  return overlaps & !((p.cloth[n] == q.cloth) & near);
}

std::uint32_t filterFrom(const NearbyParticles& p, const NearbyQuery& q, std::uint32_t begin, std::uint32_t* out,
                         std::uint32_t found) {
  for (std::uint32_t n = begin; n < p.count; ++n) {
    out[found] = n;
    found += passes(p, q, n) ? 1u : 0u;
  }
  return found;
}

#ifdef DRAPE_X86_64

__attribute__((target("avx512f"))) std::uint32_t filterNearbyAvx512(const NearbyParticles& p, const NearbyQuery& q,
                                                                    std::uint32_t* out) {
  const __m512 loX = _mm512_set1_ps(q.box.min.x), loY = _mm512_set1_ps(q.box.min.y), loZ = _mm512_set1_ps(q.box.min.z);
  const __m512 hiX = _mm512_set1_ps(q.box.max.x), hiY = _mm512_set1_ps(q.box.max.y), hiZ = _mm512_set1_ps(q.box.max.z);
  const __m512 gap2 = _mm512_set1_ps(q.restGap2);
  const __m512i cloth = _mm512_set1_epi32(static_cast<int>(q.cloth));
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  std::uint32_t found = 0, n = 0;
  for (; n + 16 <= p.count; n += 16) {
    __mmask16 pass = _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minX.data() + n), hiX, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxX.data() + n), loX, _CMP_GE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minY.data() + n), hiY, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxY.data() + n), loY, _CMP_GE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minZ.data() + n), hiZ, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxZ.data() + n), loZ, _CMP_GE_OQ);
    if (pass == 0) continue;
    const __m512 rx = _mm512_loadu_ps(p.restX.data() + n), ry = _mm512_loadu_ps(p.restY.data() + n),
                 rz = _mm512_loadu_ps(p.restZ.data() + n);
    __mmask16 near = 0;
    for (const Vec3& corner : q.rest) {
      const __m512 dx = _mm512_sub_ps(_mm512_set1_ps(corner.x), rx), dy = _mm512_sub_ps(_mm512_set1_ps(corner.y), ry),
                   dz = _mm512_sub_ps(_mm512_set1_ps(corner.z), rz);
      const __m512 d2 =
          _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
      near |= _mm512_cmp_ps_mask(d2, gap2, _CMP_LT_OQ);
    }
    const __mmask16 same = _mm512_cmpeq_epi32_mask(_mm512_loadu_si512(p.cloth.data() + n), cloth);
    pass &= static_cast<__mmask16>(~(same & near));
    const __m512i places = _mm512_add_epi32(lanes, _mm512_set1_epi32(static_cast<int>(n)));
    _mm512_mask_compressstoreu_epi32(out + found, pass, places);
    found += static_cast<std::uint32_t>(__builtin_popcount(pass));
  }
  return filterFrom(p, q, n, out, found);
}

__attribute__((target("avx2"))) std::uint32_t filterNearbyAvx2(const NearbyParticles& p, const NearbyQuery& q,
                                                               std::uint32_t* out) {
  const __m256 loX = _mm256_set1_ps(q.box.min.x), loY = _mm256_set1_ps(q.box.min.y), loZ = _mm256_set1_ps(q.box.min.z);
  const __m256 hiX = _mm256_set1_ps(q.box.max.x), hiY = _mm256_set1_ps(q.box.max.y), hiZ = _mm256_set1_ps(q.box.max.z);
  const __m256 gap2 = _mm256_set1_ps(q.restGap2);
  const __m256i cloth = _mm256_set1_epi32(static_cast<int>(q.cloth));
  std::uint32_t found = 0, n = 0;
  for (; n + 8 <= p.count; n += 8) {
    __m256 pass = _mm256_cmp_ps(_mm256_loadu_ps(p.minX.data() + n), hiX, _CMP_LE_OQ);
    pass = _mm256_and_ps(pass, _mm256_cmp_ps(_mm256_loadu_ps(p.maxX.data() + n), loX, _CMP_GE_OQ));
    pass = _mm256_and_ps(pass, _mm256_cmp_ps(_mm256_loadu_ps(p.minY.data() + n), hiY, _CMP_LE_OQ));
    pass = _mm256_and_ps(pass, _mm256_cmp_ps(_mm256_loadu_ps(p.maxY.data() + n), loY, _CMP_GE_OQ));
    pass = _mm256_and_ps(pass, _mm256_cmp_ps(_mm256_loadu_ps(p.minZ.data() + n), hiZ, _CMP_LE_OQ));
    pass = _mm256_and_ps(pass, _mm256_cmp_ps(_mm256_loadu_ps(p.maxZ.data() + n), loZ, _CMP_GE_OQ));
    if (_mm256_movemask_ps(pass) == 0) continue;
    const __m256 rx = _mm256_loadu_ps(p.restX.data() + n), ry = _mm256_loadu_ps(p.restY.data() + n),
                 rz = _mm256_loadu_ps(p.restZ.data() + n);
    __m256 near = _mm256_setzero_ps();
    for (const Vec3& corner : q.rest) {
      const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(corner.x), rx), dy = _mm256_sub_ps(_mm256_set1_ps(corner.y), ry),
                   dz = _mm256_sub_ps(_mm256_set1_ps(corner.z), rz);
      const __m256 d2 =
          _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
      near = _mm256_or_ps(near, _mm256_cmp_ps(d2, gap2, _CMP_LT_OQ));
    }
    const __m256 same = _mm256_castsi256_ps(
        _mm256_cmpeq_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p.cloth.data() + n)), cloth));
    pass = _mm256_andnot_ps(_mm256_and_ps(same, near), pass);
    for (auto bits = static_cast<unsigned>(_mm256_movemask_ps(pass)); bits != 0; bits &= bits - 1) {
      out[found++] = n + static_cast<std::uint32_t>(__builtin_ctz(bits));
    }
  }
  return filterFrom(p, q, n, out, found);
}

#endif

}  // namespace

void NearbyParticles::reserve(std::uint32_t capacity) {
  key = AlignedArray<std::uint32_t>(capacity, Unfilled{});
  cloth = AlignedArray<std::uint32_t>(capacity, Unfilled{});
  for (AlignedArray<float>* side : {&minX, &minY, &minZ, &maxX, &maxY, &maxZ, &restX, &restY, &restZ}) {
    *side = AlignedArray<float>(capacity, Unfilled{});
  }
  count = 0;
}

std::uint32_t filterNearbyScalar(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out) {
  return filterFrom(nearby, query, 0, out, 0);
}

std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return filterNearbyAvx512(nearby, query, out);
    case SimdLevel::Avx2:
      return filterNearbyAvx2(nearby, query, out);
    case SimdLevel::Scalar:
      break;
  }
#endif
  return filterNearbyScalar(nearby, query, out);
}

}  // namespace drape
