#!/usr/bin/env bash
# The long soak of issue 10 (outside the test suite, which runs a 100,000-step version): each seed
# scene for STEPS steps (default 1,000,000), one thread. First the suite's soak test at that length
# (finite, held by the pins, energy never above what it was once the shots landed), then `drape run`
# for the step time of the first and the last block of 10,000 steps and their ratio (flat: within 10 %).
# Usage: scripts/soak.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-1000000}"
drape=build/release/apps/drape/drape
tests=build/release/tests/drape_scene_tests
cmake --preset release >/dev/null
cmake --build --preset release --target drape_cli drape_scene_tests
DRAPE_SOAK_STEPS="$steps" "$tests" --gtest_filter='SeedScenes/Soak.*'
for scene in scenes/hanging.json scenes/net.json; do
  log=$(mktemp)
  "$drape" run "$scene" --steps "$steps" --threads 1 --stats-every 10000 >"$log"
  first=$(grep -m1 '^step=' "$log" | sed 's/.*step_ms=//')
  last=$(grep '^step=' "$log" | tail -n1 | sed 's/.*step_ms=//')
  echo "$scene: $steps steps, first 10,000 at $first ms a step, last 10,000 at $last ms ($(awk -v a="$first" -v b="$last" 'BEGIN { printf "%.2f", b / a }') times)"
  rm -f "$log"
done
