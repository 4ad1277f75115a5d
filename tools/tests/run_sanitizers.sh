#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (issue 6): configures
# build-asan with -DMCS_SANITIZE=ON, builds everything the tests need, runs ctest. Any sanitizer
# report fails the test that triggered it (-fno-sanitize-recover=all, halt_on_error).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${ASAN_BUILD_DIR:-$ROOT/build-asan}
JOBS=${SANITIZER_JOBS:-2}
cmake -S "$ROOT" -B "$BUILD" -DMCS_SANITIZE=ON -DMCS_BUILD_BENCHMARKS=OFF -DMCS_BUILD_DOC=OFF >/dev/null
cmake --build "$BUILD" -j "$JOBS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# LeakSanitizer cannot run under ptrace (some CI sandboxes); detect that once and say so.
if ! ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=1" "$BUILD/bin/skeletonize" --help >/dev/null 2>&1; then
  echo "run_sanitizers.sh: LeakSanitizer unavailable here; running without leak detection"
  export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"
fi
cd "$BUILD"
ctest --output-on-failure -j "$JOBS" --timeout 900
