#include "distance_simd.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "drape/assert.h"
#include "drape/simd.h"
#include "link_lanes.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {
namespace {

// The ends of a link in separate position arrays.
struct SeparateEnds {
  float* x[3];
  std::uint32_t first, second;
  float wa, wb;
  float& a(int axis) const { return x[axis][first]; }
  float& b(int axis) const { return x[axis][second]; }
};

// One link law, one constraint at a time: the portable level, and what the vector kernels leave
// (LinkArrays has the formula, which every vector kernel follows operation by operation). Returns
// the largest relative violation of a constraint that can move.
// perLink: the rest lengths are restOf's, one per constraint (a mesh), instead of the batch's one.
template <LinkLaw law, bool perLink>
float projectLinksScalarWith(const LinkArrays& r, std::uint32_t begin, std::uint32_t end) {
  float maxViolation = 0.0f;
  const float batchRest = r.rest, batchRestSq = batchRest * batchRest;  // in locals: stores could alias r
  for (std::uint32_t c = begin; c < end; ++c) {
    const float rest = perLink ? r.restOf[c] : batchRest;
    const float restSq = perLink ? rest * rest : batchRestSq;
    const std::uint32_t a = r.first[c], b = r.second[c];
    const SeparateEnds ends{{r.x, r.y, r.z}, a, b, r.inverseMass[a], r.inverseMass[b]};
    lanes::projectLink<law>(r, c, rest, restSq, ends, maxViolation);
  }
  return maxViolation;
}

template <LinkLaw law>
float projectLinksScalar(const LinkArrays& r, std::uint32_t begin, std::uint32_t end) {
  return r.restOf != nullptr ? projectLinksScalarWith<law, true>(r, begin, end)
                             : projectLinksScalarWith<law, false>(r, begin, end);
}

#ifdef DRAPE_X86_64

using lanes::EndLanes;
using lanes::EndLanes8;
using lanes::LawLanes;
using lanes::LawLanes8;
using lanes::reduceMax8;

// Every kernel follows the scalar rigid kernel operation by operation (sums and products in the same
// order, no fused multiply-add), so a vector lane gives exactly the scalar result.

// ---- AVX-512 -------------------------------------------------------------------------------------

// Lane k of a strided access reads element stride * k; these tables pick or spread those elements.
alignas(64) constexpr std::int32_t kEvenElements[16] = {0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30};
alignas(64) constexpr std::int32_t kOddElements[16] = {1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31};
// Lanes of two vectors a, b interleaved a0 b0 a1 b1 ...: the first 16 elements, then the next 16.
alignas(64) constexpr std::int32_t kInterleaveLow[16] = {0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23};
alignas(64) constexpr std::int32_t kInterleaveHigh[16] = {8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31};
alignas(64) constexpr std::int32_t kEveryFourth[16] = {0, 4, 8, 12, 16, 20, 24, 28, 0, 0, 0, 0, 0, 0, 0, 0};
alignas(64) constexpr std::int32_t kLowHalves[16] = {0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23};
alignas(64) constexpr std::int32_t kSpreadByTwo[2][16] = {{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7},
                                                          {8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15}};
alignas(64) constexpr std::int32_t kSpreadByFour[4][16] = {
    {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3},
    {4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 7, 7},
    {8, 8, 8, 8, 9, 9, 9, 9, 10, 10, 10, 10, 11, 11, 11, 11},
    {12, 12, 12, 12, 13, 13, 13, 13, 14, 14, 14, 14, 15, 15, 15, 15}};

// Paired skips (kPairedSkips, bend links along a row): 16 constraints whose first ends are
// particles 0, 1, 4, 5, 8, 9, ... and whose second ends are 2, 3, 6, 7, ... of 32 consecutive floats.
// kPairFirsts and kPairSeconds pick the two ends from the two memory vectors; kPairJoin builds the
// memory vectors back from the two lane vectors (a0 a1 b0 b1 a2 a3 b2 b3 ...).
alignas(64) constexpr std::int32_t kPairFirsts[16] = {0, 1, 4, 5, 8, 9, 12, 13, 16, 17, 20, 21, 24, 25, 28, 29};
alignas(64) constexpr std::int32_t kPairSeconds[16] = {2, 3, 6, 7, 10, 11, 14, 15, 18, 19, 22, 23, 26, 27, 30, 31};
alignas(64) constexpr std::int32_t kPairJoin[2][16] = {{0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23},
                                                       {8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31}};

constexpr __mmask16 prefixMask(std::int64_t n) {
  return n >= 16 ? __mmask16{0xFFFF} : n <= 0 ? __mmask16{0} : static_cast<__mmask16>((1u << n) - 1u);
}

__attribute__((target("avx512f"), always_inline)) inline __m512i indexTable(const std::int32_t* table) {
  return _mm512_load_si512(table);
}

// Up to 16 lanes of a strided access: lane k is element Stride * k. The masks of the contiguous
// memory vectors involved are computed once per chunk and shared by every array of that end. Masked
// loads and stores touch only the elements between the first and the last lane used, so nothing
// outside a particle array is read and elements in between are left untouched.
template <int Stride>
struct StridedLanes {
  __mmask16 memory[Stride];  // which floats of each 16-float memory vector hold a lane (or lie between)
  __mmask16 lanes[Stride];   // the same, only the lanes themselves (for stores)

