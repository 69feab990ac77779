"""Every result of Nugent & Posch, Phys. Rev. E 62, 4968 (2000), from one command.

    python3 -m spam_analysis.reproduce quick|full [--out DIR] [--np N] [--only GROUP,...]
    python3 -m spam_analysis.reproduce full --estimate      # time a few hundred steps per job

runs the input scripts examples/{drops,oscillation,squeeze,rotation}/in.* (and, in full mode or
with --only 3d, examples/{drop3d,oscillation3d,rotation3d}: module analysis3d) with build/lmp
(under mpirun when --np > 1), one job after the other, each in DIR/runs/<tag>/ (a finished run
whose script, variables, rank count and binary are unchanged is reused); reads their logs,
dumps and fix ave/time files with spam_analysis.lammpsio; fits; draws DIR/fig1.png ...
DIR/fig11.png; and writes DIR/report.md (the table "paper vs this run", the runs and their
timings) and DIR/results.json (every number of the table, for tests).

quick: the paper's set-ups with a quarter of the particles (mass rescaled so that the drops
are the same continuum) and short runs: a few minutes on one core.  full: the paper's
parameters (N = 2500 etc.) with Delta t = 0.1 (the squeeze 0.2, the rotation at h = 15 0.5):
47 min with --np 2 on 2 cores (doc/reproduce.md).

Environment: SPAM_LMP (path of lmp, default build/lmp of this repository).
"""
import argparse
import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import vdw
from . import analysis3d
from .fits import fit_exponential, fit_inverse_square, fit_period_xy
from .lammpsio import read_ave_time, read_ave_time_scalar, read_dump, read_log
from .report import PAPER, paper_table, row

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
GROUPS = ("drops", "oscillation", "squeeze", "rotation", "3d")
QUICK_GROUPS = GROUPS[:4]    # quick mode runs the 3d group only when asked (--only 3d)


# --- the jobs ----------------------------------------------------------------------------------

@dataclass
class Job:
    tag: str                 # run directory name
    example: str             # examples/<example>/in.<example>
    vars: dict = field(default_factory=dict)   # -var name value
    expect_error: bool = False                  # the run is meant to stop with an ERROR
    steps: int = 0           # total steps (for the CPU estimate)
    what: str = ""

    @property
    def script(self):
        return EXAMPLES / self.example / f"in.{self.example}"

    @property
    def group(self):
        return "3d" if self.example.endswith("3d") else self.example


# the stages of each example, whose steps add up to a run
STAGES = {"drops": ("nprep", "nrun"), "oscillation": ("nprep", "nrelax", "nosc"),
          "squeeze": ("nprep", "nrelax", "nfree", "nhold"),
          "rotation": ("nprep", "nsettle", "nspin", "ndecay"), "drop3d": ("nprep", "nrun"),
          "oscillation3d": ("nprep", "nrelax", "nosc"),
          "rotation3d": ("nprep", "nsettle", "nspin", "ndecay")}


def script_defaults(example):
    """The `variable NAME index VALUE` defaults of examples/<example>/in.<example>."""
    text = (EXAMPLES / example / f"in.{example}").read_text()
    return dict(re.findall(r"^variable\s+(\w+)\s+index\s+(\S+)", text, re.M))


def _steps(example, v):
    """Total steps of a job from its -var settings and the script defaults."""
    defaults = script_defaults(example)
    d = {k: int(v.get(k, defaults[k])) for k in STAGES[example]}
    if example == "squeeze":   # the pistons travel about 23 - 8.5 = 14.5 at speed vwall
        d["nsq"] = int(14.5 / (float(v.get("vwall", 0.1)) * float(v.get("dt", 0.05))))
    return sum(d.values())


QUICK_T = (0.6, 0.75, 0.87, 0.91, 1.05)
FULL_T = (0.6, 0.7, 0.75, 0.8, 0.87, 0.91, 0.95, 1.0, 1.05)

# Full mode: the stage lengths as physical times, and the RK4 time step of each group: 0.1,
# twice the paper's; 0.2 for the squeeze; 0.5 for the rotation at h = 15 (what that does to the
# results: doc/reproduce.md, "The time step of full mode").
FULL_DT = {"drops": 0.1, "oscillation": 0.1, "squeeze": 0.2, "rotation": 0.1}


def rotation_dt(h):
    """0.5 at h = 15, where whole runs give the tau of dt = 0.1 within 0.6 % for every N and eta
    (most to 4 digits); at smaller h, where the drop's preparation is chaotic and any change of
    dt gives another history (tau within a few %), the 0.1 of the other groups."""
    return 0.5 if h >= 15 else FULL_DT["rotation"]


FULL_TIMES = {"drops": dict(nprep=500, nrun=1000, nave=500, ndump=250),
              "oscillation": dict(nprep=500, nrelax=500, nave=250, nosc=1000),
              "squeeze": dict(nprep=500, nrelax=500, nfree=800, nhold=20, nsnap=20, nthermo=2),
              "rotation": dict(nprep=100, nsettle=100, nspin=50, nevery=2.5)}


