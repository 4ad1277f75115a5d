#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run every test: unit tests,
# examples, the command-line tool's tests, a consumer project built against the package both ways,
# the documentation (warnings are errors), the unit tests and the tool's tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), and a bounded libFuzzer run
# (build-fuzz/, two targets: OFF, then OBJ/PLY/STL input; about three minutes).
# For everyday work, `ctest -L quick` in build/ runs a subset of every area in under three minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
cmake --build build --target mcs_doc
(cd build && ctest --output-on-failure -j 2)
tools/tests/run_sanitizers.sh
tools/tests/run_fuzz.sh
echo "all tests passed"
