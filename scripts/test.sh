#!/usr/bin/env bash
# Installs the dependencies, builds the test suite and runs it with ctest.
#   scripts/test.sh             Release build in build-tests/
#   scripts/test.sh --sanitize  Debug build with ASan+UBSan in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
mode=release
[ "${1:-}" = "--sanitize" ] && mode=asan
jobs=$(nproc)
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
if [ "$mode" = asan ]; then
  dir=build-asan
  # -O1 keeps the sanitized suite fast enough for CI while keeping stack traces useful.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
    -DPHOTIC_SANITIZE=ON -DPHOTIC_BUILD_BENCH=OFF
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
else
  dir=build-tests
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$dir" -j "$jobs"
cd "$dir"
ctest --output-on-failure -j "$jobs" --timeout 600
