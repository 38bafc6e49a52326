#!/usr/bin/env bash
# `drape export --out FILE.glb` writes glTF files in which the Khronos glTF validator (npm:
# gltf-validator, installed into tools/ by scripts/test.sh) finds no error: a grid scene with
# projectiles and the ground, a mesh scene, a curtain that tears, linear and stepped. Exits 77 (skipped) only where node or
# the validator is not installed.
set -euo pipefail
drape="$1"
source="$2"
command -v node >/dev/null || { echo "node is not installed (Debian: nodejs; scripts/test.sh installs it)"; exit 77; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for scene in hanging tablecloth flag tearing; do
  "$drape" export "$source/scenes/$scene.json" --seconds 2 --fps 15 --out "$out/$scene.glb"
  node "$source/tools/validate_gltf.js" "$out/$scene.glb"
done
"$drape" export "$source/scenes/net.json" --seconds 1 --fps 10 --stepped --out "$out/net.glb"
node "$source/tools/validate_gltf.js" "$out/net.glb"
