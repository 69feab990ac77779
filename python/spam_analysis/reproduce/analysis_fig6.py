"""The fig6 group of the reproduction driver: Fig. 6 redone.  Drops five interface widths in
radius (drop_size) with the Wendland C2 kernel, whose liquid flows, started as discs at the
liquid's density with their vapour seeded at the coexistence density, and a wide C2 slab beside
them; the paper's drops of 2500 particles with the paper's kernel in the same vapour; three
independent histories (seeds) per temperature of each drop series; and oscillating drops at two
more temperatures (Sec. IV's at T = 0.54 is the third).  Each drop series is compared with the
slab of its own kernel (the fig6 group's, or the slab group's: analysis_slab) and with the
mean-field gamma of its model (theory.surface_tension), planar and at the drop's radius.

The Laplace gamma (p_l - p_g) R_e with the equimolar radius estimates the planar gamma to first
order in 1/R (doc/theory.md, section 7: gamma (1 - delta/R)(1 + delta/R)), so that is the theory
it is compared with; the theory's Tolman length delta is reported beside it.  With the lammps
module at hand, the circular drops also get their mechanical pressures (droppressure), among
them the Laplace jump through the interface from the per-atom stresses (gamma_jump).
"""
import functools
import importlib.util
import math

import numpy as np

from .. import outputs, vdw
from . import droppressure
from ..lammpsio import read_log
from ..slab import block_average
from .analysis2d import analyse_drop, analyse_oscillation, run_outputs
from .analysis_slab import SLAB_T_FULL, analyse_slab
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
# t = 300 thermostatted, 600 microcanonical, the last 300 averaged, a snapshot every 150
DROP_TIMES = dict(nprep=300.0, nrun=600.0, nave=300.0, ndump=150.0)
# the kernel of the drops sized in interface widths and of the group's slabs: Wendland C2, whose
# liquid flows; Lucy's pairs, and near T_c its sized drops' mechanical gamma fell 22-26 % below
# its mean field (doc/notes/reproduce.md).  The paper's drops keep the paper's kernel.
SIZED_KERNEL = "wendland/c2"
# the time step by kernel and particle mass, 0.7-0.83 of fix spam/rk4's estimate (its heat-
# conduction limit): Lucy 0.126 at m = 1 (T = 1.05) and 0.048 at m = 1/2 (T = 0.7), C2 0.112 at
# m = 1 (T = 1.0) and 0.052 at m = 1/2 (T = 0.8)
TIME_STEP = {("lucy", 1.0): 0.1, ("lucy", 0.5): 0.04, ("wendland/c2", 1.0): 0.08, ("wendland/c2", 0.5): 0.04}
# the drop's radius in planar interface widths (10-90 %, the mean field's), and the vapour
# between the drop's surface and the edge of its periodic cell, in widths and in ranges H
RADIUS_IN_WIDTHS = 5.0
GAP_IN_WIDTHS, GAP_IN_H = 2.0, 2.0
# the particle masses a drop may have, the cheapest first: the largest whose lone particle's
# density m w_h(0) is at most rho_g represents the vapour (the slab's criterion, doc/notes/slab.md);
# where none is, m = 1 (C2 at T <= 0.7: m = 1/4 at T = 0.7 takes 1.7 s per step, about 21 hours
# per history on one core, against 0.2 hours at m = 1, and a vapour particle of that mass beside
# the liquid cools below T = 0: doc/notes/slab.md)
PARTICLE_MASSES = (1.0, 0.5)
# the wide planar slab beside the sized drops, at their kernel and particle mass: L_x = 80 along
# the interface, 240 normal to it, a liquid 100 wide; stage 2 t = 800 in profile blocks of t = 200
SLAB_BOX = dict(Lx=80, Lnormal=240, width=100)
SLAB_TIMES = dict(nprep=100.0, nrun=800.0, nprofile=200.0)
SLAB = "fig6_slab"
# the averaging window is cut into this many consecutive blocks for the error within a history
BLOCKS = 3
# the drop series, by the prefix of their tags, and what their keys in the summary add to T: the
# drops of R = 5 w (drop_size), and the paper's drops of PAPER_N particles (R = 22 at T = 0.5
# to 26.5 at 1.05, 1.6 w there) in in.drops's box (L = 80), started as its square
PAPER_N = 2500
SIZED, PAPER_SIZE = "fig6_drop", "fig6_n2500"
DROP_SERIES = {SIZED: "", PAPER_SIZE: f", N = {PAPER_N}"}
# droppressure's results kept per drop: the gammas whose mean and error over the histories the
# summary gives, the values it only averages, and the flag that every core was clear
MECHANICAL_GAMMAS = ("gamma_mech", "gamma_jump", "gamma_stress")
MECHANICAL_MEANS = ("gamma_mech_interface", "interior_anisotropy", "p_core_mech", "p_core_eos", "p_vap_mech",
                    "p_vap_eos")
