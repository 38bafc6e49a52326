#include "tether_lens.h"

#include <algorithm>
#include <cmath>

#include "drape/simd.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {

void projectLensesScalar(const LensArrays& t, std::uint32_t begin, std::uint32_t end) {
  for (std::uint32_t k = begin; k < end; ++k) {
    if (t.inverseMass[k] == 0.0f) continue;  // pinned, or held by a drag
    const float x = t.x[k], y = t.y[k], z = t.z[k];
    const float ax = t.anchorAX[k], ay = t.anchorAY[k], az = t.anchorAZ[k];
    const float bx = t.anchorBX[k], by = t.anchorBY[k], bz = t.anchorBZ[k];
    const float raSq = t.lengthA[k] * t.lengthA[k], rbSq = t.lengthB[k] * t.lengthB[k];
    const float dxa = x - ax, dya = y - ay, dza = z - az;
    const float dxb = x - bx, dyb = y - by, dzb = z - bz;
    const float daSq = dxa * dxa + dya * dya + dza * dza;
    const float dbSq = dxb * dxb + dyb * dyb + dzb * dzb;
    const bool inA = daSq <= raSq, inB = dbSq <= rbSq;
    if (inA && inB) continue;
    // Onto ball A.
    const float sa = t.lengthA[k] / std::sqrt(daSq);
    const float qax = inA ? x : ax + dxa * sa, qay = inA ? y : ay + dya * sa, qaz = inA ? z : az + dza * sa;
    const float fxa = qax - bx, fya = qay - by, fza = qaz - bz;
    if (fxa * fxa + fya * fya + fza * fza <= rbSq) {
      t.x[k] = qax;
      t.y[k] = qay;
      t.z[k] = qaz;
      continue;
    }
    // Onto ball B.
    const float sb = t.lengthB[k] / std::sqrt(dbSq);
    const float qbx = inB ? x : bx + dxb * sb, qby = inB ? y : by + dyb * sb, qbz = inB ? z : bz + dzb * sb;
    const float fxb = qbx - ax, fyb = qby - ay, fzb = qbz - az;
    if (fxb * fxb + fyb * fyb + fzb * fzb <= raSq) {
      t.x[k] = qbx;
      t.y[k] = qby;
      t.z[k] = qbz;
      continue;
    }
    // Onto the circle where the spheres meet: centre c on the axis a -> b, radius rho.
    const float ex = bx - ax, ey = by - ay, ez = bz - az;
    const float dSq = ex * ex + ey * ey + ez * ez;
    const float d = std::sqrt(dSq);
    if (!(d > 0.0f)) {
      t.x[k] = qax;
      t.y[k] = qay;
      t.z[k] = qaz;
      continue;
    }
    const float ra = t.lengthA[k], rb = t.lengthB[k];
    const float along = (dSq + raSq - rbSq) / (d + d);
    // rho^2 = ra^2 - along^2, factored so that the small difference is taken of lengths, not of their
    // squares: (ra + along) (ra + rb - d) (rb - ra + d) / 2d. Near the line between two corners the
    // lens is thin and ra^2 - along^2 lost all its digits (13 % of the rim's radius at 1024 x 1024).
    const float square = (ra + along) * (ra + rb - d) * (rb - ra + d) / (d + d);
    const float rho = std::sqrt(square > 0.0f ? square : 0.0f);  // as the vectors' max(square, 0)
    const float inverse = 1.0f / d;
    const float ux = ex * inverse, uy = ey * inverse, uz = ez * inverse;
    const float cx = ax + ux * along, cy = ay + uy * along, cz = az + uz * along;
    const float px = x - cx, py = y - cy, pz = z - cz;
    const float axial = px * ux + py * uy + pz * uz;
    const float ox = px - ux * axial, oy = py - uy * axial, oz = pz - uz * axial;
    const float offset = std::sqrt(ox * ox + oy * oy + oz * oz);
    const float s = rho / offset;
    const bool onAxis = !(offset > 0.0f);
    t.x[k] = onAxis ? cx : cx + ox * s;
    t.y[k] = onAxis ? cy : cy + oy * s;
    t.z[k] = onAxis ? cz : cz + oz * s;
  }
}

