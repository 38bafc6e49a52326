#!/usr/bin/env bash
# Frames per second of the interactive demo: each seed scene for 600 frames under Xvfb (Mesa llvmpipe
# unless the machine has a GPU the X server uses), shots every simulated second, no vsync, 1280x720.
# Prints the `demo: scene=... fps=... sim_ms_per_step=... renderer=... size=...` lines of each scene.
#   bench/demo_fps.sh [path/to/drape]      (default: build/release/apps/drape/drape)
set -euo pipefail
cd "$(dirname "$0")/.."
drape="${1:-build/release/apps/drape/drape}"
if [[ ! -x "$drape" ]]; then
  echo "demo_fps.sh: $drape is not an executable (build it: cmake --preset release && cmake --build build/release)" >&2
  exit 2
fi
if ! command -v xvfb-run >/dev/null; then
  echo "demo_fps.sh: xvfb-run not found (apt-get install xvfb xauth)" >&2
  exit 2
fi
for scene in scenes/hanging.json scenes/net.json; do
  xvfb-run -a -s "-screen 0 1280x720x24" "$drape" demo "$scene" --frames 600 --autofire 1 --no-vsync --report-fps \
    --size 1280x720
done