MECHANICAL = MECHANICAL_GAMMAS + MECHANICAL_MEANS + ("core_clear",)


@functools.lru_cache(maxsize=None)     # a planar solve (about 1 s) per T, for every job list
def planar_width(T, h, H, kernel):
    """The mean field's planar 10-90 % interface width at T."""
    from .. import theory
    return float(theory.planar_interface(T, h=h, H=H, kernel=kernel).width)


def drop_size(T, h=UNITS_H, H=2.0 * UNITS_H, kernel="lucy"):
    """The sized drop at T, by the mean field's planar interface width w (10-90 %, with the
    kernel's theory: Lucy's unless given; the group's drops are SIZED_KERNEL's) so that
    its radius R is RADIUS_IN_WIDTHS w: its mass M, its number of particles N (of mass m, the
    first of PARTICLE_MASSES whose lone particle's density m w_h(0) is at most rho_g, else the
    first), the liquid density rho0 it starts at (a disc), the box side L (the cell's half
    width is R + GAP_IN_WIDTHS w + GAP_IN_H H: the drop sees neither its images nor their
    vapour tails), and R.  summarise_drops says whether the run's m represents its vapour."""
    from .. import theory
    w = planar_width(T, h, H, kernel)
    c = vdw.coexistence(T)
    R = RADIUS_IN_WIDTHS * w
    M = round(math.pi * R * R * c.rho_liquid)
    L = math.ceil(2.0 * (R + GAP_IN_WIDTHS * w + GAP_IN_H * H))
    self_density = float(theory.smoothing_kernel(0.0, h, kernel=kernel))
    represented = [m for m in PARTICLE_MASSES if m * self_density <= c.rho_gas]
    m = represented[0] if represented else PARTICLE_MASSES[0]
    return dict(M=M, N=round(M / m), m=m, rho0=float(c.rho_liquid), L=L, R=R)


def stage_steps(times, m, kernel="lucy", dt=None):
    """The time step dt (TIME_STEP's for the kernel and particle mass m unless given) and the
    stages of times ({name: t}) in its steps."""
    if dt is None and (kernel, m) not in TIME_STEP:
        raise ValueError(f"fig6: no time step for {kernel} at particle mass {m:g} (TIME_STEP); give dt")
    dt = TIME_STEP[(kernel, m)] if dt is None else dt
    return dict(dt=dt, **{k: round(t / dt) for k, t in times.items()})


def drop_vars(T, seed, kernel=SIZED_KERNEL, dt=None):
    """The -var settings of the sized drop at T: a disc of R = RADIUS_IN_WIDTHS w of the kernel's
    mean field in vapour seeded at Maxwell's rho_g, the stages of DROP_TIMES."""
    size = drop_size(T, kernel=kernel)
    return dict(T=T, N=size["N"], M=size["M"], L=size["L"], rho0=repr(size["rho0"]), start="disc",
                rhog=repr(float(vdw.coexistence(T).rho_gas)), seed=seed, kernel=kernel,
                **stage_steps(DROP_TIMES, size["m"], kernel, dt))


def slab_vars(T, kernel=SIZED_KERNEL, dt=None):
    """The -var settings of the wide slab at T beside the sized drops: their kernel and particle
    mass, the coexistence densities, SLAB_BOX and the stages of SLAB_TIMES."""
    c, m = vdw.coexistence(T), drop_size(T, kernel=kernel)["m"]
    return dict(T=T, rhol=repr(float(c.rho_liquid)), rhog=repr(float(c.rho_gas)), m=m, kernel=kernel,
                **SLAB_BOX, **stage_steps(SLAB_TIMES, m, kernel, dt))


