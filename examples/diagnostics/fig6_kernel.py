#!/usr/bin/env python3
"""The fig6 group's drops, and a wide planar slab beside them, with another kernel: a plan for
the reproduction driver (OUT/jobs.json) to run and analyse like the group itself.

Each drop is the fig6 group's (analysis_fig6, which runs them with Wendland C2): a disc of radius
five planar interface widths (the kernel's own mean field, drop_size) at the Maxwell rho_l, in
vapour seeded at rho_g, t = 300 thermostatted and 600 microcanonical, the last 300 averaged; the
slab is the group's wide one (L_x = 80, L_normal = 240, a liquid 100 wide), t = 800 in blocks of
200.

    PYTHONPATH=python /usr/bin/python3 examples/diagnostics/fig6_kernel.py OUT --kernel wendland/c4 \
        --T 1.0,1.05 --dt 0.05
    python3 -m spam_analysis.reproduce run-one TAG --out OUT     # each tag it lists
    python3 -m spam_analysis.reproduce report --out OUT          # OUT/report.md
"""
import argparse
from pathlib import Path

from spam_analysis.reproduce import analysis_fig6 as fig6
from spam_analysis.reproduce.jobs import Job, Plan
from spam_analysis.reproduce.scripts import total_steps


def drop_job(T, seed, kernel, dt):
    v = fig6.drop_vars(T, seed, kernel, dt)
    return Job(f"{fig6.SIZED}_T{T:g}_s{seed}", "drops", {k: str(x) for k, x in v.items()}, False, 0,
               f"{kernel} drop of R = {fig6.drop_size(T, kernel=kernel)['R']:.0f} at T = {T:g}, seed {seed}")


def slab_job(T, kernel, dt):
    v = fig6.slab_vars(T, kernel, dt)
    return Job(f"slab_T{T:g}", "slab", {k: str(x) for k, x in v.items()}, False, 0,
               f"{kernel} slab at T = {T:g}, L_x = {fig6.SLAB_BOX['Lx']}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--kernel", default="lucy",
                    help="smoothing kernel (default: the paper's, which the group's sized drops left)")
    ap.add_argument("--T", default="1.0", help="temperatures, comma separated")
    ap.add_argument("--seeds", default=",".join(map(str, fig6.SEEDS)))
    ap.add_argument("--dt", type=float, default=None,
                    help="time step (default: the fig6 group's for the kernel and particle mass; needed for others)")
    a = ap.parse_args(argv)
    temps, seeds = [float(t) for t in a.T.split(",")], [int(s) for s in a.seeds.split(",")]
    untimed = sorted({T for T in temps if (a.kernel, fig6.drop_size(T, kernel=a.kernel)["m"]) not in fig6.TIME_STEP})
    if a.dt is None and untimed:
        ap.error(f"--dt is needed: the fig6 group has no time step for {a.kernel} at T = "
                 + ", ".join(f"{T:g}" for T in untimed))
    jobs = [drop_job(T, s, a.kernel, a.dt) for T in temps for s in seeds] + [slab_job(T, a.kernel, a.dt) for T in temps]
    for j in jobs:
        j.steps = total_steps(j)
    a.out.mkdir(parents=True, exist_ok=True)
    Plan("full", jobs, 1, 0).write(a.out)
    print(f"wrote {a.out / 'jobs.json'}: " + " ".join(j.tag for j in jobs))


if __name__ == "__main__":
    main()
