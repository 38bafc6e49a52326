#pragma once
// The arithmetic of one link law, shared by the kernels on separate position arrays
// (distance_simd.cpp) and on interleaved particles (interleaved_simd.cpp): one link at a time, and on
// vector lanes. However the ends of a link are stored and loaded, they are projected by the same
// operations in the same order, so every layout and SIMD level gives the same bytes.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>

#include "distance_simd.h"

namespace drape::lanes {

// One link, constraint c of r, whose ends `ends` reads and moves: ends.a(axis) and ends.b(axis)
// are references to the ends' coordinates, ends.wa and ends.wb their inverse masses. rest and
// restSq are the link's rest length and its square. Raises maxViolation to the link's relative
// violation, unless it cannot move (coincident ends, or both pinned). The formula is LinkArrays'.
template <LinkLaw law, class Ends>
inline void projectLink(const LinkArrays& r, std::uint32_t c, float rest, float restSq, const Ends& ends,
                        float& maxViolation) {
  const float dx = ends.b(0) - ends.a(0);
  const float dy = ends.b(1) - ends.a(1);
  const float dz = ends.b(2) - ends.a(2);
  const float lengthSq = dx * dx + dy * dy + dz * dz;
  float scale = 0.0f, violation = 0.0f;
  if constexpr (law == LinkLaw::SqrtApproximation) {
    scale = lengthSq + restSq;
    violation = lengthSq - restSq;
  } else {
    scale = std::sqrt(lengthSq);
    violation = scale - rest;
  }
  const float wa = ends.wa, wb = ends.wb;
  float weight = wa + wb;
  if constexpr (law == LinkLaw::Compliant) weight = weight + r.alphaTilde;
  const float denominator = scale * weight;
  if (!(denominator > 0.0f)) return;  // coincident ends (no direction) or both ends pinned
  const float reciprocal = 1.0f / denominator;
  maxViolation = std::max(maxViolation, std::fabs(violation) * reciprocal * weight);
  float numerator = violation;
  if constexpr (law == LinkLaw::Compliant) numerator = violation + r.alphaTilde * r.lambda[c];
  const float k = numerator * r.stiffness * reciprocal;
  if constexpr (law == LinkLaw::Compliant) r.lambda[c] = r.lambda[c] - k * scale;
  ends.a(0) += wa * k * dx;
  ends.a(1) += wa * k * dy;
  ends.a(2) += wa * k * dz;
  ends.b(0) -= wb * k * dx;
  ends.b(1) -= wb * k * dy;
  ends.b(2) -= wb * k * dz;
}

}  // namespace drape::lanes

#if defined(__x86_64__) || defined(_M_X64)
#include <immintrin.h>

namespace drape::lanes {

// ---- AVX-512 -------------------------------------------------------------------------------------

// The positions of one end of 16 constraints.
struct EndLanes {
  __m512 x, y, z;
};

// A batch's constants for one link law, broadcast once per run, and the projection of up to 16
// constraints whose ends are loaded in a and b: updates their positions (and multipliers) in place
// and raises `largest`. `lanes` masks the constraints present; c is the constraint of lane 0.
template <LinkLaw law>
struct LawLanes {
  __m512 batchRest, batchRestSq, stiffness, alphaTilde;
  float* lambda;
  const float* restOf;

  __attribute__((target("avx512f"), always_inline)) inline explicit LawLanes(const LinkArrays& r)
      : batchRest(_mm512_set1_ps(r.rest)),
        batchRestSq(_mm512_set1_ps(r.rest * r.rest)),
        stiffness(_mm512_set1_ps(r.stiffness)),
        alphaTilde(_mm512_set1_ps(r.alphaTilde)),
        lambda(r.lambda),
        restOf(r.restOf) {}

  __attribute__((target("avx512f"), always_inline)) inline void project(EndLanes& a, EndLanes& b, __m512 wa, __m512 wb,
                                                                        __mmask16 lanes, std::uint32_t c,
                                                                        __m512& largest) const {
    // A mesh's links have a rest length each (a branch per chunk, the same way for a whole batch).
    const __m512 rest = restOf != nullptr ? _mm512_maskz_loadu_ps(lanes, restOf + c) : batchRest;
    const __m512 restSq = restOf != nullptr ? _mm512_mul_ps(rest, rest) : batchRestSq;
    const __m512 dx = _mm512_sub_ps(b.x, a.x), dy = _mm512_sub_ps(b.y, a.y), dz = _mm512_sub_ps(b.z, a.z);
    const __m512 lengthSq =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
    __m512 scale, violation;
    if constexpr (law == LinkLaw::SqrtApproximation) {
      scale = _mm512_add_ps(lengthSq, restSq);
      violation = _mm512_sub_ps(lengthSq, restSq);
    } else {
      scale = _mm512_sqrt_ps(lengthSq);
      violation = _mm512_sub_ps(scale, rest);
    }
    __m512 weight = _mm512_add_ps(wa, wb);
    if constexpr (law == LinkLaw::Compliant) weight = _mm512_add_ps(weight, alphaTilde);
    const __m512 denominator = _mm512_mul_ps(scale, weight);
    const __mmask16 active = _mm512_mask_cmp_ps_mask(lanes, denominator, _mm512_setzero_ps(), _CMP_GT_OQ);
    const __m512 reciprocal = _mm512_maskz_div_ps(active, _mm512_set1_ps(1.0f), denominator);
    const __m512 measure = _mm512_mul_ps(_mm512_mul_ps(_mm512_abs_ps(violation), reciprocal), weight);
    largest = _mm512_mask_max_ps(largest, active, largest, measure);
    __m512 numerator = violation, multiplier = _mm512_setzero_ps();
    if constexpr (law == LinkLaw::Compliant) {
      multiplier = _mm512_maskz_loadu_ps(lanes, lambda + c);
      numerator = _mm512_add_ps(violation, _mm512_mul_ps(alphaTilde, multiplier));
    }
    // Lanes that are not active have reciprocal 0, so k = 0 and they keep what they read.
    const __m512 k = _mm512_maskz_mul_ps(active, _mm512_mul_ps(numerator, stiffness), reciprocal);
    if constexpr (law == LinkLaw::Compliant) {
      _mm512_mask_storeu_ps(lambda + c, lanes, _mm512_sub_ps(multiplier, _mm512_mul_ps(k, scale)));
    }
    const __m512 ka = _mm512_mul_ps(wa, k), kb = _mm512_mul_ps(wb, k);
    a.x = _mm512_add_ps(a.x, _mm512_mul_ps(ka, dx));
    a.y = _mm512_add_ps(a.y, _mm512_mul_ps(ka, dy));
    a.z = _mm512_add_ps(a.z, _mm512_mul_ps(ka, dz));
    b.x = _mm512_sub_ps(b.x, _mm512_mul_ps(kb, dx));
    b.y = _mm512_sub_ps(b.y, _mm512_mul_ps(kb, dy));
    b.z = _mm512_sub_ps(b.z, _mm512_mul_ps(kb, dz));
  }
};

// ---- AVX2 ----------------------------------------------------------------------------------------

// The positions of one end of 8 constraints.
struct EndLanes8 {
  __m256 x, y, z;
};

// The AVX2 form of LawLanes: up to 8 constraints. `present` masks the constraints present (all
// bits set per lane); c is the constraint of lane 0.
template <LinkLaw law>
struct LawLanes8 {
  __m256 batchRest, batchRestSq, stiffness, alphaTilde;
  float* lambda;
  const float* restOf;