def jobs(mode, add):
    """Adds the fig6 jobs (full mode only) with add(tag, example, what, **vars)."""
    if mode != "full":
        return
    # Each T's sized drop starts as a disc at the liquid's density in vapour seeded at Maxwell's
    # rho_g, with R five interface widths of C2's mean field (drop_size): R = 22 at T = 0.5, 74 at
    # T = 1.05 (the paper's 2500 particles give R = 22-26.5, 1.6 Lucy widths at T = 1.05).  A
    # square of that size would not round off within the run.  The seed picks the vapour and the
    # disc's jitter.  The paper's drops run with the paper's kernel, time step and square start.
    for T in FIG6_T:
        rhog = vdw.coexistence(T).rho_gas
        R = drop_size(T, kernel=SIZED_KERNEL)["R"]
        for seed in SEEDS:
            add(f"{SIZED}_T{T:g}_s{seed}", "drops",
                f"{SIZED_KERNEL} drop of R = {R:.0f} at T = {T:g} in vapour seeded at rho_g = {rhog:.4f}, seed {seed}",
                **drop_vars(T, seed))
            add(f"{PAPER_SIZE}_T{T:g}_s{seed}", "drops",
                f"drop of {PAPER_N} particles at T = {T:g} in vapour seeded at rho_g = {rhog:.4f}, seed {seed}",
                T=T, N=PAPER_N, rhog=repr(float(rhog)), seed=seed, **stage_steps(DROP_TIMES, 1.0))
        add(f"{SLAB}_T{T:g}", "slab", f"{SIZED_KERNEL} slab at T = {T:g}, L_x = {SLAB_BOX['Lx']}",
            **slab_vars(T))
    for T in OSC_T:
        add(f"fig6_osc_T{T:g}", "oscillation", f"l = 2 oscillation of a drop at T = {T:g}",
            T=T, **full_vars("oscillation"))


def drop_series(tag):
    """The series (a key of DROP_SERIES) of a fig6 drop's tag; None for another job."""
    return next((s for s in DROP_SERIES if tag.startswith(s + "_")), None)


def theory_gamma(T, h=UNITS_H, H=None, dim=2, kernel="lucy"):
    """The planar mean-field gamma of the model at T (H = 2h unless given) and its Tolman
    length delta."""
    from .. import theory
    it = theory.planar_interface(T, h=h, H=2.0 * h if H is None else H, dim=dim, kernel=kernel)
    return float(it.gamma), float(theory.tolman_length(it).delta)


def mean_and_error(values):
    """The mean over independent histories and its standard error (std / sqrt(n); NaN for one)."""
    b = block_average(values)
    return float(b.mean), float(b.stderr)


def window_blocks(res, nblocks=BLOCKS):
    """The Laplace gamma of the drop in nblocks consecutive blocks of its averaging window (the
    last nave steps), from the thermo rows there (the same instantaneous (p_l - p_g) R_e that
    drops.laplace averages every nevery steps): slab.block_average's mean of the block means and
    their standard error; None before the window has nblocks rows."""
    out = run_outputs(res)
    blocks = read_log(res.dir / "log.lammps") if out is not None else []
    if not blocks:
        return None
    blk = blocks[-1]
    step = np.asarray(blk["Step"], float)
    gamma = np.asarray(outputs.value(blk, out.thermo("spam/radial", "gamma"), "log.lammps"), float)
    in_window = step > step[-1] - float(res.job.var("nave"))
    if np.count_nonzero(in_window) < nblocks:
        return None
    return block_average(gamma[in_window], nblocks)


def interface_width(d):
    """The drop's 10-90 % interface width from its averaged radial profile, between its own
    rho_l (centre) and rho_g (far field); NaN without a profile that crosses both levels."""
    p = d.get("profile")
    if not p or not all(k in d for k in ("rho_l", "rho_g")):
        return float("nan")
    from .. import theory
    r, rho = np.asarray(p["r"], float), np.asarray(p["rho"], float)
    ok = np.isfinite(rho)
    try:
        return theory.width_10_90(r[ok], rho[ok], d["rho_g"], d["rho_l"])
    except IndexError:      # a level not crossed
        return float("nan")


