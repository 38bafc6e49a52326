#include "nearby_filter.h"

#include <algorithm>
#include <array>
#include <cmath>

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
  const Aabb reach{{p.minX[n], p.minY[n], p.minZ[n]}, {p.maxX[n], p.maxY[n], p.maxZ[n]}};
  if (!reach.overlaps(q.box)) return false;
  if (p.cloth[n] == q.cloth) {
    for (const Vec3& corner : q.rest) {
      const float dx = corner.x - p.restX[n], dy = corner.y - p.restY[n], dz = corner.z - p.restZ[n];
      if ((dx * dx + dy * dy) + dz * dz < q.restGap2) return false;
    }
  }
  return true;
}

// The widest SIMD block.
constexpr std::uint32_t kLanes = 16;

Aabb sweepOf(const NearbyQueries& q, std::uint32_t t) {
  return {{q.sweepMinX[t], q.sweepMinY[t], q.sweepMinZ[t]}, {q.sweepMaxX[t], q.sweepMaxY[t], q.sweepMaxZ[t]}};
}

void setBox(float* minX, float* minY, float* minZ, float* maxX, float* maxY, float* maxZ, std::uint32_t t,
            const Aabb& box) {
  minX[t] = box.min.x;
  minY[t] = box.min.y;
  minZ[t] = box.min.z;
  maxX[t] = box.max.x;
  maxY[t] = box.max.y;
  maxZ[t] = box.max.z;
}

// Vector v as lane t of three sides.
void setLane(float* x, float* y, float* z, std::uint32_t t, Vec3 v) {
  x[t] = v.x;
  y[t] = v.y;
  z[t] = v.z;
}

// How much the bound below the distance to a triangle (a corner at a, the ball round its corners of
// that radius) may be off by rounding: its coordinates' rounding (a relative 6e-8 of the largest)
// over the few operations of the bound and of the exact distance, ten times over and more.
float toleranceOf(Vec3 a, float radius) {
  return 1e-5f * ((((1.0f + std::fabs(a.x)) + std::fabs(a.y)) + std::fabs(a.z)) + radius);
}

// The widest of three squared distances, as std::max({a, b, c}) takes it (the first of equals).
float widest(float a, float b, float c) { return std::max({a, b, c}); }

// Triangle t's lane.
void prepareQuery(const CornerArrays& corners, const GroupCorners& group, std::uint32_t t, NearbyQueries& into) {
  const std::uint32_t key[3] = {group.first + group.corner[0][t], group.first + group.corner[1][t],
                                group.first + group.corner[2][t]};
  const Vec3 a = corners.position[key[0]], b = corners.position[key[1]], c = corners.position[key[2]];
  const Vec3 m0 = corners.move[key[0]], m1 = corners.move[key[1]], m2 = corners.move[key[2]];
  const auto sweepOfCorner = [&](std::uint32_t k) {
    const Vec3 x = corners.position[k];
    return boxOf(x, x + corners.move[k], corners.slack[k]);
  };
  const Aabb sweep = unionOf(unionOf(sweepOfCorner(key[0]), sweepOfCorner(key[1])), sweepOfCorner(key[2]));
  setBox(into.sweepMinX, into.sweepMinY, into.sweepMinZ, into.sweepMaxX, into.sweepMaxY, into.sweepMaxZ, t, sweep);
  into.sweeps = unionOf(into.sweeps, sweep);
  setBox(into.cornerMinX, into.cornerMinY, into.cornerMinZ, into.cornerMaxX, into.cornerMaxY, into.cornerMaxZ, t,
         unionOf(boxOf(a, b, 0.0f), boxOf(c, c, 0.0f)));
  for (int corner = 0; corner < 3; ++corner) {
    setLane(into.restX[corner], into.restY[corner], into.restZ[corner], t, corners.rest[key[corner]]);
  }
  const Vec3 move = (m0 + m1 + m2) * (1.0f / 3.0f);
  setLane(into.moveX, into.moveY, into.moveZ, t, move);
  into.spread[t] = std::sqrt(widest(lengthSquared(m0 - move), lengthSquared(m1 - move), lengthSquared(m2 - move)));
  const Vec3 centre = (a + b + c) * (1.0f / 3.0f);
  setLane(into.centreX, into.centreY, into.centreZ, t, centre);
  const float radius =
      std::sqrt(widest(lengthSquared(a - centre), lengthSquared(b - centre), lengthSquared(c - centre)));
  into.radius[t] = radius * 1.0001f + 1e-6f;
  const Vec3 x[3] = {a, b, c};
  const Vec3 normal = normalize(cross(b - a, c - a));
  for (int corner = 0; corner < 3; ++corner) {
    setLane(into.cornerX[corner], into.cornerY[corner], into.cornerZ[corner], t, x[corner]);
    setLane(into.edgeX[corner], into.edgeY[corner], into.edgeZ[corner], t,
            normalize(cross(x[(corner + 1) % 3] - x[corner], normal)));
  }
  setLane(into.normalX, into.normalY, into.normalZ, t, normal);
  into.tolerance[t] = toleranceOf(a, radius);
}

