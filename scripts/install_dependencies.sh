#!/usr/bin/env bash
# Installs the Debian packages the project needs, if any is missing. Safe to run again.
set -euo pipefail
packages=(build-essential cmake python3 libcgal-dev libcgal-demo libeigen3-dev libboost-dev libboost-graph-dev
          libboost-test-dev libsuitesparse-dev libopenmesh-dev doxygen clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi
