"""The stability limits behind fix spam/rk4's time step estimate (doc/fix_spam_rk4.rst, "Time
step"): a uniform 2d fluid (square lattice of the given density, random displacements 0.05,
h = 5, H = 10) run for t = 100 at each time step; prints the energy drift or the error that
stopped the run, and the estimate the fix printed.  Not a timing; not run by the tests.

    python3 bench/stability.py RHO N T "PAIR_COEFF" DT1,DT2,... [KERNEL]
    python3 bench/stability.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0" 0.6,0.8,1.0,1.3      # sound
    python3 bench/stability.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 kappa 500.0" 0.05,0.06  # heat
    python3 bench/stability.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 kappa 500.0 conduction pairwise" 0.01,0.012
    python3 bench/stability.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 eta 50.0" 0.5,0.7       # viscosity
    python3 bench/stability.py 0.1 8 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 kappa 5.0" 0.3,0.5        # gas
    python3 bench/stability.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0" 0.8,1.0,1.3 wendland/c2
"""
import os
import re
import subprocess
import sys
from pathlib import Path

LMP = os.environ.get("SPAM_LMP", str(Path(__file__).resolve().parents[1] / "build" / "lmp"))
TEMPLATE = """
units lj
dimension 2
atom_style sph
boundary p p p
comm_modify vel yes
lattice sq {rho}
region box block 0 {n} 0 {n} -0.5 0.5
create_box 1 box
create_atoms 1 box
mass * 1.0
variable dx atom 0.05*sin(12.9898*x+78.233*y)
variable dy atom 0.05*cos(39.346*x+11.135*y)
displace_atoms all move v_dx v_dy 0 units box
velocity all create 0.01 4712 dist gaussian loop geom
pair_style spam/vdw h {h} H {H} kernel {kernel}
pair_coeff * * {coeff}
neighbor 2.0 bin
fix int all spam/rk4 temp {T}
timestep {dt}
thermo_style custom step time f_int[3] f_int[5]
thermo_modify format float %.12g
thermo {every}
run {steps}
"""


def run(dt, tend=100.0, **kw):
    steps = int(round(tend/dt))
    script = TEMPLATE.format(dt=dt, steps=steps, every=max(1, steps//10), **kw)
    p = subprocess.run([LMP, "-log", "none", "-nocite"], input=script, capture_output=True, text=True)
    out = p.stdout
    est = re.search(r"stable timestep estimate (.*)", out)
    err = [l for l in out.splitlines() if l.startswith("ERROR")]
    rows = [l.split() for l in out.splitlines() if re.match(r"^\s+\d+\s", l) and len(l.split()) == 4]
    drift = None
    if rows:
        e = [float(r[2]) for r in rows]
        drift = (e[-1]-e[0])/abs(e[0]) if e[0] else None
    return est.group(1) if est else None, err[0][:100] if err else "", drift


if __name__ == "__main__":
    kw = dict(rho=float(sys.argv[1]), n=int(sys.argv[2]), h=5.0, H=10.0, T=float(sys.argv[3]), coeff=sys.argv[4],
              kernel=sys.argv[6] if len(sys.argv) > 6 else "lucy")
    for dt in map(float, sys.argv[5].split(",")):
        est, err, drift = run(dt, **kw)
        print(f"dt={dt}: drift={drift} {err}\n   est: {est}", flush=True)
