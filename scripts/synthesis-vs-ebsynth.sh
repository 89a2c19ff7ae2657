#!/usr/bin/env bash
# Issue 11's speed goal in one run: ebsynth (scripts/ebsynth-anchor.sh) and
# photic's synthesis benchmark on the same files, one after the other.
#   scripts/synthesis-vs-ebsynth.sh [BUILD_DIR] [SIZES] [RUNS]
#   (defaults: build, "256 512 1024", 3)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
sizes=${2:-"256 512 1024"}
runs=${3:-3}
inputs=${PHOTIC_SYNTHESIS_INPUTS:-/tmp/ebsynth-inputs}
scripts/ebsynth-anchor.sh --inputs "$inputs" --sizes "$sizes" --runs "$runs"
filter="synthesis/(analogy|feature-guided)/($(echo $sizes | tr ' ' '|'))/"
PHOTIC_SYNTHESIS_INPUTS="$inputs" "$build/photic-bench" --benchmark_filter="$filter" \
  --benchmark_repetitions="$runs" --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "_median"