  __attribute__((target("avx2"), always_inline)) inline explicit LawLanes8(const LinkArrays& r)
      : batchRest(_mm256_set1_ps(r.rest)),
        batchRestSq(_mm256_set1_ps(r.rest * r.rest)),
        stiffness(_mm256_set1_ps(r.stiffness)),
        alphaTilde(_mm256_set1_ps(r.alphaTilde)),
        lambda(r.lambda),
        restOf(r.restOf) {}

  __attribute__((target("avx2"), always_inline)) inline void project(EndLanes8& a, EndLanes8& b, __m256 wa, __m256 wb,
                                                                     __m256i present, std::uint32_t c,
                                                                     __m256& largest) const {
    const __m256 rest = restOf != nullptr ? _mm256_maskload_ps(restOf + c, present) : batchRest;
    const __m256 restSq = restOf != nullptr ? _mm256_mul_ps(rest, rest) : batchRestSq;
    const __m256 signMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
    const __m256 dx = _mm256_sub_ps(b.x, a.x), dy = _mm256_sub_ps(b.y, a.y), dz = _mm256_sub_ps(b.z, a.z);
    const __m256 lengthSq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
    __m256 scale, violation;
    if constexpr (law == LinkLaw::SqrtApproximation) {
      scale = _mm256_add_ps(lengthSq, restSq);
      violation = _mm256_sub_ps(lengthSq, restSq);
    } else {
      scale = _mm256_sqrt_ps(lengthSq);
      violation = _mm256_sub_ps(scale, rest);
    }
    __m256 weight = _mm256_add_ps(wa, wb);
    if constexpr (law == LinkLaw::Compliant) weight = _mm256_add_ps(weight, alphaTilde);
    const __m256 denominator = _mm256_mul_ps(scale, weight);
    const __m256 active =
        _mm256_and_ps(_mm256_castsi256_ps(present), _mm256_cmp_ps(denominator, _mm256_setzero_ps(), _CMP_GT_OQ));
    const __m256 reciprocal = _mm256_and_ps(active, _mm256_div_ps(_mm256_set1_ps(1.0f), denominator));
    const __m256 measure = _mm256_mul_ps(_mm256_mul_ps(_mm256_and_ps(violation, signMask), reciprocal), weight);
    largest = _mm256_max_ps(largest, _mm256_and_ps(active, measure));
    __m256 numerator = violation, multiplier = _mm256_setzero_ps();
    if constexpr (law == LinkLaw::Compliant) {
      multiplier = _mm256_maskload_ps(lambda + c, present);
      numerator = _mm256_add_ps(violation, _mm256_mul_ps(alphaTilde, multiplier));
    }
    // Lanes that are not active have k = 0 and keep what they read.
    const __m256 k = _mm256_and_ps(active, _mm256_mul_ps(_mm256_mul_ps(numerator, stiffness), reciprocal));
    if constexpr (law == LinkLaw::Compliant) {
      _mm256_maskstore_ps(lambda + c, present, _mm256_sub_ps(multiplier, _mm256_mul_ps(k, scale)));
    }
    const __m256 ka = _mm256_mul_ps(wa, k), kb = _mm256_mul_ps(wb, k);
    a.x = _mm256_add_ps(a.x, _mm256_mul_ps(ka, dx));
    a.y = _mm256_add_ps(a.y, _mm256_mul_ps(ka, dy));
    a.z = _mm256_add_ps(a.z, _mm256_mul_ps(ka, dz));
    b.x = _mm256_sub_ps(b.x, _mm256_mul_ps(kb, dx));
    b.y = _mm256_sub_ps(b.y, _mm256_mul_ps(kb, dy));
    b.z = _mm256_sub_ps(b.z, _mm256_mul_ps(kb, dz));
  }
};

__attribute__((target("avx2"), always_inline)) inline float reduceMax8(__m256 v) {
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, v);
  return *std::max_element(std::begin(lanes), std::end(lanes));
}

}  // namespace drape::lanes

#endif