def summarise_drops(drops):
    """Per series (DROP_SERIES), temperature, smoothing length h and kernel (series_key): the circular
    drops' Laplace gamma (mean and standard error over the histories), R, the drop-centre T, rho_g
    and p_g against coexistence and against Kelvin's vapour of a drop of that R (kelvin_rho_g), the
    planar theory, the mechanical gamma where measured, the spread of the
    histories (gamma_spread) and the mean standard error of the blocks within one
    (gamma_block_err), the measured interface width, gamma at the surface of tension against the
    theory's gamma(R) (gamma_s, gamma_theory_R), and gamma_h5 = gamma 5/h (gamma_err_h5, R_h5,
    gamma_mech_h5, ... likewise): the same drop's values in the units of h = 5 (similarity)."""
    from .. import theory
    out = {}
    for series, T, h, kernel in sorted({(d["series"], d["T_set"], d["h"], d["kernel"]) for d in drops}):
        ds = [d for d in drops if (d["series"], d["T_set"], d["h"], d["kernel"]) == (series, T, h, kernel)]
        ok = [d for d in ds if d.get("state") == "circular drop" and "gamma" in d]
        s = {"series": series, "T_set": T, "h": h, "kernel": kernel, "histories": len(ds), "circular": len(ok),
             "gammas": [d["gamma"] for d in ok], "states": [d.get("state") for d in ds]}
        if ok:
            s["gamma"], s["gamma_err"] = mean_and_error(s["gammas"])
            for k in ("R", "T", "rho_l", "rho_g", "p_l", "p_g"):
                s[k] = float(np.mean([d[k] for d in ok]))
            if all("gamma_mech" in d for d in ok):
                for k in MECHANICAL_GAMMAS:
                    s[k], s[k + "_err"] = mean_and_error([d[k] for d in ok])
                for k in MECHANICAL_MEANS:
                    s[k] = float(np.mean([d[k] for d in ok]))    # NaN without a bulk interior
                s["core_clear"] = all(d["core_clear"] for d in ok)
            s["gamma_spread"] = float(np.std(s["gammas"], ddof=1)) if len(ok) > 1 else float("nan")
            s["width"] = float(np.mean([interface_width(d) for d in ok]))
            blocks = [d["gamma_block_err"] for d in ok if "gamma_block_err" in d]
            s["gamma_block_err"] = float(np.mean(blocks)) if blocks else float("nan")
            c = vdw.coexistence(T)
            s["maxwell_rho_g"], s["p_sat"] = float(c.rho_gas), float(c.p_sat)
            run = ok[0]     # the model the drops ran (their logs): h, H, dimension, kernel, m
            s["m"] = run.get("m")
            if run.get("m"):    # a lone particle's density against the vapour's
                s["self_density"] = float(run["m"] * theory.smoothing_kernel(0.0, h, run["dim"], run["kernel"]))
                s["vapour_represented"] = s["self_density"] <= s["maxwell_rho_g"]
            s["gamma_theory"], s["delta"] = theory_gamma(T, h, run["H"], run["dim"], run["kernel"])
            # the vapour of a drop of that R in equilibrium (Kelvin): above Maxwell's by the
            # theory's Laplace jump
            jump = (run["dim"] - 1) * s["gamma_theory"] / s["R"]
            try:
                s["kelvin_rho_g"] = float(vdw.drop_coexistence(T, jump).rho_gas)
            except ValueError:      # a drop too small to have a vapour on the gas branch
                s["kelvin_rho_g"] = float("nan")
            # at the surface of tension R_s = R_e - delta: the drops' Delta p R_s against the
            # theory's gamma(R_s) (Tolman, to first order in delta/R)
            R_s = s["R"] - s["delta"]
            s["gamma_s"] = float(np.mean([d["gamma"] * (1.0 - s["delta"] / d["R"]) for d in ok]))
            s["gamma_theory_R"] = float(theory.gamma_of_radius(s["gamma_theory"], s["delta"], R_s, run["dim"]))
            if "gamma_jump" in s:       # the jump's Delta p R_e likewise at R_s
                s["gamma_jump_s"] = float(np.mean([d["gamma_jump"] * (1.0 - s["delta"] / d["R"]) for d in ok]))
            for k in ("gamma", "gamma_err", "R", "gamma_mech", "gamma_mech_err", "gamma_mech_interface",
                      "gamma_jump", "gamma_jump_err", "gamma_stress", "gamma_stress_err",
                      "gamma_jump_s", "gamma_spread", "gamma_block_err", "gamma_s", "gamma_theory_R", "width"):
                if k in s:
                    s[k + "_h5"] = UNITS_H / h * s[k]
        out[series_key(T, h, kernel, series)] = s
    return out


def series_key(T, h, kernel, series):
    """A drop series' key in the summary and its rows: T, then what differs from the paper's
    model and the sized drops (h, the kernel, the paper's size)."""
    return f"{T:g}" + ("" if h == UNITS_H else f", h = {h:g}") + ("" if kernel == "lucy" else f", {kernel}") + \
        DROP_SERIES[series]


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


