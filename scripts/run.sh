#!/usr/bin/env bash
# The main job: set up, build (release), and run the default seed scene headless.
# Extra arguments are passed to `drape run` (for example --seconds 10 --dump out.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/release/apps/drape/drape run scenes/hanging.json "$@"