#ifdef DRAPE_X86_64
namespace {

// The portable kernel, 16 particles at a time: every candidate is computed in every lane and the
// first that applies is kept, in the portable kernel's order.
__attribute__((target("avx512f"))) std::uint32_t projectLensesAvx512(const LensArrays& t, std::uint32_t count) {
  const __m512 zero = _mm512_setzero_ps();
  std::uint32_t k = 0;
  for (; k + 16 <= count; k += 16) {
    const __m512 x = _mm512_loadu_ps(t.x + k), y = _mm512_loadu_ps(t.y + k), z = _mm512_loadu_ps(t.z + k);
    const __m512 ax = _mm512_loadu_ps(t.anchorAX + k), ay = _mm512_loadu_ps(t.anchorAY + k),
                 az = _mm512_loadu_ps(t.anchorAZ + k);
    const __m512 bx = _mm512_loadu_ps(t.anchorBX + k), by = _mm512_loadu_ps(t.anchorBY + k),
                 bz = _mm512_loadu_ps(t.anchorBZ + k);
    const __m512 ra = _mm512_loadu_ps(t.lengthA + k), rb = _mm512_loadu_ps(t.lengthB + k);
    const __m512 raSq = _mm512_mul_ps(ra, ra), rbSq = _mm512_mul_ps(rb, rb);
    const __m512 dxa = _mm512_sub_ps(x, ax), dya = _mm512_sub_ps(y, ay), dza = _mm512_sub_ps(z, az);
    const __m512 dxb = _mm512_sub_ps(x, bx), dyb = _mm512_sub_ps(y, by), dzb = _mm512_sub_ps(z, bz);
    const __m512 daSq =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dxa, dxa), _mm512_mul_ps(dya, dya)), _mm512_mul_ps(dza, dza));
    const __m512 dbSq =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dxb, dxb), _mm512_mul_ps(dyb, dyb)), _mm512_mul_ps(dzb, dzb));
    const __mmask16 free = _mm512_cmp_ps_mask(_mm512_loadu_ps(t.inverseMass + k), zero, _CMP_NEQ_UQ);
    const __mmask16 inA = _mm512_cmp_ps_mask(daSq, raSq, _CMP_LE_OQ);
    const __mmask16 inB = _mm512_cmp_ps_mask(dbSq, rbSq, _CMP_LE_OQ);
    const __mmask16 active = free & static_cast<__mmask16>(~(inA & inB));
    if (active == 0) continue;
    const __m512 sa = _mm512_div_ps(ra, _mm512_sqrt_ps(daSq));
    const __m512 qax = _mm512_mask_blend_ps(inA, _mm512_add_ps(ax, _mm512_mul_ps(dxa, sa)), x);
    const __m512 qay = _mm512_mask_blend_ps(inA, _mm512_add_ps(ay, _mm512_mul_ps(dya, sa)), y);
    const __m512 qaz = _mm512_mask_blend_ps(inA, _mm512_add_ps(az, _mm512_mul_ps(dza, sa)), z);
    const __m512 fxa = _mm512_sub_ps(qax, bx), fya = _mm512_sub_ps(qay, by), fza = _mm512_sub_ps(qaz, bz);
    const __mmask16 fitA = _mm512_cmp_ps_mask(
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(fxa, fxa), _mm512_mul_ps(fya, fya)), _mm512_mul_ps(fza, fza)), rbSq,
        _CMP_LE_OQ);
    if ((active & ~fitA) == 0) {  // ball A was enough everywhere: the common case
      _mm512_mask_storeu_ps(t.x + k, active, qax);
      _mm512_mask_storeu_ps(t.y + k, active, qay);
      _mm512_mask_storeu_ps(t.z + k, active, qaz);
      continue;
    }
    const __m512 sb = _mm512_div_ps(rb, _mm512_sqrt_ps(dbSq));
    const __m512 qbx = _mm512_mask_blend_ps(inB, _mm512_add_ps(bx, _mm512_mul_ps(dxb, sb)), x);
    const __m512 qby = _mm512_mask_blend_ps(inB, _mm512_add_ps(by, _mm512_mul_ps(dyb, sb)), y);
    const __m512 qbz = _mm512_mask_blend_ps(inB, _mm512_add_ps(bz, _mm512_mul_ps(dzb, sb)), z);
    const __m512 fxb = _mm512_sub_ps(qbx, ax), fyb = _mm512_sub_ps(qby, ay), fzb = _mm512_sub_ps(qbz, az);
    const __mmask16 fitB = _mm512_cmp_ps_mask(
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(fxb, fxb), _mm512_mul_ps(fyb, fyb)), _mm512_mul_ps(fzb, fzb)), raSq,
        _CMP_LE_OQ);
    if ((active & ~fitA & ~fitB) == 0) {  // no lane needs the circle
      _mm512_mask_storeu_ps(t.x + k, active, _mm512_mask_blend_ps(fitA, qbx, qax));
      _mm512_mask_storeu_ps(t.y + k, active, _mm512_mask_blend_ps(fitA, qby, qay));
      _mm512_mask_storeu_ps(t.z + k, active, _mm512_mask_blend_ps(fitA, qbz, qaz));
      continue;
    }
    const __m512 ex = _mm512_sub_ps(bx, ax), ey = _mm512_sub_ps(by, ay), ez = _mm512_sub_ps(bz, az);
    const __m512 dSq =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ex, ex), _mm512_mul_ps(ey, ey)), _mm512_mul_ps(ez, ez));
    const __m512 d = _mm512_sqrt_ps(dSq);
    const __mmask16 apart = _mm512_cmp_ps_mask(d, zero, _CMP_GT_OQ);
    const __m512 along = _mm512_div_ps(_mm512_sub_ps(_mm512_add_ps(dSq, raSq), rbSq), _mm512_add_ps(d, d));
    const __m512 square =
        _mm512_div_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_add_ps(ra, along), _mm512_sub_ps(_mm512_add_ps(ra, rb), d)),
                                    _mm512_add_ps(_mm512_sub_ps(rb, ra), d)),
                      _mm512_add_ps(d, d));
    const __m512 rho = _mm512_sqrt_ps(_mm512_max_ps(square, zero));
    const __m512 inverse = _mm512_div_ps(_mm512_set1_ps(1.0f), d);
    const __m512 ux = _mm512_mul_ps(ex, inverse), uy = _mm512_mul_ps(ey, inverse), uz = _mm512_mul_ps(ez, inverse);
    const __m512 cx = _mm512_add_ps(ax, _mm512_mul_ps(ux, along));
    const __m512 cy = _mm512_add_ps(ay, _mm512_mul_ps(uy, along));
    const __m512 cz = _mm512_add_ps(az, _mm512_mul_ps(uz, along));
    const __m512 px = _mm512_sub_ps(x, cx), py = _mm512_sub_ps(y, cy), pz = _mm512_sub_ps(z, cz);
    const __m512 axial =
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(px, ux), _mm512_mul_ps(py, uy)), _mm512_mul_ps(pz, uz));
    const __m512 ox = _mm512_sub_ps(px, _mm512_mul_ps(ux, axial));
    const __m512 oy = _mm512_sub_ps(py, _mm512_mul_ps(uy, axial));
    const __m512 oz = _mm512_sub_ps(pz, _mm512_mul_ps(uz, axial));
    const __m512 offset = _mm512_sqrt_ps(
        _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ox, ox), _mm512_mul_ps(oy, oy)), _mm512_mul_ps(oz, oz)));
    const __m512 s = _mm512_div_ps(rho, offset);
    const __mmask16 offAxis = _mm512_cmp_ps_mask(offset, zero, _CMP_GT_OQ);
    // The circle (or its centre, on the axis), else B, else A: the portable kernel's order reversed.
    __m512 rx = _mm512_mask_blend_ps(offAxis, cx, _mm512_add_ps(cx, _mm512_mul_ps(ox, s)));
    __m512 ry = _mm512_mask_blend_ps(offAxis, cy, _mm512_add_ps(cy, _mm512_mul_ps(oy, s)));
    __m512 rz = _mm512_mask_blend_ps(offAxis, cz, _mm512_add_ps(cz, _mm512_mul_ps(oz, s)));
    const __mmask16 takeA = fitA | static_cast<__mmask16>(~fitB & ~apart);  // coincident anchors: A
    rx = _mm512_mask_blend_ps(fitB, rx, qbx);
    ry = _mm512_mask_blend_ps(fitB, ry, qby);
    rz = _mm512_mask_blend_ps(fitB, rz, qbz);
    rx = _mm512_mask_blend_ps(takeA, rx, qax);
    ry = _mm512_mask_blend_ps(takeA, ry, qay);
    rz = _mm512_mask_blend_ps(takeA, rz, qaz);
    _mm512_mask_storeu_ps(t.x + k, active, rx);
    _mm512_mask_storeu_ps(t.y + k, active, ry);
    _mm512_mask_storeu_ps(t.z + k, active, rz);
  }
  return k;
}

