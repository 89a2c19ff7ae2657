#!/usr/bin/env bash
# The speed anchor of example-based shading (issue 11, SPEC section 6):
# ebsynth (Jamriska; StyLit's patch-based synthesis, CPU build) timed on the
# StyLit set resized to N x N, on the same input files our benchmark reads.
#
# Usage: scripts/ebsynth-anchor.sh [options] [EBSYNTH_DIR]
#   EBSYNTH_DIR      scratch folder, outside the repository, holding the
#                    ebsynth build (default $EBSYNTH_DIR, else
#                    /tmp/ebsynth-anchor). When it has no bin/ebsynth, the
#                    sources are copied there and built (about 4 minutes of
#                    one core, at nice 10).
#   --inputs DIR     where the resized inputs go (default /tmp/ebsynth-inputs):
#                    DIR/<N>/style.png  (A', from source_style.png)
#                    DIR/<N>/source.png (A guide, from source_fullgi.png)
#                    DIR/<N>/target.png (B guide, from target_fullgi.png)
#                    DIR/<N>/ebsynth.png (B', ebsynth's output of the last
#                    run) and DIR/<N>/ebsynth.log (its console output)
#   --sizes "N ..."  square sizes (default "256 512 1024")
#   --runs R         runs per size (default 3)
#   --stylit DIR     the StyLit set (default /work/shared/styles/stylit)
#   --source DIR     the ebsynth sources (default /work/shared/anchors/ebsynth)
#
# Aspect: the 1200 x 912 images are cropped to their centred 912 x 912
# square (144 columns off each side; the sphere and the target figure stay
# whole), then resized to N x N: cv2.INTER_AREA when shrinking, INTER_CUBIC
# when enlarging. Cropping rather than padding keeps every pixel of A' a
# pixel of the drawing.
#
# Each run is `bin/ebsynth -style style.png -guide source.png target.png
# -weight 1 -output ebsynth.png`, timed by wall clock; per size it prints
#   ebsynth <N>: median X s of R runs (threads T)
# (the single runs go to stderr), T being omp_get_max_threads() as
# ebsynth's own OpenMP runtime sees it: ebsynth uses that many threads
# (OMP_NUM_THREADS, else the CPUs this process may run on).
set -euo pipefail

dir=${EBSYNTH_DIR:-/tmp/ebsynth-anchor}
inputs=/tmp/ebsynth-inputs
sizes="256 512 1024"
runs=3
stylit=/work/shared/styles/stylit
source=/work/shared/anchors/ebsynth
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit "${1:-0}"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --inputs) inputs=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --stylit) stylit=$2; shift 2 ;;
    --source) source=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "unknown option $1" >&2; usage 2 >&2 ;;
    *) dir=$1; shift ;;
  esac
done
case "$runs" in ''|*[!0-9]*|0) echo "--runs wants a positive whole number" >&2; exit 2 ;; esac
for n in $sizes; do
  case "$n" in ''|*[!0-9]*|0) echo "--sizes wants positive whole numbers" >&2; exit 2 ;; esac
done
repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel 2>/dev/null || true)
dir=$(realpath -m "$dir")
if [ -n "$repo" ]; then
  case "$dir/" in "$(realpath -m "$repo")"/*) echo "$dir is inside the repository; choose a scratch folder outside it" >&2; exit 2 ;; esac
fi
mkdir -p "$dir"

# Build once.
if [ ! -x "$dir/bin/ebsynth" ]; then
  echo "building ebsynth in $dir (a few minutes)" >&2
  cp -r "$source"/. "$dir"/
  chmod -R u+w "$dir"
  (cd "$dir" && mkdir -p bin && nice -n 10 sh build-linux-cpu_only.sh)
fi
if [ ! -x "$dir/bin/omp-threads" ]; then
  printf '#include <omp.h>\n#include <stdio.h>\nint main(void) { printf("%%d\\n", omp_get_max_threads()); return 0; }\n' > "$dir/bin/omp-threads.c"
  gcc -fopenmp -O1 "$dir/bin/omp-threads.c" -o "$dir/bin/omp-threads"
fi
threads=$("$dir/bin/omp-threads")

# Resized inputs.
mkdir -p "$inputs"
# shellcheck disable=SC2086  # $sizes: one argument per size
/usr/bin/python3 - "$stylit" "$inputs" $sizes <<'EOF'
import os, sys
import cv2
stylit, out, sizes = sys.argv[1], sys.argv[2], [int(s) for s in sys.argv[3:]]
for n in sizes:
    os.makedirs(os.path.join(out, str(n)), exist_ok=True)
    for name, role in (("source_style", "style"), ("source_fullgi", "source"), ("target_fullgi", "target")):
        image = cv2.imread(os.path.join(stylit, name + ".png"), cv2.IMREAD_COLOR)
        if image is None:
            sys.exit(f"could not read {name}.png in {stylit}")
        h, w = image.shape[:2]
        side = min(w, h)
        x0, y0 = (w - side) // 2, (h - side) // 2
        square = image[y0:y0 + side, x0:x0 + side]
        filt = cv2.INTER_AREA if n <= side else cv2.INTER_CUBIC
        resized = cv2.resize(square, (n, n), interpolation=filt)
        if not cv2.imwrite(os.path.join(out, str(n), role + ".png"), resized, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
            sys.exit(f"could not write {role}.png")
EOF

# Timed runs.
for n in $sizes; do
  d=$inputs/$n
  : > "$d/ebsynth.log"
  times=()
  for ((r = 1; r <= runs; r++)); do
    t0=$EPOCHREALTIME
    "$dir/bin/ebsynth" -style "$d/style.png" -guide "$d/source.png" "$d/target.png" \
      -weight 1 -output "$d/ebsynth.png" >> "$d/ebsynth.log" 2>&1
    t1=$EPOCHREALTIME
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.2f", m }')
  echo "ebsynth $n: runs ${times[*]} s" >&2
  echo "ebsynth $n: median $median s of $runs runs (threads $threads)"
done
