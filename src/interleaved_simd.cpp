#include "interleaved_simd.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "drape/simd.h"
#include "link_lanes.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {

void interleaveParticles(const ParticleArrays& particles, float* interleaved, std::uint32_t begin, std::uint32_t end) {
  for (std::uint32_t k = begin; k < end; ++k) {
    float* q = interleaved + 4 * std::size_t{k};
    q[0] = particles.x[k];
    q[1] = particles.y[k];
    q[2] = particles.z[k];
    q[3] = particles.inverseMass[k];
  }
}

void deinterleavePositions(const float* interleaved, ParticleArrays& particles, std::uint32_t begin,
                           std::uint32_t end) {
  for (std::uint32_t k = begin; k < end; ++k) {
    const float* q = interleaved + 4 * std::size_t{k};
    particles.x[k] = q[0];
    particles.y[k] = q[1];
    particles.z[k] = q[2];
  }
}

namespace {

// The ends of a link among interleaved particles.
struct InterleavedEnds {
  float* pa;
  float* pb;
  float wa, wb;
  float& a(int axis) const { return pa[axis]; }
  float& b(int axis) const { return pb[axis]; }
};

// One constraint at a time, with a rest length each (lanes::projectLink, as the separate arrays'
// scalar kernel), reading each end as one particle of four floats.
template <LinkLaw law>
float projectScalar(const LinkArrays& r, float* particles, std::uint32_t begin, std::uint32_t end) {
  float maxViolation = 0.0f;
  for (std::uint32_t c = begin; c < end; ++c) {
    const float rest = r.restOf[c];
    float* a = particles + 4 * std::size_t{r.first[c]};
    float* b = particles + 4 * std::size_t{r.second[c]};
    lanes::projectLink<law>(r, c, rest, rest * rest, InterleavedEnds{a, b, a[3], b[3]}, maxViolation);
  }
  return maxViolation;
}

#ifdef DRAPE_X86_64

// ---- AVX-512 -------------------------------------------------------------------------------------

// One end of 16 constraints: positions and inverse masses in lanes.
struct Ends16 {
  lanes::EndLanes position;
  __m512 inverseMass;
};

// Loads the particles index[0 .. 15] into lanes 0 .. 15. Vector q gets particles q, q + 4, q + 8
// and q + 12 in its four 128-bit blocks; the transpose within blocks then puts particle 4j + q's
// components in lane 4j + q of the x, y, z and w vectors.
__attribute__((target("avx512f"), always_inline)) inline Ends16 loadEnds16(const float* particles,
                                                                           const std::uint32_t* index) {
  __m512 rows[4];
  for (int q = 0; q < 4; ++q) {
    __m512 v = _mm512_castps128_ps512(_mm_load_ps(particles + 4 * std::size_t{index[q]}));
    v = _mm512_insertf32x4(v, _mm_load_ps(particles + 4 * std::size_t{index[q + 4]}), 1);
    v = _mm512_insertf32x4(v, _mm_load_ps(particles + 4 * std::size_t{index[q + 8]}), 2);
    v = _mm512_insertf32x4(v, _mm_load_ps(particles + 4 * std::size_t{index[q + 12]}), 3);
    rows[q] = v;
  }
  const __m512 xy01 = _mm512_unpacklo_ps(rows[0], rows[1]), zw01 = _mm512_unpackhi_ps(rows[0], rows[1]);
  const __m512 xy23 = _mm512_unpacklo_ps(rows[2], rows[3]), zw23 = _mm512_unpackhi_ps(rows[2], rows[3]);
  return {
      {_mm512_shuffle_ps(xy01, xy23, 0x44), _mm512_shuffle_ps(xy01, xy23, 0xEE), _mm512_shuffle_ps(zw01, zw23, 0x44)},
      _mm512_shuffle_ps(zw01, zw23, 0xEE)};
}

// Stores lanes 0 .. 15 back to the particles index[0 .. 15] (the transpose of loadEnds16).
__attribute__((target("avx512f"), always_inline)) inline void storeEnds16(float* particles, const std::uint32_t* index,
                                                                          const Ends16& ends) {
  const lanes::EndLanes& p = ends.position;
  const __m512 xy01 = _mm512_unpacklo_ps(p.x, p.y), xy23 = _mm512_unpackhi_ps(p.x, p.y);
  const __m512 zw01 = _mm512_unpacklo_ps(p.z, ends.inverseMass), zw23 = _mm512_unpackhi_ps(p.z, ends.inverseMass);
  const __m512 rows[4] = {_mm512_shuffle_ps(xy01, zw01, 0x44), _mm512_shuffle_ps(xy01, zw01, 0xEE),
                          _mm512_shuffle_ps(xy23, zw23, 0x44), _mm512_shuffle_ps(xy23, zw23, 0xEE)};
  for (int q = 0; q < 4; ++q) {
    _mm_store_ps(particles + 4 * std::size_t{index[q]}, _mm512_castps512_ps128(rows[q]));
    _mm_store_ps(particles + 4 * std::size_t{index[q + 4]}, _mm512_extractf32x4_ps(rows[q], 1));
    _mm_store_ps(particles + 4 * std::size_t{index[q + 8]}, _mm512_extractf32x4_ps(rows[q], 2));
    _mm_store_ps(particles + 4 * std::size_t{index[q + 12]}, _mm512_extractf32x4_ps(rows[q], 3));
  }
}

// 32 constraints per round (two vectors loaded before either is stored: the links of a batch share
// no particle, and the second vector's loads overlap the first one's arithmetic), then 16, then
// the scalar kernel.
template <LinkLaw law>
__attribute__((target("avx512f"))) float projectAvx512(const LinkArrays& r, float* particles, std::uint32_t begin,
                                                       std::uint32_t end) {
  const lanes::LawLanes<law> links(r);
  __m512 largest = _mm512_setzero_ps();
  std::uint32_t c = begin;
  for (; c + 32 <= end; c += 32) {
    Ends16 a0 = loadEnds16(particles, r.first + c), b0 = loadEnds16(particles, r.second + c);
    Ends16 a1 = loadEnds16(particles, r.first + c + 16), b1 = loadEnds16(particles, r.second + c + 16);
    links.project(a0.position, b0.position, a0.inverseMass, b0.inverseMass, 0xFFFF, c, largest);
    links.project(a1.position, b1.position, a1.inverseMass, b1.inverseMass, 0xFFFF, c + 16, largest);
    storeEnds16(particles, r.first + c, a0);
    storeEnds16(particles, r.second + c, b0);
    storeEnds16(particles, r.first + c + 16, a1);
    storeEnds16(particles, r.second + c + 16, b1);
  }
  for (; c + 16 <= end; c += 16) {
    Ends16 a = loadEnds16(particles, r.first + c), b = loadEnds16(particles, r.second + c);
    links.project(a.position, b.position, a.inverseMass, b.inverseMass, 0xFFFF, c, largest);
    storeEnds16(particles, r.first + c, a);
    storeEnds16(particles, r.second + c, b);
  }
  return std::max(_mm512_reduce_max_ps(largest), projectScalar<law>(r, particles, c, end));
}

// ---- AVX2 ----------------------------------------------------------------------------------------

// One end of 8 constraints.
struct Ends8 {
  lanes::EndLanes8 position;
  __m256 inverseMass;
};

// The AVX2 form of loadEnds16: vector q gets particles q and q + 4 in its two 128-bit halves.
__attribute__((target("avx2"), always_inline)) inline Ends8 loadEnds8(const float* particles,
                                                                      const std::uint32_t* index) {
  __m256 rows[4];
  for (int q = 0; q < 4; ++q) {
    rows[q] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_load_ps(particles + 4 * std::size_t{index[q]})),
                                   _mm_load_ps(particles + 4 * std::size_t{index[q + 4]}), 1);
  }
  const __m256 xy01 = _mm256_unpacklo_ps(rows[0], rows[1]), zw01 = _mm256_unpackhi_ps(rows[0], rows[1]);
  const __m256 xy23 = _mm256_unpacklo_ps(rows[2], rows[3]), zw23 = _mm256_unpackhi_ps(rows[2], rows[3]);
  return {
      {_mm256_shuffle_ps(xy01, xy23, 0x44), _mm256_shuffle_ps(xy01, xy23, 0xEE), _mm256_shuffle_ps(zw01, zw23, 0x44)},
      _mm256_shuffle_ps(zw01, zw23, 0xEE)};
}