  __attribute__((target("avx512f"), always_inline)) inline explicit StridedLanes(std::uint32_t n) {
    const std::int64_t extent = std::int64_t{Stride} * (n - 1) + 1;
    constexpr __mmask16 pattern = Stride == 1 ? 0xFFFF : Stride == 2 ? 0x5555 : 0x1111;
    for (int q = 0; q < Stride; ++q) {
      memory[q] = prefixMask(extent - 16 * q);
      lanes[q] = static_cast<__mmask16>(pattern & memory[q]);
    }
  }

  __attribute__((target("avx512f"), always_inline)) inline __m512 load(const float* p) const {
    if constexpr (Stride == 1) {
      return _mm512_maskz_loadu_ps(memory[0], p);
    } else if constexpr (Stride == 2) {
      return _mm512_permutex2var_ps(_mm512_maskz_loadu_ps(memory[0], p), indexTable(kEvenElements),
                                    _mm512_maskz_loadu_ps(memory[1], p + 16));
    } else {
      const __m512i everyFourth = indexTable(kEveryFourth);
      const __m512 low = _mm512_permutex2var_ps(_mm512_maskz_loadu_ps(memory[0], p), everyFourth,
                                                _mm512_maskz_loadu_ps(memory[1], p + 16));
      const __m512 high = _mm512_permutex2var_ps(_mm512_maskz_loadu_ps(memory[2], p + 32), everyFourth,
                                                 _mm512_maskz_loadu_ps(memory[3], p + 48));
      return _mm512_permutex2var_ps(low, indexTable(kLowHalves), high);
    }
  }

