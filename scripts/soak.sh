#!/usr/bin/env bash
# The long soak of issue 10 (outside the test suite, which runs a 100,000-step version): each seed
# scene for STEPS steps (default 1,000,000), one thread; prints the step time of the first and the last
# block of 10,000 steps and their ratio, and fails on a non-finite state (drape run exits 1).
# Usage: scripts/soak.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-1000000}"
drape=build/release/apps/drape/drape
[ -x "$drape" ] || { cmake --preset release >/dev/null && cmake --build --preset release --target drape_cli; }
for scene in scenes/hanging.json scenes/net.json; do
  log=$(mktemp)
  "$drape" run "$scene" --steps "$steps" --threads 1 --stats-every 10000 >"$log"
  first=$(grep -m1 '^step=' "$log" | sed 's/.*step_ms=//')
  last=$(grep '^step=' "$log" | tail -n1 | sed 's/.*step_ms=//')
  echo "$scene: $steps steps, first 10,000 at $first ms a step, last 10,000 at $last ms ($(awk -v a="$first" -v b="$last" 'BEGIN { printf "%.2f", b / a }') times)"
  rm -f "$log"
done
