#!/usr/bin/env bash
# The whole test suite, in four passes (about 30 minutes on a 2-core machine):
#  1. gcc 12, optimised, warnings as errors: every test.
#  2. clang 14 with address and undefined-behaviour sanitizers, optimised (-O2), warnings as errors:
#     every test but the three heaviest physics checks, which pass 1 runs (the two 100,000-step soaks
#     and the 1024 x 1024 curtain: 6 of the 13 minutes this pass would take, on code the smaller
#     cases of the same tests cover). This is also the clang 14 build: both of Debian's compilers.
#  3. clang 14 with the thread sanitizer: the tests that step a cloth split between threads, or
#     drive the thread pool (wavefront, threaded worlds, the determinism hash on 1 to 3 threads,
#     interleaved sweeps and dihedral hinges split between threads, self-collision's searches shared
#     out between threads).
#  4. each libFuzzer target (scene loader, load-then-step, command line, mesh files) for 45 s under address and
#     undefined-behaviour sanitizers.
# Any failure, sanitizer report or fuzzer finding fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# JavaScript tools of the tests (the Khronos glTF validator), pinned by tools/package-lock.json.
(cd tools && npm ci --no-audit --no-fund --loglevel=error)

cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j2

heavy='Soak\.|HangsFromTwoCornersWithoutStretching/1024$'
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
ctest --preset sanitize -j2 -E "$heavy"

threaded='^Wavefront\.|^World\.|DeterminismHash|^SplitGovernor\.|^InterleavedSweep\.|^DihedralBend\.|^SelfCollision\.GivesTheSameBytesOnAnyThreadCount$'
cmake --preset tsan >/dev/null
cmake --build --preset tsan --target drape_internal_tests drape_library_tests drape_scene_tests
ctest --preset tsan -j2 -R "$threaded"

scripts/fuzz.sh scene_loader 45
scripts/fuzz.sh load_and_step 45
scripts/fuzz.sh cli_arguments 45
scripts/fuzz.sh mesh_file 45
