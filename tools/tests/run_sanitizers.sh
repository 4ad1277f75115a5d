#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (issue 6): configures
# build-asan with -DMCS_SANITIZE=ON, builds the tool and the unit tests, runs their ctest. Any
# sanitizer report fails the test that triggered it (-fno-sanitize-recover=all, halt_on_error).
#
# Left out here, because they add build time but no library code that the unit tests and the tool's
# tests do not already run under the sanitizers: the benchmarks, the Python module (the tool's
# pipeline behind bindings; an instrumented extension would need the sanitizer runtime preloaded
# into the interpreter), the examples (six translation units;
# the unit tests call the same functions, on the elephant too; the main build compiles and runs
# them), the documentation, and the consumer_project test (it builds projects of its own, without
# the sanitizers).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${ASAN_BUILD_DIR:-$ROOT/build-asan}
JOBS=${SANITIZER_JOBS:-2}
# CGAL's data set: the one that build/ (scripts/build.sh) already unpacked, if any.
DATA=()
[ -f "$ROOT/build/data/meshes/elephant.off" ] && DATA=(-DMCS_DATA_DIR="$ROOT/build/data")
cmake -S "$ROOT" -B "$BUILD" -DMCS_SANITIZE=ON -DMCS_BUILD_BENCHMARKS=OFF -DMCS_BUILD_EXAMPLES=OFF \
      -DMCS_BUILD_DOC=OFF -DMCS_BUILD_PYTHON=OFF "${DATA[@]}" >/dev/null
cmake --build "$BUILD" -j "$JOBS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# LeakSanitizer cannot run under ptrace (some CI sandboxes); detect that once and say so.
if ! ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=1" "$BUILD/bin/skeletonize" --help >/dev/null 2>&1; then
  echo "run_sanitizers.sh: LeakSanitizer unavailable here; running without leak detection"
  export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"
fi
cd "$BUILD"
ctest --output-on-failure -j "$JOBS" --timeout 900 -E '^consumer_project$'
