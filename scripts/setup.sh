#!/usr/bin/env bash
# Installs the Debian packages libhamilton needs, only those missing
# (the npm packages of the 3-D player are installed by the build: `npm ci`).
# Safe to run again: it does nothing when everything is there.
set -euo pipefail

packages=(
  build-essential cmake
  python3-dev python3-numpy python3-pybind11 pybind11-dev python3-pytest python3-matplotlib
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libsundials-dev liburdfdom-dev libtinyxml-dev
  libcli11-dev nlohmann-json3-dev libsuitesparse-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  doxygen
  clang libclang-rt-14-dev
  libassimp-dev chromium
)
# The 3-D player is bundled with npm at build time (apps/viewer): Debian's
# nodejs and npm, unless a node with npm is already there.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq "${missing[@]}" >/dev/null
