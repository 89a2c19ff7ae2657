#!/usr/bin/env bash
# The README's main job after the build: the GUI on the bundled default model
# where a display is available; otherwise it says so and renders the model
# headless to out/, as photic-render always can.
set -euo pipefail
cd "$(dirname "$0")/.."
model=assets/meshes/spot.obj
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x build/photic ]; then
  exec build/photic "$model"
fi
if [ ! -x build/photic ]; then
  echo "photic: the GUI was not built (needs libglfw3-dev and libimgui-dev); rendering headless instead"
else
  echo "photic: no display available (DISPLAY is not set); rendering headless instead"
fi
mkdir -p out
build/photic-render "$model" --view 225,15 -o out/spot.svg -o out/spot.png --stats out/spot-stats.json