  __attribute__((target("avx512f"), always_inline)) inline void store(float* p, __m512 v) const {
    if constexpr (Stride == 1) {
      _mm512_mask_storeu_ps(p, lanes[0], v);
    } else if constexpr (Stride == 2) {
      for (int q = 0; q < 2; ++q)
        _mm512_mask_storeu_ps(p + 16 * q, lanes[q], _mm512_permutexvar_ps(indexTable(kSpreadByTwo[q]), v));
    } else {
      for (int q = 0; q < 4; ++q)
        _mm512_mask_storeu_ps(p + 16 * q, lanes[q], _mm512_permutexvar_ps(indexTable(kSpreadByFour[q]), v));
    }
  }
};

// A strided run, 16 constraints at a time, the last chunk masked: no scalar tail is left.
template <LinkLaw law, int Stride>
__attribute__((target("avx512f"))) void projectStridedAvx512(const LinkArrays& r, const ConstraintRun& run,
                                                             __m512& largest) {
  const LawLanes<law> links(r);
  for (std::uint32_t k = 0; k < run.count; k += 16) {
    const std::uint32_t n = std::min<std::uint32_t>(16, run.count - k);
    const StridedLanes<Stride> lanes(n);
    const std::uint32_t pa = run.first + Stride * k;
    const std::uint32_t pb = run.second + Stride * k;
    EndLanes a{lanes.load(r.x + pa), lanes.load(r.y + pa), lanes.load(r.z + pa)};
    EndLanes b{lanes.load(r.x + pb), lanes.load(r.y + pb), lanes.load(r.z + pb)};
    links.project(a, b, lanes.load(r.inverseMass + pa), lanes.load(r.inverseMass + pb), prefixMask(n), run.begin + k,
                  largest);
    // The first end is stored before the second end: where the two interleave (a horizontal link's
    // ends are neighbours) the masked stores touch disjoint elements.
    lanes.store(r.x + pa, a.x);
    lanes.store(r.y + pa, a.y);
    lanes.store(r.z + pa, a.z);
    lanes.store(r.x + pb, b.x);
    lanes.store(r.y + pb, b.y);
    lanes.store(r.z + pb, b.z);
  }
}

// Two layouts in which the ends of 16 links lie in the same 32 consecutive floats, so that each
// array is loaded once (two vectors), split into first and second ends, and joined back for the
// store: half the loads and stores of the general strided kernel, with the same arithmetic, so the
// same result. `used(n)` is the mask of the 32 floats that the first n links touch: loads and stores
// cover exactly those, so nothing another stage may be writing is stored back.
//
// Neighbour pairs: stride-2 links whose second end is the first end's neighbour (links along a row,
// every other one): first ends at the even elements, second ends at the odd ones.
struct NeighbourPairs {
  static constexpr const std::int32_t* firsts = kEvenElements;
  static constexpr const std::int32_t* seconds = kOddElements;
  static constexpr const std::int32_t* joinLow = kInterleaveLow;
  static constexpr const std::int32_t* joinHigh = kInterleaveHigh;
  static constexpr std::uint32_t used(std::uint32_t n) { return n == 16 ? 0xFFFFFFFFu : (1u << (2 * n)) - 1u; }
};

// Paired skips (kPairedSkips, bend links along a row): first ends at elements 0, 1, 4, 5, ...,
// second ends two further on. Whole pairs use 4 elements each; a lone last link uses 2 of its 4.
struct PairedSkips {
  static constexpr const std::int32_t* firsts = kPairFirsts;
  static constexpr const std::int32_t* seconds = kPairSeconds;
  static constexpr const std::int32_t* joinLow = kPairJoin[0];
  static constexpr const std::int32_t* joinHigh = kPairJoin[1];
  static constexpr std::uint32_t used(std::uint32_t n) {
    const std::uint32_t pairs = n == 16 ? 0xFFFFFFFFu : (1u << (4 * (n / 2))) - 1u;
    return n % 2 == 1 ? pairs | (0x5u << (4 * (n / 2))) : pairs;
  }
};

// A run of one of those layouts, 16 links at a time.
template <LinkLaw law, class Layout>
__attribute__((target("avx512f"))) void projectInterleavedAvx512(const LinkArrays& r, const ConstraintRun& run,
                                                                 __m512& largest) {
  const LawLanes<law> links(r);
  const __m512i firsts = indexTable(Layout::firsts), seconds = indexTable(Layout::seconds);
  const __m512i low = indexTable(Layout::joinLow), high = indexTable(Layout::joinHigh);
  for (std::uint32_t k = 0; k < run.count; k += 16) {
    const std::uint32_t n = std::min<std::uint32_t>(16, run.count - k);
    const std::uint32_t used = Layout::used(n);
    const auto lowMask = static_cast<__mmask16>(used & 0xFFFFu), highMask = static_cast<__mmask16>(used >> 16);
    const std::uint32_t p = run.first + 2 * k;  // 16 links span 32 floats in both layouts
    auto split = [&](const float* base, __m512& a, __m512& b) __attribute__((target("avx512f"))) {
      const __m512 v0 = _mm512_maskz_loadu_ps(lowMask, base + p), v1 = _mm512_maskz_loadu_ps(highMask, base + p + 16);
      a = _mm512_permutex2var_ps(v0, firsts, v1);
      b = _mm512_permutex2var_ps(v0, seconds, v1);
    };
    auto join = [&](float* base, __m512 a, __m512 b) __attribute__((target("avx512f"))) {
      _mm512_mask_storeu_ps(base + p, lowMask, _mm512_permutex2var_ps(a, low, b));
      _mm512_mask_storeu_ps(base + p + 16, highMask, _mm512_permutex2var_ps(a, high, b));
    };
    EndLanes a, b;
    __m512 wa, wb;
    split(r.x, a.x, b.x);
    split(r.y, a.y, b.y);
    split(r.z, a.z, b.z);
    split(r.inverseMass, wa, wb);
    links.project(a, b, wa, wb, prefixMask(n), run.begin + k, largest);
    join(r.x, a.x, b.x);
    join(r.y, a.y, b.y);
    join(r.z, a.z, b.z);
  }
}

// Irregular constraints, 16 at a time with gathers and scatters; whole vectors only.
template <LinkLaw law>
__attribute__((target("avx512f"))) std::uint32_t projectGatheredAvx512(const LinkArrays& r, std::uint32_t begin,
                                                                       std::uint32_t end, __m512& largest) {
  const LawLanes<law> links(r);
  std::uint32_t c = begin;
  for (; c + 16 <= end; c += 16) {
    const __m512i ia = _mm512_loadu_si512(r.first + c);
    const __m512i ib = _mm512_loadu_si512(r.second + c);
    EndLanes a{_mm512_i32gather_ps(ia, r.x, 4), _mm512_i32gather_ps(ia, r.y, 4), _mm512_i32gather_ps(ia, r.z, 4)};
    EndLanes b{_mm512_i32gather_ps(ib, r.x, 4), _mm512_i32gather_ps(ib, r.y, 4), _mm512_i32gather_ps(ib, r.z, 4)};
    links.project(a, b, _mm512_i32gather_ps(ia, r.inverseMass, 4), _mm512_i32gather_ps(ib, r.inverseMass, 4), 0xFFFF, c,
                  largest);
    _mm512_i32scatter_ps(r.x, ia, a.x, 4);
    _mm512_i32scatter_ps(r.y, ia, a.y, 4);
    _mm512_i32scatter_ps(r.z, ia, a.z, 4);
    _mm512_i32scatter_ps(r.x, ib, b.x, 4);
    _mm512_i32scatter_ps(r.y, ib, b.y, 4);
    _mm512_i32scatter_ps(r.z, ib, b.z, 4);
  }
  return c;
}

// Projects what it can of a run in vectors, raising `largest`; returns the first constraint left.
template <LinkLaw law>
__attribute__((target("avx512f"))) std::uint32_t projectRunAvx512(const LinkArrays& r, const ConstraintRun& run,
                                                                  __m512& largest) {
  if (run.stride == 0) return projectGatheredAvx512<law>(r, run.begin, run.begin + run.count, largest);
  if (run.stride == 1) projectStridedAvx512<law, 1>(r, run, largest);
  if (run.stride == 2 && run.second == run.first + 1) projectInterleavedAvx512<law, NeighbourPairs>(r, run, largest);
  if (run.stride == 2 && run.second != run.first + 1) projectStridedAvx512<law, 2>(r, run, largest);
  if (run.stride == 4) projectStridedAvx512<law, 4>(r, run, largest);
  if (run.stride == kPairedSkips) projectInterleavedAvx512<law, PairedSkips>(r, run, largest);
  return run.begin + run.count;
}

// Tethers of 16 consecutive particles, all loads and stores contiguous.
__attribute__((target("avx512f"))) std::uint32_t projectTethersAvx512(const TetherArrays& t, std::uint32_t count,
                                                                      float& overshoot) {
  const __m512 zero = _mm512_setzero_ps();
  __m512 largest = zero;
  std::uint32_t k = 0;
  for (; k + 16 <= count; k += 16) {
    const __m512 x = _mm512_loadu_ps(t.x + k), y = _mm512_loadu_ps(t.y + k), z = _mm512_loadu_ps(t.z + k);
    const __m512 dx = _mm512_sub_ps(x, _mm512_loadu_ps(t.anchorX + k));
    const __m512 dy = _mm512_sub_ps(y, _mm512_loadu_ps(t.anchorY + k));
    const __m512 dz = _mm512_sub_ps(z, _mm512_loadu_ps(t.anchorZ + k));
    const __m512 distanceSq =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
    const __m512 limit = _mm512_loadu_ps(t.length + k);
    const __mmask16 free = _mm512_cmp_ps_mask(_mm512_loadu_ps(t.inverseMass + k), zero, _CMP_NEQ_UQ);
    const __mmask16 beyond = _mm512_mask_cmp_ps_mask(free, distanceSq, _mm512_mul_ps(limit, limit), _CMP_GT_OQ);
    if (beyond == 0) continue;
    const __m512 distance = _mm512_sqrt_ps(distanceSq);
    const __m512 pull = _mm512_maskz_div_ps(beyond, _mm512_sub_ps(distance, limit), distance);
    largest = _mm512_mask_max_ps(largest, beyond, largest, pull);
    _mm512_mask_storeu_ps(t.x + k, beyond, _mm512_sub_ps(x, _mm512_mul_ps(dx, pull)));
    _mm512_mask_storeu_ps(t.y + k, beyond, _mm512_sub_ps(y, _mm512_mul_ps(dy, pull)));
    _mm512_mask_storeu_ps(t.z + k, beyond, _mm512_sub_ps(z, _mm512_mul_ps(dz, pull)));
  }
  overshoot = std::max(overshoot, _mm512_reduce_max_ps(largest));
  return k;
}

// ---- AVX2 ----------------------------------------------------------------------------------------

// Lane masks for AVX2 masked loads and stores: kPrefixLanes[n] enables lanes 0 .. n-1.
alignas(32) constexpr std::int32_t kPrefixLanes[9][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0},       {-1, 0, 0, 0, 0, 0, 0, 0},       {-1, -1, 0, 0, 0, 0, 0, 0},
    {-1, -1, -1, 0, 0, 0, 0, 0},    {-1, -1, -1, -1, 0, 0, 0, 0},    {-1, -1, -1, -1, -1, 0, 0, 0},
    {-1, -1, -1, -1, -1, -1, 0, 0}, {-1, -1, -1, -1, -1, -1, -1, 0}, {-1, -1, -1, -1, -1, -1, -1, -1}};
