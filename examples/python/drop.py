#!/usr/bin/env python3
"""SPAM from Python: a van der Waals drop built, run and analysed through the `lammps` module.

N particles (total mass 2500, as in Nugent & Posch, Phys. Rev. E 62, 4968 (2000)) start on a
square at temperature T and condense into a circular drop (h = 5, H = 10, eta = 1,
eta_v = 0.1, kappa = 5, RK4 with dt = 0.05, free boundaries).  After the run the per-atom
density and temperature of compute spam/atom come back as numpy arrays (ordered by atom ID);
the script plots the particles coloured by rho and by T, and rho_i and T_i against the distance
from the centre of mass, to a PNG, and prints a JSON summary.

    PYTHONPATH=build/python python3 examples/python/drop.py [--N 625] [--T 0.6] [--steps 1500]
                                                             [--out drop.png]

Needs LAMMPS's Python module (`lammps`) of a LAMMPS with the packages SPAM and SPH
(atom_style sph), and matplotlib for the picture.

Runs on any number of MPI ranks (mpirun -np 2 python3 examples/python/drop.py): every rank
takes part in LAMMPS; gather() brings all atoms to every rank and rank 0 plots.
"""
import argparse
import json
import math

import numpy as np


def build(lmp, N, T, h=5.0, H=10.0):
    """The drop set-up, one LAMMPS command per line."""
    n = int(round(math.sqrt(N)))
    if n * n != N:
        raise ValueError(f"N = {N} is not a square number")
    side = 40.0
    lmp.commands_string(f"""
        units           lj
        dimension       2
        atom_style      sph
        atom_modify     map array
        boundary        s s p
        comm_modify     vel yes
        lattice         sq {N / side ** 2}
        region          box block -40 40 -40 40 -0.5 0.5 units box
        create_box      1 box
        region          square block {-side / 2} {side / 2 - 1e-6} {-side / 2} {side / 2 - 1e-6} -0.5 0.5 units box
        create_atoms    1 region square
        mass            * {2500.0 / N}
        pair_style      spam/vdw h {h} H {H}
        pair_coeff      * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
        neighbor        1.0 bin
        timestep        0.05
        fix             int all spam/rk4 temp {T} thermostat {T} 5.0
        compute         spam all spam/atom
        thermo_style    custom step time f_int[1] f_int[3] f_int[5]
        thermo_modify   norm no colname f_int[1] E_kin colname f_int[3] E_tot colname f_int[5] T_spam
        thermo          500
    """)
    if lmp.get_natoms() != N:
        raise RuntimeError(f"created {lmp.get_natoms()} atoms, not {N}")


def per_atom(lmp):
    """Positions, density and temperature of all atoms as numpy arrays, ordered by atom ID."""
    N = lmp.get_natoms()
    x = np.array(lmp.gather_atoms("x", 1, 3)).reshape(N, 3)[:, :2]
    spam = np.array(lmp.gather("c_spam", 1, 10)).reshape(N, 10)   # rho T p u gradv(4) gradT(2)
    return x, spam[:, 0], spam[:, 1]


def plot(path, x, rho, T, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = x - x.mean(axis=0)            # equal masses: centre of mass
    r = np.hypot(c[:, 0], c[:, 1])
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for a, val, lab in ((ax[0], rho, r"$\rho_i$"), (ax[1], T, r"$T_i$")):
        sc = a.scatter(c[:, 0], c[:, 1], c=val, s=6, cmap="viridis", linewidths=0)
        a.set_aspect("equal")
        a.set_xlabel("x")
        a.set_ylabel("y")
        fig.colorbar(sc, ax=a, label=lab)
    ax[2].plot(r, rho, ".", ms=3, label=r"$\rho_i$")
    ax[2].plot(r, T, ".", ms=3, label=r"$T_i$")
    ax[2].set_xlabel("distance from the centre of mass")
    ax[2].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--N", type=int, default=625, help="number of particles, a square number")
    ap.add_argument("--T", type=float, default=0.6, help="temperature")
    ap.add_argument("--steps", type=int, default=1500, help="RK4 steps")
    ap.add_argument("--out", default="drop.png", help="PNG file")
    args = ap.parse_args(argv)

    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    build(lmp, args.N, args.T)
    lmp.command(f"run {args.steps}")
    x, rho, T = per_atom(lmp)
    # fix spam/rk4's global vector: [KE, U, E, L_z, mean T] (0-based here)
    ke, etot, tmean = (lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, i) for i in (0, 2, 4))
    me = lmp.extract_setting("world_rank")
    lmp.finalize()          # closes LAMMPS and finalizes MPI (needed under mpirun)

    r = np.hypot(*(x - x.mean(axis=0)).T)
    core = r < 0.5 * r.max()
    summary = {"N": args.N, "steps": args.steps, "T_set": args.T, "T_mean": tmean,
               "kinetic_energy": ke, "total_energy": etot,
               "rho_core": float(rho[core].mean()), "T_core": float(T[core].mean()),
               "rho_min": float(rho.min()), "rho_max": float(rho.max()),
               "T_min": float(T.min()), "T_max": float(T.max()), "png": args.out}
    if me == 0:
        plot(args.out, x, rho, T, f"N = {args.N}, T = {args.T:g}, t = {0.05 * args.steps:g}")
        print(json.dumps(summary))
    return summary


if __name__ == "__main__":
    main()