def full_vars(example, dt=None, **times):
    """-var settings of a full-mode job: N, dt and the stage lengths of FULL_TIMES (updated by
    times) converted to steps of dt."""
    dt = FULL_DT[example] if dt is None else dt
    t = dict(FULL_TIMES[example], **times)
    v = {k: int(round(x / dt)) for k, x in t.items()}
    v["dt"] = dt
    if example != "rotation":
        v["N"] = 2500
    return v


def jobs(mode):
    """The job list of a mode."""
    full = mode == "full"
    J = []

    def add(tag, example, what, expect_error=False, **v):
        v = {k: str(x) for k, x in v.items()}
        J.append(Job(tag, example, v, expect_error, _steps(example, v), what))

    # drops: T scan in a box where the drop cannot reach its periodic images
    dv = full_vars("drops") if full else {}
    for T in (FULL_T if full else QUICK_T):
        add(f"drops_T{T:g}", "drops", f"drop at T = {T:g}, L = 80", T=T, **dv)
    # the paper's T = 0.2: with the work of Eq. (5) shared half and half it stops with a negative
    # particle temperature; with each particle's own share of it (work own) it runs
    # (doc/reproduce.md, "The drop at T = 0.2")
    add("drops_T0.2", "drops", "drop at T = 0.2, L = 80", True, T=0.2,
        **(dict(dv, ndump=int(10 / float(dv["dt"]))) if full else dict(ndump=100)))
    add("drops_T0.2_own", "drops", "drop at T = 0.2, L = 80, work own", T=0.2, work="own", **dv)
    # the paper's periodic box L = 50: the drop bridges to its images
    add("drops_L50_T0.54", "drops", "drop at T = 0.54 in the paper's box L = 50", L=50, T=0.54, **dv)
    # H = h: microcanonical from the square at T = 0.3 (stops), and prepared at T = 0.54
    add("drops_Hh_T0.3", "drops", "H = h, microcanonical from T = 0.3", not full, H=5, T=0.3,
        **dict(dv, nprep=0))
    add("drops_Hh_T0.54", "drops", "H = h at T = 0.54", H=5, T=0.54, **dv)
    # Sec. IV
    add("oscillation", "oscillation", "Eq. (18) deformation at T = 0.54, free oscillation",
        **(full_vars("oscillation") if full else {}))
    add("squeeze", "squeeze", "squeeze to aspect ratio ~5, release",
        **(dict(full_vars("squeeze"), vwall=0.02) if full else {}))
    # appendix
    if full:
        Ns, hs, N_h, etas = (100, 400, 900, 1600, 2500), (5, 7.5, 10, 12.5, 15), 900, (2.5, 10)
    else:
        Ns, hs, N_h, etas = (100, 400), (10, 12.5, 15), 400, (2.5,)

    def decay(h, eta=5.0):  # about one decay time tau = 1.6e5/h^2 (this code) in full mode
        return full_vars("rotation", dt=rotation_dt(h),
                         ndecay=round(1.6e5 / h ** 2 * 5.0 / eta, -1)) if full else {}
    done = set()
    for N in Ns:
        add(f"rotation_N{N}_h15", "rotation", f"rotation N = {N}, h = 15", N=N, h=15, **decay(15))
        done.add((N, 15.0))
    for h in hs:
        if (N_h, float(h)) not in done:
            add(f"rotation_N{N_h}_h{h:g}", "rotation", f"rotation N = {N_h}, h = {h:g}",
                N=N_h, h=h, **decay(h))
    for eta in etas:
        add(f"rotation_N{N_h}_h15_eta{eta:g}", "rotation", f"rotation N = {N_h}, h = 15, eta = {eta:g}",
            N=N_h, h=15, eta=eta, **decay(15, eta))
    analysis3d.jobs(mode, add)
    return J


# --- running LAMMPS ----------------------------------------------------------------------------

@dataclass
class Result:
    job: Job
    dir: Path
    rc: int
    wall: float
    error: str = ""          # the first "ERROR..." line, if any
    loop_time: float = 0.0   # sum of LAMMPS loop times
    reused: bool = False     # a finished run of the same script, variables and binary

    @property
    def ok(self):
        return self.rc == 0 and not self.error

    @property
    def status(self):
        if self.ok:
            return "error expected, none" if self.job.expect_error else "ok"
        return "stopped as expected" if self.job.expect_error else "FAILED"


def lmp_path():
    return Path(os.environ.get("SPAM_LMP", REPO / "build" / "lmp"))


def _clean_env():
    """Without the variables Open MPI sets once a process has called MPI_Init (e.g. pytest
    after importing lammps): a child mpirun that sees them fails."""
    return {k: v for k, v in os.environ.items()
            if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}


