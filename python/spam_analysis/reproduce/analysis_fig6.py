"""The fig6 group of the reproduction driver: Fig. 6 redone (issue 11).  Drops with their vapour
seeded at the coexistence density, three independent histories (vapour seeds) per temperature,
drops with R/h doubled near T_c, and oscillating drops at two more temperatures (Sec. IV's at
T = 0.54 is the third), against the slab
(analysis_slab) and the planar mean-field gamma of the model (theory.surface_tension).

The Laplace gamma (p_l - p_g) R_e with the equimolar radius estimates the planar gamma to first
order in 1/R (doc/theory.md, section 7: gamma (1 - delta/R)(1 + delta/R)), so that is the theory
it is compared with; the theory's Tolman length delta is reported beside it.  With the lammps
module at hand, the circular drops also get their mechanical pressures (droppressure).
"""
import importlib.util
import math

import numpy as np

from .. import vdw
from . import droppressure
from .analysis2d import analyse_drop, analyse_oscillation
from .analysis_slab import SLAB_T_FULL
from .running import finished
from .scripts import full_vars

# the slab group's full-mode temperatures: each T's drops are compared with the slab at that T
FIG6_T = SLAB_T_FULL
SEEDS = (4928, 1234, 777)
# the h of the units Fig. 6 is drawn in: a drop of smoothing length h is the drop of h = 5
# scaled by h/5 (similarity: lengths and gamma scale with h, rho, T and p do not)
UNITS_H = 5.0
# in.oscillation's free boundaries: the drop evaporates and cools, to T = 0.64 from 0.7; from 0.8
# it loses half its mass (R = 10.5, T = 0.61 after the preparation), so no higher T
OSC_T = (0.6, 0.7)
BIG_T = (1.0, 1.05)
BIG = dict(N=10000, h=2.5, H=5.0)
BIG_STEPS = dict(nprep=4000, nrun=8000, nave=4000, ndump=4000)
DT = 0.1
# t = 300 thermostatted, 600 microcanonical, the last 300 averaged (in steps of DT)
DROP_STEPS = dict(nprep=3000, nrun=6000, nave=3000, ndump=1500)
MECHANICAL = ("gamma_mech", "gamma_mech_interface", "interior_anisotropy", "p_core_mech", "p_core_eos",
              "p_vap_mech", "p_vap_eos", "core_clear")


def jobs(mode, add):
    """Adds the fig6 jobs (full mode only) with add(tag, example, what, **vars)."""
    if mode != "full":
        return
    for T in FIG6_T:
        rhog = vdw.coexistence(T).rho_gas
        for seed in SEEDS:
            add(f"fig6_drop_T{T:g}_s{seed}", "drops",
                f"drop at T = {T:g} in vapour seeded at rho_g = {rhog:.4f}, seed {seed}",
                T=T, N=2500, dt=DT, rhog=repr(float(rhog)), seed=seed, **DROP_STEPS)
    # Near T_c the drop (R = 16-18) is hardly larger than its interface: the same drop twice as
    # large in units of h, by similarity (h and H halved, m = 2500/N quartered: rho, T and p are
    # unchanged, lengths halve, gamma halves as the theory's gamma ~ H; the viscous and thermal
    # times, eta and kappa not being scaled, quarter, which a static gamma does not see).  The
    # heat-conduction limit of dt (~ h^2/kappa) is a quarter: dt = DT/4.  In the units of h = 5
    # the stages are t = 200 + 400, the last 200 averaged, with 4 times the particles and 4
    # times the steps per time of the small drops.
    for T in BIG_T:
        rhog = vdw.coexistence(T).rho_gas
        add(f"fig6_bigdrop_T{T:g}_s{SEEDS[0]}", "drops",
            f"drop at T = {T:g} with R/h doubled (h = {BIG['h']:g}), vapour at rho_g = {rhog:.4f}",
            T=T, dt=DT / 4, rhog=repr(float(rhog)), seed=SEEDS[0], **BIG, **BIG_STEPS)
    for T in OSC_T:
        add(f"fig6_osc_T{T:g}", "oscillation", f"l = 2 oscillation of a drop at T = {T:g}",
            T=T, **full_vars("oscillation"))