// Whether pair (nearby particle n, group triangle t) lies within reach (keepWithinReach).
bool isWithinReach(const NearbyParticles& p, const NearbyQueries& q, std::uint32_t n, std::uint32_t t) {
  const Vec3 x{p.x[n], p.y[n], p.z[n]};
  const Vec3 rel = Vec3{p.moveX[n], p.moveY[n], p.moveZ[n]} - Vec3{q.moveX[t], q.moveY[t], q.moveZ[t]};
  const float travel = length(rel);
  const float thickness = p.thickness[n] > q.thickness ? p.thickness[n] : q.thickness;
  const float within = thickness + q.spread[t] + q.slackOfTravel * travel + q.slackOfThickness * thickness;
  // The path's box, grown by the reach, meets the corners' box (min and max in this order, so that
  // ties and signed zeros go as the SIMD levels take them)...
  const Vec3 to = x + rel;
  const Aabb path{{to.x < x.x ? to.x : x.x, to.y < x.y ? to.y : x.y, to.z < x.z ? to.z : x.z},
                  {x.x < to.x ? to.x : x.x, x.y < to.y ? to.y : x.y, x.z < to.z ? to.z : x.z}};
  const Aabb grown{path.min - Vec3{within, within, within}, path.max + Vec3{within, within, within}};
  const Aabb corners{{q.cornerMinX[t], q.cornerMinY[t], q.cornerMinZ[t]},
                     {q.cornerMaxX[t], q.cornerMaxY[t], q.cornerMaxZ[t]}};
  if (!grown.overlaps(corners)) return false;
  // ... and the start lies within the reach and the path of the ball round the corners...
  const float ballReach = (q.radius[t] + within) + travel;
  if (!(lengthSquared(x - Vec3{q.centreX[t], q.centreY[t], q.centreZ[t]}) <= ballReach * ballReach)) return false;
  // ... and of the plane, and by the edges' planes.
  const Vec3 normal{q.normalX[t], q.normalY[t], q.normalZ[t]};
  const float height = dot(x - Vec3{q.cornerX[0][t], q.cornerY[0][t], q.cornerZ[0][t]}, normal);
  if (std::fabs(height) > within + std::fabs(dot(rel, normal))) return false;
  float outside = 0.0f;  // how far the foot lies beyond the farthest edge's line
  for (int e = 0; e < 3; ++e) {
    const float d = dot(x - Vec3{q.cornerX[e][t], q.cornerY[e][t], q.cornerZ[e][t]},
                        Vec3{q.edgeX[e][t], q.edgeY[e][t], q.edgeZ[e][t]});
    outside = d > outside ? d : outside;
  }
  const float bound = (within + travel) * 1.0001f + q.tolerance[t];
  return !(height * height + outside * outside > bound * bound);
}

// The pairs from `begin` on within reach, one at a time, written back in place after the `kept`
// before them; returns how many are kept in all.
std::uint32_t keepWithinReachFrom(const NearbyParticles& p, const NearbyQueries& q, NearbyPairs& pairs,
                                  std::uint32_t begin, std::uint32_t kept) {
  for (std::uint32_t i = begin; i < pairs.count; ++i) {
    if (!isWithinReach(p, q, pairs.place[i], pairs.triangle[i])) continue;
    pairs.place[kept] = pairs.place[i];
    pairs.triangle[kept++] = pairs.triangle[i];
  }
  return kept;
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

__attribute__((target("avx512f"))) std::uint32_t filterNearbyAvx512(const NearbyParticles& p, const NearbyQueries& q,
                                                                    std::uint32_t t, std::uint32_t* out) {
  const BoxLanes512 box(sweepOf(q, t));
  const __m512 gap2 = _mm512_set1_ps(q.restGap2);
  const __m512i cloth = _mm512_set1_epi32(static_cast<int>(q.cloth));
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  std::uint32_t found = 0, n = 0;
  for (; n + 16 <= p.lanesEnd; n += 16) {
    __mmask16 pass = box.overlapping(p, n);
    const __m512 rx = _mm512_loadu_ps(p.restX.data() + n), ry = _mm512_loadu_ps(p.restY.data() + n),
                 rz = _mm512_loadu_ps(p.restZ.data() + n);
    __mmask16 near = 0;
    for (int corner = 0; corner < 3; ++corner) {
      const __m512 dx = _mm512_sub_ps(_mm512_set1_ps(q.restX[corner][t]), rx),
                   dy = _mm512_sub_ps(_mm512_set1_ps(q.restY[corner][t]), ry),
                   dz = _mm512_sub_ps(_mm512_set1_ps(q.restZ[corner][t]), rz);
      const __m512 d2 =
          _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
      near |= _mm512_cmp_ps_mask(d2, gap2, _CMP_LT_OQ);
    }
    const __mmask16 same = _mm512_cmpeq_epi32_mask(_mm512_loadu_si512(p.cloth.data() + n), cloth);
    pass &= static_cast<__mmask16>(~(same & near));
    const __m512i places = _mm512_add_epi32(lanes, _mm512_set1_epi32(static_cast<int>(n)));
    _mm512_storeu_si512(out + found, _mm512_maskz_compress_epi32(pass, places));
    found += static_cast<std::uint32_t>(__builtin_popcount(pass));
  }
  // Clean upper halves before the portable tail and the SSE code after: without it GCC may jump to
  // the tail with them dirty, and every SSE instruction after pays for the merge (the aerodynamics of a
  // curtain ran 3 times slower).
  _mm256_zeroupper();
  return n < p.count ? filterFrom(p, q.query(t), n, out, found) : found;  // (padded lists have no tail)
}

__attribute__((target("avx2"))) std::uint32_t filterNearbyAvx2(const NearbyParticles& p, const NearbyQueries& q,
                                                               std::uint32_t t, std::uint32_t* out) {
  const __m256 loX = _mm256_set1_ps(q.sweepMinX[t]), loY = _mm256_set1_ps(q.sweepMinY[t]),
               loZ = _mm256_set1_ps(q.sweepMinZ[t]);
  const __m256 hiX = _mm256_set1_ps(q.sweepMaxX[t]), hiY = _mm256_set1_ps(q.sweepMaxY[t]),
               hiZ = _mm256_set1_ps(q.sweepMaxZ[t]);
  const __m256 gap2 = _mm256_set1_ps(q.restGap2);
  const __m256i cloth = _mm256_set1_epi32(static_cast<int>(q.cloth));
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
    for (int corner = 0; corner < 3; ++corner) {
      const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(q.restX[corner][t]), rx),
                   dy = _mm256_sub_ps(_mm256_set1_ps(q.restY[corner][t]), ry),
                   dz = _mm256_sub_ps(_mm256_set1_ps(q.restZ[corner][t]), rz);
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
  // Clean upper halves before the portable tail and the SSE code after: without it GCC may jump to
  // the tail with them dirty, and every SSE instruction after pays for the merge (the aerodynamics of a
  // curtain ran 3 times slower).
  _mm256_zeroupper();
  return n < p.count ? filterFrom(p, q.query(t), n, out, found) : found;  // (padded lists have no tail)
}

// prepareQuery for 16 triangles at once, lane t for triangle t: the same operations in the same
// order (std::min(a, b) is _mm512_min_ps(b, a), std::max(a, b) _mm512_max_ps(b, a), std::max({a, b, c})
// max(c, max(b, a))), so the same bits. Lanes from count on hold the first triangle's again.
struct CornerLanes512 {
  __m512 x, y, z;
};

__attribute__((target("avx512f"))) CornerLanes512 gatherVec3(const Vec3* base, __m512i keys) {
  const __m512i at = _mm512_mullo_epi32(keys, _mm512_set1_epi32(3));
  const auto* floats = reinterpret_cast<const float*>(base);
  return {_mm512_i32gather_ps(at, floats, 4),
          _mm512_i32gather_ps(_mm512_add_epi32(at, _mm512_set1_epi32(1)), floats, 4),
          _mm512_i32gather_ps(_mm512_add_epi32(at, _mm512_set1_epi32(2)), floats, 4)};
}

__attribute__((target("avx512f"))) __m512 squaredLength512(__m512 x, __m512 y, __m512 z) {
  return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(x, x), _mm512_mul_ps(y, y)), _mm512_mul_ps(z, z));
}