def _file_digest(path, cache={}):
    """sha256 of a file, computed once per file version (path, size, mtime)"""
    path = Path(path).resolve()
    st = path.stat()
    key = (path, st.st_size, st.st_mtime_ns)
    if key not in cache:
        cache[key] = hashlib.sha256(path.read_bytes()).hexdigest()
    return cache[key]


def fingerprint(job, v, nprocs):
    """What a run's result depends on: the script, its -var settings, the rank count (the runs
    are deterministic at a fixed one) and the LAMMPS binary with its library."""
    exe = lmp_path()
    binaries = [exe] + sorted(p for p in exe.resolve().parent.glob("liblammps.so*") if not p.is_symlink())
    return {"script": _file_digest(job.script), "vars": {k: str(x) for k, x in sorted(v.items())},
            "nprocs": nprocs, "binary": [_file_digest(b) for b in binaries]}


def finished(rundir):
    """A run that ran to its end: LAMMPS printed its total wall time, or stopped with an ERROR."""
    screen = Path(rundir) / "screen.txt"
    if not screen.exists():
        return False
    text = screen.read_text(errors="replace")
    return "Total wall time" in text or any(ln.startswith("ERROR") for ln in text.splitlines())


def _result_of(job, rundir, wall, rc=None, reused=False):
    text = (rundir / "screen.txt").read_text(errors="replace")
    err = next((ln.strip() for ln in text.splitlines() if ln.startswith("ERROR")), "")
    loops = [float(m) for m in re.findall(r"^Loop time of (\S+)", text, re.M)]
    return Result(job, rundir, (1 if err else 0) if rc is None else rc, wall, err, sum(loops), reused)


def run_job(job, rundir, nprocs=1, extra_vars=None, log=print):
    """Run one job in rundir, or reuse the finished run there if nothing it depends on changed.
    A finished run that is out of date is kept, renamed to <rundir>.stale-<time>; only an
    unfinished one is deleted."""
    rundir = Path(rundir)
    v = dict(job.vars, **(extra_vars or {}))
    fp = fingerprint(job, v, nprocs)
    stamp = rundir / "job.json"
    if finished(rundir) and stamp.exists() and json.loads(stamp.read_text()) == fp:
        res = _result_of(job, rundir, 0.0, reused=True)
        log(f"  {job.tag:28s} {res.status:22s}  reused")
        return res
    if rundir.exists():
        if finished(rundir):
            rundir.rename(rundir.with_name(f"{rundir.name}.stale-{time.strftime('%Y%m%d-%H%M%S')}"))
        else:
            shutil.rmtree(rundir)
    rundir.mkdir(parents=True)
    cmd = [str(lmp_path()), "-in", str(job.script), "-log", "log.lammps", "-nocite"]
    for k, x in v.items():
        cmd += ["-var", k, str(x)]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    (rundir / "command").write_text(" ".join(cmd) + "\n")
    t0 = time.time()
    with open(rundir / "screen.txt", "w") as out:
        rc = subprocess.run(cmd, cwd=rundir, stdout=out, stderr=subprocess.STDOUT,
                            env=_clean_env()).returncode
    wall = time.time() - t0
    if finished(rundir):
        stamp.write_text(json.dumps(fp, indent=1) + "\n")
    res = _result_of(job, rundir, wall, rc)
    log(f"  {job.tag:28s} {res.status:22s} {wall:7.1f} s" + (f"   {res.error[:90]}" if res.error else ""))
    return res


# --- analysis ----------------------------------------------------------------------------------

def _last_block(res, i=-1):
    blocks = read_log(res.dir / "log.lammps")
    return blocks[i] if blocks else None


def _nan(x):
    return float("nan") if x is None else float(x)


def variant(v):
    """The pair_coeff choices of a drops job that differ from the defaults, e.g. "work own"."""
    return ", ".join(f"{k} {v[k]}" for k, default in (("caloric", "pair"), ("work", "symmetric"))
                     if v.get(k, default) != default)


