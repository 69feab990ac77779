#!/usr/bin/env python3
"""Benchmark: one spam/vdw force evaluation and one spam/rk4 step against one step of LAMMPS's
own SPH package (sph/rhosum + sph/taitwater + fix sph) on the same particles, in one process.

N = 2500 on a square lattice filling a periodic 50 x 50 box (rho = 1), h = 5, H = 10; the peer
uses cutoff 10 = H.  Each figure is the median of several interleaved repetitions; the ratios
are what to compare across machines.  Not a test: nothing here asserts on time.

    PYTHONPATH=build/python python3 bench/bench_force.py [--reps 5] [--steps 50]
"""
import argparse
import statistics
import time

from lammps import lammps

COMMON = """
units lj
dimension 2
atom_style sph
boundary p p p
comm_modify vel yes
lattice sq 1.0
region box block 0 50 0 50 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass * 1.0
neighbor 1.0 bin
timestep 0.005
"""

SPAM = COMMON + """
pair_style spam/vdw h 5.0 H 10.0
pair_coeff * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
"""

SPAM_FORCE = SPAM + "fix int all nve\nset group all sph/e 0.5\n"          # one evaluation a step
SPAM_RK4 = SPAM + "fix int all spam/rk4 temp 0.54\n"                     # four evaluations a step
PEER = COMMON + """
pair_style hybrid/overlay sph/rhosum 1 sph/taitwater
pair_coeff * * sph/rhosum 10.0
pair_coeff * * sph/taitwater 1.0 10.0 1.0 10.0
set group all sph/rho 1.0
fix int all sph
"""


def make(script):
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    for line in script.strip().splitlines():
        lmp.command(line)
    lmp.command("run 0")
    return lmp


def seconds_per_step(lmp, steps):
    start = time.perf_counter()
    lmp.command(f"run {steps} pre no post no")
    return (time.perf_counter() - start) / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--steps", type=int, default=50)
    args = parser.parse_args()

    cases = {"spam/vdw force": (SPAM_FORCE, args.steps), "spam/rk4 step": (SPAM_RK4, max(1, args.steps // 4)),
             "SPH peer step": (PEER, args.steps)}
    systems = {name: make(script) for name, (script, _) in cases.items()}
    times = {name: [] for name in cases}
    for _ in range(args.reps):
        for name, (_, steps) in cases.items():
            times[name].append(seconds_per_step(systems[name], steps))
    median = {name: statistics.median(t) for name, t in times.items()}
    peer = median["SPH peer step"]
    print(f"N = 2500, L = 50, h = 5, H = 10 (peer cutoff 10); median of {args.reps} repetitions")
    print(f"{'case':<18}{'ms':>10}{'/ peer step':>14}")
    for name, t in median.items():
        print(f"{name:<18}{1e3 * t:>10.2f}{t / peer:>14.2f}")
    for lmp in systems.values():
        lmp.close()


if __name__ == "__main__":
    main()
