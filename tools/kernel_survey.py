#!/usr/bin/python3
"""What the kernel changes: the measurements of doc/kernels.md for each of pair_style spam/vdw's
kernels (lucy, wendland/c2, wendland/c4), at the same h = 5, H = 10 and particle masses as
Lucy's reference runs, in 2d and 3d.

Runs (each serial, two at a time; a run whose log ends with "Total wall time" is kept):
- rest_fresh_{2,3}d, rest_aged_{2,3}d: examples/diagnostics/in.packing_shear at T = 0.6 (2d: m = 1, rho = 1.633,
  the vdW liquid at coexistence, 1600 particles; 3d: its defaults, m = 12, rho = 1.65, 1728
  particles), relaxed for t = 200 (fresh) or aged to t = 1000 (aged): the packing's residual
  anisotropic stress N1, its shear modulus G at once and after t = 50 free, the rms velocity
  of the flow at rest, and the positions at rest (rest.dump) for the pairing fraction and g(r);
- drop_2d: examples/drops at T = 0.6 with the paper's N = 2500 (full mode's stage lengths),
  drop_3d: examples/drop3d at T = 0.6, m = 12 (full mode's stage lengths): the Laplace gamma
  (EOS and, in 3d, mechanical pressure of the core) against the mean-field theory of that kernel;
- slab_2d: examples/slab at T = 0.8, L_x = 10, as the reproduction's full mode: gamma_excess and
  the raw (L_y/2)(P_yy - P_xx) against that theory;
- oscillation_3d: examples/oscillation3d at T = 0.6 without thermal motion (full mode's stage
  lengths): the l = 2 period's gamma_tau against the same drop's Laplace gamma.

    /usr/bin/python3 tools/kernel_survey.py run OUTDIR [--kernels lucy,wendland/c2] [--only rest]
    /usr/bin/python3 tools/kernel_survey.py analyse OUTDIR     # the tables, from OUTDIR's runs

The pairing fraction is the share of particles whose nearest neighbour is closer than half the
mean spacing a0 = (m/rho)^(1/d); a Poisson (random) arrangement of the same density has
1 - exp(-pi/4) = 0.544 in 2d and 1 - exp(-pi/6) = 0.408 in 3d, and the same analysis of a
random arrangement with the run's box and N is printed beside it.
"""
import argparse
import math
import re
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
from spam_analysis import outputs, theory, vdw  # noqa: E402
from spam_analysis.reproduce import analysis3d, analysis_slab, jobs, lammpsrun, running  # noqa: E402
from spam_analysis.lammpsio import read_ave_time_scalar, read_dump, read_log  # noqa: E402

KERNELS = ("lucy", "wendland/c2", "wendland/c4")
T_REST = 0.6
# 3d: the lattice displaced by 0.18 spacings, not 0.3: at m = 12 (65 neighbours within h) the
# Wendland kernels start from 0.3 (c4 from 0.2), or from particles at random none closer than
# 0.85 spacings, with rho b > 1 where two particles land close
REST = {2: dict(dim=2, m=1.0, rho=1.633, n=40, T=T_REST), 3: dict(dim=3, T=T_REST, disp=0.18)}
# 3d at twice the neighbours (m = 6: 144 within h) from the lattice displaced by 0.3, which
# wendland/c2 survives there (wendland/c4 does not)
REST_FINE = dict(dim=3, T=T_REST, m=6.0, n=13, disp=0.3)
FINE_KERNELS = ("lucy", "wendland/c2")
AGE_STEPS = 8000                     # t = 800 after the t = 200 of the relaxation
PACKING = REPO / "examples" / "diagnostics" / "in.packing_shear"
DROP_2D = dict(T=0.6, N=2500, dt=0.1, nprep=5000, nrun=10000, nave=5000, ndump=2500)
DROP_3D = dict(T=0.6, image="no", nprep=1000, nrun=3000, nave=2000, snapshot="yes")
_COEX08 = vdw.coexistence(0.8)
SLAB_2D = dict(T=0.8, Lx=10, rhol=repr(_COEX08.rho_liquid), rhog=repr(_COEX08.rho_gas),
               **analysis_slab.FULL_STEPS)
OSC_3D = dict(T=0.6, **analysis3d.FULL_OSC)