alignas(32) constexpr std::int32_t kEvenLanes[8] = {-1, 0, -1, 0, -1, 0, -1, 0};
alignas(32) constexpr std::int32_t kEveryFourthLane[8] = {-1, 0, 0, 0, -1, 0, 0, 0};
alignas(32) constexpr std::int32_t kElementsZeroAndFour[8] = {0, 4, 0, 4, 0, 4, 0, 4};
alignas(32) constexpr std::int32_t kSpreadByFour8[4][8] = {
    {0, 0, 0, 0, 1, 1, 1, 1}, {2, 2, 2, 2, 3, 3, 3, 3}, {4, 4, 4, 4, 5, 5, 5, 5}, {6, 6, 6, 6, 7, 7, 7, 7}};
alignas(32) constexpr std::int32_t kSpreadLow[8] = {0, 0, 1, 1, 2, 2, 3, 3};
alignas(32) constexpr std::int32_t kSpreadHigh[8] = {4, 4, 5, 5, 6, 6, 7, 7};

__attribute__((target("avx2"), always_inline)) inline __m256i tableLanes(const std::int32_t* table) {
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(table));
}

__attribute__((target("avx2"), always_inline)) inline __m256i prefixLanes(std::int64_t n) {
  return tableLanes(kPrefixLanes[std::clamp<std::int64_t>(n, 0, 8)]);
}