def analyse_drop(res):
    """Numbers of one drops run: averages of drops.laplace, the profile, the last snapshot
    and its classification (drop / bridged to its periodic images / stopped)."""
    d = {"tag": res.job.tag, "T_set": float(res.job.vars.get("T", 0.87)),
         "L": float(res.job.vars.get("L", 80)), "H": float(res.job.vars.get("H", 10)),
         "variant": variant(res.job.vars), "status": res.status, "error": res.error}
    snaps = read_dump(res.dir / "drops.dump") if (res.dir / "drops.dump").exists() else []
    if snaps:
        s = snaps[-1]
        d["snapshot"] = (s["x"], s["y"], s["c_spam[1]"], s.timestep)
        # circularity: farthest dense particle from the dense centre over the half extent
        # (1 for a disk, 1.41 for a square)
        dense = s["c_spam[1]"] >= 0.5
        if dense.sum() > 10:
            x, y = s["x"][dense], s["y"][dense]
            rmax = np.max(np.hypot(x - x.mean(), y - y.mean()))
            d["roundness"] = float(rmax / (0.25 * (np.ptp(x) + np.ptp(y))))
    blk = _last_block(res)
    if blk is not None and len(blk["Step"]):
        ext = max(blk["c_shape[3]"][-1], blk["c_shape[4]"][-1])
        d["extent"] = float(ext)
        d["aspect"] = float(max(blk["c_shape[3]"][-1], blk["c_shape[4]"][-1])
                            / min(blk["c_shape[3]"][-1], blk["c_shape[4]"][-1]))
    lap = res.dir / "drops.laplace"
    if res.ok and lap.exists() and lap.stat().st_size > 0:
        a = read_ave_time_scalar(lap)
        keys = ("rho_l", "rho_g", "R", "p_l", "p_g", "gamma")
        for j, k in enumerate(keys, 1):
            d[k] = float(a[f"c_rad[{j}]"][-1])
        d["T_mean"] = float(a["f_int[5]"][-1])
        d["T"] = float(a["v_Tc"][-1])           # drop-centre temperature
        prof = read_ave_time(res.dir / "drops.profile")
        if prof:
            arr = prof[-1][1]
            d["profile"] = {"r": arr[:, 1], "rho": arr[:, 2], "T": arr[:, 3], "p": arr[:, 4]}
    # a drop is "bridged" if its dense part spans the periodic box to within H/2
    if not res.ok:
        d["state"] = "stopped"
    elif d.get("extent", 0) > d["L"] - d["H"] / 2:
        d["state"] = "bridged to its periodic images"
    elif d.get("aspect", 1) > 1.15 or d.get("roundness", 1) > 1.15:
        d["state"] = "not circular"
    else:
        d["state"] = "circular drop"
    if "T" in d and d["T"] < vdw.critical_point().T:
        c = vdw.coexistence(d["T"])
        d["maxwell_rho_l"], d["maxwell_rho_g"], d["p_sat"] = c.rho_liquid, c.rho_gas, c.p_sat
    return d


def analyse_oscillation(res):
    d = {"status": res.status, "error": res.error}
    if not res.ok:
        return d
    a = read_ave_time_scalar(res.dir / "osc.laplace")
    for j, k in enumerate(("rho_l", "rho_g", "R", "p_l", "p_g", "gamma"), 1):
        d[k] = float(a[f"c_rad[{j}]"][-1])
    d["T"] = float(a["v_Tc"][-1])
    blk = _last_block(res)
    t, x, y = blk["Time"], blk["c_shape[3]"], blk["c_shape[4]"]
    fit = fit_period_xy(t, x, y)
    d.update(t=t, x=x, y=y, fit=fit, tau=fit.tau, tau_err=fit.tau_err,
             t_d=0.5 * (fit.fit_x.t_d + fit.fit_y.t_d), antiphase=bool(fit.antiphase),
             cycles=float(fit.fit_x.cycles))
    d["gamma_tau"] = float(vdw.gamma_tau(fit.tau, d["R"], d["rho_l"]))
    d["tau_rayleigh"] = float(vdw.rayleigh_period(d["R"], d["rho_l"], d["gamma"]))
    return d


def analyse_squeeze(res):
    d = {"status": res.status, "error": res.error, "dt": float(res.job.vars.get("dt", 0.05))}
    if not res.ok:
        return d
    blocks = read_log(res.dir / "log.lammps")
    sq, free = blocks[-2], blocks[-1]
    d["aspect_release"] = float(sq["c_shape[5]"][-1])
    d["x_release"], d["y_release"] = float(sq["c_shape[3]"][-1]), float(sq["c_shape[4]"][-1])
    t, ar = free["Time"], free["c_shape[5]"]
    # long axis: +aspect when x is longer, -aspect when y is longer; its first return
    signed = np.where(free["c_shape[3]"] >= free["c_shape[4]"], ar, -ar)
    d["t"], d["signed_aspect"] = t, signed
    # first time circular: where x - y first changes sign, interpolated between the samples
    gap = free["c_shape[3]"] - free["c_shape[4]"]
    flips = np.nonzero(np.diff(np.sign(gap)) != 0)[0]
    if len(flips):
        k = flips[0]
        d["t_round"] = float(t[k] - gap[k] * (t[k + 1] - t[k]) / (gap[k + 1] - gap[k]))
    else:
        d["t_round"] = float("nan")
    d["aspect_min_after"] = float(np.min(signed))                        # most elongated along y
    d["snapshots"] = [(s["x"], s["y"], s["c_spam[1]"], s.timestep)
                      for s in read_dump(res.dir / "squeeze.dump")]
    return d


T_SKIP = 0.2


