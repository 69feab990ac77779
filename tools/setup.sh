#!/usr/bin/env bash
# SPAM set-up in one command (Debian 12, as root):
#   installs the Debian packages, fetches LAMMPS 4Feb2025 from Debian's source package,
#   builds LAMMPS with SPAM into build/ (incrementally, with ccache), the SPAM plugin and a LAMMPS
#   without SPAM to test it (tools/build-plugin.sh), then runs the drop example.
# Options:  --no-example   build only
# Environment: LAMMPS_SOURCE_DIR=/path/to/lammps  use your own LAMMPS tree (4Feb2025 or newer)
#              SPAM_BUILD=/path                    build folder (default: build/ in the repository)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SPAM_BUILD:-$repo/build}
run_example=1
[ "${1:-}" = "--no-example" ] && run_example=0

# 1. Debian packages (only the missing ones, so reruns need no network)
packages=(build-essential cmake ccache libopenmpi-dev openmpi-bin libpng-dev libjpeg-dev
          zlib1g-dev xz-utils python3 python3-numpy python3-scipy python3-matplotlib
          python3-pytest python3-venv python3-pip python3-setuptools googletest libyaml-dev patch
          valgrind snakemake python3-sphinx python3-myst-parser python3-sphinx-rtd-theme
          libjs-mathjax)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# 2. LAMMPS source
lammps_src=${LAMMPS_SOURCE_DIR:-$build/lammps-src}
if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
  bash "$repo/tools/fetch-lammps.sh" "$lammps_src"
fi

# 3. configure and build; ccache keys on paths relative to the repository, so clones share it
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=$repo
mkdir -p "$build"
cmake -S "$repo/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLAMMPS_SOURCE_DIR="$lammps_src" \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache \
  -DWITH_PNG=on -DWITH_JPEG=on -DWITH_GZIP=on -DWITH_FFMPEG=off \
  -DPython_EXECUTABLE=/usr/bin/python3 > "$build/cmake.log" 2>&1 \
  || { tail -30 "$build/cmake.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
styles=$("$build/lmp" -h)
grep -q "spam/vdw" <<< "$styles" || { echo "setup: build/lmp lacks spam/vdw" >&2; exit 1; }
echo "setup: built $build/lmp with SPAM"

# 3b. SPAM as a plugin, and a LAMMPS without SPAM to load it into (tested by test_plugin.py)
LAMMPS_SOURCE_DIR="$lammps_src" SPAM_BUILD="$build" bash "$repo/tools/build-plugin.sh"

# 4. the main job: a drop condensing from a square of particles
if [ $run_example = 1 ]; then
  rundir=$build/run/drop
  mkdir -p "$rundir"
  cp "$repo/examples/drop/in.drop" "$rundir/"
  (cd "$rundir" && mpirun --allow-run-as-root --oversubscribe -np "$(nproc)" "$build/lmp" -in in.drop)
  echo "setup: picture of the final drop: $rundir/drop.png"
fi
