#!/usr/bin/env bash
# Builds Entity with heliograph's in-situ rendering: Kokkos 4.6.01 (OpenMP), heliograph
# installed from a build tree, Entity 1.4.4 (7f608f6) with entity.patch, one executable per
# problem generator; then Entity's own raytrace renderer branch (dev/raytrace_renderer,
# b50fad6) with its two build fixes, for the comparison (run.sh). Not part of CI: it needs the
# Entity and Kokkos sources, which CI cannot fetch, and ~10 minutes of building on 2 cores.
#
#   bash integrations/entity/build.sh ENTITY_GIT KOKKOS_GIT [WORK]
#
# ENTITY_GIT / KOKKOS_GIT: clones (or mirrors) of entity-toolkit/entity and kokkos/kokkos;
# WORK (default ./entity-work): where everything is built. heliograph itself is taken from
# HELIO_BUILD (default: this checkout's build/, made by scripts/test.sh or demo.sh).
# GCC 12 stops with an internal compiler error on Entity, so Entity and Kokkos use clang-15
# (and libomp-15-dev for its OpenMP), installed from Debian when missing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
entity_git="${1:?usage: build.sh ENTITY_GIT KOKKOS_GIT [WORK]}"
kokkos_git="${2:?usage: build.sh ENTITY_GIT KOKKOS_GIT [WORK]}"
work="$(mkdir -p "${3:-entity-work}" && cd "${3:-entity-work}" && pwd)"
helio_build="${HELIO_BUILD:-$repo/build}"
jobs="${JOBS:-2}"
pgens="${PGENS:-turbulence magnetosphere wald}"
entity_commit=7f608f69
raytrace_commit=b50fad67

. "$repo/scripts/deps.sh"
helio_install_packages clang-15 libomp-15-dev
[ -f "$helio_build/lib/libheliograph.so" ] ||
  { echo "no heliograph build in $helio_build: run scripts/test.sh first (or set HELIO_BUILD)"; exit 1; }

# 1. Kokkos 4.6.01, OpenMP and Serial (the newest reachable; Entity pins 5.0.1).
if [ ! -f "$work/kokkos/lib/cmake/Kokkos/KokkosConfig.cmake" ]; then
  rm -rf "$work/kokkos-src" && git clone -q --branch 4.6.01 "$kokkos_git" "$work/kokkos-src"
  cmake -S "$work/kokkos-src" -B "$work/kokkos-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-15 \
    -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON -DCMAKE_INSTALL_PREFIX="$work/kokkos"
  cmake --build "$work/kokkos-build" -j "$jobs"
  cmake --install "$work/kokkos-build"
fi

# 2. heliograph, installed: Entity links libheliograph.so, whose toml11 stays private (Entity
#    bundles toml11 4.1, heliograph uses 3.7).
cmake --install "$helio_build" --prefix "$work/heliograph" > /dev/null

# 3. Entity with the hook, one build per problem generator (an Entity build compiles one).
if [ ! -d "$work/entity-src" ]; then
  git clone -q "$entity_git" "$work/entity-src"
  git -C "$work/entity-src" checkout -q "$entity_commit"
  git -C "$work/entity-src" apply "$here/entity.patch"
fi
entity_cmake=(-D mpi=ON -D output=OFF -DCMAKE_CXX_COMPILER=clang++-15
              -DCMAKE_CXX_FLAGS="-Wno-c++11-narrowing"  # Kokkos 4.6 rejects int sizes in braced View extents otherwise
              -DCMAKE_PREFIX_PATH="$work/kokkos;$work/heliograph")
for p in $pgens; do
  cmake -S "$work/entity-src" -B "$work/build-$p" -D pgen="$p" -D heliograph=ON \
    -D heliograph_entity_dir="$here" "${entity_cmake[@]}" > "$work/build-$p.log"
  cmake --build "$work/build-$p" -j "$jobs" >> "$work/build-$p.log" ||
    { tail -30 "$work/build-$p.log"; exit 1; }
  echo "built $work/build-$p/src/entity.xc"
done

# 4. The raytrace branch, its renderer built without ADIOS2 and against Kokkos 4.6.
if [ ! -d "$work/raytrace-src" ]; then
  git clone -q "$entity_git" "$work/raytrace-src"
  git -C "$work/raytrace-src" checkout -q "$raytrace_commit"
  git -C "$work/raytrace-src" apply "$here/raytrace_fixes.patch"
fi
for p in $pgens; do
  cmake -S "$work/raytrace-src" -B "$work/raytrace-$p" -D pgen="$p" "${entity_cmake[@]}" > "$work/raytrace-$p.log"
  cmake --build "$work/raytrace-$p" -j "$jobs" >> "$work/raytrace-$p.log" ||
    { tail -30 "$work/raytrace-$p.log"; exit 1; }
  echo "built $work/raytrace-$p/src/entity.xc (Entity's own renderer)"
done