def analyse_rotation(res):
    v = res.job.vars
    d = {"tag": res.job.tag, "N": int(v.get("N", 400)), "h": float(v.get("h", 15)),
         "eta": float(v.get("eta", 5)), "status": res.status, "error": res.error}
    if not res.ok:
        return d
    blk = _last_block(res)
    t, L = blk["Time"], blk["c_shape[6]"]
    # the first fifth of the record is left out of the fit: the flow inside the drop adjusts
    # to the free rotation after the spin-up (a viscous time R^2 rho/eta ~ 100)
    keep = t >= T_SKIP * t[-1]
    fit = fit_exponential(t[keep], L[keep])
    d.update(t=t, L=L, fit=fit, tau=fit.tau, tau_err=fit.tau_err,
             exp_residual=fit.max_rel_residual, rate_drift=fit.rate_drift, L0=fit.L0)
    if "v_tau_now" in blk:   # the momentary decay time -L/(dL/dt), averaged as a rate
        d["tau_now"] = float(1.0 / np.mean(1.0 / blk["v_tau_now"][keep]))
    return d


# --- figures and table -------------------------------------------------------------------------

def _fig_all(out, drops, osc, squeeze, rot, n_h, log=print):
    from . import figures
    figs = {}
    # Fig. 1: the paper's temperatures where available
    want = [0.2, 0.6, 0.87, 1.05]
    panels, labels = [], []
    for T in want:
        cand = [d for d in drops if d["T_set"] == T and d["H"] == 10 and d["L"] != 50]
        dd = min(cand, key=lambda d: d["state"] == "stopped", default=None)
        if dd and "snapshot" in dd:
            x, y, rho, step = dd["snapshot"]
            panels.append((x, y, rho))
            lab = f"T = {T:g}: {dd['state']}" + (f" ({dd['variant']})" if dd["variant"] else "")
            if dd["state"] == "stopped":
                lab += f" (step {step})"
            labels.append(lab)
    if panels:
        figs["fig1"] = figures.fig1_drop_snapshots(out / "fig1.png", panels, labels, color_label="ρ")
    d91 = next((d for d in drops if d["T_set"] == 0.91 and "profile" in d), None)
    if d91:
        p = d91["profile"]
        figs["fig2"] = figures.fig2_temperature_profile(out / "fig2.png", p["r"], p["T"], d91["T_mean"])
        figs["fig3"] = figures.fig3_density_profile(out / "fig3.png", p["r"], p["rho"], d91["R"])
        figs["fig4"] = figures.fig4_pressure_profile(out / "fig4.png", p["r"], p["p"], d91.get("p_sat"))
    good = [d for d in drops if d["state"] == "circular drop" and "rho_l" in d and d["H"] == 10
            and not d["variant"]]
    if osc.get("rho_l") is not None:
        good_osc = {"T": osc["T"], "rho_l": osc["rho_l"], "rho_g": osc["rho_g"], "gamma": osc["gamma"]}
    else:
        good_osc = None
    pts = sorted(good + ([good_osc] if good_osc else []), key=lambda d: d["T"])
    if pts:
        figs["fig5"] = figures.fig5_phase_diagram(out / "fig5.png", [d["T"] for d in pts],
                                                  [d["rho_l"] for d in pts], [d["rho_g"] for d in pts])
        figs["fig6"] = figures.fig6_surface_tension(out / "fig6.png", [d["T"] for d in pts],
                                                    [d["gamma"] for d in pts],
                                                    paper=([0.54], [PAPER["sec4_gamma"]["value"]]))
    if "fit" in osc:
        figs["fig7"] = figures.fig7_oscillation(out / "fig7.png", osc["t"], osc["x"], osc["y"],
                                                osc["fit"].fit_x, osc["fit"].fit_y)
    if squeeze.get("snapshots"):
        sn = squeeze["snapshots"]
        pick = np.unique(np.linspace(0, len(sn) - 1, min(8, len(sn))).round().astype(int))
        dt = squeeze["dt"]
        figs["fig8"] = figures.fig8_snapshot_sequence(out / "fig8.png",
                                                      [sn[i][:3] for i in pick],
                                                      [round(sn[i][3] * dt, 1) for i in pick])
    okrot = [d for d in rot if "fit" in d]
    n_scan = {d["N"]: (d["t"], d["L"]) for d in okrot if d["h"] == 15 and d["eta"] == 5}
    if n_scan:
        figs["fig9"] = figures.fig9_decay_vs_N(out / "fig9.png", dict(sorted(n_scan.items())),
                                               {d["N"]: d["fit"] for d in okrot if d["h"] == 15 and d["eta"] == 5})
    h_scan = sorted((d for d in okrot if d["N"] == n_h and d["eta"] == 5), key=lambda d: d["h"])
    if h_scan:
        figs["fig10"] = figures.fig10_decay_vs_h(out / "fig10.png", {d["h"]: (d["t"], d["L"]) for d in h_scan},
                                                 {d["h"]: d["fit"] for d in h_scan})
    if len(h_scan) >= 2:
        pw = fit_inverse_square([d["h"] for d in h_scan], [d["tau"] for d in h_scan])
        figs["fig11"] = figures.fig11_tau_vs_h(out / "fig11.png", [d["h"] for d in h_scan],
                                               [d["tau"] for d in h_scan], c=pw.c,
                                               tau_err=[d["tau_err"] for d in h_scan],
                                               paper_c=PAPER["fig11_c"]["value"])
    log(f"figures: {', '.join(sorted(figs, key=lambda k: int(k[3:])))}")
    return figs