__attribute__((target("avx512f"))) CornerLanes512 difference512(const CornerLanes512& a, const CornerLanes512& b) {
  return {_mm512_sub_ps(a.x, b.x), _mm512_sub_ps(a.y, b.y), _mm512_sub_ps(a.z, b.z)};
}

// cross(a, b), as Vec3's.
__attribute__((target("avx512f"))) CornerLanes512 cross512(const CornerLanes512& a, const CornerLanes512& b) {
  return {_mm512_sub_ps(_mm512_mul_ps(a.y, b.z), _mm512_mul_ps(a.z, b.y)),
          _mm512_sub_ps(_mm512_mul_ps(a.z, b.x), _mm512_mul_ps(a.x, b.z)),
          _mm512_sub_ps(_mm512_mul_ps(a.x, b.y), _mm512_mul_ps(a.y, b.x))};
}

// normalize(a): a / length(a), the zero vector where the length is not above 0.
__attribute__((target("avx512f"))) CornerLanes512 unit512(const CornerLanes512& a) {
  const __m512 length = _mm512_sqrt_ps(squaredLength512(a.x, a.y, a.z));
  const __mmask16 some = _mm512_cmp_ps_mask(length, _mm512_setzero_ps(), _CMP_GT_OQ);
  return {_mm512_maskz_div_ps(some, a.x, length), _mm512_maskz_div_ps(some, a.y, length),
          _mm512_maskz_div_ps(some, a.z, length)};
}

// std::max({a, b, c}), and std::min(std::min(a, b), c).
__attribute__((target("avx512f"))) __m512 widest512(__m512 a, __m512 b, __m512 c) {
  return _mm512_max_ps(c, _mm512_max_ps(b, a));
}

__attribute__((target("avx512f"))) __m512 lowest512(__m512 a, __m512 b, __m512 c) {
  return _mm512_min_ps(c, _mm512_min_ps(b, a));
}

// The corners' box: unionOf(boxOf(a, b, 0), boxOf(c, c, 0)).
__attribute__((target("avx512f"))) __m512 cornerLow512(__m512 a, __m512 b, __m512 c) {
  const __m512 zero = _mm512_setzero_ps();
  return _mm512_min_ps(_mm512_sub_ps(_mm512_min_ps(c, c), zero), _mm512_sub_ps(_mm512_min_ps(b, a), zero));
}

__attribute__((target("avx512f"))) __m512 cornerHigh512(__m512 a, __m512 b, __m512 c) {
  const __m512 zero = _mm512_setzero_ps();
  return _mm512_max_ps(_mm512_add_ps(_mm512_max_ps(c, c), zero), _mm512_add_ps(_mm512_max_ps(b, a), zero));
}

// (a + b + c) / 3, as Vec3's (a + b + c) * (1.0f / 3.0f).
__attribute__((target("avx512f"))) __m512 mean512(__m512 a, __m512 b, __m512 c) {
  return _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(a, b), c), _mm512_set1_ps(1.0f / 3.0f));
}

