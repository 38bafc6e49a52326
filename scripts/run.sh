#!/usr/bin/env bash
# The main job: set up, build (release), and start the interactive demo on the default seed scene
# (scenes/hanging.json). Extra arguments are passed to `drape demo` (for example scenes/net.json or
# --autofire 1). Where there is no display, `drape demo` says so and renders the scene to
# drape-demo.mp4 instead. The headless run is `build/release/apps/drape/drape run scenes/hanging.json`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/release/apps/drape/drape demo "$@"