__attribute__((target("avx2"), always_inline)) inline void storeEnds8(float* particles, const std::uint32_t* index,
                                                                      const Ends8& ends) {
  const lanes::EndLanes8& p = ends.position;
  const __m256 xy01 = _mm256_unpacklo_ps(p.x, p.y), xy23 = _mm256_unpackhi_ps(p.x, p.y);
  const __m256 zw01 = _mm256_unpacklo_ps(p.z, ends.inverseMass), zw23 = _mm256_unpackhi_ps(p.z, ends.inverseMass);
  const __m256 rows[4] = {_mm256_shuffle_ps(xy01, zw01, 0x44), _mm256_shuffle_ps(xy01, zw01, 0xEE),
                          _mm256_shuffle_ps(xy23, zw23, 0x44), _mm256_shuffle_ps(xy23, zw23, 0xEE)};
  for (int q = 0; q < 4; ++q) {
    _mm_store_ps(particles + 4 * std::size_t{index[q]}, _mm256_castps256_ps128(rows[q]));
    _mm_store_ps(particles + 4 * std::size_t{index[q + 4]}, _mm256_extractf128_ps(rows[q], 1));
  }
}

template <LinkLaw law>
__attribute__((target("avx2"))) float projectAvx2(const LinkArrays& r, float* particles, std::uint32_t begin,
                                                  std::uint32_t end) {
  const lanes::LawLanes8<law> links(r);
  const __m256i all = _mm256_set1_epi32(-1);
  __m256 largest = _mm256_setzero_ps();
  std::uint32_t c = begin;
  for (; c + 16 <= end; c += 16) {
    Ends8 a0 = loadEnds8(particles, r.first + c), b0 = loadEnds8(particles, r.second + c);
    Ends8 a1 = loadEnds8(particles, r.first + c + 8), b1 = loadEnds8(particles, r.second + c + 8);
    links.project(a0.position, b0.position, a0.inverseMass, b0.inverseMass, all, c, largest);
    links.project(a1.position, b1.position, a1.inverseMass, b1.inverseMass, all, c + 8, largest);
    storeEnds8(particles, r.first + c, a0);
    storeEnds8(particles, r.second + c, b0);
    storeEnds8(particles, r.first + c + 8, a1);
    storeEnds8(particles, r.second + c + 8, b1);
  }
  for (; c + 8 <= end; c += 8) {
    Ends8 a = loadEnds8(particles, r.first + c), b = loadEnds8(particles, r.second + c);
    links.project(a.position, b.position, a.inverseMass, b.inverseMass, all, c, largest);
    storeEnds8(particles, r.first + c, a);
    storeEnds8(particles, r.second + c, b);
  }
  return std::max(lanes::reduceMax8(largest), projectScalar<law>(r, particles, c, end));
}

#endif

template <LinkLaw law>
float projectAtLevel(const LinkArrays& r, float* particles, std::uint32_t begin, std::uint32_t end) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return projectAvx512<law>(r, particles, begin, end);
    case SimdLevel::Avx2:
      return projectAvx2<law>(r, particles, begin, end);
    case SimdLevel::Scalar:
      break;
  }
#endif
  return projectScalar<law>(r, particles, begin, end);
}

}  // namespace

float projectInterleavedLinks(const LinkArrays& links, float* interleaved, LinkLaw law, std::uint32_t begin,
                              std::uint32_t end) {
  switch (law) {
    case LinkLaw::Rigid:
      return projectAtLevel<LinkLaw::Rigid>(links, interleaved, begin, end);
    case LinkLaw::SqrtApproximation:
      return projectAtLevel<LinkLaw::SqrtApproximation>(links, interleaved, begin, end);
    case LinkLaw::Compliant:
      return projectAtLevel<LinkLaw::Compliant>(links, interleaved, begin, end);
  }
  return 0.0f;
}

}  // namespace drape
