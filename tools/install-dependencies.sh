#!/usr/bin/env bash
# Installs everything povtrace needs to build and test on Debian 12, from Debian's own packages.
# Safe to run again: apt-get skips what is already there.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config       # the build
  libglm-dev                             # vector and matrix math
  libopenimageio-dev                     # every image read or written
  libtbb-dev                             # the render's work queue across all cores
  zlib1g-dev                             # inflating a palette PNG's indices (image/png_indices)
  libgtest-dev                           # unit tests
  povray povray-includes                 # the reference renderer and the standard include library
  povray-examples                        # the conformance corpus (tools/conformance/run)
  python3                                # the golden-test and conformance runners
  openbabel                              # babel_povray3.inc, which scenes/exporters/openbabel include
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