def summarise(drops, osc, squeeze, rot, n_h):
    """The numbers of the table, as a flat dict (results.json)."""
    S = {}
    for d in drops:
        k = d["tag"]
        S[k] = {x: d.get(x) for x in ("T_set", "variant", "T", "rho_l", "rho_g", "R", "p_l", "p_g", "gamma",
                                      "maxwell_rho_l", "maxwell_rho_g", "p_sat", "state", "error",
                                      "extent", "aspect", "roundness")}
    S["oscillation"] = {x: osc.get(x) for x in ("T", "rho_l", "rho_g", "R", "p_l", "p_g", "gamma",
                                                 "tau", "tau_err", "t_d", "gamma_tau", "tau_rayleigh",
                                                 "antiphase", "cycles", "error")}
    S["squeeze"] = {x: squeeze.get(x) for x in ("aspect_release", "x_release", "y_release",
                                                 "t_round", "aspect_min_after", "error")}
    S["rotation"] = {d["tag"]: {x: d.get(x) for x in ("N", "h", "eta", "tau", "tau_err", "tau_now",
                                                      "exp_residual", "rate_drift", "L0", "error")}
                     for d in rot}
    h_scan = sorted((d for d in rot if "tau" in d and d["N"] == n_h and d["eta"] == 5), key=lambda d: d["h"])
    if len(h_scan) >= 2:
        pw = fit_inverse_square([d["h"] for d in h_scan], [d["tau"] for d in h_scan])
        S["rotation_fit"] = {"N": n_h, "c": pw.c, "c_err": pw.c_err, "exponent": pw.exponent,
                             "exponent_err": pw.exponent_err}
    base = next((d for d in rot if "tau" in d and d["N"] == n_h and d["h"] == 15 and d["eta"] == 5), None)
    half = next((d for d in rot if "tau" in d and d["N"] == n_h and d["h"] == 15 and d["eta"] == 2.5), None)
    if base and half:
        S["rotation_eta_ratio"] = half["tau"] / base["tau"]
    return S