def runs(kernels, only=None):
    """(name, kernel, script, variables) of every run, the runs at rest first."""
    out = []
    for dim in (3, 2):
        for kernel in kernels:
            out.append((f"rest_aged_{dim}d", kernel, PACKING, dict(REST[dim], nage=AGE_STEPS)))
            out.append((f"rest_fresh_{dim}d", kernel, PACKING, dict(REST[dim])))
    for kernel in (k for k in kernels if k in FINE_KERNELS):
        out.append(("rest_aged_3d_m6", kernel, PACKING, dict(REST_FINE, nage=AGE_STEPS)))
    if "lucy" in kernels:    # Lucy's packing from in.packing_shear's default start, for reference
        out.append(("rest_aged_3d_disp0.3", "lucy", PACKING, dict(dim=3, T=T_REST, nage=AGE_STEPS)))
        out.append(("rest_fresh_3d_disp0.3", "lucy", PACKING, dict(dim=3, T=T_REST)))
    for kernel in kernels:
        out.append(("drop_3d", kernel, REPO / "examples/drop3d/in.drop3d", dict(DROP_3D)))
    for kernel in kernels:
        out.append(("drop_2d", kernel, REPO / "examples/drops/in.drops", dict(DROP_2D)))
    for kernel in kernels:
        out.append(("slab_2d", kernel, REPO / "examples/slab/in.slab", dict(SLAB_2D)))
    for kernel in kernels:
        out.append(("oscillation_3d", kernel, REPO / "examples/oscillation3d/in.oscillation3d", dict(OSC_3D)))
    return [r for r in out if only is None or r[0].startswith(only)]


def run_dir(outdir, name, kernel):
    return Path(outdir) / kernel.replace("/", "_") / name


def finished(path):
    log = path / "log.lammps"
    return log.exists() and "Total wall time" in log.read_text()


def launch(outdir, name, kernel, script, variables):
    path = run_dir(outdir, name, kernel)
    if finished(path):
        return f"kept     {path}"
    path.mkdir(parents=True, exist_ok=True)
    args = ["-log", "log.lammps", "-screen", "none", "-var", "kernel", kernel]
    for key, value in variables.items():
        args += ["-var", key, str(value)]
    proc = lammpsrun.run_lmp(script, path, 1, args, capture_output=True, text=True)
    return f"{'done' if proc.returncode == 0 else 'FAILED'}     {path}"


# --- analysis ---------------------------------------------------------------------------------

POISSON = {2: 1.0 - math.exp(-math.pi / 4.0), 3: 1.0 - math.exp(-math.pi / 6.0)}


def nearest_distances(x, box):
    tree = cKDTree(np.mod(x, box), boxsize=box)
    dist, _ = tree.query(np.mod(x, box), k=2)
    return dist[:, 1]


def pair_distribution(x, box, a0, rmax=3.0, nbins=60):
    """g(r) against r/a0 up to rmax a0, from all pairs (periodic)."""
    tree = cKDTree(np.mod(x, box), boxsize=box)
    edges = np.linspace(0.0, rmax * a0, nbins + 1)
    counts = np.diff(tree.count_neighbors(tree, edges).astype(float))
    dim = len(box)
    shell = np.diff(math.pi * edges ** 2 if dim == 2 else 4.0 / 3.0 * math.pi * edges ** 3)
    density = len(x) / np.prod(box)
    return 0.5 * (edges[1:] + edges[:-1]) / a0, counts / (len(x) * density * shell)


def local_psi6(x, box, which=slice(None)):
    """2d bond-orientational order psi_6,i of the particles x[which] over their 6 nearest
    neighbours (periodic box): |psi_6,i| is 1 on a triangular lattice, about 0.35 at random"""
    tree = cKDTree(np.mod(x, box), boxsize=box)
    centres = x[which]
    _, idx = tree.query(np.mod(centres, box), k=7)
    d = x[idx[:, 1:]] - centres[:, None, :]
    d -= box * np.round(d / box)
    return np.exp(6j * np.arctan2(d[..., 1], d[..., 0])).mean(axis=1)


def hexatic_order(x, box):
    """the mean of |psi_6,i| (local order) and |mean psi_6,i| (long-range orientational order)"""
    psi = local_psi6(x, box)
    return float(np.mean(np.abs(psi))), float(np.abs(psi.mean()))


def box_of(log_text, dim):
    m = re.search(r"Created orthogonal box = \(([^)]*)\) to \(([^)]*)\)", log_text)
    lo, hi = (np.array(g.split(), float) for g in m.groups())
    return (hi - lo)[:dim]