// Up to 8 lanes of a strided access (stride 1, 2 or 4), lane k at element Stride * k: the AVX2 form
// of StridedLanes. Masked loads and stores touch only the elements between the first and last lane.
template <int Stride>
struct StridedLanes8 {
  __m256i memory[Stride];
  __m256i lanes[Stride];

  __attribute__((target("avx2"), always_inline)) inline explicit StridedLanes8(std::uint32_t n) {
    const std::int64_t extent = std::int64_t{Stride} * (n - 1) + 1;
    for (int q = 0; q < Stride; ++q) {
      memory[q] = prefixLanes(extent - 8 * q);
      const std::int32_t* pattern = Stride == 2 ? kEvenLanes : kEveryFourthLane;
      lanes[q] = Stride == 1 ? memory[q] : _mm256_and_si256(memory[q], tableLanes(pattern));
    }
  }

  __attribute__((target("avx2"), always_inline)) inline __m256 load(const float* p) const {
    if constexpr (Stride == 1) {
      return _mm256_maskload_ps(p, memory[0]);
    } else if constexpr (Stride == 2) {
      const __m256 low = _mm256_maskload_ps(p, memory[0]), high = _mm256_maskload_ps(p + 8, memory[1]);
      // The even elements of low and high, interleaved by 128-bit half, then put in order.
      const __m256 evens = _mm256_shuffle_ps(low, high, _MM_SHUFFLE(2, 0, 2, 0));
      return _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(evens), _MM_SHUFFLE(3, 1, 2, 0)));
    } else {
      // Elements 0 and 4 of each of the four vectors become lanes 2q and 2q + 1.
      __m256 result = _mm256_setzero_ps();
      for (int q = 0; q < 4; ++q) {
        const __m256 picked =
            _mm256_permutevar8x32_ps(_mm256_maskload_ps(p + 8 * q, memory[q]), tableLanes(kElementsZeroAndFour));
        result = q == 0 ? picked : _mm256_blendv_ps(result, picked, _mm256_castsi256_ps(pairMask(q)));
      }
      return result;
    }
  }

  // Lanes 2q and 2q + 1.
  __attribute__((target("avx2"), always_inline)) static inline __m256i pairMask(int q) {
    return _mm256_andnot_si256(prefixLanes(2 * q), prefixLanes(2 * q + 2));
  }

  __attribute__((target("avx2"), always_inline)) inline void store(float* p, __m256 v) const {
    if constexpr (Stride == 1) {
      _mm256_maskstore_ps(p, lanes[0], v);
    } else if constexpr (Stride == 2) {
      _mm256_maskstore_ps(p, lanes[0], _mm256_permutevar8x32_ps(v, tableLanes(kSpreadLow)));
      _mm256_maskstore_ps(p + 8, lanes[1], _mm256_permutevar8x32_ps(v, tableLanes(kSpreadHigh)));
    } else {
      for (int q = 0; q < 4; ++q) {
        _mm256_maskstore_ps(p + 8 * q, lanes[q], _mm256_permutevar8x32_ps(v, tableLanes(kSpreadByFour8[q])));
      }
    }
  }
};