def with_blocks(d, res):
    """d with the standard error of its Laplace gamma's block means (gamma_block_err), when the
    run got as far as its averaging window."""
    b = window_blocks(res) if "gamma" in d else None
    if b:
        d["gamma_block_err"] = float(b.stderr)
    return d


def analyse(by_tag, slab_summary=None):
    """The fig6 results from {tag: Result} (drops, oscillations and the group's slabs, which
    analysis_slab analyses) and the slab group's summary: (summary for results.json, report
    rows).  Runs that have neither finished (LAMMPS's closing
    "Total wall time") nor stopped with an error count as histories that were not run."""
    drops, oscs, slabs = [], [], {}
    for t, r in by_tag.items():
        ran = finished(r.dir)
        series = drop_series(t)
        if series:
            d = with_blocks(with_mechanical_pressure(analyse_drop(r), r), r) if ran else \
                {"T_set": float(r.job.var("T")), "h": float(r.job.var("h")), "kernel": r.job.var("kernel"),
                 "state": "not run"}
            drops.append(dict(d, series=series))
        elif t.startswith("fig6_osc") and ran:
            oscs.append(dict(analyse_oscillation(r), T_set=float(r.job.var("T"))))
        elif t.startswith(SLAB + "_"):
            slabs[t] = {k: v for k, v in analyse_slab(r).items() if k != "tag"}
    S = {"drops": summarise_drops(drops), "oscillation": summarise_oscillations(oscs), "slabs": slabs}
    return S, rows(S, slab_summary)


def slab_of(slab_summaries):
    """{(T, kernel, m): slab} of the slabs that measured gamma_excess, from the summaries given
    in turn (a later one's slab replaces an earlier one's of the same T, kernel and particle
    mass m)."""
    return {(d["T_set"], d["model"]["kernel"], d["m"]): d for summary in slab_summaries
            for d in summary.values() if "gamma_excess" in d}


# a drop's particle mass matches a slab's within this: a disc start's M/N differs from the
# nominal m by a few tenths of a percent (in.drops fills the disc with a lattice)
SAME_MASS = 0.05


def slab_for(slab, T, kernel, m):
    """The slab of slab_of's {(T, kernel, m): slab} with the drops' T, kernel and particle mass
    m (within SAME_MASS), or None."""
    return next((d for (T_s, k_s, m_s), d in slab.items()
                 if (T_s, k_s) == (T, kernel) and m is not None and math.isclose(m_s, m, rel_tol=SAME_MASS)), None)