// The largest of the three corners' squared distances from (cx, cy, cz).
__attribute__((target("avx512f"))) __m512 farthest512(const CornerLanes512* v, __m512 cx, __m512 cy, __m512 cz) {
  __m512 d[3];
  for (int corner = 0; corner < 3; ++corner) {
    d[corner] = squaredLength512(_mm512_sub_ps(v[corner].x, cx), _mm512_sub_ps(v[corner].y, cy),
                                 _mm512_sub_ps(v[corner].z, cz));
  }
  return widest512(d[0], d[1], d[2]);
}

// f of each axis of three vectors' lanes (f(a.x, b.x, c.x), ...).
template <__m512 (*f)(__m512, __m512, __m512)>
__attribute__((target("avx512f"))) CornerLanes512 eachAxis512(const CornerLanes512* v) {
  return {f(v[0].x, v[1].x, v[2].x), f(v[0].y, v[1].y, v[2].y), f(v[0].z, v[1].z, v[2].z)};
}

// Vectors v as the lanes of three sides.
__attribute__((target("avx512f"))) void store512(float* x, float* y, float* z, const CornerLanes512& v) {
  _mm512_store_ps(x, v.x);
  _mm512_store_ps(y, v.y);
  _mm512_store_ps(z, v.z);
}

__attribute__((target("avx512f"))) void prepareQueriesAvx512(const CornerArrays& corners, const GroupCorners& group,
                                                             std::uint32_t count, NearbyQueries& into) {
  into.count = count;
  // (Lanes from count on take the group's first key: another cloth's triangles may follow.)
  const __mmask16 valid = count >= kLanes ? __mmask16{0xffff} : static_cast<__mmask16>((1u << count) - 1u);
  const __m512i first = _mm512_set1_epi32(static_cast<int>(group.first));
  CornerLanes512 x[3], m[3], sweepLo[3], sweepHi[3];
  for (int corner = 0; corner < 3; ++corner) {
    const __m512i key = _mm512_add_epi32(first, _mm512_maskz_loadu_epi32(valid, group.corner[corner]));
    x[corner] = gatherVec3(corners.position, key);
    m[corner] = gatherVec3(corners.move, key);
    store512(into.restX[corner], into.restY[corner], into.restZ[corner], gatherVec3(corners.rest, key));
    const __m512 slack = _mm512_i32gather_ps(key, corners.slack, 4);
    const __m512 toX = _mm512_add_ps(x[corner].x, m[corner].x), toY = _mm512_add_ps(x[corner].y, m[corner].y),
                 toZ = _mm512_add_ps(x[corner].z, m[corner].z);
    sweepLo[corner] = {_mm512_sub_ps(_mm512_min_ps(toX, x[corner].x), slack),
                       _mm512_sub_ps(_mm512_min_ps(toY, x[corner].y), slack),
                       _mm512_sub_ps(_mm512_min_ps(toZ, x[corner].z), slack)};
    sweepHi[corner] = {_mm512_add_ps(_mm512_max_ps(toX, x[corner].x), slack),
                       _mm512_add_ps(_mm512_max_ps(toY, x[corner].y), slack),
                       _mm512_add_ps(_mm512_max_ps(toZ, x[corner].z), slack)};
  }
  store512(into.sweepMinX, into.sweepMinY, into.sweepMinZ, eachAxis512<lowest512>(sweepLo));
  store512(into.sweepMaxX, into.sweepMaxY, into.sweepMaxZ, eachAxis512<widest512>(sweepHi));
  store512(into.cornerMinX, into.cornerMinY, into.cornerMinZ, eachAxis512<cornerLow512>(x));
  store512(into.cornerMaxX, into.cornerMaxY, into.cornerMaxZ, eachAxis512<cornerHigh512>(x));
  const CornerLanes512 move = eachAxis512<mean512>(m);
  store512(into.moveX, into.moveY, into.moveZ, move);
  _mm512_store_ps(into.spread, _mm512_sqrt_ps(farthest512(m, move.x, move.y, move.z)));
  const CornerLanes512 centre = eachAxis512<mean512>(x);
  store512(into.centreX, into.centreY, into.centreZ, centre);
  const __m512 radius = _mm512_sqrt_ps(farthest512(x, centre.x, centre.y, centre.z));
  _mm512_store_ps(into.radius, _mm512_add_ps(_mm512_mul_ps(radius, _mm512_set1_ps(1.0001f)), _mm512_set1_ps(1e-6f)));
  const CornerLanes512 normal = unit512(cross512(difference512(x[1], x[0]), difference512(x[2], x[0])));
  store512(into.normalX, into.normalY, into.normalZ, normal);
  for (int corner = 0; corner < 3; ++corner) {
    store512(into.cornerX[corner], into.cornerY[corner], into.cornerZ[corner], x[corner]);
    store512(into.edgeX[corner], into.edgeY[corner], into.edgeZ[corner],
             unit512(cross512(difference512(x[(corner + 1) % 3], x[corner]), normal)));
  }
  const __m512 sum = _mm512_add_ps(
      _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(_mm512_set1_ps(1.0f), _mm512_abs_ps(x[0].x)), _mm512_abs_ps(x[0].y)),
                    _mm512_abs_ps(x[0].z)),
      radius);
  _mm512_store_ps(into.tolerance, _mm512_mul_ps(_mm512_set1_ps(1e-5f), sum));
  _mm256_zeroupper();
  // The union of the sweeps in the triangles' order, as prepareQueriesScalar takes it.
  into.sweeps = kEmptyBox;
  for (std::uint32_t t = 0; t < count; ++t) into.sweeps = unionOf(into.sweeps, sweepOf(into, t));
}

