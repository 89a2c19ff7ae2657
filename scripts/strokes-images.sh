#!/usr/bin/env bash
# Regenerates docs/strokes.md's pictures: per model and view, the clean lines,
# the curvature-break baseline, normalized cuts with either affinity at
# K = 90 (each stroke its own colour), and the default four-level overlay,
# side by side at 384² each, labelled.
#   scripts/strokes-images.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
render="${1:-build}/photic-render"
out=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() {  # NAME MESH VIEW
  local name=$1 mesh=$2 view=$3 base=(assets/meshes/$2.obj --view "$3" --size 384x384)
  "$render" "${base[@]}" -o "$tmp/$name-1.png" >/dev/null 2>&1
  "$render" "${base[@]}" --strokes --segmentation curvature-breaks --color-strokes --stroke-opacity 1 \
    -o "$tmp/$name-2.png" >/dev/null 2>&1
  "$render" "${base[@]}" --strokes --levels 90 --color-strokes --stroke-opacity 1 -o "$tmp/$name-3.png" >/dev/null 2>&1
  "$render" "${base[@]}" --strokes --levels 90 --affinity figure8 --color-strokes --stroke-opacity 1 \
    -o "$tmp/$name-4.png" >/dev/null 2>&1
  "$render" "${base[@]}" --strokes -o "$tmp/$name-5.png" >/dev/null 2>&1
  local labels=("clean lines" "curvature breaks" "ncut, arc, K=90" "ncut, figure-8, K=90" "4 levels overlaid")
  local args=()
  for i in 1 2 3 4 5; do
    args+=("$tmp/$name-$i.png" --text:x=8:y=20:size=15:color=0.2,0.2,0.2:font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf "${labels[$((i - 1))]}")
  done
  oiiotool "${args[@]}" --mosaic:pad=4 5x1 --ch R,G,B -o "$out/strokes-$name.png"
  echo "wrote $out/strokes-$name.png"
}
row bunny bunny 0,0
row nefertiti nefertiti 0,-90
row rocker-arm rocker-arm 30,20
row cow cow 30,15
row cow-side cow 90,10
row spot spot 200,20