def rows(S, slab_summary=None):
    """The report rows: the group's slabs against their mean field (or what stopped them); per T
    and drop series the drops' Laplace gamma (in the units of h = 5) against the gamma_excess of
    the slab of their kernel (slab_of: the group's, or the slab group's when it ran) and against
    the planar theory, the mechanical gammas, the vapour against Maxwell's, Kelvin's and the
    slab's; gamma_tau against the oscillating drop's own Laplace gamma."""
    slab = slab_of([slab_summary or {}, S.get("slabs", {})])
    R = []
    for tag, d in S.get("slabs", {}).items():
        if "gamma_excess" not in d:
            R.append((f"Fig. 6: slab {tag}", "γ_excess", d["status"], "fig6"))
    for d in sorted((d for d in S.get("slabs", {}).values() if "gamma_excess" in d), key=lambda d: d["T_set"]):
        what = f"{d['model']['kernel']} slab's {{}} at T = {d['T_set']:g} (L_x = {SLAB_BOX['Lx']})"
        R.append((f"Fig. 6: {what.format('γ_excess')} vs its mean field", d["gamma_theory"], d["gamma_excess"],
                  "fig6"))
        R.append((f"Fig. 6: {what.format('P_N')} vs p_sat", d["p_sat"], d["p_normal"], "fig6"))
    for key, s in S["drops"].items():
        if "gamma" not in s:
            R.append((f"Fig. 6: drops at T = {key}", "circular drops", ", ".join(map(str, s["states"])), "fig6"))
            continue
        n = f"{s['circular']} histories, ±{s['gamma_err_h5']:.2g}" if s["circular"] > 1 else "one history"
        what = f"drops' Laplace γ at T = {key} (R/h = {s['R'] / s['h']:.1f}, {n}; in the units of h = 5)"
        theory = UNITS_H / s["h"] * s["gamma_theory"]
        its_slab = slab_for(slab, s["T_set"], s["kernel"], s.get("m"))
        if its_slab:
            R.append((f"Fig. 6: {what} vs the slab's γ_excess", its_slab["gamma_excess"], s["gamma_h5"], "fig6"))
        R.append((f"Fig. 6: {what} vs the planar mean field (Tolman δ = {s['delta']:.2f})", theory,
                  s["gamma_h5"], "fig6"))
        R.append((f"Fig. 6: drops' γ at the surface of tension R_e − δ at T = {key} vs the theory's "
                  f"γ(R) = γ(1 − δ/R)", UNITS_H / s["h"] * s["gamma_theory_R"], s["gamma_s_h5"], "fig6"))
        if s["circular"] > 1:
            R.append((f"Fig. 6: drops' Laplace γ at T = {key}: spread of the histories (std) vs the "
                      f"mean standard error of {BLOCKS} blocks within one", s["gamma_block_err_h5"],
                      s["gamma_spread_h5"], "fig6"))
        if s["series"] == SIZED:
            R.append((f"Fig. 6: drops' R at T = {key} in their measured 10–90 % interface widths "
                      f"(target: {RADIUS_IN_WIDTHS:g} of the mean field's)", RADIUS_IN_WIDTHS,
                      s["R"] / s["width"], "fig6"))
        if "gamma_mech" in s:
            err = f", ±{s['gamma_mech_err_h5']:.2g}" if s["circular"] > 1 else ""
            clear = "" if s["core_clear"] else "; core within H of the interface"
            R.append((f"Fig. 6: drops' mechanical Laplace γ at T = {key} (core virial pressure − "
                      f"vapour's{err}{clear}) vs the planar mean field", theory, s["gamma_mech_h5"], "fig6"))
            if not math.isnan(s["gamma_mech_interface"]):
                R.append((f"Fig. 6: the same without the bulk interior's anisotropic stress at T = {key} "
                          f"(∫(P_rr − P_θθ)/r dr = {s['interior_anisotropy']:.2g})", theory,
                          s["gamma_mech_interface_h5"], "fig6"))
            err = f", ±{s['gamma_jump_err_h5']:.2g}" if s["circular"] > 1 else ""
            jump = f"drops' Laplace jump through the interface at T = {key} (R ∫(P_rr − P_θθ)/r dr " \
                   f"from the liquid to the vapour{err})"
            R.append((f"Fig. 6: {jump} vs the planar mean field", theory, s["gamma_jump_h5"], "fig6"))
            if its_slab:
                R.append((f"Fig. 6: {jump} vs the slab's γ_excess", its_slab["gamma_excess"], s["gamma_jump_h5"],
                          "fig6"))
            R.append((f"Fig. 6: drops' Laplace jump at the surface of tension R_e − δ at T = {key} vs the "
                      f"theory's γ(R)",
                      UNITS_H / s["h"] * s["gamma_theory_R"], s["gamma_jump_s_h5"], "fig6"))
            err = f", ±{s['gamma_stress_err_h5']:.2g}" if s["circular"] > 1 else ""
            R.append((f"Fig. 6: drops' interfacial stress ∫(P_rr − P_θθ) dr of the per-atom stresses at "
                      f"T = {key} (not γ at R ~ 5w: it depends on how a pair's virial is placed{err}) vs "
                      f"the planar mean field", theory, s["gamma_stress_h5"], "fig6"))
        lone = "" if s.get("vapour_represented", True) else \
            f"; not represented: a lone particle's m w_h(0) = {s['self_density']:.3f}"
        R.append((f"Fig. 6: drops' ρ_g at T = {key} (Maxwell{lone})", s["maxwell_rho_g"], s["rho_g"], "fig6"))
        R.append((f"Fig. 6: drops' ρ_g at T = {key} (Kelvin's: Maxwell's across the theory's Laplace jump)",
                  s["kelvin_rho_g"], s["rho_g"], "fig6"))
        if its_slab:
            R.append((f"Fig. 6: drops' ρ_g at T = {key} (their slab's vapour × Kelvin's rise)",
                      its_slab["rho_g"] * s["kelvin_rho_g"] / s["maxwell_rho_g"], s["rho_g"], "fig6"))
        R.append((f"Fig. 6: drops' p_g at T = {key} (p_sat)", s["p_sat"], s["p_g"], "fig6"))
    for key, o in S["oscillation"].items():
        R.append((f"Fig. 6: γ_τ of the l = 2 oscillation at T = {key} (its Laplace γ)",
                  o["gamma"], o["gamma_tau"], "fig6"))
    return R
