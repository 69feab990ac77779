#!/bin/bash
# run.sh DIR [-var k v ...]: examples/slab/in.slab in DIR (made if missing) with a final dump of
# positions, velocities, masses and rho_i, T_i, p_i for ik.py and structure.py.
# LMP: the LAMMPS binary (default: the repository's build/lmp).  Serial, niced.
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-$here/../../../build/lmp}
dir=$1; shift
mkdir -p "$dir" && cd "$dir" && cp "$here/../../../examples/slab/in.slab" . || exit 1
cat > in.wrap <<'W'
include         in.slab
write_dump      all custom final.dump id x y vx vy mass c_spam[1] c_spam[2] c_spam[3] modify format float %.17g
W
nice -n 10 "$lmp" -in in.wrap -log log.lammps "$@" > out.txt 2>&1