// The portable kernel, 8 particles at a time: every candidate is computed in every lane and the
// first that applies is kept, in the portable kernel's order.
__attribute__((target("avx2"))) std::uint32_t projectLensesAvx2(const LensArrays& t, std::uint32_t count) {
  const __m256 zero = _mm256_setzero_ps();
  std::uint32_t k = 0;
  for (; k + 8 <= count; k += 8) {
    const __m256 x = _mm256_loadu_ps(t.x + k), y = _mm256_loadu_ps(t.y + k), z = _mm256_loadu_ps(t.z + k);
    const __m256 ax = _mm256_loadu_ps(t.anchorAX + k), ay = _mm256_loadu_ps(t.anchorAY + k),
                 az = _mm256_loadu_ps(t.anchorAZ + k);
    const __m256 bx = _mm256_loadu_ps(t.anchorBX + k), by = _mm256_loadu_ps(t.anchorBY + k),
                 bz = _mm256_loadu_ps(t.anchorBZ + k);
    const __m256 ra = _mm256_loadu_ps(t.lengthA + k), rb = _mm256_loadu_ps(t.lengthB + k);
    const __m256 raSq = _mm256_mul_ps(ra, ra), rbSq = _mm256_mul_ps(rb, rb);
    const __m256 dxa = _mm256_sub_ps(x, ax), dya = _mm256_sub_ps(y, ay), dza = _mm256_sub_ps(z, az);
    const __m256 dxb = _mm256_sub_ps(x, bx), dyb = _mm256_sub_ps(y, by), dzb = _mm256_sub_ps(z, bz);
    const __m256 daSq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dxa, dxa), _mm256_mul_ps(dya, dya)), _mm256_mul_ps(dza, dza));
    const __m256 dbSq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dxb, dxb), _mm256_mul_ps(dyb, dyb)), _mm256_mul_ps(dzb, dzb));
    const __m256 free = _mm256_cmp_ps(_mm256_loadu_ps(t.inverseMass + k), zero, _CMP_NEQ_UQ);
    const __m256 inA = _mm256_cmp_ps(daSq, raSq, _CMP_LE_OQ);
    const __m256 inB = _mm256_cmp_ps(dbSq, rbSq, _CMP_LE_OQ);
    const __m256 active = _mm256_andnot_ps(_mm256_and_ps(inA, inB), free);
    if (_mm256_movemask_ps(active) == 0) continue;
    const __m256 sa = _mm256_div_ps(ra, _mm256_sqrt_ps(daSq));
    const __m256 qax = _mm256_blendv_ps(_mm256_add_ps(ax, _mm256_mul_ps(dxa, sa)), x, inA);
    const __m256 qay = _mm256_blendv_ps(_mm256_add_ps(ay, _mm256_mul_ps(dya, sa)), y, inA);
    const __m256 qaz = _mm256_blendv_ps(_mm256_add_ps(az, _mm256_mul_ps(dza, sa)), z, inA);
    const __m256 fxa = _mm256_sub_ps(qax, bx), fya = _mm256_sub_ps(qay, by), fza = _mm256_sub_ps(qaz, bz);
    const __m256 fitA = _mm256_cmp_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(fxa, fxa), _mm256_mul_ps(fya, fya)), _mm256_mul_ps(fza, fza)), rbSq,
        _CMP_LE_OQ);
    const __m256i store = _mm256_castps_si256(active);
    if (_mm256_movemask_ps(_mm256_andnot_ps(fitA, active)) == 0) {  // ball A was enough everywhere
      _mm256_maskstore_ps(t.x + k, store, qax);
      _mm256_maskstore_ps(t.y + k, store, qay);
      _mm256_maskstore_ps(t.z + k, store, qaz);
      continue;
    }
    const __m256 sb = _mm256_div_ps(rb, _mm256_sqrt_ps(dbSq));
    const __m256 qbx = _mm256_blendv_ps(_mm256_add_ps(bx, _mm256_mul_ps(dxb, sb)), x, inB);
    const __m256 qby = _mm256_blendv_ps(_mm256_add_ps(by, _mm256_mul_ps(dyb, sb)), y, inB);
    const __m256 qbz = _mm256_blendv_ps(_mm256_add_ps(bz, _mm256_mul_ps(dzb, sb)), z, inB);
    const __m256 fxb = _mm256_sub_ps(qbx, ax), fyb = _mm256_sub_ps(qby, ay), fzb = _mm256_sub_ps(qbz, az);
    const __m256 fitB = _mm256_cmp_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(fxb, fxb), _mm256_mul_ps(fyb, fyb)), _mm256_mul_ps(fzb, fzb)), raSq,
        _CMP_LE_OQ);
    if (_mm256_movemask_ps(_mm256_andnot_ps(_mm256_or_ps(fitA, fitB), active)) == 0) {  // no lane needs the circle
      _mm256_maskstore_ps(t.x + k, store, _mm256_blendv_ps(qbx, qax, fitA));
      _mm256_maskstore_ps(t.y + k, store, _mm256_blendv_ps(qby, qay, fitA));
      _mm256_maskstore_ps(t.z + k, store, _mm256_blendv_ps(qbz, qaz, fitA));
      continue;
    }
    const __m256 ex = _mm256_sub_ps(bx, ax), ey = _mm256_sub_ps(by, ay), ez = _mm256_sub_ps(bz, az);
    const __m256 dSq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ex, ex), _mm256_mul_ps(ey, ey)), _mm256_mul_ps(ez, ez));
    const __m256 d = _mm256_sqrt_ps(dSq);
    const __m256 apart = _mm256_cmp_ps(d, zero, _CMP_GT_OQ);
    const __m256 along = _mm256_div_ps(_mm256_sub_ps(_mm256_add_ps(dSq, raSq), rbSq), _mm256_add_ps(d, d));
    const __m256 square =
        _mm256_div_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_add_ps(ra, along), _mm256_sub_ps(_mm256_add_ps(ra, rb), d)),
                                    _mm256_add_ps(_mm256_sub_ps(rb, ra), d)),
                      _mm256_add_ps(d, d));
    const __m256 rho = _mm256_sqrt_ps(_mm256_max_ps(square, zero));
    const __m256 inverse = _mm256_div_ps(_mm256_set1_ps(1.0f), d);
    const __m256 ux = _mm256_mul_ps(ex, inverse), uy = _mm256_mul_ps(ey, inverse), uz = _mm256_mul_ps(ez, inverse);
    const __m256 cx = _mm256_add_ps(ax, _mm256_mul_ps(ux, along));
    const __m256 cy = _mm256_add_ps(ay, _mm256_mul_ps(uy, along));
    const __m256 cz = _mm256_add_ps(az, _mm256_mul_ps(uz, along));
    const __m256 px = _mm256_sub_ps(x, cx), py = _mm256_sub_ps(y, cy), pz = _mm256_sub_ps(z, cz);
    const __m256 axial =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(px, ux), _mm256_mul_ps(py, uy)), _mm256_mul_ps(pz, uz));
    const __m256 ox = _mm256_sub_ps(px, _mm256_mul_ps(ux, axial));
    const __m256 oy = _mm256_sub_ps(py, _mm256_mul_ps(uy, axial));
    const __m256 oz = _mm256_sub_ps(pz, _mm256_mul_ps(uz, axial));
    const __m256 offset = _mm256_sqrt_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ox, ox), _mm256_mul_ps(oy, oy)), _mm256_mul_ps(oz, oz)));
    const __m256 s = _mm256_div_ps(rho, offset);
    const __m256 offAxis = _mm256_cmp_ps(offset, zero, _CMP_GT_OQ);
    // The circle (or its centre, on the axis), else B, else A: the portable kernel's order reversed.
    __m256 rx = _mm256_blendv_ps(cx, _mm256_add_ps(cx, _mm256_mul_ps(ox, s)), offAxis);
    __m256 ry = _mm256_blendv_ps(cy, _mm256_add_ps(cy, _mm256_mul_ps(oy, s)), offAxis);
    __m256 rz = _mm256_blendv_ps(cz, _mm256_add_ps(cz, _mm256_mul_ps(oz, s)), offAxis);
    const __m256 takeA =
        _mm256_or_ps(fitA, _mm256_andnot_ps(_mm256_or_ps(fitB, apart),
                                            _mm256_castsi256_ps(_mm256_set1_epi32(-1))));  // coincident anchors: A
    rx = _mm256_blendv_ps(rx, qbx, fitB);
    ry = _mm256_blendv_ps(ry, qby, fitB);
    rz = _mm256_blendv_ps(rz, qbz, fitB);
    rx = _mm256_blendv_ps(rx, qax, takeA);
    ry = _mm256_blendv_ps(ry, qay, takeA);
    rz = _mm256_blendv_ps(rz, qaz, takeA);
    _mm256_maskstore_ps(t.x + k, store, rx);
    _mm256_maskstore_ps(t.y + k, store, ry);
    _mm256_maskstore_ps(t.z + k, store, rz);
  }
  return k;
}

}  // namespace
#endif

std::uint32_t projectLensesSimd(const LensArrays& arrays, std::uint32_t count) {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return projectLensesAvx512(arrays, count);
    case SimdLevel::Avx2:
      return projectLensesAvx2(arrays, count);
    case SimdLevel::Scalar:
      break;
  }
#endif
  (void)arrays;
  (void)count;
  return 0;
}

}  // namespace drape
