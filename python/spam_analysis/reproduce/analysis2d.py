"""The numbers of the 2d runs of the reproduction: each drops, oscillation, squeeze and rotation
run analysed from its log, dumps and fix ave/time files (a Result of
spam_analysis.reproduce.running), and their flat summary for results.json (all groups together:
analysis; the 3d runs: analysis3d)."""
import numpy as np

from .. import outputs, vdw
from ..fits import fit_exponential, fit_inverse_square, fit_period_xy
from ..lammpsio import read_ave_time, read_ave_time_scalar, read_dump, read_log
from ..paper import SETUP
from .scripts import script_defaults


def _last_block(res, i=-1):
    blocks = read_log(res.dir / "log.lammps")
    return blocks[i] if blocks else None


def run_outputs(res):
    """The named outputs of a run (spam_analysis.outputs, from its log); None without a log."""
    log = res.dir / "log.lammps"
    return outputs.of_run(log) if log.exists() else None


LAPLACE = ("rho_l", "rho_g", "R", "p_l", "p_g", "gamma")


def laplace_averages(out, path):
    """The last averages of compute spam/radial's vector (LAPLACE), of fix spam/rk4's mean T
    (T_mean) and, by their names, of the script's variables and computes in a fix ave/time file
    (the drop-centre T, v_Tc: T; ...)."""
    a = read_ave_time_scalar(path)
    d = {k: float(v[-1]) for k, v in out.vector_values(a, "spam/radial", path.name, LAPLACE).items()}
    d["T_mean"] = float(outputs.value(a, out.vector("spam/rk4", "T"), path.name)[-1])
    d["T"] = float(outputs.value(a, "v_Tc", path.name)[-1])     # drop-centre temperature
    return d, a


def variant(job):
    """The pair_coeff choices of a drops job that differ from the script's, e.g. "work own"."""
    defaults = script_defaults(job.example)
    return ", ".join(f"{k} {job.var(k)}" for k in ("caloric", "work") if job.var(k) != defaults[k])


def analyse_drop(res):
    """Numbers of one drops run: averages of drops.laplace, the profile, the last snapshot
    and its classification (drop / bridged to its periodic images / stopped)."""
    out = run_outputs(res)
    # h, H and the kernel of the run's own pair_style (the job's settings for a run whose log
    # has none: no log, or an error before pair_style)
    setup = out.setup if out else None
    ran = lambda k: getattr(setup, k, None) is not None      # noqa: E731
    h, H = (setup.h, setup.H) if ran("h") else (float(res.job.var("h")), float(res.job.var("H")))
    d = {"tag": res.job.tag, "T_set": float(res.job.var("T")), "L": float(res.job.var("L")),
         "h": h, "H": H, "dim": setup.dimension if out else None,
         "kernel": setup.kernel if ran("kernel") else res.job.var("kernel"),
         "m": out.setup.mass if out and out.setup.masses else None,
         "variant": variant(res.job), "status": res.status, "error": res.error}
    snaps = read_dump(res.dir / "drops.dump") if (res.dir / "drops.dump").exists() else []
    if snaps:
        s = snaps[-1]
        rho = outputs.value(s, out.peratom("spam/atom", "rho"), "drops.dump")
        d["snapshot"] = (s["x"], s["y"], rho, s.timestep)
        # circularity: farthest dense particle from the dense centre over the half extent
        # (1 for a disk, 1.41 for a square)
        dense = rho >= 0.5
        if dense.sum() > 10:
            x, y = s["x"][dense], s["y"][dense]
            rmax = np.max(np.hypot(x - x.mean(), y - y.mean()))
            d["roundness"] = float(rmax / (0.25 * (np.ptp(x) + np.ptp(y))))
    blk = _last_block(res)
    if blk is not None and len(blk["Step"]):
        x, y = (outputs.value(blk, out.thermo("spam/shape", k), "log.lammps")[-1] for k in ("x_extent", "y_extent"))
        d["extent"] = float(max(x, y))
        d["aspect"] = float(max(x, y) / min(x, y))
    lap = res.dir / "drops.laplace"
    if res.ok and lap.exists() and lap.stat().st_size > 0:
        d.update(laplace_averages(out, lap)[0])
        prof = read_ave_time(res.dir / "drops.profile")
        if prof:
            p = out.array_values(prof, "spam/radial", "drops.profile")
            d["profile"] = {"r": p["r"], "rho": p["rho"], "T": p["T"], "p": p["p"]}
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
    out = run_outputs(res)
    lap = laplace_averages(out, res.dir / "osc.laplace")[0]
    d.update({k: lap[k] for k in LAPLACE + ("T",)})
    blk = _last_block(res)
    t, x, y = (outputs.value(blk, k, "log.lammps") for k in
               ("Time", out.thermo("spam/shape", "x_extent"), out.thermo("spam/shape", "y_extent")))
    fit = fit_period_xy(t, x, y)
    d.update(t=t, x=x, y=y, fit=fit, tau=fit.tau, tau_err=fit.tau_err,
             t_d=0.5 * (fit.fit_x.t_d + fit.fit_y.t_d), antiphase=bool(fit.antiphase),
             cycles=float(fit.fit_x.cycles))
    d["gamma_tau"] = float(vdw.gamma_tau(fit.tau, d["R"], d["rho_l"]))
    d["tau_rayleigh"] = float(vdw.rayleigh_period(d["R"], d["rho_l"], d["gamma"]))
    return d


