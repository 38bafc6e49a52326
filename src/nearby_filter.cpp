#include "nearby_filter.h"

#include <array>

#include "drape/simd.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {
namespace {

// Whether nearby particle n passes: its box overlaps, it is of another cloth or no corner of the
// triangle lies within the rest gap of it, and its path may reach the triangle.
bool passes(const NearbyParticles& p, const NearbyQuery& q, std::uint32_t n) {
  const Aabb reach{{p.minX[n], p.minY[n], p.minZ[n]}, {p.maxX[n], p.maxY[n], p.maxZ[n]}};
  if (!reach.overlaps(q.box)) return false;
  if (p.cloth[n] == q.cloth) {
    for (const Vec3& corner : q.rest) {
      const float dx = corner.x - p.restX[n], dy = corner.y - p.restY[n], dz = corner.z - p.restZ[n];
      if ((dx * dx + dy * dy) + dz * dz < q.restGap2) return false;
    }
  }
  return mayReach(q, {p.x[n], p.y[n], p.z[n]}, {p.moveX[n], p.moveY[n], p.moveZ[n]}, p.thickness[n]);
}

// The widest SIMD block.
constexpr std::uint32_t kLanes = 16;

std::uint32_t filterFrom(const NearbyParticles& p, const NearbyQuery& q, std::uint32_t begin, std::uint32_t* out,
                         std::uint32_t found) {
  for (std::uint32_t n = begin; n < p.count; ++n) {
    out[found] = n;
    found += passes(p, q, n) ? 1u : 0u;
  }
  return found;
}

#ifdef DRAPE_X86_64

// A box in every lane, and which of 16 particles' reach boxes from n on overlap it.
struct BoxLanes512 {
  __m512 loX, loY, loZ, hiX, hiY, hiZ;
  __attribute__((target("avx512f"))) explicit BoxLanes512(const Aabb& box)
      : loX(_mm512_set1_ps(box.min.x)),
        loY(_mm512_set1_ps(box.min.y)),
        loZ(_mm512_set1_ps(box.min.z)),
        hiX(_mm512_set1_ps(box.max.x)),
        hiY(_mm512_set1_ps(box.max.y)),
        hiZ(_mm512_set1_ps(box.max.z)) {}
  __attribute__((target("avx512f"))) __mmask16 overlapping(const NearbyParticles& p, std::uint32_t n) const {
    __mmask16 pass = _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minX.data() + n), hiX, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxX.data() + n), loX, _CMP_GE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minY.data() + n), hiY, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxY.data() + n), loY, _CMP_GE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.minZ.data() + n), hiZ, _CMP_LE_OQ);
    pass &= _mm512_cmp_ps_mask(_mm512_loadu_ps(p.maxZ.data() + n), loZ, _CMP_GE_OQ);
    return pass;
  }
};

// mayReach's constants, in every lane.
struct PathLanes512 {
  __m512 moveX, moveY, moveZ, spread, thickness, slackOfTravel, slackOfThickness;
  __m512 boxLoX, boxLoY, boxLoZ, boxHiX, boxHiY, boxHiZ;
  __m512 centreX, centreY, centreZ, radius;
  __attribute__((target("avx512f"))) explicit PathLanes512(const NearbyQuery& q)
      : moveX(_mm512_set1_ps(q.cornerMove.x)),
        moveY(_mm512_set1_ps(q.cornerMove.y)),
        moveZ(_mm512_set1_ps(q.cornerMove.z)),
        spread(_mm512_set1_ps(q.spread)),
        thickness(_mm512_set1_ps(q.thickness)),
        slackOfTravel(_mm512_set1_ps(q.slackOfTravel)),
        slackOfThickness(_mm512_set1_ps(q.slackOfThickness)),
        boxLoX(_mm512_set1_ps(q.cornerBox.min.x)),
        boxLoY(_mm512_set1_ps(q.cornerBox.min.y)),
        boxLoZ(_mm512_set1_ps(q.cornerBox.min.z)),
        boxHiX(_mm512_set1_ps(q.cornerBox.max.x)),
        boxHiY(_mm512_set1_ps(q.cornerBox.max.y)),
        boxHiZ(_mm512_set1_ps(q.cornerBox.max.z)),
        centreX(_mm512_set1_ps(q.centre.x)),
        centreY(_mm512_set1_ps(q.centre.y)),
        centreZ(_mm512_set1_ps(q.centre.z)),
        radius(_mm512_set1_ps(q.radius)) {}
};