// A strided run, 8 constraints at a time, the last chunk masked.
template <LinkLaw law, int Stride>
__attribute__((target("avx2"))) void projectStridedAvx2(const LinkArrays& r, const ConstraintRun& run,
                                                        __m256& largest) {
  const LawLanes8<law> links(r);
  for (std::uint32_t k = 0; k < run.count; k += 8) {
    const std::uint32_t n = std::min<std::uint32_t>(8, run.count - k);
    const StridedLanes8<Stride> lanes(n);
    const __m256i present = prefixLanes(n);
    const std::uint32_t pa = run.first + Stride * k, pb = run.second + Stride * k;
    EndLanes8 a{lanes.load(r.x + pa), lanes.load(r.y + pa), lanes.load(r.z + pa)};
    EndLanes8 b{lanes.load(r.x + pb), lanes.load(r.y + pb), lanes.load(r.z + pb)};
    links.project(a, b, lanes.load(r.inverseMass + pa), lanes.load(r.inverseMass + pb), present, run.begin + k,
                  largest);
    // The first end is stored before the second end, as in the AVX-512 kernel.
    lanes.store(r.x + pa, a.x);
    lanes.store(r.y + pa, a.y);
    lanes.store(r.z + pa, a.z);
    lanes.store(r.x + pb, b.x);
    lanes.store(r.y + pb, b.y);
    lanes.store(r.z + pb, b.z);
  }
}

// Irregular runs, 8 constraints at a time with gathers (AVX2 has no scatter: results are written
// lane by lane); whole vectors only.
template <LinkLaw law>
__attribute__((target("avx2"))) std::uint32_t projectGatheredAvx2(const LinkArrays& r, const ConstraintRun& run,
                                                                  __m256& largest) {
  const LawLanes8<law> links(r);
  const __m256i all = _mm256_set1_epi32(-1);
  alignas(32) float out[6][8];
  alignas(32) std::uint32_t index[2][8];
  std::uint32_t c = run.begin;
  const std::uint32_t end = run.begin + run.count;
  for (; c + 8 <= end; c += 8) {
    const __m256i ia = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r.first + c));
    const __m256i ib = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r.second + c));
    EndLanes8 a{_mm256_i32gather_ps(r.x, ia, 4), _mm256_i32gather_ps(r.y, ia, 4), _mm256_i32gather_ps(r.z, ia, 4)};
    EndLanes8 b{_mm256_i32gather_ps(r.x, ib, 4), _mm256_i32gather_ps(r.y, ib, 4), _mm256_i32gather_ps(r.z, ib, 4)};
    links.project(a, b, _mm256_i32gather_ps(r.inverseMass, ia, 4), _mm256_i32gather_ps(r.inverseMass, ib, 4), all, c,
                  largest);
    const __m256 results[6] = {a.x, a.y, a.z, b.x, b.y, b.z};
    for (int k = 0; k < 6; ++k) _mm256_store_ps(out[k], results[k]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(index[0]), ia);
    _mm256_store_si256(reinterpret_cast<__m256i*>(index[1]), ib);
    for (int lane = 0; lane < 8; ++lane) {
      const std::uint32_t pa = index[0][lane], pb = index[1][lane];
      r.x[pa] = out[0][lane];
      r.y[pa] = out[1][lane];
      r.z[pa] = out[2][lane];
      r.x[pb] = out[3][lane];
      r.y[pb] = out[4][lane];
      r.z[pb] = out[5][lane];
    }
  }
  return c;
}