def table_rows(drops, osc, squeeze, rot, S, n_h):
    R = []
    for d in sorted((d for d in drops if d["H"] == 10 and d["L"] != 50), key=lambda d: d["T_set"]):
        if d["T_set"] in PAPER["fig1_T"]["value"]:
            local = f" ({d['variant']})" if d["variant"] else ""
            R.append((f"Fig. 1: drop at T = {d['T_set']:g}{local}", "stable circular drop", d["state"], "Fig. 1"))
    for d in drops:
        if d["L"] == 50 and d["H"] == 10:
            R.append((f"Fig. 1 set-up: periodic L = 50, T = {d['T_set']:g}", "stable circular drop",
                      d["state"], "Sec. III"))
    for d in drops:
        if d["H"] == 5:
            run = ("stopped: " + re.sub(r"\(src/.*", "", d["error"]).replace("ERROR: ", "")[:70]
                   if d["error"] else f"runs; gamma = {d.get('gamma', float('nan')):.3g} ({d['state']})")
            R.append((f"H = h, T = {d['T_set']:g}" + (" (microcanonical)" if d["tag"].endswith("0.3") else ""),
                      PAPER["fig1_Hh"]["value"], run, "Sec. III"))
    for d in sorted(drops, key=lambda d: d["T_set"]):
        if d["H"] == 10 and d["L"] != 50 and "rho_l" in d and "maxwell_rho_l" in d:
            local = f", {d['variant']}" if d["variant"] else ""
            R.append((f"Fig. 5: ρ_l at T = {d['T']:.3f} (vdW coexistence{local})", d["maxwell_rho_l"], d["rho_l"], "Fig. 5"))
            R.append((f"Fig. 5: ρ_g at T = {d['T']:.3f} (vdW coexistence{local})", d["maxwell_rho_g"], d["rho_g"], "Fig. 5"))
    for d in sorted(drops, key=lambda d: d["T_set"]):
        if d["H"] == 10 and d["L"] != 50 and "gamma" in d and d["state"] == "circular drop":
            local = f" ({d['variant']})" if d["variant"] else ""
            R.append((f"Fig. 6: γ at T = {d['T']:.3f}{local}", None, d["gamma"], "Fig. 6"))
    if "rho_l" in osc:
        R += [row("sec4_T", osc["T"], "Sec. IV: drop-centre T"),
              row("sec4_rho_l", osc["rho_l"], "Sec. IV: ρ_l"),
              row("sec4_R", osc["R"], "Sec. IV: equimolar R"),
              row("sec4_R_mass", osc["R"], "Sec. IV: R from the mass"),
              row("sec4_p_g", osc["p_g"], "Sec. IV: p_g"),
              row("sec4_dp", osc["p_l"] - osc["p_g"], "Sec. IV: p_l − p_g"),
              row("sec4_gamma", osc["gamma"], "Sec. IV: γ (Laplace)")]
    if "tau" in osc:
        R += [row("fig7_tau", osc["tau"], "Fig. 7: period τ"),
              row("fig7_gamma_tau", osc["gamma_tau"], "Fig. 7: γ_τ, Eq. (19)")]
    if "aspect_release" in squeeze:
        R.append(row("fig8_aspect", squeeze["aspect_release"], "Fig. 8: aspect ratio at release"))
    base = [d for d in rot if "tau" in d and d["h"] == 15 and d["eta"] == 5]
    for d in sorted(base, key=lambda d: d["N"]):
        R.append(row("appendix_tau_h15", d["tau"], f"Fig. 9: τ at h = 15, N = {d['N']}"))
    for d in sorted((d for d in rot if "tau" in d and d["N"] == n_h and d["eta"] == 5 and d["h"] != 15),
                    key=lambda d: d["h"]):
        R.append((f"Fig. 10: τ at h = {d['h']:g}, N = {n_h}", PAPER["fig11_c"]["value"] / d["h"] ** 2,
                  d["tau"], "Fig. 11 (c/h²)"))
    if "rotation_fit" in S:
        R.append(row("appendix_c", S["rotation_fit"]["c"], f"Fig. 11: c of τ = c/h² (N = {n_h})"))
        R.append(row("appendix_exponent", S["rotation_fit"]["exponent"], "Fig. 11: free exponent n of τ ∝ h^−n"))
    if "rotation_eta_ratio" in S:
        R.append(row("appendix_eta_ratio", S["rotation_eta_ratio"], "Appendix: τ(η = 2.5)/τ(η = 5)"))
    return R


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def analyse(results, out, mode, log=print):
    by = {r.job.tag: r for r in results}
    n_h = 900 if mode == "full" else 400
    drops = [analyse_drop(r) for t, r in by.items() if t.startswith("drops")]
    osc = analyse_oscillation(by["oscillation"]) if "oscillation" in by else {}
    squeeze = analyse_squeeze(by["squeeze"]) if "squeeze" in by else {}
    rot = [analyse_rotation(r) for t, r in by.items() if t.startswith("rotation")]
    figs = _fig_all(out, drops, osc, squeeze, rot, n_h, log) if len(by) > sum(t.startswith("3d_") for t in by) else {}
    S = summarise(drops, osc, squeeze, rot, n_h)
    rows = table_rows(drops, osc, squeeze, rot, S, n_h)
    S["3d"], rows3d = analysis3d.analyse({t: r for t, r in by.items() if t.startswith("3d_")})
    return S, rows + rows3d, figs


def write_report(out, mode, nprocs, results, S, rows, figs, wall):
    lines = [f"# Nugent & Posch (2000) reproduced: {mode} mode", "",
             f"{time.strftime('%Y-%m-%d %H:%M')}, "
             + (f"{len(results)} LAMMPS runs on {nprocs} MPI rank(s), {wall:.0f} s wall time in total.  "
                if wall is not None else f"{len(results)} earlier LAMMPS runs re-analysed (--analyse-only).  ")
             + ("Quick mode: the paper's set-ups with N = 625 (drops) and N = 400 (rotation) "
                "particles of rescaled mass, and short runs; see doc/reproduce.md for why its "
                "numbers differ from the paper's." if mode == "quick" else "Full mode: the paper's parameters."),
             "", "## Paper vs this run", "", paper_table(rows),
             "Deviations are (this run − paper)/paper.  Fig. 5 rows compare with the vdW coexistence "
             "curve (Maxwell construction) at the measured drop-centre temperature, which is what the paper "
             "reports its drops follow; Fig. 10 rows compare with the paper's fit c/h² (c = 107100).", "",
             "## Figures", ""]
    lines += [f"- [{k}]({Path(p).name})" for k, p in sorted(figs.items(), key=lambda kv: int(kv[0][3:]))]
    lines += ["", "## Runs", "", f"{sum(r.reused for r in results)} of {len(results)} runs reused (finished "
              "earlier with the same script, variables, rank count and binary), the others computed now.", "",
              "| run | what | status | wall time (s) | LAMMPS loop time (s) | note |",
              "|---|---|---|---|---|---|"]
    for r in results:
        note = re.sub(r"\(src/.*", "", r.error).replace("|", "/")[:110]
        wall = "reused" if r.reused else f"{r.wall:.1f}"
        lines.append(f"| {r.job.tag} | {r.job.what} | {r.status} | {wall} | {r.loop_time:.1f} | {note} |")
    text = "\n".join(lines) + "\n"
    (out / "report.md").write_text(text)
    (out / "results.json").write_text(json.dumps(_jsonable(S), indent=1) + "\n")
    return text


