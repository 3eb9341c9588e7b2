#!/usr/bin/env bash
# Installs the built tree into a temporary prefix and builds small outside programs against
# it as simulation codes would: C++ and C through the CMake package, C and Fortran through a
# Makefile and pkg-config. Checks that the programs the documentation names are installed and
# that only the public API's headers are.
set -euo pipefail
build="$1"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/install_consumer"
fortran="${2:-ON}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
for p in helio-compositor helio-tap helio-preview helio-config helio-colormaps helio-demo render.py; do
  test -x "$prefix/bin/$p" || { echo "bin/$p is not installed"; exit 1; }
done
inc="$prefix/include/heliograph"
test -f "$inc/heliograph.h" && test -f "$inc/sim_side/renderer.hpp" && test -f "$inc/embedded/embedded_compositor.hpp"
headers=$(cd "$inc" && find . -name '*.h*' | sort)
echo "installed headers:" $headers
for internal in sim_side/render sim_side/geometry compositor kernels api; do
  [ ! -e "$inc/$internal" ] || { echo "internal headers installed: include/heliograph/$internal"; exit 1; }
done
libdir="$(dirname "$(find "$prefix" -name 'libheliograph.so' | head -1)")"
[ -n "$(find "$prefix" -name 'libheliograph*.a')" ] && { echo "static libraries installed"; exit 1; }

# CMake: C++ and C.
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j2 >/dev/null
"$work/build/consumer"
"$work/build/consumer_c"

# make + pkg-config: C and Fortran.
cp "$src/consumer.c" "$src/consumer.f90" "$src/Makefile" "$work/"
targets="consumer_c"
[ "$fortran" = "ON" ] && targets="$targets consumer_f"
PKG_CONFIG_PATH="$libdir/pkgconfig" make -s -C "$work" $targets
for t in $targets; do "$work/$t"; done
