#!/usr/bin/env bash
# SPAM as a plugin (plugin/): builds build/plugin/spamplugin.so against the LAMMPS tree of
# build/, and, for the test that loads it, build/plain/lmp: LAMMPS with the PLUGIN, SPH and OPENMP
# packages and without SPAM.  It lacks EXTRA-FIX and DPD-BASIC on purpose: test_plugin.py checks
# that an example needing one of them (the rotations: fix addtorque; -var kTnoise: pair_style
# dpd/tstat) stops with an ERROR that names it.  Called by tools/setup.sh (incremental, with ccache).
# Environment: SPAM_BUILD (default build/), LAMMPS_SOURCE_DIR (default build/lammps-src).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SPAM_BUILD:-$repo/build}
lammps_src=${LAMMPS_SOURCE_DIR:-$build/lammps-src}
[ -f "$lammps_src/src/version.h" ] || lammps_src=$(cd "$lammps_src/.." && pwd)
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=$repo
launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

# a LAMMPS binary without SPAM, as a user's existing installation would be
cmake -S "$lammps_src/cmake" -B "$build/plain" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DBUILD_SHARED_LIBS=on -DPKG_PLUGIN=on -DPKG_SPH=on -DPKG_OPENMP=on -DPKG_EXTRA-FIX=off \
  -DWITH_PNG=on -DWITH_JPEG=on -DWITH_GZIP=on -DWITH_FFMPEG=off > "$build/plain.cmake.log" 2>&1 \
  || { tail -30 "$build/plain.cmake.log"; exit 1; }
cmake --build "$build/plain" -j"$(nproc)" --target lmp
# the plugin, from plugin/CMakeLists.txt
cmake -S "$repo/plugin" -B "$build/plugin" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DLAMMPS_SOURCE_DIR="$lammps_src/src" > "$build/plugin.cmake.log" 2>&1 \
  || { tail -30 "$build/plugin.cmake.log"; exit 1; }
cmake --build "$build/plugin" -j"$(nproc)"
echo "build-plugin: $build/plugin/spamplugin.so for $build/plain/lmp (plugin load ...)"
