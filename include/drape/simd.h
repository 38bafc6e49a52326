#pragma once
/// \file simd.h
/// Which vector instructions the solver uses. The widest the processor supports is chosen at start-up;
/// a narrower one can be forced (for comparisons and tests). Every level computes the same operations
/// in the same order on each constraint, with no fused multiply-add, so results are identical bytes
/// whatever the level.

namespace drape {

/// Vector instruction sets of the constraint kernels, narrowest first.
enum class SimdLevel {
  Scalar = 0,  ///< portable C++: one constraint at a time
  Avx2 = 1,    ///< 8 constraints at a time (x86-64 AVX2)
  Avx512 = 2,  ///< 16 constraints at a time (x86-64 AVX-512F)
};

/// The widest level this processor supports.
SimdLevel detectedSimdLevel();
/// The level in use (detectedSimdLevel() unless changed by setSimdLevel).
SimdLevel simdLevel();
/// Uses `level`, or the widest supported level below it. Returns the level now in use. Not for
/// calling while a World steps on another thread.
SimdLevel setSimdLevel(SimdLevel level);
/// "scalar", "avx2" or "avx512".
const char* simdLevelName(SimdLevel level);

}  // namespace drape