def structure(path, dim):
    """Pairing fraction, nearest-neighbour quantiles, the first peak of g(r), of rest.dump."""
    snap = read_dump(path / "rest.dump")[-1]
    x = np.column_stack([snap[c] for c in "xyz"[:dim]])
    box = box_of((path / "log.lammps").read_text(), dim)
    a0 = (np.prod(box) / len(x)) ** (1.0 / dim)
    nn = nearest_distances(x, box) / a0
    r, g = pair_distribution(x, box, a0)
    rng = np.random.default_rng(1)
    random_x = rng.random((len(x), dim)) * box
    peak = int(np.argmax(g))
    order = hexatic_order(x, box) if dim == 2 else (float("nan"), float("nan"))
    order_random = hexatic_order(random_x, box) if dim == 2 else (float("nan"), float("nan"))
    return dict(psi6_local=order[0], psi6_global=order[1], psi6_local_random=order_random[0],
                paired=float(np.mean(nn < 0.5)),
                paired_random=float(np.mean(nearest_distances(random_x, box) / a0 < 0.5)),
                nn_median=float(np.median(nn)), nn_p5=float(np.percentile(nn, 5)),
                g_peak_r=float(r[peak]), g_peak=float(g[peak]),
                g_below_half=float(np.mean(g[r < 0.5])))


def drop_core_structure(path, radius, margin=5.0):
    """Pairing fraction and hexatic order of the 2d drop's core (within R - margin of its
    centre) in the last snapshot of drops.dump, the liquid the drop condensed into"""
    snap = read_dump(path / "drops.dump")[-1]
    box = np.array([80.0, 80.0])
    x = np.mod(np.column_stack([snap["x"], snap["y"]]) + 0.5 * box, box)
    angle = 2.0 * np.pi * x / box       # the centre of mass on the torus
    centre = box * np.mod(np.arctan2(np.sin(angle).mean(0), np.cos(angle).mean(0)), 2 * np.pi) / (2 * np.pi)
    d = x - centre
    d -= box * np.round(d / box)
    core = np.hypot(d[:, 0], d[:, 1]) < radius - margin
    rho = np.asarray(snap[outputs.of_run(path / "log.lammps").peratom("spam/atom", "rho")])[core]
    a0 = (1.0 / np.median(rho)) ** 0.5
    nn = nearest_distances(x, box)[core] / a0
    return dict(core_atoms=int(core.sum()), core_paired=float(np.mean(nn < 0.5)),
                core_nn_median=float(np.median(nn)),
                core_psi6=float(np.mean(np.abs(local_psi6(x, box, core)))))


def drop3d_core_structure(path, radius, margin=5.0):
    """Pairing fraction of the 3d drop's core (within R - margin of its centre of mass) in
    drop3d.dump, the liquid the drop condensed into (free of the periodic box: the drop is far
    from its faces)"""
    snap = read_dump(path / "drop3d.dump")[-1]
    x = np.column_stack([snap[c] for c in "xyz"])
    centre = x.mean(axis=0)
    core = np.linalg.norm(x - centre, axis=1) < radius - margin
    out = outputs.of_run(path / "log.lammps")
    a0 = (out.setup.mass / np.median(np.asarray(snap[out.peratom("spam/atom", "rho")])[core])) ** (1.0 / 3.0)
    dist, _ = cKDTree(x).query(x[core], k=2)
    nn = dist[:, 1] / a0
    return dict(core_atoms=int(core.sum()), core_paired=float(np.mean(nn < 0.5)),
                core_nn_median=float(np.median(nn)), core_nn_p5=float(np.percentile(nn, 5)))


def packing_numbers(path, dim, mass=None):
    text = (path / "log.lammps").read_text()
    residual = re.search(r"^residual: N1 = (\S+) N2 = (\S+) pressure = (\S+)", text, re.M)
    affine = re.search(r"^affine: G = (\S+)", text, re.M)
    after = re.search(r"^after t = \S+: G = (\S+)", text, re.M)
    blocks = read_log(text)
    # the flow at rest: rms velocity over the runs after the damped relaxation (blocks 2 ...)
    n = len(read_dump(path / "rest.dump")[-1]["x"])
    mass = float(REST[dim].get("m", 12.0)) if mass is None else mass
    vrms = []
    for blk in blocks[1:-1]:
        if "KinEng" in blk and blk["Step"].size > 1:
            vrms.append(np.sqrt(2.0 * np.asarray(blk["KinEng"]) / (n * mass)))
    vrms = np.concatenate(vrms) if vrms else np.array([np.nan])
    return dict(N1=float(residual.group(1)), N2=float(residual.group(2)),
                pressure=float(residual.group(3)), G_affine=float(affine.group(1)),
                G_after=float(after.group(1)), vrms_mean=float(np.mean(vrms)),
                vrms_last=float(vrms[-1]), mass=mass)