// mayReach for 16 particles from n on, in mayReach's order of operations (min and max with its
// operands' order, so that ties and signed zeros go the same way).
__attribute__((target("avx512f"))) __mmask16 mayReachAvx512(const NearbyParticles& p, std::uint32_t n,
                                                            const PathLanes512& q) {
  const __m512 x = _mm512_loadu_ps(p.x.data() + n), y = _mm512_loadu_ps(p.y.data() + n),
               z = _mm512_loadu_ps(p.z.data() + n);
  const __m512 rx = _mm512_sub_ps(_mm512_loadu_ps(p.moveX.data() + n), q.moveX),
               ry = _mm512_sub_ps(_mm512_loadu_ps(p.moveY.data() + n), q.moveY),
               rz = _mm512_sub_ps(_mm512_loadu_ps(p.moveZ.data() + n), q.moveZ);
  const __m512 length =
      _mm512_sqrt_ps(_mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(rx, rx), _mm512_mul_ps(ry, ry)), _mm512_mul_ps(rz, rz)));
  const __m512 mine = _mm512_loadu_ps(p.thickness.data() + n);
  const __m512 thickness = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(mine, q.thickness, _CMP_GT_OQ), q.thickness, mine);
  const __m512 within =
      _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(thickness, q.spread), _mm512_mul_ps(q.slackOfTravel, length)),
                    _mm512_mul_ps(q.slackOfThickness, thickness));
  const __m512 tx = _mm512_add_ps(x, rx), ty = _mm512_add_ps(y, ry), tz = _mm512_add_ps(z, rz);
  // (to < x ? to : x) and (x < to ? to : x), as mayReach.
  const __m512 loX = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(tx, x, _CMP_LT_OQ), x, tx),
               loY = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(ty, y, _CMP_LT_OQ), y, ty),
               loZ = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(tz, z, _CMP_LT_OQ), z, tz);
  const __m512 hiX = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(x, tx, _CMP_LT_OQ), x, tx),
               hiY = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(y, ty, _CMP_LT_OQ), y, ty),
               hiZ = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(z, tz, _CMP_LT_OQ), z, tz);
  __mmask16 meets = _mm512_cmp_ps_mask(_mm512_sub_ps(loX, within), q.boxHiX, _CMP_LE_OQ);
  meets &= _mm512_cmp_ps_mask(q.boxLoX, _mm512_add_ps(hiX, within), _CMP_LE_OQ);
  meets &= _mm512_cmp_ps_mask(_mm512_sub_ps(loY, within), q.boxHiY, _CMP_LE_OQ);
  meets &= _mm512_cmp_ps_mask(q.boxLoY, _mm512_add_ps(hiY, within), _CMP_LE_OQ);
  meets &= _mm512_cmp_ps_mask(_mm512_sub_ps(loZ, within), q.boxHiZ, _CMP_LE_OQ);
  meets &= _mm512_cmp_ps_mask(q.boxLoZ, _mm512_add_ps(hiZ, within), _CMP_LE_OQ);
  const __m512 cx = _mm512_sub_ps(x, q.centreX), cy = _mm512_sub_ps(y, q.centreY), cz = _mm512_sub_ps(z, q.centreZ);
  const __m512 d2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(cx, cx), _mm512_mul_ps(cy, cy)), _mm512_mul_ps(cz, cz));
  const __m512 ballReach = _mm512_add_ps(_mm512_add_ps(q.radius, within), length);
  meets &= _mm512_cmp_ps_mask(d2, _mm512_mul_ps(ballReach, ballReach), _CMP_LE_OQ);
  return meets;
}