__attribute__((target("avx2"))) std::uint32_t projectTethersAvx2(const TetherArrays& t, std::uint32_t count,
                                                                 float& overshoot) {
  const __m256 zero = _mm256_setzero_ps();
  __m256 largest = zero;
  std::uint32_t k = 0;
  for (; k + 8 <= count; k += 8) {
    const __m256 x = _mm256_loadu_ps(t.x + k), y = _mm256_loadu_ps(t.y + k), z = _mm256_loadu_ps(t.z + k);
    const __m256 dx = _mm256_sub_ps(x, _mm256_loadu_ps(t.anchorX + k));
    const __m256 dy = _mm256_sub_ps(y, _mm256_loadu_ps(t.anchorY + k));
    const __m256 dz = _mm256_sub_ps(z, _mm256_loadu_ps(t.anchorZ + k));
    const __m256 distanceSq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
    const __m256 limit = _mm256_loadu_ps(t.length + k);
    const __m256 free = _mm256_cmp_ps(_mm256_loadu_ps(t.inverseMass + k), zero, _CMP_NEQ_UQ);
    const __m256 beyond = _mm256_and_ps(free, _mm256_cmp_ps(distanceSq, _mm256_mul_ps(limit, limit), _CMP_GT_OQ));
    if (_mm256_movemask_ps(beyond) == 0) continue;
    const __m256 distance = _mm256_sqrt_ps(distanceSq);
    const __m256 pull = _mm256_and_ps(beyond, _mm256_div_ps(_mm256_sub_ps(distance, limit), distance));
    largest = _mm256_max_ps(largest, pull);
    const __m256i store = _mm256_castps_si256(beyond);
    _mm256_maskstore_ps(t.x + k, store, _mm256_sub_ps(x, _mm256_mul_ps(dx, pull)));
    _mm256_maskstore_ps(t.y + k, store, _mm256_sub_ps(y, _mm256_mul_ps(dy, pull)));
    _mm256_maskstore_ps(t.z + k, store, _mm256_sub_ps(z, _mm256_mul_ps(dz, pull)));
  }
  overshoot = std::max(overshoot, reduceMax8(largest));
  return k;
}

template <LinkLaw law>
__attribute__((target("avx2"))) std::uint32_t projectRunAvx2(const LinkArrays& r, const ConstraintRun& run,
                                                             __m256& largest) {
  // Paired skips have no AVX2 loader of their own: their index arrays are exact, so they are gathered.
  if (run.stride == 0 || run.stride == kPairedSkips) return projectGatheredAvx2<law>(r, run, largest);
  if (run.stride == 1) projectStridedAvx2<law, 1>(r, run, largest);
  if (run.stride == 2) projectStridedAvx2<law, 2>(r, run, largest);
  if (run.stride == 4) projectStridedAvx2<law, 4>(r, run, largest);
  return run.begin + run.count;
}

SimdLevel detect() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::Avx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::Avx2;
  return SimdLevel::Scalar;
}

#else

SimdLevel detect() { return SimdLevel::Scalar; }

#endif

const SimdLevel g_detected = detect();
std::atomic<SimdLevel> g_level{g_detected};

}  // namespace

SimdLevel detectedSimdLevel() { return g_detected; }
SimdLevel simdLevel() { return g_level.load(std::memory_order_relaxed); }

SimdLevel setSimdLevel(SimdLevel level) {
  DRAPE_ASSERT(static_cast<int>(level) >= 0 && static_cast<int>(level) <= static_cast<int>(SimdLevel::Avx512),
               "no such SIMD level");
  const SimdLevel chosen = static_cast<int>(level) < static_cast<int>(g_detected) ? level : g_detected;
  g_level.store(chosen, std::memory_order_relaxed);
  return chosen;
}

