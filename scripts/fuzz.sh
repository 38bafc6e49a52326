#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS on a copy of its seed corpus (fuzz/corpus/TARGET), built by the
# fuzz preset (clang 14, address and undefined-behaviour sanitizers). Fails on any finding (a crash,
# a sanitizer report, a leak or an input slower than 10 s), leaving the input in build/fuzz/findings.
# Usage: scripts/fuzz.sh scene_loader|load_and_step|cli_arguments|mesh_file SECONDS
set -euo pipefail
cd "$(dirname "$0")/.."
target="${1:?usage: scripts/fuzz.sh TARGET SECONDS}"
seconds="${2:?usage: scripts/fuzz.sh TARGET SECONDS}"
[ -d "fuzz/corpus/$target" ] || { echo "fuzz.sh: no target $target (fuzz/corpus/$target)" >&2; exit 2; }
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${target}_fuzz"
work="build/fuzz/corpus-$target"
findings="build/fuzz/findings"
mkdir -p "$work" "$findings"
cp -n "fuzz/corpus/$target"/* "$work"/ 2>/dev/null || true
"build/fuzz/fuzz/${target}_fuzz" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -max_len=65536 -artifact_prefix="$findings/$target-" -print_final_stats=1
