#!/usr/bin/env bash
# Runs the simulation benchmarks (drape_bench, drape_curtain_bench, drape_holding_bench and, where
# Bullet was found at configure time, drape_bullet_peer) and writes their results as CSV files into a
# directory: $1, by default build/release/bench-results. Build first:
#   cmake --preset release && cmake --build build/release --target drape_bench drape_curtain_bench drape_holding_bench drape_bullet_peer
# The host's load (uptime) is recorded before and after every program in uptime.txt: timings taken
# under load are slower, so rerun when it is high. The method is in bench/README.md.
# DRAPE_BUILD_DIR overrides build/release. Extra arguments after $1 go to the Google Benchmark programs.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${DRAPE_BUILD_DIR:-$root/build/release}"
out="${1:-$build/bench-results}"
shift || true
mkdir -p "$out"
: >"$out/uptime.txt"

load() { echo "$1: $(uptime)" | tee -a "$out/uptime.txt"; }

for program in drape_bench drape_curtain_bench drape_holding_bench; do
  if [ ! -x "$build/bench/$program" ]; then
    echo "run_benchmarks: $build/bench/$program is not built" >&2
    exit 1
  fi
  load "before $program"
  "$build/bench/$program" --benchmark_counters_tabular=true \
    --benchmark_out="$out/$program.csv" --benchmark_out_format=csv "$@"
  load "after $program"
done

if [ -x "$build/bench/drape_bullet_peer" ]; then
  load "before drape_bullet_peer"
  "$build/bench/drape_bullet_peer" --csv "$out/drape_bullet_peer.csv"
  "$build/bench/drape_bullet_peer" --no-tethers --csv "$out/drape_bullet_peer_no_tethers.csv"
  "$build/bench/drape_bullet_peer" --bending=skip-one --csv "$out/drape_bullet_peer_bending.csv"
  "$build/bench/drape_bullet_peer" --seed-cloth --csv "$out/drape_bullet_peer_seed_cloth.csv"
  load "after drape_bullet_peer"
else
  echo "run_benchmarks: drape_bullet_peer not built (Bullet not found at configure time); skipped"
fi
echo "run_benchmarks: CSV files in $out"