// Each pair's triangle's value of one of the group's sides.
__attribute__((target("avx512f"))) __m512 laneOf(const float* side, __m512i t) {
  return _mm512_permutexvar_ps(t, _mm512_load_ps(side));
}

// Each pair's particle's value of one of the nearby list's sides (0 past the valid lanes).
__attribute__((target("avx512f"))) __m512 gatherOf(const AlignedArray<float>& side, __mmask16 valid, __m512i n) {
  return _mm512_mask_i32gather_ps(_mm512_setzero_ps(), valid, n, side.data(), 4);
}

// dot(a, b), as Vec3's.
__attribute__((target("avx512f"))) __m512 dot512(__m512 ax, __m512 ay, __m512 az, __m512 bx, __m512 by, __m512 bz) {
  return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ax, bx), _mm512_mul_ps(ay, by)), _mm512_mul_ps(az, bz));
}

// isWithinReach for 16 pairs from i on (lanes past the count kept out), in its order of operations;
// the pairs kept are written back in place, in order.
__attribute__((target("avx512f"))) void keepWithinReachAvx512(const NearbyParticles& p, const NearbyQueries& q,
                                                              NearbyPairs& pairs) {
  std::uint32_t kept = 0;
  for (std::uint32_t i = 0; i < pairs.count; i += kLanes) {
    const std::uint32_t left = pairs.count - i;
    const __mmask16 valid = left >= kLanes ? __mmask16{0xffff} : static_cast<__mmask16>((1u << left) - 1u);
    const __m512i n = _mm512_maskz_loadu_epi32(valid, pairs.place.data() + i);
    const __m512i t = _mm512_maskz_loadu_epi32(valid, pairs.triangle.data() + i);
    const __m512 zero = _mm512_setzero_ps();
    const __m512 x = gatherOf(p.x, valid, n), y = gatherOf(p.y, valid, n), z = gatherOf(p.z, valid, n);
    const __m512 rx = _mm512_sub_ps(gatherOf(p.moveX, valid, n), laneOf(q.moveX, t)),
                 ry = _mm512_sub_ps(gatherOf(p.moveY, valid, n), laneOf(q.moveY, t)),
                 rz = _mm512_sub_ps(gatherOf(p.moveZ, valid, n), laneOf(q.moveZ, t));
    const __m512 travel = _mm512_sqrt_ps(squaredLength512(rx, ry, rz));
    const __m512 mine = gatherOf(p.thickness, valid, n), theirs = _mm512_set1_ps(q.thickness);
    const __m512 thickness = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(mine, theirs, _CMP_GT_OQ), theirs, mine);
    const __m512 within = _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(thickness, laneOf(q.spread, t)),
                                                      _mm512_mul_ps(_mm512_set1_ps(q.slackOfTravel), travel)),
                                        _mm512_mul_ps(_mm512_set1_ps(q.slackOfThickness), thickness));
    const __m512 tx = _mm512_add_ps(x, rx), ty = _mm512_add_ps(y, ry), tz = _mm512_add_ps(z, rz);
    // (to < x ? to : x) and (x < to ? to : x), as isWithinReach.
    const __m512 loX = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(tx, x, _CMP_LT_OQ), x, tx),
                 loY = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(ty, y, _CMP_LT_OQ), y, ty),
                 loZ = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(tz, z, _CMP_LT_OQ), z, tz);
    const __m512 hiX = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(x, tx, _CMP_LT_OQ), x, tx),
                 hiY = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(y, ty, _CMP_LT_OQ), y, ty),
                 hiZ = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(z, tz, _CMP_LT_OQ), z, tz);
    __mmask16 keep = valid;
    keep &= _mm512_cmp_ps_mask(_mm512_sub_ps(loX, within), laneOf(q.cornerMaxX, t), _CMP_LE_OQ);
    keep &= _mm512_cmp_ps_mask(laneOf(q.cornerMinX, t), _mm512_add_ps(hiX, within), _CMP_LE_OQ);
    keep &= _mm512_cmp_ps_mask(_mm512_sub_ps(loY, within), laneOf(q.cornerMaxY, t), _CMP_LE_OQ);
    keep &= _mm512_cmp_ps_mask(laneOf(q.cornerMinY, t), _mm512_add_ps(hiY, within), _CMP_LE_OQ);
    keep &= _mm512_cmp_ps_mask(_mm512_sub_ps(loZ, within), laneOf(q.cornerMaxZ, t), _CMP_LE_OQ);
    keep &= _mm512_cmp_ps_mask(laneOf(q.cornerMinZ, t), _mm512_add_ps(hiZ, within), _CMP_LE_OQ);
    const __m512 cx = _mm512_sub_ps(x, laneOf(q.centreX, t)), cy = _mm512_sub_ps(y, laneOf(q.centreY, t)),
                 cz = _mm512_sub_ps(z, laneOf(q.centreZ, t));
    const __m512 ballReach = _mm512_add_ps(_mm512_add_ps(laneOf(q.radius, t), within), travel);
    keep &= _mm512_cmp_ps_mask(squaredLength512(cx, cy, cz), _mm512_mul_ps(ballReach, ballReach), _CMP_LE_OQ);
    const __m512 nx = laneOf(q.normalX, t), ny = laneOf(q.normalY, t), nz = laneOf(q.normalZ, t);
    const __m512 height = dot512(_mm512_sub_ps(x, laneOf(q.cornerX[0], t)), _mm512_sub_ps(y, laneOf(q.cornerY[0], t)),
                                 _mm512_sub_ps(z, laneOf(q.cornerZ[0], t)), nx, ny, nz);
    keep &= _mm512_cmp_ps_mask(_mm512_abs_ps(height),
                               _mm512_add_ps(within, _mm512_abs_ps(dot512(rx, ry, rz, nx, ny, nz))), _CMP_NGT_UQ);
    __m512 outside = zero;
    for (int e = 0; e < 3; ++e) {
      const __m512 d = dot512(_mm512_sub_ps(x, laneOf(q.cornerX[e], t)), _mm512_sub_ps(y, laneOf(q.cornerY[e], t)),
                              _mm512_sub_ps(z, laneOf(q.cornerZ[e], t)), laneOf(q.edgeX[e], t), laneOf(q.edgeY[e], t),
                              laneOf(q.edgeZ[e], t));
      outside = _mm512_max_ps(d, outside);
    }
    const __m512 bound =
        _mm512_add_ps(_mm512_mul_ps(_mm512_add_ps(within, travel), _mm512_set1_ps(1.0001f)), laneOf(q.tolerance, t));
    keep &= _mm512_cmp_ps_mask(_mm512_add_ps(_mm512_mul_ps(height, height), _mm512_mul_ps(outside, outside)),
                               _mm512_mul_ps(bound, bound), _CMP_NGT_UQ);
    // (In place: the kept of this block go at or before it, and it is read.)
    _mm512_storeu_si512(pairs.place.data() + kept, _mm512_maskz_compress_epi32(keep, n));
    _mm512_storeu_si512(pairs.triangle.data() + kept, _mm512_maskz_compress_epi32(keep, t));
    kept += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
  pairs.count = kept;
  _mm256_zeroupper();
}