// The same in 8 lanes.
struct PathLanes256 {
  __m256 moveX, moveY, moveZ, spread, thickness, slackOfTravel, slackOfThickness;
  __m256 boxLoX, boxLoY, boxLoZ, boxHiX, boxHiY, boxHiZ;
  __m256 centreX, centreY, centreZ, radius;
  __attribute__((target("avx2"))) explicit PathLanes256(const NearbyQuery& q)
      : moveX(_mm256_set1_ps(q.cornerMove.x)),
        moveY(_mm256_set1_ps(q.cornerMove.y)),
        moveZ(_mm256_set1_ps(q.cornerMove.z)),
        spread(_mm256_set1_ps(q.spread)),
        thickness(_mm256_set1_ps(q.thickness)),
        slackOfTravel(_mm256_set1_ps(q.slackOfTravel)),
        slackOfThickness(_mm256_set1_ps(q.slackOfThickness)),
        boxLoX(_mm256_set1_ps(q.cornerBox.min.x)),
        boxLoY(_mm256_set1_ps(q.cornerBox.min.y)),
        boxLoZ(_mm256_set1_ps(q.cornerBox.min.z)),
        boxHiX(_mm256_set1_ps(q.cornerBox.max.x)),
        boxHiY(_mm256_set1_ps(q.cornerBox.max.y)),
        boxHiZ(_mm256_set1_ps(q.cornerBox.max.z)),
        centreX(_mm256_set1_ps(q.centre.x)),
        centreY(_mm256_set1_ps(q.centre.y)),
        centreZ(_mm256_set1_ps(q.centre.z)),
        radius(_mm256_set1_ps(q.radius)) {}
};

__attribute__((target("avx2"))) __m256 mayReachAvx2(const NearbyParticles& p, std::uint32_t n, const PathLanes256& q) {
  const __m256 x = _mm256_loadu_ps(p.x.data() + n), y = _mm256_loadu_ps(p.y.data() + n),
               z = _mm256_loadu_ps(p.z.data() + n);
  const __m256 rx = _mm256_sub_ps(_mm256_loadu_ps(p.moveX.data() + n), q.moveX),
               ry = _mm256_sub_ps(_mm256_loadu_ps(p.moveY.data() + n), q.moveY),
               rz = _mm256_sub_ps(_mm256_loadu_ps(p.moveZ.data() + n), q.moveZ);
  const __m256 length =
      _mm256_sqrt_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(rx, rx), _mm256_mul_ps(ry, ry)), _mm256_mul_ps(rz, rz)));
  const __m256 mine = _mm256_loadu_ps(p.thickness.data() + n);
  const __m256 thickness = _mm256_blendv_ps(q.thickness, mine, _mm256_cmp_ps(mine, q.thickness, _CMP_GT_OQ));
  const __m256 within =
      _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(thickness, q.spread), _mm256_mul_ps(q.slackOfTravel, length)),
                    _mm256_mul_ps(q.slackOfThickness, thickness));
  const __m256 tx = _mm256_add_ps(x, rx), ty = _mm256_add_ps(y, ry), tz = _mm256_add_ps(z, rz);
  const __m256 loX = _mm256_blendv_ps(x, tx, _mm256_cmp_ps(tx, x, _CMP_LT_OQ)),
               loY = _mm256_blendv_ps(y, ty, _mm256_cmp_ps(ty, y, _CMP_LT_OQ)),
               loZ = _mm256_blendv_ps(z, tz, _mm256_cmp_ps(tz, z, _CMP_LT_OQ));
  const __m256 hiX = _mm256_blendv_ps(x, tx, _mm256_cmp_ps(x, tx, _CMP_LT_OQ)),
               hiY = _mm256_blendv_ps(y, ty, _mm256_cmp_ps(y, ty, _CMP_LT_OQ)),
               hiZ = _mm256_blendv_ps(z, tz, _mm256_cmp_ps(z, tz, _CMP_LT_OQ));
  __m256 meets = _mm256_cmp_ps(_mm256_sub_ps(loX, within), q.boxHiX, _CMP_LE_OQ);
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(q.boxLoX, _mm256_add_ps(hiX, within), _CMP_LE_OQ));
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(_mm256_sub_ps(loY, within), q.boxHiY, _CMP_LE_OQ));
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(q.boxLoY, _mm256_add_ps(hiY, within), _CMP_LE_OQ));
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(_mm256_sub_ps(loZ, within), q.boxHiZ, _CMP_LE_OQ));
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(q.boxLoZ, _mm256_add_ps(hiZ, within), _CMP_LE_OQ));
  const __m256 cx = _mm256_sub_ps(x, q.centreX), cy = _mm256_sub_ps(y, q.centreY), cz = _mm256_sub_ps(z, q.centreZ);
  const __m256 d2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(cx, cx), _mm256_mul_ps(cy, cy)), _mm256_mul_ps(cz, cz));
  const __m256 ballReach = _mm256_add_ps(_mm256_add_ps(q.radius, within), length);
  meets = _mm256_and_ps(meets, _mm256_cmp_ps(d2, _mm256_mul_ps(ballReach, ballReach), _CMP_LE_OQ));
  return meets;
}

