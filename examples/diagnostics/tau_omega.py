#!/usr/bin/python3
"""tau(omega): the angular-momentum decay time of the appendix drop as a function of the spin.

Runs examples/rotation/in.rotation (N = 900, m = 2.778, h = 10, eta = 5, dt = 0.1, a free decay
of t = 1500) spun up to each omega, and once not spun up at all (the control), then fits
L(t) = L0 exp(-t/tau) after the first fifth of the record: raw, and after subtracting the
control's L(t), which removes the torque of the flows left over from the preparation (they are
the same in every run, the runs being one history until the spin-up).  One serial run each,
about 3 min on one core.  Results and their reading: doc/notes/reproduce.md, "tau(omega)".

    /usr/bin/python3 examples/diagnostics/tau_omega.py OUTDIR [--omega 0.0005,0.001,0.002,0.005,0.01,0.02]
    /usr/bin/python3 examples/diagnostics/tau_omega.py OUTDIR --analyse   # tables from the logs in OUTDIR
    /usr/bin/python3 examples/diagnostics/tau_omega.py OUTDIR --omega 0.002,0.01 --kernel wendland/c2
    /usr/bin/python3 examples/diagnostics/tau_omega.py OUTDIR --var N 100 --var ndecay 500   # other settings
"""
import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))
from spam_analysis import outputs  # noqa: E402
from spam_analysis.fits import fit_exponential, subtract_control  # noqa: E402
from spam_analysis.lammpsio import read_log  # noqa: E402
from spam_analysis.reproduce import lammpsrun  # noqa: E402

SETTINGS = dict(N=900, h=10, dt=0.1, nprep=1000, nsettle=1000, nspin=500, ndecay=15000, nevery=25)
SKIP = 0.2    # the first fifth of the record, where the flow adjusts to the free rotation


def log_path(outdir, omega):
    return Path(outdir) / f"log.rotation.{omega:g}"


def run(outdir, omega, kernel="lucy", settings=SETTINGS):
    path = log_path(outdir, omega)
    if path.exists():
        return
    args = [f"-var {k} {v}" for k, v in dict(settings, omega=omega, kernel=kernel).items()]
    args = " ".join(args).split() + ["-log", path.name + ".part", "-screen", "none"]
    proc = lammpsrun.run_lmp(REPO / "examples/rotation/in.rotation", outdir, args=args)
    if proc.returncode != 0:
        sys.exit(f"tau_omega: the run at omega = {omega} failed (see {path}.part)")
    (Path(outdir) / (path.name + ".part")).rename(path)


def decay_record(outdir, omega):
    """t, L_z about the centre of mass, moment of inertia and -L/torque of the free decay"""
    log = log_path(outdir, omega)
    block, out = read_log(log)[-1], outputs.of_run(log)
    L, inertia = (outputs.value(block, out.thermo("spam/shape", k), log.name) for k in ("Lz", "I"))
    return block["Time"], L, inertia, block["v_tau_now"]


def analyse(outdir, omegas):
    t0, L0, _, _ = decay_record(outdir, 0.0)
    print("| omega | L0 | tau (raw fit) | rate drift | tau (control subtracted) | rate drift | "
          "-L/torque, early / late |")
    print("|---|---|---|---|---|---|---|")
    for omega in omegas:
        t, L, inertia, tau_now = decay_record(outdir, omega)
        keep = t >= SKIP * t[-1]
        raw = fit_exponential(t[keep], L[keep])
        own = fit_exponential(t[keep], subtract_control(t, L, t0, L0)[keep])
        thirds = np.array_split(np.nonzero(keep)[0], 3)
        early, late = (1.0 / np.mean(1.0 / tau_now[i]) for i in (thirds[0], thirds[2]))
        print(f"| {omega:g} | {L[0]:.4g} | {raw.tau:.0f} ± {raw.tau_err:.0f} | {raw.rate_drift:+.2f} | "
              f"{own.tau:.0f} ± {own.tau_err:.0f} | {own.rate_drift:+.2f} | {early:.0f} / {late:.0f} |")
    keep = t0 >= SKIP * t0[-1]
    inertia = decay_record(outdir, 0.0)[2][0]
    print(f"\ncontrol (no spin): L from {L0[0]:.3g} to {L0[-1]:.3g}, |L| <= {np.max(np.abs(L0[keep])):.3g} "
          f"(an angular velocity of {np.max(np.abs(L0[keep])) / inertia:.2e})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir")
    parser.add_argument("--omega", default="0.0005,0.001,0.002,0.005,0.01,0.02")
    parser.add_argument("--analyse", action="store_true", help="only the tables, from existing logs")
    parser.add_argument("--kernel", default="lucy", help="pair_style spam/vdw kernel (one per OUTDIR)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a setting of in.rotation other than SETTINGS' (one OUTDIR per set)")
    opts = parser.parse_args()
    omegas = [float(w) for w in opts.omega.split(",")]
    Path(opts.outdir).mkdir(parents=True, exist_ok=True)
    if not opts.analyse:
        for omega in [0.0] + omegas:
            run(opts.outdir, omega, opts.kernel, dict(SETTINGS, **dict(opts.var)))
    analyse(opts.outdir, omegas)


if __name__ == "__main__":
    main()
