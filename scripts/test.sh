#!/usr/bin/env bash
# The whole test suite: set up, build with warnings as errors, run every test with ctest; then the same
# with clang 14 (the library must build with both of Debian's compilers); then each libFuzzer target
# for 60 s under address and undefined-behaviour sanitizers (a finding fails the run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j2
cmake --preset clang >/dev/null
cmake --build --preset clang
ctest --preset clang -j2
scripts/fuzz.sh scene_loader 60
scripts/fuzz.sh load_and_step 60