def laplace(path, name):
    a, out = read_ave_time_scalar(path / name), outputs.of_run(path / "log.lammps")
    d = {k: float(v[-1]) for k, v in out.vector_values(a, "spam/radial", name).items()}
    d["T"] = float(a["v_Tc"][-1])
    if "v_pcore" in a:
        d["gamma_mech"] = float(vdw.gamma_laplace(float(a["v_pcore"][-1]), d["p_g"], d["R"],
                                                  dim=out.setup.dimension))
    return d


def theory_gamma(T, dim, kernel):
    """the mean-field planar gamma of the kernel at h = 5, H = 10"""
    return float(theory.surface_tension(T, h=5.0, H=10.0, dim=dim, kernel=kernel))


def result(path, example, variables):
    """The run at path as the reproduction's Result, for its analysis functions"""
    job = jobs.Job(path.name, example, {k: str(v) for k, v in variables.items()})
    return running.Result(job=job, dir=path, rc=0, wall=0.0)


def analyse(outdir, kernels):
    rows = {}
    for kernel in kernels:
        row = {}
        for dim in (2, 3):
            for age in ("fresh", "aged"):
                path = run_dir(outdir, f"rest_{age}_{dim}d", kernel)
                if finished(path):
                    row[f"rest_{age}_{dim}d"] = dict(structure(path, dim), **packing_numbers(path, dim))
        for dim, name in ((2, "drops.laplace"), (3, "drop3d.laplace")):
            path = run_dir(outdir, f"drop_{dim}d", kernel)
            if finished(path):
                d = laplace(path, name)
                d["gamma_theory"] = theory_gamma(0.6, dim, kernel)
                if dim == 2:
                    d.update(drop_core_structure(path, d["R"]))
                elif (path / "drop3d.dump").exists():
                    d.update(drop3d_core_structure(path, d["R"]))
                # the vdW liquid at the pressure the theory's gamma puts inside the drop: the
                # EOS reading of gamma needs rho(0) to dp/drho = 2kT/(1 - b rho)^2 ~ 40 of that
                coex = vdw.coexistence(0.6)
                d["rho_l_theory"] = float(vdw.liquid_density(coex.p_sat + (dim - 1) * d["gamma_theory"] / d["R"], 0.6))
                row[f"drop_{dim}d"] = d
        path = run_dir(outdir, "slab_2d", kernel)
        if finished(path):
            d = analysis_slab.analyse_slab(result(path, "slab", SLAB_2D))
            d["gamma_theory"] = theory_gamma(0.8, 2, kernel)
            row["slab_2d"] = d
        path = run_dir(outdir, "oscillation_3d", kernel)
        if finished(path):
            row["oscillation_3d"] = analysis3d.analyse_oscillation(result(path, "oscillation3d", OSC_3D))
        rows[kernel] = row
    for kernel in FINE_KERNELS:
        path = run_dir(outdir, "rest_aged_3d_m6", kernel)
        if finished(path):
            rows[f"{kernel}, 3d m = 6"] = {"rest_aged_3d": dict(structure(path, 3),
                                                              **packing_numbers(path, 3, REST_FINE["m"]))}
    # Lucy's 3d packing from the lattice displaced by 0.3 spacings (examples/diagnostics/in.packing_shear's
    # default, the reference of doc/notes/reproduce.md), kept in rest_*_3d_disp0.3 if it was run
    extra = {}
    for age in ("fresh", "aged"):
        path = run_dir(outdir, f"rest_{age}_3d_disp0.3", "lucy")
        if finished(path):
            extra[f"rest_{age}_3d"] = dict(structure(path, 3), **packing_numbers(path, 3))
    if extra:
        rows["lucy, 3d from 0.3"] = extra
    return rows


