"""The fig6 group of the reproduction driver: Fig. 6 redone (issue 11).  Drops with their vapour
seeded at the coexistence density, three independent histories (vapour seeds) per temperature,
and oscillating drops at three temperatures, against the slab (analysis_slab) and the
mean-field theory of the model (theory.surface_tension, with Tolman's curvature correction).
"""
import numpy as np

from . import vdw

FULL_T = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.05)
SEEDS = (4928, 1234, 777)
OSC_T = (0.6, 0.7, 0.8)
BIG_T = (1.0, 1.05)
BIG = dict(N=10000, h=2.5, H=5.0)
BIG_STEPS = dict(nprep=4000, nrun=8000, nave=4000, ndump=4000)
DT = 0.1
# t = 300 thermostatted, 600 microcanonical, the last 300 averaged (in steps of DT)
DROP_STEPS = dict(nprep=3000, nrun=6000, nave=3000, ndump=1500)


def jobs(mode, add):
    """Adds the fig6 jobs (full mode only) with add(tag, example, what, **vars)."""
    if mode != "full":
        return
    for T in FULL_T:
        rhog = vdw.coexistence(T).rho_gas
        for seed in SEEDS:
            add(f"fig6_drop_T{T:g}_s{seed}", "drops",
                f"drop at T = {T:g} in vapour seeded at rho_g = {rhog:.4f}, seed {seed}",
                T=T, N=2500, dt=DT, rhog=repr(float(rhog)), seed=seed, **DROP_STEPS)
    # near T_c the drop (R = 16-18) is hardly larger than its interface: the same drop in units
    # of h twice as large, by similarity (h and H halved, m = 2500/N quartered; rho, T and p
    # unchanged, lengths and times halved, gamma halved as the theory's gamma ~ H).  The
    # script's kappa is not halved, so the heat-conduction limit of dt (~ h^2/kappa) is a
    # quarter: dt = DT/4.  The stages are 2/3 as long as the small drops' (in units of h/2:
    # t = 200 + 400, the last 200 averaged), at 4.7 times the particles and 4 times the steps
    # per time.
    for T in BIG_T:
        rhog = vdw.coexistence(T).rho_gas
        add(f"fig6_bigdrop_T{T:g}_s{SEEDS[0]}", "drops",
            f"drop at T = {T:g} with R/h doubled (h = {BIG['h']:g}), vapour at rho_g = {rhog:.4f}",
            T=T, dt=DT / 4, rhog=repr(float(rhog)), seed=SEEDS[0], **BIG,
            **BIG_STEPS)
    from .jobs import full_vars
    for T in OSC_T:
        add(f"fig6_osc_T{T:g}", "oscillation", f"l = 2 oscillation of a drop at T = {T:g}",
            T=T, **full_vars("oscillation"))


def theory_gamma(T, R=None, h=5.0):
    """The mean-field planar gamma of the model at T (2d, H = 2h) and, for a drop of equimolar
    radius R, Tolman's gamma(R) = gamma (1 - delta/R) with the theory's delta: (gamma, delta,
    gamma(R) or None)."""
    from . import theory
    it = theory.planar_interface(T, h=h, H=2.0 * h, dim=2)
    delta = theory.tolman_length(it).delta
    g_R = None if R is None else float(theory.gamma_of_radius(it.gamma, delta, R, dim=2))
    return float(it.gamma), float(delta), g_R


def mean_and_error(values):
    """The mean over independent histories and its standard error (std / sqrt(n); NaN for one)."""
    v = np.asarray(values, float)
    err = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else float("nan")
    return float(v.mean()), err


def summarise_drops(drops):
    """Per temperature and smoothing length h: the circular drops' Laplace gamma (mean and
    standard error over the histories), R, the drop-centre T, rho_g and p_g against
    coexistence, the theory at the drops' radius, and gamma_h5 = gamma 5/h, the same drop's
    gamma in the units of h = 5 (similarity; R_h5 likewise)."""
    out = {}
    for T, h in sorted({(d["T_set"], d.get("h", 5.0)) for d in drops}):
        ds = [d for d in drops if d["T_set"] == T and d.get("h", 5.0) == h]
        ok = [d for d in ds if d.get("state") == "circular drop" and "gamma" in d]
        s = {"T_set": T, "h": h, "histories": len(ds), "circular": len(ok),
             "gammas": [d["gamma"] for d in ok], "states": [d.get("state") for d in ds]}
        if ok:
            s["gamma"], s["gamma_err"] = mean_and_error(s["gammas"])
            if all("gamma_mech" in d for d in ok):
                s["gamma_mech"], s["gamma_mech_err"] = mean_and_error([d["gamma_mech"] for d in ok])
                for k in MECHANICAL[1:]:
                    s[k] = float(np.mean([d[k] for d in ok]))    # NaN without a bulk interior
            for k in ("R", "T", "rho_l", "rho_g", "p_l", "p_g"):
                s[k] = float(np.mean([d[k] for d in ok]))
            c = vdw.coexistence(T)
            s["maxwell_rho_g"], s["p_sat"] = float(c.rho_gas), float(c.p_sat)
            s["gamma_theory"], s["delta"], s["gamma_theory_R"] = theory_gamma(T, s["R"], h)
            s["gamma_h5"], s["gamma_h5_err"], s["R_h5"] = (5.0 / h * s["gamma"], 5.0 / h * s["gamma_err"],
                                                         5.0 / h * s["R"])
        out[f"{T:g}" if h == 5.0 else f"{T:g}, h = {h:g}"] = s
    return out


