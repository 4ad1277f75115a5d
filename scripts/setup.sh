#!/usr/bin/env bash
# The README's first command: install what is missing, build, and skeletonize the default mesh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
build/bin/skeletonize --json build/elephant.json --svg build/elephant.svg
echo "wrote build/elephant.json and build/elephant.svg"
