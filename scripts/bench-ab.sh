#!/usr/bin/env bash
# Runs two photic-bench binaries alternately on the same benchmarks and prints
# each benchmark's medians per binary, one round after another. This machine
# switches between fast and slow phases within seconds, so only binaries
# measured alternately in one run may be compared (compare minima).
#   scripts/bench-ab.sh OLD_BENCH NEW_BENCH FILTER [ROUNDS=2] [REPETITIONS=5]
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 OLD_BENCH NEW_BENCH FILTER [ROUNDS] [REPETITIONS]" >&2; exit 2; }
old=$1 new=$2 filter=$3 rounds=${4:-2} reps=${5:-5}
cd "$(dirname "$0")/.."
for ((i = 0; i < rounds; ++i)); do
  for b in "$old" "$new"; do
    "$b" --benchmark_filter="$filter" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
      2>/dev/null | awk -v who="$([ "$b" = "$old" ] && echo old || echo new)" \
      '/_median/ {name = $1; sub(/\/min_time[^ ]*/, "", name); sub(/_median$/, "", name); print name, who, $2, $3}'
  done
done | sort -s -k1,1 -k2,2r | awk '{k = $1 " " $2; if (!(k in v)) order[n++] = k; v[k] = v[k] " " $3} END {for (i = 0; i < n; ++i) print order[i] ":" v[order[i]] " ms"}'
