#!/usr/bin/env bash
# Builds umesh in release mode and installs it into PREFIX:
#   PREFIX/lib/libumesh.so*, libumesh.a, PREFIX/include/umesh.h, PREFIX/bin/umesh,
#   PREFIX/lib/cmake/umesh/, PREFIX/lib/pkgconfig/umesh.pc and umesh-static.pc
# Usage: scripts/install.sh PREFIX [BUILD_DIR]
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 PREFIX [BUILD_DIR]" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
prefix=$1
build=${2:-"$root/build/install"}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib >/dev/null
cmake --build "$build"
cmake --install "$build"