def analyse_squeeze(res):
    d = {"status": res.status, "error": res.error, "dt": float(res.job.var("dt"))}
    if not res.ok:
        return d
    out = run_outputs(res)
    blocks = read_log(res.dir / "log.lammps")
    shape = {k: out.thermo("spam/shape", k) for k in ("x_extent", "y_extent", "aspect")}
    sq, free = ({k: outputs.value(b, c, "log.lammps") for k, c in shape.items()} for b in blocks[-2:])
    d["aspect_release"] = float(sq["aspect"][-1])
    d["x_release"], d["y_release"] = float(sq["x_extent"][-1]), float(sq["y_extent"][-1])
    t, ar = blocks[-1]["Time"], free["aspect"]
    # long axis: +aspect when x is longer, -aspect when y is longer; its first return
    signed = np.where(free["x_extent"] >= free["y_extent"], ar, -ar)
    d["t"], d["signed_aspect"] = t, signed
    # first time circular: where x - y first changes sign, interpolated between the samples
    gap = free["x_extent"] - free["y_extent"]
    flips = np.nonzero(np.diff(np.sign(gap)) != 0)[0]
    if len(flips):
        k = flips[0]
        d["t_round"] = float(t[k] - gap[k] * (t[k + 1] - t[k]) / (gap[k + 1] - gap[k]))
    else:
        d["t_round"] = float("nan")
    d["aspect_min_after"] = float(np.min(signed))                        # most elongated along y
    rho = out.peratom("spam/atom", "rho")
    d["snapshots"] = [(s["x"], s["y"], outputs.value(s, rho, "squeeze.dump"), s.timestep)
                      for s in read_dump(res.dir / "squeeze.dump")]
    return d


T_SKIP = 0.2
FIG9_H = SETUP["appendix"]["h_fig9"]    # the paper's h of its N scan (Figs. 9, 11)


def analyse_rotation(res):
    job, out = res.job, run_outputs(res)
    d = {"tag": job.tag, "N": int(job.var("N")), "h": out.setup.h if out else float(job.var("h")),
         "eta": float(job.var("eta")), "status": res.status, "error": res.error}
    if not res.ok:
        return d
    blk = _last_block(res)
    t, L = blk["Time"], outputs.value(blk, out.thermo("spam/shape", "Lz"), "log.lammps")
    # the first fifth of the record is left out of the fit: the flow inside the drop adjusts
    # to the free rotation after the spin-up (a viscous time R^2 rho/eta ~ 100)
    keep = t >= T_SKIP * t[-1]
    fit = fit_exponential(t[keep], L[keep])
    d.update(t=t, L=L, fit=fit, tau=fit.tau, tau_err=fit.tau_err,
             exp_residual=fit.max_rel_residual, rate_drift=fit.rate_drift, L0=fit.L0)
    if "v_tau_now" in blk:   # the momentary decay time -L/(dL/dt), averaged as a rate
        d["tau_now"] = float(1.0 / np.mean(1.0 / blk["v_tau_now"][keep]))
    return d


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
    base = next((d for d in rot if "tau" in d and d["N"] == n_h and d["h"] == FIG9_H and d["eta"] == 5), None)
    half = next((d for d in rot if "tau" in d and d["N"] == n_h and d["h"] == FIG9_H and d["eta"] == 2.5), None)
    if base and half:
        S["rotation_eta_ratio"] = half["tau"] / base["tau"]
    return S