def report(rows):
    def fmt(v, spec=".3g"):
        return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)

    print("| quantity | " + " | ".join(rows) + " |")
    print("|---|" + "---|" * len(rows))

    def line(label, key, field, spec=".3g"):
        print(f"| {label} | " + " | ".join(fmt(rows[k].get(key, {}).get(field), spec) for k in rows) + " |")

    for dim in (2, 3):
        for age, t in (("fresh", 200), ("aged", 1000)):
            key = f"rest_{age}_{dim}d"
            line(f"{dim}d paired (< a0/2) at t = {t} (Poisson: {POISSON[dim]:.3f})", key, "paired")
            line(f"{dim}d paired, a random arrangement of the same box and N", key, "paired_random")
            line(f"{dim}d nearest neighbour / a0, median at t = {t}", key, "nn_median")
            line(f"{dim}d nearest neighbour / a0, 5 % quantile at t = {t}", key, "nn_p5")
            line(f"{dim}d g(r) first peak at r/a0 (t = {t})", key, "g_peak_r")
            line(f"{dim}d g(r) first peak height (t = {t})", key, "g_peak")
            line(f"{dim}d mean g(r) below a0/2 (t = {t}; random 1)", key, "g_below_half")
            if dim == 2:
                line(f"2d mean local hexatic order |psi_6| (t = {t})", key, "psi6_local")
                line("2d ... of a random arrangement", key, "psi6_local_random")
                line(f"2d global hexatic order |<psi_6>| (t = {t})", key, "psi6_global")
            line(f"{dim}d G affine (t = {t})", key, "G_affine")
            line(f"{dim}d G after t = 50 free (t = {t})", key, "G_after")
            line(f"{dim}d residual N1 = pxx - pyy (t = {t})", key, "N1")
            line(f"{dim}d rms flow velocity, mean over the run to t = {t}", key, "vrms_mean")
            line(f"{dim}d rms flow velocity at t = {t}", key, "vrms_last")
    for dim in (2, 3):
        key = f"drop_{dim}d"
        line(f"{dim}d drop T (core)", key, "T", ".4g")
        line(f"{dim}d drop R", key, "R", ".4g")
        line(f"{dim}d drop Laplace γ (EOS pressure)", key, "gamma", ".4g")
        if dim == 3:
            line("3d drop Laplace γ (mechanical pressure of the core)", key, "gamma_mech", ".4g")
        line(f"{dim}d mean-field planar γ of the kernel, T = 0.6", key, "gamma_theory", ".4g")
        if dim == 2:
            line("2d drop core (r < R - 5) atoms", key, "core_atoms", "d")
            line("2d drop core paired (< a0/2) at the end (t = 1500)", key, "core_paired")
            line("2d drop core nearest neighbour / a0, median", key, "core_nn_median")
            line("2d drop core local hexatic order |psi_6|", key, "core_psi6")
        if dim == 3:
            line("3d drop core (r < R - 5) atoms", key, "core_atoms", "d")
            line(f"3d drop core paired (< a0/2) at the end (t = 400; Poisson {POISSON[3]:.3f})", key, "core_paired")
            line("3d drop core nearest neighbour / a0, median", key, "core_nn_median")
            line("3d drop core nearest neighbour / a0, 5 % quantile", key, "core_nn_p5")
        line(f"{dim}d drop ρ(0)", key, "rho_l", ".4g")
        line(f"{dim}d vdW liquid at p_sat + (d-1)γ_theory/R", key, "rho_l_theory", ".4g")
    line("2d slab T = 0.8: γ_excess", "slab_2d", "gamma_excess", ".4g")
    line("2d slab T = 0.8: γ_excess spread of the late blocks", "slab_2d", "gamma_excess_err", ".2g")
    line("2d slab T = 0.8: raw (L_y/2)(P_yy − P_xx)", "slab_2d", "gamma_raw", ".4g")
    line("2d slab T = 0.8: mean-field planar γ of the kernel", "slab_2d", "gamma_theory", ".4g")
    line("2d slab T = 0.8: P_N", "slab_2d", "p_normal", ".4g")
    line("2d slab T = 0.8: p_sat", "slab_2d", "p_sat", ".4g")
    for field, label in (("gamma", "Laplace γ (EOS)"), ("gamma_mech", "Laplace γ (mechanical)"),
                         ("R", "R"), ("tau", "l = 2 period τ"), ("tau_err", "its error"),
                         ("tau_rayleigh", "Rayleigh period with the Laplace γ"),
                         ("gamma_tau", "γ_τ (Rayleigh)"), ("gamma_tau_damped", "γ_τ (damped oscillator)"),
                         ("t_d", "decay time t_d"), ("cycles", "cycles fitted")):
        line(f"3d oscillation T = 0.6: {label}", "oscillation_3d", field, ".4g")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("action", choices=("run", "analyse"))
    ap.add_argument("outdir")
    ap.add_argument("--kernels", default=",".join(KERNELS))
    ap.add_argument("--only", default=None, help="runs whose name starts with this")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    kernels = args.kernels.split(",")
    if args.action == "run":
        with ThreadPoolExecutor(args.jobs) as pool:
            for line in pool.map(lambda r: launch(args.outdir, *r), runs(kernels, args.only)):
                print(line, flush=True)
    else:
        report(analyse(args.outdir, kernels))


if __name__ == "__main__":
    main()
