#!/usr/bin/env bash
# Installs the Debian packages the project needs, if any is missing, and the Khronos glTF validator
# (npm, outside git). Safe to run again.
set -euo pipefail
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
packages=(build-essential cmake python3 libcgal-dev libcgal-demo libeigen3-dev libboost-dev libboost-graph-dev
          libboost-test-dev libsuitesparse-dev libopenmesh-dev doxygen clang libclang-rt-14-dev
          python3-dev python3-numpy python3-pybind11 python3-pytest python3-distributed python3-meshio)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js for the glTF validator: Debian's nodejs and npm, unless an npm is there already (NodeSource's
# nodejs ships its own npm and conflicts with Debian's npm package).
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The Khronos glTF validator, a pinned version, into npm's global folder (found there by CMake). The
# test skeleton_export_gltf_validator is skipped, and says so, where it is missing: a failed download
# warns here instead of stopping the other installs.
gltf_validator="gltf-validator@2.0.0-dev.3.10"
if command -v npm >/dev/null 2>&1; then
  npm_root="$(npm root -g)"
  if ! grep -qs '"version": "2.0.0-dev.3.10"' "$npm_root/gltf-validator/package.json"; then
    echo "installing: $gltf_validator (npm, into $npm_root)"
    npm_sudo=""
    [ -w "$(dirname "$npm_root")" ] || npm_sudo="$sudo_cmd"
    $npm_sudo npm install -g --no-audit --no-fund "$gltf_validator" >/dev/null \
      || echo "warning: npm could not install $gltf_validator: the glTF validation test will be skipped" >&2
  fi
else
  echo "warning: no npm: the glTF validation test will be skipped" >&2
fi
