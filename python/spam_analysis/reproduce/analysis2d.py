"""The numbers of the 2d runs of the reproduction: each drops, oscillation, squeeze and rotation
run analysed from its log, dumps and fix ave/time files (a Result of
spam_analysis.reproduce.running), and their flat summary for results.json (all groups together:
analysis; the 3d runs: analysis3d)."""
import numpy as np

from .. import vdw
from ..fits import fit_exponential, fit_inverse_square, fit_period_xy
from ..lammpsio import read_ave_time, read_ave_time_scalar, read_dump, read_log
from .scripts import script_defaults


def _last_block(res, i=-1):
    blocks = read_log(res.dir / "log.lammps")
    return blocks[i] if blocks else None


def variant(job):
    """The pair_coeff choices of a drops job that differ from the script's, e.g. "work own"."""
    defaults = script_defaults(job.example)
    return ", ".join(f"{k} {job.var(k)}" for k in ("caloric", "work") if job.var(k) != defaults[k])


def analyse_drop(res):
    """Numbers of one drops run: averages of drops.laplace, the profile, the last snapshot
    and its classification (drop / bridged to its periodic images / stopped)."""
    d = {"tag": res.job.tag, "T_set": float(res.job.var("T")), "L": float(res.job.var("L")),
         "h": float(res.job.var("h")), "H": float(res.job.var("H")), "variant": variant(res.job), "status": res.status, "error": res.error}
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
    d = {"status": res.status, "error": res.error, "dt": float(res.job.var("dt"))}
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
    job = res.job
    d = {"tag": job.tag, "N": int(job.var("N")), "h": float(job.var("h")), "eta": float(job.var("eta")),
         "status": res.status, "error": res.error}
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