def theory_gamma(T, h=UNITS_H, H=None, dim=2, kernel="lucy"):
    """The planar mean-field gamma of the model at T (H = 2h unless given) and its Tolman
    length delta."""
    from .. import theory
    it = theory.planar_interface(T, h=h, H=2.0 * h if H is None else H, dim=dim, kernel=kernel)
    return float(it.gamma), float(theory.tolman_length(it).delta)


def mean_and_error(values):
    """The mean over independent histories and its standard error (std / sqrt(n); NaN for one)."""
    v = np.asarray(values, float)
    err = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else float("nan")
    return float(v.mean()), err


def summarise_drops(drops):
    """Per temperature and smoothing length h: the circular drops' Laplace gamma (mean and
    standard error over the histories), R, the drop-centre T, rho_g and p_g against
    coexistence, the planar theory, the mechanical gamma where measured, and gamma_h5 = gamma 5/h
    (gamma_err_h5, R_h5, gamma_mech_h5, ... likewise): the same drop's values in the units of
    h = 5 (similarity)."""
    out = {}
    for T, h in sorted({(d["T_set"], d["h"]) for d in drops}):
        ds = [d for d in drops if d["T_set"] == T and d["h"] == h]
        ok = [d for d in ds if d.get("state") == "circular drop" and "gamma" in d]
        s = {"T_set": T, "h": h, "histories": len(ds), "circular": len(ok),
             "gammas": [d["gamma"] for d in ok], "states": [d.get("state") for d in ds]}
        if ok:
            s["gamma"], s["gamma_err"] = mean_and_error(s["gammas"])
            for k in ("R", "T", "rho_l", "rho_g", "p_l", "p_g"):
                s[k] = float(np.mean([d[k] for d in ok]))
            if all("gamma_mech" in d for d in ok):
                s["gamma_mech"], s["gamma_mech_err"] = mean_and_error([d["gamma_mech"] for d in ok])
                for k in MECHANICAL[1:-1]:
                    s[k] = float(np.mean([d[k] for d in ok]))    # NaN without a bulk interior
                s["core_clear"] = all(d["core_clear"] for d in ok)
            c = vdw.coexistence(T)
            s["maxwell_rho_g"], s["p_sat"] = float(c.rho_gas), float(c.p_sat)
            run = ok[0]     # the model the drops ran (their logs): h, H, dimension, kernel
            s["gamma_theory"], s["delta"] = theory_gamma(T, h, run["H"], run["dim"], run["kernel"])
            for k in ("gamma", "gamma_err", "R", "gamma_mech", "gamma_mech_err", "gamma_mech_interface"):
                if k in s:
                    s[k + "_h5"] = UNITS_H / h * s[k]
        out[f"{T:g}" if h == UNITS_H else f"{T:g}, h = {h:g}"] = s
    return out


def gamma_tau_error(o):
    """The error of gamma_tau from the fitted period's: gamma_tau ~ 1/tau^2."""
    return 2.0 * o["gamma_tau"] * o["tau_err"] / o["tau"]


def summarise_oscillations(oscs):
    out = {}
    for d in oscs:
        if "gamma_tau" not in d:
            continue
        o = out[f"{d['T_set']:g}"] = {k: d[k] for k in ("T", "R", "rho_l", "gamma", "tau", "tau_err",
                                                         "gamma_tau", "tau_rayleigh")}
        o["gamma_tau_err"] = gamma_tau_error(d)
    return out


