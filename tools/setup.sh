#!/usr/bin/env bash
# Shared set-up for run.sh and test.sh: install missing Debian packages (as root), configure and
# build the Release tree in build/. Sourced, not executed.
set -euo pipefail

SUTURESIM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SUTURESIM_BUILD="${SUTURESIM_BUILD:-$SUTURESIM_ROOT/build}"

suturesim_packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev libassimp-dev libgtest-dev libbenchmark-dev
  libglfw3-dev libimgui-dev libstb-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  ffmpeg xvfb xauth gnuplot-nox python3
)

suturesim_install_packages() {
  local missing=()
  for p in "${suturesim_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing Debian packages: ${missing[*]} (run as root, or: sudo apt-get install ${missing[*]})" >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

suturesim_build() {
  cmake -S "$SUTURESIM_ROOT" -B "$SUTURESIM_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$SUTURESIM_BUILD" -j "$(nproc)"
}

suturesim_install_packages
suturesim_build
