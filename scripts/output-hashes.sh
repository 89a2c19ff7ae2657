#!/usr/bin/env bash
# Prints the sha256 of photic-render's SVG and PNG for the bundled models at a
# few views and line sets, one line per file. Run before and after a change
# that must not alter output (diff the two listings).
#   scripts/output-hashes.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
render="${1:-build}/photic-render"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
all=pel,contours,boundaries,suggestive-contours,ridges,valleys,apparent-ridges,creases,isophotes
for mesh in assets/meshes/*.obj; do
  name=$(basename "$mesh" .obj)
  for view in default 60,20 200,-30; do
    args=(); [ "$view" = default ] || args=(--view "$view")
    "$render" "$mesh" "${args[@]}" --size 512x512 -o "$out/$name-$view.svg" -o "$out/$name-$view.png" >/dev/null 2>&1
  done
  "$render" "$mesh" --view 30,15 --size 512x512 --lines "$all" --hidden --shading toon \
    -o "$out/$name-all.svg" -o "$out/$name-all.png" >/dev/null 2>&1
done
(cd "$out" && sha256sum -- *.svg *.png)
