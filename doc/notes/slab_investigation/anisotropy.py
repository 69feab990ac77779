"""gamma_excess against the liquid's bulk anisotropy D = P_N - P_T over several histories:
python3 anisotropy.py T:DIR [T:DIR ...]

gamma_excess removes D over the whole liquid width, up to the dividing surfaces.  If the
packing carries D only up to a distance l from them, gamma_excess = gamma - l D: histories at
one T with different D then lie on a line of slope -l.  The script fits, over the last profile
block of each run, gamma_excess = gamma_0(T) - l D with one l for all T (and, at T with three
or more runs, l of that T alone) and prints gamma_0 beside the mean field (2d kernels, h = 5,
H = 10).  Runs whose slab broke up (more than two mid-density crossings) are listed and left
out.  The margin of the bulk bins is 15, and 25 at T >= 1.0 (as in doc/slab.md)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from spam_analysis import slab, theory


def last_block(directory, T):
    r = slab.read_run(directory, dim=2, dt=slab_dt(directory))
    k = len(r.profile_steps) - 1
    b = slab.bulk_densities(r.n, r.rho[k], 25.0 if T >= 1.0 else 15.0)
    diff = r.P_N[k] - r.P_T[k]
    gx = slab.gamma_excess(r.n, r.P_N[k], r.P_T[k], r.n[1] - r.n[0], b)
    return r.gamma_profile[k], gx, diff[b.liquid_mask].mean()


def slab_dt(directory):
    """the run's time step, from the log's 'timestep' line with its variable substituted"""
    for line in (Path(directory) / "log.lammps").read_text().splitlines():
        words = line.split()
        if len(words) == 2 and words[0] == "timestep" and "$" not in words[1]:
            return float(words[1])
    raise ValueError(f"{directory}: no timestep in log.lammps")


def main(args):
    rows = []
    for arg in args:
        T, d = arg.split(":", 1)
        try:
            rows.append((float(T), d, *last_block(d, float(T))))
        except ValueError as e:
            print(f"# {d}: left out ({e})")
    Ts = sorted({r[0] for r in rows})
    A = np.zeros((len(rows), len(Ts) + 1))
    for i, r in enumerate(rows):
        A[i, Ts.index(r[0])], A[i, -1] = 1.0, -r[4]
    y = np.array([r[3] for r in rows])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    dof = len(rows) - A.shape[1]
    s2 = float(np.sum((y - A @ coef) ** 2) / dof)
    cov = s2 * np.linalg.inv(A.T @ A)
    print("%5s %-34s %8s %8s %9s" % ("T", "run", "raw", "excess", "D_liquid"))
    for r in rows:
        print("%5.2f %-34s %8.4f %8.4f %9.5f" % (r[0], r[1][-34:], r[2], r[3], r[4]))
    print(f"\ncommon l = {coef[-1]:.2f} +- {np.sqrt(cov[-1, -1]):.2f} "
          f"({len(rows)} runs, {dof} degrees of freedom, rms residual {np.sqrt(s2):.4f})")
    print("%5s %3s %8s %8s %18s %16s %9s" % ("T", "n", "mean D", "excess", "gamma_0 (common l)",
                                             "l, gamma_0 (own)", "mean field"))
    for j, T in enumerate(Ts):
        sel = np.array([r[0] == T for r in rows])
        g, D = y[sel], np.array([r[4] for r in rows])[sel]
        mf = theory.planar_interface(T, h=5.0, H=10.0, dim=2).gamma
        own = "%6.1f %8.4f" % tuple(-np.polyfit(D, g, 1) * [1, -1]) if sel.sum() >= 3 else ""
        print("%5.2f %3d %8.4f %8.4f %9.4f +- %.4f %16s %9.4f   excess %+5.1f %%, gamma_0 %+5.1f %%" % (
            T, sel.sum(), D.mean(), g.mean(), coef[j], np.sqrt(cov[j, j]), own, mf,
            100 * (g.mean() / mf - 1), 100 * (coef[j] / mf - 1)))


if __name__ == "__main__":
    main(sys.argv[1:])
