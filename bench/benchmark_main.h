#pragma once
/// \file benchmark_main.h
/// The main function of drape's Google Benchmark programs: BENCHMARK_MAIN plus --simd=scalar|avx2|
/// avx512, to measure a narrower kernel than the widest the processor has, and the level in use
/// written into the output's context.

#include <benchmark/benchmark.h>

#include <string_view>
#include <vector>

#include "drape/simd.h"

/// Parses --simd=, runs every registered benchmark (after registerMore, when given, has added the
/// programmatic ones) and returns the exit status.
inline int runBenchmarks(int argc, char** argv, void (*registerMore)() = nullptr) {
  std::vector<char*> rest;
  for (int k = 0; k < argc; ++k) {
    const std::string_view arg = argv[k];
    if (arg.rfind("--simd=", 0) == 0) {
      const std::string_view name = arg.substr(7);
      drape::setSimdLevel(name == "scalar" ? drape::SimdLevel::Scalar
                          : name == "avx2" ? drape::SimdLevel::Avx2
                                           : drape::SimdLevel::Avx512);
      continue;
    }
    rest.push_back(argv[k]);
  }
  if (registerMore != nullptr) registerMore();
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::AddCustomContext("simd", drape::simdLevelName(drape::simdLevel()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
