#!/usr/bin/env bash
# The pictures of docs/style.md: every medium, every thickness scheme, the
# 6B-on-rough against 2H-on-smooth pencils, and a photograph in pencil, all
# on the same view, rendered with photic-render (build dir as $1).
set -euo pipefail
B=${1:-build}
R="$B/photic-render"
OUT=docs/images/style
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$OUT"
M=assets/meshes/bunny.obj
V="--size 512x512 --view 20,10 --style"
label() { oiiotool "$1" --text:x=8:y=22:size=18:color=0.1,0.1,0.1:font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf "$2" -o "$1"; }
for m in ink dry-brush wet-brush thick-brush charcoal pencil; do
  "$R" "$M" $V --medium "$m" --grade 4B --stroke-width 4 -o "$T/medium-$m.png" > /dev/null 2>&1
  label "$T/medium-$m.png" "$m"
done
oiiotool "$T"/medium-{ink,dry-brush,wet-brush}.png --mosaic 3x1 -o "$T/row1.png"
oiiotool "$T"/medium-{thick-brush,charcoal,pencil}.png --mosaic 3x1 -o "$T/row2.png"
oiiotool "$T/row1.png" "$T/row2.png" --mosaic 1x2 --resize 50% -o "$OUT/media.png"
for t in constant random depth curvature strength isophote taper along-stroke calligraphy noise; do
  "$R" "$M" $V --thickness "constant,$t" --stroke-width 4 -o "$T/thick-$t.png" > /dev/null 2>&1
  label "$T/thick-$t.png" "$t"
done
oiiotool "$T"/thick-{constant,random,depth,curvature,strength}.png --mosaic 5x1 -o "$T/t1.png"
oiiotool "$T"/thick-{isophote,taper,along-stroke,calligraphy,noise}.png --mosaic 5x1 -o "$T/t2.png"
oiiotool "$T/t1.png" "$T/t2.png" --mosaic 1x2 --resize 40% -o "$OUT/thickness.png"
"$R" "$M" $V --medium pencil --grade 6B --paper rough --stroke-width 5 -o "$T/p6b.png" > /dev/null 2>&1
"$R" "$M" $V --medium pencil --grade 2H --paper smooth --stroke-width 5 -o "$T/p2h.png" > /dev/null 2>&1
label "$T/p6b.png" "6B, rough paper"
label "$T/p2h.png" "2H, smooth paper"
oiiotool "$T/p6b.png" "$T/p2h.png" --mosaic 2x1 -o "$OUT/pencil-grades.png"
"$R" "$M" $V --dash 10,4,2,4 --cap butt --stroke-width 4 -o "$T/dash.png" > /dev/null 2>&1
"$R" "$M" $V --modifiers displace,smooth --thickness constant,taper,random --stroke-width 4 -o "$T/mod.png" > /dev/null 2>&1
label "$T/dash.png" "dash 10,4,2,4, butt caps"
label "$T/mod.png" "displace + smooth, random"
oiiotool "$T/dash.png" "$T/mod.png" --mosaic 2x1 --resize 50% -o "$OUT/modifiers.png"
P=/usr/lib/python3/dist-packages/sklearn/datasets/images/china.jpg
if [ -f "$P" ]; then
  "$R" --from-image "$P" --size 512x341 --grade 2B --stroke-width 3 -o "$T/photo.png" > /dev/null 2>&1
  oiiotool "$T/photo.png" -o "$OUT/photo-pencil.png"
fi
ls -la "$OUT"