def summarise_oscillations(oscs):
    out = {}
    for d in oscs:
        if "gamma_tau" not in d:
            continue
        out[f"{d['T_set']:g}"] = {k: d[k] for k in ("T", "R", "rho_l", "gamma", "tau", "tau_err",
                                                     "gamma_tau", "tau_rayleigh")}
        # gamma_tau ~ 1/tau^2: its relative error is twice the period's
        out[f"{d['T_set']:g}"]["gamma_tau_err"] = 2.0 * d["gamma_tau"] * d["tau_err"] / d["tau"]
    return out


MECHANICAL = ("gamma_mech", "gamma_mech_interface", "interior_anisotropy", "p_core_mech", "p_core_eos",
              "p_vap_mech", "p_vap_eos")


def with_mechanical_pressure(d, res):
    """d with the drop's mechanical pressures and gamma_mech (droppressure: the forces of its
    last snapshots re-evaluated in LAMMPS) when the lammps module is there."""
    import importlib.util
    from . import droppressure
    if res.ok and importlib.util.find_spec("lammps") and droppressure.finished(res.dir):
        m = droppressure.analyse(res.dir)
        d.update({k: m[k] for k in MECHANICAL})
    return d


def analyse(by_tag, slab_summary=None):
    """The fig6 results from {tag: Result} and the slab group's summary (analysis_slab):
    (summary for results.json, report rows)."""
    from .analysis import analyse_drop, analyse_oscillation
    ran = {t: r for t, r in by_tag.items() if (r.dir / "log.lammps").exists()}
    drops = [with_mechanical_pressure(analyse_drop(r), r) for t, r in ran.items()
             if t.startswith(("fig6_drop", "fig6_bigdrop"))]
    oscs = [dict(analyse_oscillation(r), T_set=float(r.job.vars["T"]))
            for t, r in ran.items() if t.startswith("fig6_osc")]
    S = {"drops": summarise_drops(drops), "oscillation": summarise_oscillations(oscs)}
    return S, rows(S, slab_summary)


def rows(S, slab_summary=None):
    """The report rows: per T the drops' Laplace gamma against the slab's gamma_excess (when the
    slab group ran; drops of another h in the units of h = 5) and against the theory at the
    drops' radius, their vapour against coexistence; gamma_tau against the oscillating drop's
    own Laplace gamma."""
    slab = {d["T_set"]: d for d in (slab_summary or {}).values() if "gamma_excess" in d}
    R = []
    for key, s in S["drops"].items():
        if "gamma" not in s:
            R.append((f"Fig. 6: drops at T = {key}", "circular drops", ", ".join(map(str, s["states"])), "fig6"))
            continue
        what = f"drops' Laplace γ at T = {key} (R/h = {s['R'] / s['h']:.1f}, " + \
            (f"{s['circular']} histories, ±{s['gamma_err']:.2g})" if s["circular"] > 1 else "one history)")
        if s["T_set"] in slab:
            R.append((f"Fig. 6: {what}, in units of h = 5, vs the slab's γ_excess",
                      slab[s["T_set"]]["gamma_excess"], s["gamma_h5"], "fig6"))
        R.append((f"Fig. 6: {what} vs the mean field at R (Tolman δ = {s['delta']:.2f})",
                  s["gamma_theory_R"], s["gamma"], "fig6"))
        if "gamma_mech" in s:
            err = "" if s["circular"] < 2 else f"; ±{s['gamma_mech_err']:.2g}"
            R.append((f"Fig. 6: drops' mechanical Laplace γ at T = {key} (core virial pressure − "
                      f"vapour's{err}) vs the mean field at R",
                      s["gamma_theory_R"], s["gamma_mech"], "fig6"))
            if not np.isnan(s["gamma_mech_interface"]):
                R.append((f"Fig. 6: the same without the bulk interior's anisotropic stress at T = {key} "
                          f"(∫(P_rr − P_θθ)/r dr = {s['interior_anisotropy']:.2g})",
                          s["gamma_theory_R"], s["gamma_mech_interface"], "fig6"))
        R.append((f"Fig. 6: drops' ρ_g at T = {key} (Maxwell)", s["maxwell_rho_g"], s["rho_g"], "fig6"))
        R.append((f"Fig. 6: drops' p_g at T = {key} (p_sat)", s["p_sat"], s["p_g"], "fig6"))
    for key, o in S["oscillation"].items():
        R.append((f"Fig. 6: γ_τ of the l = 2 oscillation at T = {key} (its Laplace γ)",
                  o["gamma"], o["gamma_tau"], "fig6"))
    return R