// The same in 8 lanes (a group's sides taken by the pairs' triangles with two permutes, the
// particles' gathered); the last few pairs one at a time.
__attribute__((target("avx2"))) __m256 laneOf256(const float* side, __m256i t) {
  const __m256 low = _mm256_permutevar8x32_ps(_mm256_load_ps(side), t);
  const __m256 high = _mm256_permutevar8x32_ps(_mm256_load_ps(side + 8), t);
  return _mm256_blendv_ps(low, high, _mm256_castsi256_ps(_mm256_cmpgt_epi32(t, _mm256_set1_epi32(7))));
}

__attribute__((target("avx2"))) __m256 gatherOf256(const AlignedArray<float>& side, __m256i n) {
  return _mm256_i32gather_ps(side.data(), n, 4);
}

__attribute__((target("avx2"))) __m256 dot256(__m256 ax, __m256 ay, __m256 az, __m256 bx, __m256 by, __m256 bz) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ax, bx), _mm256_mul_ps(ay, by)), _mm256_mul_ps(az, bz));
}

__attribute__((target("avx2"))) __m256 abs256(__m256 a) {
  return _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)));
}

__attribute__((target("avx2"))) void keepWithinReachAvx2(const NearbyParticles& p, const NearbyQueries& q,
                                                         NearbyPairs& pairs) {
  std::uint32_t kept = 0, i = 0;
  for (; i + 8 <= pairs.count; i += 8) {
    const __m256i n = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pairs.place.data() + i));
    const __m256i t = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pairs.triangle.data() + i));
    const __m256 x = gatherOf256(p.x, n), y = gatherOf256(p.y, n), z = gatherOf256(p.z, n);
    const __m256 rx = _mm256_sub_ps(gatherOf256(p.moveX, n), laneOf256(q.moveX, t)),
                 ry = _mm256_sub_ps(gatherOf256(p.moveY, n), laneOf256(q.moveY, t)),
                 rz = _mm256_sub_ps(gatherOf256(p.moveZ, n), laneOf256(q.moveZ, t));
    const __m256 travel = _mm256_sqrt_ps(dot256(rx, ry, rz, rx, ry, rz));
    const __m256 mine = gatherOf256(p.thickness, n), theirs = _mm256_set1_ps(q.thickness);
    const __m256 thickness = _mm256_blendv_ps(theirs, mine, _mm256_cmp_ps(mine, theirs, _CMP_GT_OQ));
    const __m256 within = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(thickness, laneOf256(q.spread, t)),
                                                      _mm256_mul_ps(_mm256_set1_ps(q.slackOfTravel), travel)),
                                        _mm256_mul_ps(_mm256_set1_ps(q.slackOfThickness), thickness));
    const __m256 tx = _mm256_add_ps(x, rx), ty = _mm256_add_ps(y, ry), tz = _mm256_add_ps(z, rz);
    const __m256 loX = _mm256_blendv_ps(x, tx, _mm256_cmp_ps(tx, x, _CMP_LT_OQ)),
                 loY = _mm256_blendv_ps(y, ty, _mm256_cmp_ps(ty, y, _CMP_LT_OQ)),
                 loZ = _mm256_blendv_ps(z, tz, _mm256_cmp_ps(tz, z, _CMP_LT_OQ));
    const __m256 hiX = _mm256_blendv_ps(x, tx, _mm256_cmp_ps(x, tx, _CMP_LT_OQ)),
                 hiY = _mm256_blendv_ps(y, ty, _mm256_cmp_ps(y, ty, _CMP_LT_OQ)),
                 hiZ = _mm256_blendv_ps(z, tz, _mm256_cmp_ps(z, tz, _CMP_LT_OQ));
    __m256 keep = _mm256_cmp_ps(_mm256_sub_ps(loX, within), laneOf256(q.cornerMaxX, t), _CMP_LE_OQ);
    keep = _mm256_and_ps(keep, _mm256_cmp_ps(laneOf256(q.cornerMinX, t), _mm256_add_ps(hiX, within), _CMP_LE_OQ));
    keep = _mm256_and_ps(keep, _mm256_cmp_ps(_mm256_sub_ps(loY, within), laneOf256(q.cornerMaxY, t), _CMP_LE_OQ));
    keep = _mm256_and_ps(keep, _mm256_cmp_ps(laneOf256(q.cornerMinY, t), _mm256_add_ps(hiY, within), _CMP_LE_OQ));
    keep = _mm256_and_ps(keep, _mm256_cmp_ps(_mm256_sub_ps(loZ, within), laneOf256(q.cornerMaxZ, t), _CMP_LE_OQ));
    keep = _mm256_and_ps(keep, _mm256_cmp_ps(laneOf256(q.cornerMinZ, t), _mm256_add_ps(hiZ, within), _CMP_LE_OQ));
    const __m256 cx = _mm256_sub_ps(x, laneOf256(q.centreX, t)), cy = _mm256_sub_ps(y, laneOf256(q.centreY, t)),
                 cz = _mm256_sub_ps(z, laneOf256(q.centreZ, t));
    const __m256 ballReach = _mm256_add_ps(_mm256_add_ps(laneOf256(q.radius, t), within), travel);
    keep = _mm256_and_ps(
        keep, _mm256_cmp_ps(dot256(cx, cy, cz, cx, cy, cz), _mm256_mul_ps(ballReach, ballReach), _CMP_LE_OQ));
    const __m256 nx = laneOf256(q.normalX, t), ny = laneOf256(q.normalY, t), nz = laneOf256(q.normalZ, t);
    const __m256 height =
        dot256(_mm256_sub_ps(x, laneOf256(q.cornerX[0], t)), _mm256_sub_ps(y, laneOf256(q.cornerY[0], t)),
               _mm256_sub_ps(z, laneOf256(q.cornerZ[0], t)), nx, ny, nz);
    keep = _mm256_and_ps(
        keep,
        _mm256_cmp_ps(abs256(height), _mm256_add_ps(within, abs256(dot256(rx, ry, rz, nx, ny, nz))), _CMP_NGT_UQ));
    __m256 outside = _mm256_setzero_ps();
    for (int e = 0; e < 3; ++e) {
      const __m256 d =
          dot256(_mm256_sub_ps(x, laneOf256(q.cornerX[e], t)), _mm256_sub_ps(y, laneOf256(q.cornerY[e], t)),
                 _mm256_sub_ps(z, laneOf256(q.cornerZ[e], t)), laneOf256(q.edgeX[e], t), laneOf256(q.edgeY[e], t),
                 laneOf256(q.edgeZ[e], t));
      outside = _mm256_max_ps(d, outside);
    }
    const __m256 bound =
        _mm256_add_ps(_mm256_mul_ps(_mm256_add_ps(within, travel), _mm256_set1_ps(1.0001f)), laneOf256(q.tolerance, t));
    keep =
        _mm256_and_ps(keep, _mm256_cmp_ps(_mm256_add_ps(_mm256_mul_ps(height, height), _mm256_mul_ps(outside, outside)),
                                          _mm256_mul_ps(bound, bound), _CMP_NGT_UQ));
    // (In place: a kept pair goes at or before its own place, after those of this block before it.)
    for (auto bits = static_cast<unsigned>(_mm256_movemask_ps(keep)); bits != 0; bits &= bits - 1) {
      const std::uint32_t from = i + static_cast<std::uint32_t>(__builtin_ctz(bits));
      pairs.place[kept] = pairs.place[from];
      pairs.triangle[kept++] = pairs.triangle[from];
    }
  }
  _mm256_zeroupper();
  pairs.count = keepWithinReachFrom(p, q, pairs, i, kept);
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
  for (; n + 16 <= from.lanesEnd; n += 16) {  // (padded lanes overlap no box)
    const __mmask16 pass = lanes.overlapping(from, n);
    if (pass == 0) continue;
    const std::uint32_t m = into.count;
    _mm512_storeu_si512(into.key.data() + m,
                        _mm512_maskz_compress_epi32(pass, _mm512_loadu_si512(from.key.data() + n)));
    _mm512_storeu_si512(into.cloth.data() + m,
                        _mm512_maskz_compress_epi32(pass, _mm512_loadu_si512(from.cloth.data() + n)));
    for (std::size_t side = 0; side < source.size(); ++side) {
      _mm512_storeu_ps(target[side]->data() + m,
                       _mm512_maskz_compress_ps(pass, _mm512_loadu_ps(source[side]->data() + n)));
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
  // An empty box overlaps none: the padded lanes' other sides are never kept, whatever they hold.
  constexpr float kFar = 1e30f;
  const std::uint32_t end = (count + kLanes - 1) / kLanes * kLanes;
  for (std::uint32_t n = count; n < end; ++n) {
    minX[n] = minY[n] = minZ[n] = kFar;
    maxX[n] = maxY[n] = maxZ[n] = -kFar;
  }
  lanesEnd = end;
}

void NearbyPairs::reserve(std::uint32_t capacity) {
  place = AlignedArray<std::uint32_t>(capacity + kPadding, Unfilled{});
  triangle = AlignedArray<std::uint32_t>(capacity + kPadding, Unfilled{});
  count = 0;
}

void keepWithinReachScalar(const NearbyParticles& nearby, const NearbyQueries& queries, NearbyPairs& pairs) {
  pairs.count = keepWithinReachFrom(nearby, queries, pairs, 0, 0);
}

void keepWithinReach(const NearbyParticles& nearby, const NearbyQueries& queries, NearbyPairs& pairs) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      keepWithinReachAvx512(nearby, queries, pairs);
      return;
    case SimdLevel::Avx2:
      keepWithinReachAvx2(nearby, queries, pairs);
      return;
    case SimdLevel::Scalar:
      break;
  }