def with_mechanical_pressure(d, res):
    """d with the circular drop's mechanical pressures (droppressure: the snapshots of its
    averaging window rebuilt in LAMMPS) when the lammps module is there; a failure is recorded
    in d["mechanical_error"], not raised."""
    if d.get("state") != "circular drop" or not importlib.util.find_spec("lammps") \
            or not droppressure.finished(res.dir):
        return d
    try:
        m = droppressure.analyse(res.dir, res.job.vars)
        d.update({k: m[k] for k in MECHANICAL})
    except Exception as e:      # noqa: BLE001 (one run's failure must not stop the report)
        d["mechanical_error"] = str(e)
    return d


def analyse(by_tag, slab_summary=None):
    """The fig6 results from {tag: Result} and the slab group's summary (analysis_slab):
    (summary for results.json, report rows).  Runs that have neither finished (LAMMPS's closing
    "Total wall time") nor stopped with an error count as histories that were not run."""
    drops, oscs = [], []
    for t, r in by_tag.items():
        ran = finished(r.dir)
        if t.startswith(("fig6_drop", "fig6_bigdrop")):
            drops.append(with_mechanical_pressure(analyse_drop(r), r) if ran else
                         {"T_set": float(r.job.var("T")), "h": float(r.job.var("h")), "state": "not run"})
        elif t.startswith("fig6_osc") and ran:
            oscs.append(dict(analyse_oscillation(r), T_set=float(r.job.var("T"))))
    S = {"drops": summarise_drops(drops), "oscillation": summarise_oscillations(oscs)}
    return S, rows(S, slab_summary)


def rows(S, slab_summary=None):
    """The report rows: per T the drops' Laplace gamma (in the units of h = 5) against the slab's
    gamma_excess (when the slab group ran) and against the planar theory, the mechanical gamma,
    the vapour against coexistence; gamma_tau against the oscillating drop's own Laplace gamma."""
    slab = {d["T_set"]: d for d in (slab_summary or {}).values() if "gamma_excess" in d}
    R = []
    for key, s in S["drops"].items():
        if "gamma" not in s:
            R.append((f"Fig. 6: drops at T = {key}", "circular drops", ", ".join(map(str, s["states"])), "fig6"))
            continue
        n = f"{s['circular']} histories, ±{s['gamma_err_h5']:.2g}" if s["circular"] > 1 else "one history"
        what = f"drops' Laplace γ at T = {key} (R/h = {s['R'] / s['h']:.1f}, {n}; in the units of h = 5)"
        theory = UNITS_H / s["h"] * s["gamma_theory"]
        if s["T_set"] in slab:
            R.append((f"Fig. 6: {what} vs the slab's γ_excess", slab[s["T_set"]]["gamma_excess"],
                      s["gamma_h5"], "fig6"))
        R.append((f"Fig. 6: {what} vs the planar mean field (Tolman δ = {s['delta']:.2f})", theory,
                  s["gamma_h5"], "fig6"))
        if "gamma_mech" in s:
            err = f", ±{s['gamma_mech_err_h5']:.2g}" if s["circular"] > 1 else ""
            clear = "" if s["core_clear"] else "; core within H of the interface"
            R.append((f"Fig. 6: drops' mechanical Laplace γ at T = {key} (core virial pressure − "
                      f"vapour's{err}{clear}) vs the planar mean field", theory, s["gamma_mech_h5"], "fig6"))
            if not math.isnan(s["gamma_mech_interface"]):
                R.append((f"Fig. 6: the same without the bulk interior's anisotropic stress at T = {key} "
                          f"(∫(P_rr − P_θθ)/r dr = {s['interior_anisotropy']:.2g})", theory,
                          s["gamma_mech_interface_h5"], "fig6"))
        R.append((f"Fig. 6: drops' ρ_g at T = {key} (Maxwell)", s["maxwell_rho_g"], s["rho_g"], "fig6"))
        R.append((f"Fig. 6: drops' p_g at T = {key} (p_sat)", s["p_sat"], s["p_g"], "fig6"))
    for key, o in S["oscillation"].items():
        R.append((f"Fig. 6: γ_τ of the l = 2 oscillation at T = {key} (its Laplace γ)",
                  o["gamma"], o["gamma_tau"], "fig6"))
    return R