const char* simdLevelName(SimdLevel level) {
  switch (level) {
    case SimdLevel::Scalar:
      return "scalar";
    case SimdLevel::Avx2:
      return "avx2";
    case SimdLevel::Avx512:
      return "avx512";
  }
  DRAPE_ASSERT(false, "no such SIMD level");
  return "";
}

std::uint32_t projectTethersSimd(const TetherArrays& arrays, std::uint32_t count, float& overshoot) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return projectTethersAvx512(arrays, count, overshoot);
    case SimdLevel::Avx2:
      return projectTethersAvx2(arrays, count, overshoot);
    case SimdLevel::Scalar:
      break;
  }
#endif
  (void)arrays;
  (void)count;
  (void)overshoot;
  return 0;
}

namespace {

// The loop of projectLinkRuns for one level: projectRun(run, largest) projects what it can in
// vectors, raising the vector of largest violations, and returns the first constraint it left; the
// vector is reduced once at the end (a reduction per run costs as much as a short run). Always
// inlined, also without optimisation: the vector must not cross a call into code built without its
// instruction set (which passes it differently). It is passed by reference, never by value, for the
// same reason: clang refuses a vector argument to a function not built for its instruction set.
template <LinkLaw law, class Largest, class ProjectRun, class Reduce>
__attribute__((always_inline)) inline float projectRunsWith(const LinkArrays& arrays, const ConstraintRun* runs,
                                                            std::uint32_t count, Largest& largest,
                                                            ProjectRun projectRun, Reduce reduce) {
  float maxViolation = 0.0f;
  for (std::uint32_t r = 0; r < count; ++r) {
    const ConstraintRun& run = runs[r];
    const std::uint32_t left = projectRun(run, largest);
    const std::uint32_t end = run.begin + run.count;
    if (left < end) maxViolation = std::max(maxViolation, projectLinksScalar<law>(arrays, left, end));
  }
  return std::max(maxViolation, reduce(largest));
}

#ifdef DRAPE_X86_64
template <LinkLaw law>
__attribute__((target("avx512f"))) float projectRunsAvx512(const LinkArrays& arrays, const ConstraintRun* runs,
                                                           std::uint32_t count) {
  __m512 largest = _mm512_setzero_ps();
  return projectRunsWith<law>(
      arrays, runs, count, largest,
      [&](const ConstraintRun& run, __m512& most)
          __attribute__((target("avx512f"))) { return projectRunAvx512<law>(arrays, run, most); },
      [](const __m512& most) __attribute__((target("avx512f"))) { return _mm512_reduce_max_ps(most); });
}

template <LinkLaw law>
__attribute__((target("avx2"))) float projectRunsAvx2(const LinkArrays& arrays, const ConstraintRun* runs,
                                                      std::uint32_t count) {
  __m256 largest = _mm256_setzero_ps();
  return projectRunsWith<law>(
      arrays, runs, count, largest,
      [&](const ConstraintRun& run, __m256& most)
          __attribute__((target("avx2"))) { return projectRunAvx2<law>(arrays, run, most); },
      [](const __m256& most) __attribute__((target("avx2"))) { return reduceMax8(most); });
}
#endif

template <LinkLaw law>
float projectRunsAtLevel(const LinkArrays& arrays, const ConstraintRun* runs, std::uint32_t count) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return projectRunsAvx512<law>(arrays, runs, count);
    case SimdLevel::Avx2:
      return projectRunsAvx2<law>(arrays, runs, count);
    case SimdLevel::Scalar:
      break;
  }
#endif
  float largest = 0.0f;
  return projectRunsWith<law>(
      arrays, runs, count, largest, [](const ConstraintRun& run, float&) { return run.begin; },
      [](const float& most) { return most; });
}

}  // namespace

float projectLinkRuns(const LinkArrays& arrays, LinkLaw law, const ConstraintRun* runs, std::uint32_t count) {
  switch (law) {
    case LinkLaw::Rigid:
      return projectRunsAtLevel<LinkLaw::Rigid>(arrays, runs, count);
    case LinkLaw::SqrtApproximation:
      return projectRunsAtLevel<LinkLaw::SqrtApproximation>(arrays, runs, count);
    case LinkLaw::Compliant:
      return projectRunsAtLevel<LinkLaw::Compliant>(arrays, runs, count);
  }
  return 0.0f;
}

}  // namespace drape