#endif
  keepWithinReachScalar(nearby, queries, pairs);
}

void NearbyParticles::reserve(std::uint32_t capacity) {
  capacity += kLanes;
  key = AlignedArray<std::uint32_t>(capacity);  // (zeros: the padding's lanes read only what was written)
  cloth = AlignedArray<std::uint32_t>(capacity);
  for (AlignedArray<float>* side : {&minX, &minY, &minZ, &maxX, &maxY, &maxZ, &restX, &restY, &restZ, &x, &y, &z,
                                    &moveX, &moveY, &moveZ, &thickness}) {
    *side = AlignedArray<float>(capacity);
  }
  clear();
}

std::uint32_t filterNearbyScalar(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out) {
  return filterFrom(nearby, query, 0, out, 0);
}

std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQueries& queries, std::uint32_t t,
                           std::uint32_t* out) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return filterNearbyAvx512(nearby, queries, t, out);
    case SimdLevel::Avx2:
      return filterNearbyAvx2(nearby, queries, t, out);
    case SimdLevel::Scalar:
      break;
  }
#endif
  return filterFrom(nearby, queries.query(t), 0, out, 0);
}

std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out) {
  NearbyQueries one;
  one.set(0, query);
  return filterNearby(nearby, one, 0, out);
}

NearbyQuery NearbyQueries::query(std::uint32_t t) const {
  NearbyQuery q;
  q.box = sweepOf(*this, t);
  q.cloth = cloth;
  for (int corner = 0; corner < 3; ++corner) q.rest[corner] = {restX[corner][t], restY[corner][t], restZ[corner][t]};
  q.restGap2 = restGap2;
  q.cornerBox = {{cornerMinX[t], cornerMinY[t], cornerMinZ[t]}, {cornerMaxX[t], cornerMaxY[t], cornerMaxZ[t]}};
  q.cornerMove = {moveX[t], moveY[t], moveZ[t]};
  q.spread = spread[t];
  q.thickness = thickness;
  q.slackOfTravel = slackOfTravel;
  q.slackOfThickness = slackOfThickness;
  q.centre = {centreX[t], centreY[t], centreZ[t]};
  q.radius = radius[t];
  return q;
}