__attribute__((target("avx512f"))) std::uint32_t filterNearbyAvx512(const NearbyParticles& p, const NearbyQuery& q,
                                                                    std::uint32_t* out) {
  const BoxLanes512 box(q.box);
  const __m512 gap2 = _mm512_set1_ps(q.restGap2);
  const __m512i cloth = _mm512_set1_epi32(static_cast<int>(q.cloth));
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const PathLanes512 path(q);
  std::uint32_t found = 0, n = 0;
  for (; n + 16 <= p.lanesEnd; n += 16) {
    __mmask16 pass = box.overlapping(p, n);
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
    if (pass == 0) continue;
    pass &= mayReachAvx512(p, n, path);
    const __m512i places = _mm512_add_epi32(lanes, _mm512_set1_epi32(static_cast<int>(n)));
    _mm512_mask_compressstoreu_epi32(out + found, pass, places);
    found += static_cast<std::uint32_t>(__builtin_popcount(pass));
  }
  // Clean upper halves before the portable tail and the SSE code after: without it GCC may jump to
  // the tail with them dirty, and every SSE instruction after pays for the merge (the aerodynamics of a
  // curtain ran 3 times slower).
  _mm256_zeroupper();
  return filterFrom(p, q, n, out, found);
}

__attribute__((target("avx2"))) std::uint32_t filterNearbyAvx2(const NearbyParticles& p, const NearbyQuery& q,
                                                               std::uint32_t* out) {
  const __m256 loX = _mm256_set1_ps(q.box.min.x), loY = _mm256_set1_ps(q.box.min.y), loZ = _mm256_set1_ps(q.box.min.z);
  const __m256 hiX = _mm256_set1_ps(q.box.max.x), hiY = _mm256_set1_ps(q.box.max.y), hiZ = _mm256_set1_ps(q.box.max.z);
  const __m256 gap2 = _mm256_set1_ps(q.restGap2);
  const __m256i cloth = _mm256_set1_epi32(static_cast<int>(q.cloth));
  const PathLanes256 path(q);
  std::uint32_t found = 0, n = 0;
  for (; n + 8 <= p.lanesEnd; n += 8) {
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
    if (_mm256_movemask_ps(pass) == 0) continue;
    pass = _mm256_and_ps(pass, mayReachAvx2(p, n, path));
    for (auto bits = static_cast<unsigned>(_mm256_movemask_ps(pass)); bits != 0; bits &= bits - 1) {
      out[found++] = n + static_cast<std::uint32_t>(__builtin_ctz(bits));
    }
  }
  // Clean upper halves before the portable tail and the SSE code after: without it GCC may jump to
  // the tail with them dirty, and every SSE instruction after pays for the merge (the aerodynamics of a
  // curtain ran 3 times slower).
  _mm256_zeroupper();
  return filterFrom(p, q, n, out, found);
}

