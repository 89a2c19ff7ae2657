#!/usr/bin/env bash
# The pictures of docs/synthesis.md: a model shaded from the bundled examples
# by each method, the feature field and the κ map, and the StyLit pair.
#   scripts/synthesis-images.sh [BUILD_DIR]     (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
R=${1:-build}/photic-render
out=docs/images/synthesis
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
S=assets/styles
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
label() { oiiotool "$1" --text:x=8:y=24:size=18:color=0,0,0:font="$font" "$2" -o "$1"; }

# Plain shading, feature-guided, plain image analogies, quilting: the same
# view, the same example (pencil hatching of a sphere, with its source).
for model in spot bunny; do
  view=30,15
  [ "$model" = bunny ] && view=20,5
  common=(assets/meshes/$model.obj --size 400x400 --view $view)
  "$R" "${common[@]}" --shading lambert -o "$tmp/$model-b.png" >/dev/null
  label "$tmp/$model-b.png" "B: Lambert"
  for m in feature-guided analogy quilting; do
    "$R" "${common[@]}" --shading-example $S/hatching-pencil-style.png --example-source $S/hatching-sphere-source.png \
      --example-method $m -o "$tmp/$model-$m.png" >/dev/null
    label "$tmp/$model-$m.png" "$m"
  done
  oiiotool "$tmp/$model-b.png" "$tmp/$model-feature-guided.png" "$tmp/$model-analogy.png" "$tmp/$model-quilting.png" \
    --mosaic 4x1 -o "$out/$model-methods.png"
done

# The feature field of spot's view: feature pixels, v, κ.
"$R" assets/meshes/spot.obj --size 400x400 --view 30,15 --shading-example $S/hatching-pencil-style.png \
  --example-source $S/hatching-sphere-source.png -o "$tmp/fg.png" --example-maps "$tmp/maps" >/dev/null
label "$tmp/maps-features.png" "features"
label "$tmp/maps-v.png" "v"
label "$tmp/maps-kappa.png" "kappa"
oiiotool "$tmp/maps-features.png" "$tmp/maps-v.png" "$tmp/maps-kappa.png" --mosaic 3x1 -o "$out/spot-maps.png"

# The comic screentone and the StyLit drawing (no source: A′ smoothed for the latter's colours).
"$R" assets/meshes/spot.obj --size 400x400 --view 30,15 --shading-example $S/hatching-comic-style.png \
  --example-source $S/hatching-sphere-source.png -o "$tmp/comic.png" >/dev/null
"$R" assets/meshes/spot.obj --size 400x400 --view 30,15 --shading-example $S/stylit-sphere-style.png \
  --example-source $S/stylit-sphere-source.png -o "$tmp/stylit.png" >/dev/null
"$R" assets/meshes/spot.obj --size 400x400 --view 30,15 --shading-example $S/stylit-sphere-style.png \
  -o "$tmp/stylit-nosource.png" >/dev/null
label "$tmp/comic.png" "comic tones"
label "$tmp/stylit.png" "StyLit, with A"
label "$tmp/stylit-nosource.png" "StyLit, A smoothed"
oiiotool "$tmp/comic.png" "$tmp/stylit.png" "$tmp/stylit-nosource.png" --mosaic 3x1 -o "$out/spot-examples.png"
echo "wrote $out"
