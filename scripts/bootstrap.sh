#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, or says how to.
# Called by `make`; does nothing when everything is already there.
# `scripts/bootstrap.sh --list` prints the package list, one a line (tests/packages/ reads it).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev python3-glad libimgui-dev libtinyobjloader-dev
  catch2 libosmesa6-dev libstb-dev libassimp-dev libtinygltf-dev
  # core/rig's sparse Cholesky (header-only)
  libeigen3-dev
  # assimp's CMake package links /usr/lib/x86_64-linux-gnu/libz.so, and nothing pulls it in
  zlib1g-dev
  # DejaVu Sans, the typeface of the plots' text (read at run time: core/io/font_file.hpp)
  fonts-dejavu-core
  # tests: the assimp sample files, and a virtual X server for the viewer test
  # (libxtst6: synthetic key and mouse input for the viewer's input test)
  assimp-testmodels xvfb xauth libxtst6
  # tests: xdg-user-dir, the pictures folder S saves into (the viewer reads user-dirs.dirs itself)
  xdg-user-dirs
  # make fuzz / make test-asan (and .ci/run): clang 14, its sanitizer and libFuzzer
  # runtimes (libclang-rt-14-dev, only recommended by clang), llvm-symbolizer (llvm)
  clang libclang-rt-14-dev llvm
  # scripts/check-format.sh: clang-format 14
  clang-format
  # tests: the installed manual pages rendered by man -l (tests/install)
  man-db
)

if [[ ${1:-} == --list ]]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

if [[ $(id -u) -ne 0 ]]; then
  # A minimal system has no sudo: su asks for root's password.
  echo "skinlab: missing Debian packages; install them as root, for example with:" >&2
  echo "  su -c 'apt-get update && apt-get install -y --no-install-recommends ${missing[*]}'" >&2
  exit 1
fi
echo "skinlab: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