#endif

// The fields of the particles, by side, for copying them all alike.
template <typename List>
auto floatSides(List& p) {
  return std::array{&p.minX,  &p.minY, &p.minZ, &p.maxX, &p.maxY,  &p.maxZ,  &p.restX, &p.restY,
                    &p.restZ, &p.x,    &p.y,    &p.z,    &p.moveX, &p.moveY, &p.moveZ, &p.thickness};
}

void keepOverlappingFrom(const NearbyParticles& from, const Aabb& box, NearbyParticles& into, std::uint32_t begin) {
  const auto source = floatSides(from);
  const auto target = floatSides(into);
  for (std::uint32_t n = begin; n < from.count; ++n) {
    const Aabb reach{{from.minX[n], from.minY[n], from.minZ[n]}, {from.maxX[n], from.maxY[n], from.maxZ[n]}};
    if (!reach.overlaps(box)) continue;
    const std::uint32_t m = into.count++;
    into.key[m] = from.key[n];
    into.cloth[m] = from.cloth[n];
    for (std::size_t side = 0; side < source.size(); ++side) (*target[side])[m] = (*source[side])[n];
  }
}

#ifdef DRAPE_X86_64

__attribute__((target("avx512f"))) void keepOverlappingAvx512(const NearbyParticles& from, const Aabb& box,
                                                              NearbyParticles& into) {
  const BoxLanes512 lanes(box);
  const auto source = floatSides(from);
  const auto target = floatSides(into);
  std::uint32_t n = 0;
  for (; n + 16 <= from.count; n += 16) {
    const __mmask16 pass = lanes.overlapping(from, n);
    if (pass == 0) continue;
    const std::uint32_t m = into.count;
    _mm512_mask_compressstoreu_epi32(into.key.data() + m, pass, _mm512_loadu_si512(from.key.data() + n));
    _mm512_mask_compressstoreu_epi32(into.cloth.data() + m, pass, _mm512_loadu_si512(from.cloth.data() + n));
    for (std::size_t side = 0; side < source.size(); ++side) {
      _mm512_mask_compressstoreu_ps(target[side]->data() + m, pass, _mm512_loadu_ps(source[side]->data() + n));
    }
    into.count += static_cast<std::uint32_t>(__builtin_popcount(pass));
  }
  _mm256_zeroupper();
  keepOverlappingFrom(from, box, into, n);
}

#endif

}  // namespace

void keepOverlapping(const NearbyParticles& from, const Aabb& box, NearbyParticles& into) {
  into.clear();
#ifdef DRAPE_X86_64
  if (simdLevel() == SimdLevel::Avx512) {
    keepOverlappingAvx512(from, box, into);
    into.padLanes();
    return;
  }
#endif
  keepOverlappingFrom(from, box, into, 0);
  into.padLanes();
}

void NearbyParticles::padLanes() {
  constexpr float kFar = 1e30f;
  const std::uint32_t end = (count + kLanes - 1) / kLanes * kLanes;
  for (std::uint32_t n = count; n < end; ++n) {
    key[n] = cloth[n] = 0;
    minX[n] = minY[n] = minZ[n] = kFar;
    maxX[n] = maxY[n] = maxZ[n] = -kFar;
    restX[n] = restY[n] = restZ[n] = x[n] = y[n] = z[n] = moveX[n] = moveY[n] = moveZ[n] = thickness[n] = 0.0f;
  }
  lanesEnd = end;
}

void NearbyParticles::reserve(std::uint32_t capacity) {
  capacity += kLanes;
  key = AlignedArray<std::uint32_t>(capacity, Unfilled{});
  cloth = AlignedArray<std::uint32_t>(capacity, Unfilled{});
  for (AlignedArray<float>* side : {&minX, &minY, &minZ, &maxX, &maxY, &maxZ, &restX, &restY, &restZ, &x, &y, &z,
                                    &moveX, &moveY, &moveZ, &thickness}) {
    *side = AlignedArray<float>(capacity, Unfilled{});
  }
  clear();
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
