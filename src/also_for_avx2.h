#pragma once
// DRAPE_ALSO_FOR_AVX2 before a function's definition: on x86-64 the function is also built for AVX2
// and the loader picks that build where the machine has it (GCC's and Clang's target_clones). For
// scalar code that runs often between SIMD kernels: VEX-encoded, the same operations give the same
// bits (the library is built without contraction into fused multiply-adds or reordering), so the
// results stay those of any SIMD level. (Self-collision's contact stages: the pile's drop 358 -> 350 ms;
// the search's exact tests and closestOnTriangle so gained nothing.)

#if (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__))
#define DRAPE_ALSO_FOR_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define DRAPE_ALSO_FOR_AVX2
#endif
