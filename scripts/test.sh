#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run every test (unit tests,
# examples, the command-line tool, the documentation with warnings as errors, the sanitizer build
# and a bounded fuzzing run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
cmake --build build --target doc
(cd build && ctest --output-on-failure -j 2)
