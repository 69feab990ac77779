#!/usr/bin/env bash
# Install SPAM into a LAMMPS source tree (4Feb2025) as one of its packages, for both of its builds:
#   bash tools/install-upstream.sh /path/to/lammps
#   cmake -S /path/to/lammps/cmake -B build -D PKG_SPH=on -D PKG_SPAM=on [-D PKG_OPENMP=on] && cmake --build build
#   cd /path/to/lammps/src && make yes-sph yes-spam [yes-openmp] && make mpi
# It copies src/SPAM (and pair_spam_vdw_omp.* into src/OPENMP, where upstream keeps /omp styles)
# and registers the package where LAMMPS lists its own: cmake/CMakeLists.txt (STANDARD_PACKAGES,
# pkg_depends(SPAM SPH)), src/Makefile (PACKAGE) and src/Depend.sh (the /omp file follows SPAM;
# SPAM follows SPH), and SPAM's tests into unittest/force-styles.  Running it again updates the
# files and registers nothing twice.
# The examples need, besides SPAM and SPH: EXTRA-FIX for the rotations (fix addtorque) and
# DPD-BASIC for the thermal motion of -var kTnoise (in.oscillation3d, in.slab) and for
# examples/diagnostics/in.shear_wave (pair_style dpd/tstat):
#   cmake ... -D PKG_SPH=on -D PKG_SPAM=on -D PKG_EXTRA-FIX=on -D PKG_DPD-BASIC=on
#   make yes-sph yes-spam yes-extra-fix yes-dpd-basic
# Without one of them, LAMMPS stops at the style with an ERROR that names the package.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lammps=${1:?usage: install-upstream.sh /path/to/lammps}
lammps=$(cd "$lammps" && pwd)
[ -f "$lammps/src/version.h" ] && [ -f "$lammps/cmake/CMakeLists.txt" ] \
  || { echo "install-upstream: $lammps is not a LAMMPS source tree" >&2; exit 1; }

rm -rf "$lammps/src/SPAM"
cp -r "$repo/src/SPAM" "$lammps/src/SPAM"
cp "$repo"/src/OPENMP/pair_spam_vdw_omp.* "$lammps/src/OPENMP/"

cmakelists=$lammps/cmake/CMakeLists.txt
grep -q '^  SPAM$' "$cmakelists" || sed -i 's/^  SPH$/  SPAM\n  SPH/' "$cmakelists"
grep -q '^pkg_depends(SPAM SPH)$' "$cmakelists" \
  || sed -i '0,/^pkg_depends(/s//pkg_depends(SPAM SPH)\npkg_depends(/' "$cmakelists"

makefile=$lammps/src/Makefile
grep -q $'^\tspam \\\\$' "$makefile" || sed -i '0,/^\tsph \\$/s//\tspam \\\n\tsph \\/' "$makefile"
depend=$lammps/src/Depend.sh
grep -q 'test $1 = "SPAM"' "$depend" || printf '\nif (test $1 = "SPAM") then\n  depend OPENMP\nfi\n\nif (test $1 = "SPH") then\n  depend SPAM\n  depend OPENMP\nfi\n' >> "$depend"

# LAMMPS's force-style tests (cmake -D ENABLE_TESTING=on): SPAM's YAML files and their inputs,
# and the harness hunk that runs SPAM styles with fix spam/rk4 instead of fix nve
harness=$lammps/unittest/force-styles
if [ -d "$harness/tests" ]; then
  cp "$repo"/unittest/force-styles/tests/* "$harness/tests/"
  grep -q 'spam/rk4' "$harness/test_pair_style.cpp" \
    || patch -s -p1 -d "$lammps" < "$repo/unittest/force-styles/test_pair_style.patch"
fi

for f in "$cmakelists" "$makefile" "$depend"; do
  grep -q SPAM "$f" || grep -q spam "$f" || { echo "install-upstream: could not register SPAM in $f" >&2; exit 1; }
done
echo "install-upstream: SPAM installed in $lammps (cmake -D PKG_SPAM=on, or make yes-spam)"