# --- CPU-time estimate -------------------------------------------------------------------------

def estimate(job_list, out, nprocs, nsteps=200, log=print):
    """Time nsteps RK4 steps of every job (its system at its parameters, prepared for nsteps
    only) and extrapolate to the job's total steps.  Returns a Markdown table."""
    short = {"drops": dict(nprep=nsteps, nrun=100, nave=100, ndump=nsteps),
             "oscillation": dict(nprep=nsteps, nrelax=100, nave=100, nosc=0),
             "squeeze": dict(nprep=nsteps, nrelax=0, ratio0=1.2, nhold=0, nfree=0),
             "rotation": dict(nprep=nsteps, nsettle=0, nspin=10, ndecay=10),
             "drop3d": dict(nprep=nsteps, nrun=100, nave=100),
             "oscillation3d": dict(nprep=nsteps, nrelax=100, nave=100, nosc=0),
             "rotation3d": dict(nprep=nsteps, nsettle=0, nspin=10, ndecay=10)}
    rows, total = [], 0.0
    for job in job_list:
        v = dict(short[job.example])
        if job.example == "drops" and job.vars.get("nprep") == "0":
            v = dict(nprep=0, nrun=nsteps, nave=nsteps, ndump=nsteps)
        res = run_job(job, out / "estimate" / job.tag, nprocs, extra_vars=v, log=log)
        text = (res.dir / "screen.txt").read_text(errors="replace")
        perf = [float(x) for x in re.findall(r"Performance: .*?([\d.]+) timesteps/s", text)]
        rate = max(perf) if perf else float("nan")
        cpu = job.steps / rate * nprocs if rate == rate else float("nan")
        total += cpu if cpu == cpu else 0.0
        rows.append(f"| {job.tag} | {job.steps} | {rate:.1f} | {cpu / 3600:.2f} |")
    head = ["| job | steps | steps/s measured | CPU hours |", "|---|---|---|---|"]
    return "\n".join(head + rows + [f"| **total** | | | **{total / 3600:.1f}** |"]) + "\n"


# --- main --------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m spam_analysis.reproduce", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=("quick", "full"))
    ap.add_argument("--out", default=None, help="output folder (default: reproduce-<mode>)")
    ap.add_argument("--np", type=int, default=1, dest="nprocs", help="MPI ranks per LAMMPS run")
    ap.add_argument("--only", default=None,
                    help=f"comma-separated subset of {','.join(GROUPS)} (analysis of the rest is skipped); "
                         f"default: all in full mode, all but 3d in quick mode")
    ap.add_argument("--analyse-only", action="store_true",
                    help="do not run LAMMPS; analyse the runs already in OUT/runs")
    ap.add_argument("--estimate", action="store_true",
                    help="time a few hundred steps of each job and write OUT/estimate.md")
    ap.add_argument("--estimate-steps", type=int, default=200)
    args = ap.parse_args(argv)

    out = Path(args.out or f"reproduce-{args.mode}").resolve()
    out.mkdir(parents=True, exist_ok=True)
    keep = set(args.only.split(",")) if args.only else set(GROUPS if args.mode == "full" else QUICK_GROUPS)
    bad = keep - set(GROUPS)
    if bad:
        ap.error(f"--only: unknown {sorted(bad)}")
    job_list = [j for j in jobs(args.mode) if j.group in keep]
    if not lmp_path().exists():
        sys.exit(f"{lmp_path()} not found: run tools/setup.sh first (or set SPAM_LMP)")

    t0 = time.time()
    if args.estimate:
        print(f"estimate: {args.estimate_steps} steps of each of {len(job_list)} {args.mode} jobs")
        md = estimate(job_list, out, args.nprocs, args.estimate_steps)
        (out / "estimate.md").write_text(md)
        print(md)
        return 0

    print(f"reproduce {args.mode}: {len(job_list)} runs on {args.nprocs} rank(s) in {out}/runs")
    results = []
    for job in job_list:
        rundir = out / "runs" / job.tag
        if args.analyse_only:
            results.append(_result_of(job, rundir, float("nan")))
        else:
            results.append(run_job(job, rundir, args.nprocs))
    wall = None if args.analyse_only else time.time() - t0
    S, rows, figs = analyse(results, out, args.mode)
    text = write_report(out, args.mode, args.nprocs, results, S, rows, figs, wall)
    print(text)
    print(f"written: {out / 'report.md'}, {out / 'results.json'}, {len(figs)} figures")
    unexpected = [r.job.tag for r in results if r.status in ("FAILED", "error expected, none")]
    if unexpected:
        print(f"unexpected outcome: {', '.join(unexpected)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