void NearbyQueries::set(std::uint32_t t, const NearbyQuery& q) {
  count = std::max(count, t + 1);
  cloth = q.cloth;
  restGap2 = q.restGap2;
  thickness = q.thickness;
  slackOfTravel = q.slackOfTravel;
  slackOfThickness = q.slackOfThickness;
  setBox(sweepMinX, sweepMinY, sweepMinZ, sweepMaxX, sweepMaxY, sweepMaxZ, t, q.box);
  setBox(cornerMinX, cornerMinY, cornerMinZ, cornerMaxX, cornerMaxY, cornerMaxZ, t, q.cornerBox);
  for (int corner = 0; corner < 3; ++corner) {
    restX[corner][t] = q.rest[corner].x;
    restY[corner][t] = q.rest[corner].y;
    restZ[corner][t] = q.rest[corner].z;
  }
  moveX[t] = q.cornerMove.x;
  moveY[t] = q.cornerMove.y;
  moveZ[t] = q.cornerMove.z;
  spread[t] = q.spread;
  centreX[t] = q.centre.x;
  centreY[t] = q.centre.y;
  centreZ[t] = q.centre.z;
  radius[t] = q.radius;
  sweeps = t == 0 ? q.box : unionOf(sweeps, q.box);
}

void prepareQueriesScalar(const CornerArrays& corners, const GroupCorners& group, std::uint32_t count,
                          NearbyQueries& into) {
  into.count = count;
  into.sweeps = kEmptyBox;
  for (std::uint32_t t = 0; t < count; ++t) prepareQuery(corners, group, t, into);
}

#ifdef DRAPE_X86_64
// The scalar code built for AVX2 (VEX-encoded, between the AVX2 kernels; the compiler keeps it
// scalar, so the same operations and bits): the pile's drop at the AVX2 level 605 -> 580 ms.
__attribute__((target("avx2"))) void prepareQueriesAvx2(const CornerArrays& corners, const GroupCorners& group,
                                                        std::uint32_t count, NearbyQueries& into) {
  into.count = count;
  into.sweeps = kEmptyBox;
  for (std::uint32_t t = 0; t < count; ++t) prepareQuery(corners, group, t, into);
}
#endif

void prepareQueries(const CornerArrays& corners, const GroupCorners& group, std::uint32_t count, NearbyQueries& into) {
#ifdef DRAPE_X86_64
  if (simdLevel() == SimdLevel::Avx512) {
    prepareQueriesAvx512(corners, group, count, into);
    return;
  }
  if (simdLevel() == SimdLevel::Avx2) {
    prepareQueriesAvx2(corners, group, count, into);
    return;
  }
#endif
  prepareQueriesScalar(corners, group, count, into);
}

}  // namespace drape
