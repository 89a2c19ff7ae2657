#!/usr/bin/env bash
# Regenerates the README's pictures with the GUI's own scripted mode under
# Xvfb: a screenshot of the application and a drawing exported from it.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/images
mkdir -p "$out"
script=$(mktemp)
cache=$(mktemp -d)
trap 'rm -rf "$script" "$cache"' EXIT
cat > "$script" <<SCRIPT
view 30 10
lines suggestive-contours on
shading toon
tool brush
brush-radius 40
paint 560 300
paint 580 320
add-light spot add-detail
export-size 900x600
export $out/drawing.png
frames 2
screenshot $out/gui.png
SCRIPT
MESA_SHADER_CACHE_DIR="$cache" xvfb-run -a -s "-screen 0 1280x800x24" \
  build/photic assets/meshes/cow.obj --size 1280x800 --script "$script"
