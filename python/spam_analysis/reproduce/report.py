"""The report of a reproduction: Figs. 1-11 drawn from the analysed runs, the rows of the table
"paper vs this run", DIR/report.md (the table, the figures, the runs: reused, resumed or
computed, with their timings) and DIR/results.json (the numbers of the table, for tests)."""
import json
import math
import re
import time
from pathlib import Path

import numpy as np

from ..fits import fit_inverse_square
from ..paper import PAPER, SETUP, paper_table, row

# the paper's set-ups the table and the figures pick their runs by: the drops' H (Fig. 1-6), the
# rotations' h of Fig. 9 (the runs keep their own in their logs: analysis2d)
PAPER_H = SETUP["drop"]["H"]
FIG9_H = SETUP["appendix"]["h_fig9"]


def figure_order(key):
    """fig2 < fig2b < fig3 ..."""
    m = re.match(r"fig(\d+)(.*)", key)
    return int(m.group(1)), m.group(2)


def draw_figures(out, a, log=print):
    """Figs. 1-12 of the Analysis a as PNG files in out; returns {"fig1": path, ...}."""
    drops, osc, squeeze, rot, n_h = a.drops, a.osc, a.squeeze, a.rot, a.n_h
    from .. import figures
    figs = {}
    # Fig. 1: the paper's temperatures where available
    want = [0.2, 0.6, 0.87, 1.05]
    panels, labels = [], []
    for T in want:
        cand = [d for d in drops if d["T_set"] == T and d["H"] == PAPER_H and d["L"] != 50]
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
    good = [d for d in drops if d["state"] == "circular drop" and "rho_l" in d and d["H"] == PAPER_H
            and not d["variant"]]
    if osc.get("rho_l") is not None:
        good_osc = {"T": osc["T"], "rho_l": osc["rho_l"], "rho_g": osc["rho_g"], "gamma": osc["gamma"]}
    else:
        good_osc = None
    pts = sorted(good + ([good_osc] if good_osc else []), key=lambda d: d["T"])
    if pts:
        figs["fig5"] = figures.fig5_phase_diagram(out / "fig5.png", [d["T"] for d in pts],
                                                  [d["rho_l"] for d in pts], [d["rho_g"] for d in pts])
    figs.update(surface_tension_figures(out, a, pts))
    wet = a.summary.get("wetting", {})
    done = [d for d in wet.get("drops", {}).values() if "theta" in d]
    if done:
        sets = {f"{dim}d": [d for d in done if d["model"]["dim"] == dim] for dim in (2, 3)}
        figs["fig12"] = figures.fig12_contact_angles(
            out / "fig12.png",
            {label: tuple([d[key] for d in ds] for key in ("a_fw", "theta", "theta_err", "theta_of_R"))
             for label, ds in sets.items() if ds},
            {label: (c["a_fw"], c["theta"]) for label, c in wet["young"].items()})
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
    n_scan = {d["N"]: (d["t"], d["L"]) for d in okrot if d["h"] == FIG9_H and d["eta"] == 5}
    if n_scan:
        figs["fig9"] = figures.fig9_decay_vs_N(out / "fig9.png", dict(sorted(n_scan.items())),
                                               {d["N"]: d["fit"] for d in okrot if d["h"] == FIG9_H and d["eta"] == 5})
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
    log(f"figures: {', '.join(sorted(figs, key=figure_order))}")
    return figs


# what the drops group's points in Fig. 6 are: one history per temperature, the drop in a box
# with no vapour but its own evaporation (the fig6 group's drops, full mode, sit in theirs)
DROPS_GROUP_FIG6 = "drops in an empty box (one history each, no error bar)"


def surface_tension_figures(out, a, drop_points):
    """Fig. 6 and the planar profiles (fig2b).  With the fig6 group: its drops (mean and
    standard error over the histories), oscillations and the slabs; without it, the drops
    group's points (one history each: no error bar).  The theory curve when the slab or fig6
    groups ran."""
    from .. import figures
    from ..theory import planar_interface, surface_tension
    from .analysis_fig6 import PAPER_N, RADIUS_IN_WIDTHS, SIZED, UNITS_H, gamma_tau_error
    F6, slabs = a.summary.get("fig6", {}), a.summary.get("slab", {})
    drops = [d for d in F6.get("drops", {}).values() if "gamma" in d]
    no_bar = lambda e: 0.0 if e is None or math.isnan(e) else e      # noqa: E731 (one history, one block)
    series = []
    for kind, kernel, h in sorted({(d["series"], d["kernel"], d["h"]) for d in drops},
                                  key=lambda k: (k[0], k[1], -k[2])):
        dh = [d for d in drops if (d["series"], d["kernel"], d["h"]) == (kind, kernel, h)]
        size = f"R = {RADIUS_IN_WIDTHS:g} interface widths" if kind == SIZED else f"{PAPER_N} particles"
        label = f"{kernel} drops of {size}" + (
            " in vapour, Laplace (EOS; ± s.e. over histories)" if h == UNITS_H
            else f" with R/h × {UNITS_H / h:g} (h = {h:g}; γ × {UNITS_H / h:g})")
        series.append((label, [d["T"] for d in dh], [d["gamma_h5"] for d in dh],
                       [no_bar(d["gamma_err_h5"]) for d in dh]))
    # the mechanical readings of the drops of R = RADIUS_IN_WIDTHS w only: the figure stays readable
    mech = [d for d in drops if "gamma_mech_h5" in d and d["series"] == SIZED]
    for kernel in sorted({d["kernel"] for d in mech}):
        dk = [d for d in mech if d["kernel"] == kernel]
        series.append((f"{kernel} drops, core virial pressure (γ × 5/h)", [d["T"] for d in dk],
                       [d["gamma_mech_h5"] for d in dk], [no_bar(d["gamma_mech_err_h5"]) for d in dk]))
        series.append((f"{kernel} drops, jump through the interface (γ × 5/h)",
                       [d["T"] for d in dk], [d["gamma_jump_h5"] for d in dk],
                       [no_bar(d["gamma_jump_err_h5"]) for d in dk]))
    if not drops and drop_points:
        series.append((DROPS_GROUP_FIG6, [d["T"] for d in drop_points],
                       [d["gamma"] for d in drop_points], None))
    # the oscillations: the fig6 group's and Sec. IV's (T = 0.54), at their drop-centre T
    osc = list(F6.get("oscillation", {}).values())
    if "gamma_tau" in a.osc:
        osc.append(dict(a.osc, gamma_tau_err=gamma_tau_error(a.osc)))
    if osc:
        series.append(("oscillation γ_τ (± fit error)", [o["T"] for o in osc],
                       [o["gamma_tau"] for o in osc], [o["gamma_tau_err"] for o in osc]))
    # the slab group's (L_x = 10, Lucy) and the fig6 group's wide slabs, by kernel
    slab = [d for d in list(slabs.values()) + list(F6.get("slabs", {}).values()) if "gamma_excess" in d]
    for kernel in sorted({d["model"]["kernel"] for d in slab}):
        dk = sorted((d for d in slab if d["model"]["kernel"] == kernel), key=lambda d: d["T_set"])
        series.append((f"{kernel} slab γ_excess (± spread of its blocks)", [d["T_set"] for d in dk],
                       [d["gamma_excess"] for d in dk], [no_bar(d.get("gamma_excess_err")) for d in dk]))
    figs = {}
    if not series:
        return figs
    theory = []
    if slab or drops:
        Ts = sorted({round(t, 3) for _, T, _, _ in series for t in T if t < 1.18} | {1.1, 1.15})
        # the paper's 2d model (h = 5, H = 10: the units of Fig. 6, analysis_fig6.UNITS_H), with each
        # kernel that ran
        kernels = sorted({d["kernel"] for d in drops} | {d["model"]["kernel"] for d in slab},
                         key=lambda k: (k != "lucy", k))
        theory = [(f"mean-field theory (planar), {k}", Ts,
                   [surface_tension(t, h=SETUP["drop"]["h"], H=PAPER_H, dim=2, kernel=k) for t in Ts]) for k in kernels]
    title = "Fig. 6: surface tension" + ("" if drops else " (one drop per T, empty box)")
    figs["fig6"] = figures.fig6_surface_tension(out / "fig6.png", series, theory,
                                                paper=([0.54], [PAPER["sec4_gamma"]["value"]]),
                                                title=title)
    with_profile = sorted((d for d in slabs.values() if "gamma_excess" in d and "profile" in d),
                          key=lambda d: d["T_set"])
    if with_profile:
        curves = []
        for d in with_profile[::max(1, len(with_profile) // 3)]:
            it = planar_interface(d["T_set"], **d["model"])       # the slab's own h, H, dim, kernel
            n, rho = equimolar_half(np.asarray(d["profile"]["n"]), np.asarray(d["profile"]["rho"]),
                                    d["rho_l"], d["rho_g"])
            curves.append((f"T = {d['T_set']:g}", n, rho, it.y, it.rho))
        figs["fig2b"] = figures.fig2b_planar_profile(out / "fig2b.png", curves)
    return figs


def equimolar_half(n, rho, rho_l, rho_g):
    """The upper interface of a slab centred near n = 0, shifted so that its equimolar surface
    is at 0 (the slab's centre is the centre of its excess mass)."""
    ex = rho - rho_g
    c = float(np.sum(n * ex) / np.sum(ex))
    half = 0.5 * float(np.sum(ex)) * (n[1] - n[0]) / (rho_l - rho_g)
    up = n > c
    return n[up] - c - half, rho[up]


def table_rows(a):
    """The rows of the table "paper vs this run" from the Analysis a."""
    drops, osc, squeeze, rot, S, n_h = a.drops, a.osc, a.squeeze, a.rot, a.summary, a.n_h
    R = []
    for d in sorted((d for d in drops if d["H"] == PAPER_H and d["L"] != 50), key=lambda d: d["T_set"]):
        if d["T_set"] in PAPER["fig1_T"]["value"]:
            local = f" ({d['variant']})" if d["variant"] else ""
            R.append((f"Fig. 1: drop at T = {d['T_set']:g}{local}", "stable circular drop", d["state"], "Fig. 1"))
    for d in drops:
        if d["L"] == 50 and d["H"] == PAPER_H:
            R.append((f"Fig. 1 set-up: periodic L = 50, T = {d['T_set']:g}", "stable circular drop",
                      d["state"], "Sec. III"))
    for d in drops:
        if d["H"] == d["h"]:      # the H = h runs
            run = ("stopped: " + re.sub(r"\(src/.*", "", d["error"]).replace("ERROR: ", "")[:70]
                   if d["error"] else f"runs; gamma = {d.get('gamma', float('nan')):.3g} ({d['state']})")
            R.append((f"H = h, T = {d['T_set']:g}" + (" (microcanonical)" if d["tag"].endswith("0.3") else ""),
                      PAPER["fig1_Hh"]["value"], run, "Sec. III"))
    for d in sorted(drops, key=lambda d: d["T_set"]):
        if d["H"] == PAPER_H and d["L"] != 50 and "rho_l" in d and "maxwell_rho_l" in d:
            local = f", {d['variant']}" if d["variant"] else ""
            R.append((f"Fig. 5: ρ_l at T = {d['T']:.3f} (vdW coexistence{local})", d["maxwell_rho_l"], d["rho_l"], "Fig. 5"))
            R.append((f"Fig. 5: ρ_g at T = {d['T']:.3f} (vdW coexistence{local})", d["maxwell_rho_g"], d["rho_g"], "Fig. 5"))
    for d in sorted(drops, key=lambda d: d["T_set"]):
        if d["H"] == PAPER_H and d["L"] != 50 and "gamma" in d and d["state"] == "circular drop":
            local = f" ({d['variant']})" if d["variant"] else ""
            R.append((f"Fig. 6: γ at T = {d['T']:.3f}{local} (one drop, empty box, no error bar)",
                      None, d["gamma"], "Fig. 6"))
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
    base = [d for d in rot if "tau" in d and d["h"] == FIG9_H and d["eta"] == 5]
    for d in sorted(base, key=lambda d: d["N"]):
        R.append(row("appendix_tau_h15", d["tau"], f"Fig. 9: τ at h = 15, N = {d['N']}"))
    for d in sorted((d for d in rot if "tau" in d and d["N"] == n_h and d["eta"] == 5 and d["h"] != FIG9_H),
                    key=lambda d: d["h"]):
        R.append((f"Fig. 10: τ at h = {d['h']:g}, N = {n_h}", PAPER["fig11_c"]["value"] / d["h"] ** 2,
                  d["tau"], "Fig. 11 (c/h²)"))
    if "rotation_fit" in S:
        R.append(row("appendix_c", S["rotation_fit"]["c"], f"Fig. 11: c of τ = c/h² (N = {n_h})"))
        R.append(row("appendix_exponent", S["rotation_fit"]["exponent"], "Fig. 11: free exponent n of τ ∝ h^−n"))
    if "rotation_eta_ratio" in S:
        R.append(row("appendix_eta_ratio", S["rotation_eta_ratio"], "Appendix: τ(η = 2.5)/τ(η = 5)"))
    return R + a.group_rows


def jsonable(x):
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x




def runs_section(results):
    """The runs: reused, resumed from a checkpoint or computed now, with their timings."""
    reused = sum(r.reused for r in results)
    resumed = sum(r.resumed_from is not None for r in results)
    lines = ["## Runs", "", f"{reused} of {len(results)} runs reused (finished earlier with the same script, "
             "variables, rank count, checkpoint interval and binary), "
             f"{resumed} resumed from a checkpoint of an interrupted run, the others computed now.", "",
             "| run | what | status | wall time (s) | LAMMPS loop time (s) | note |", "|---|---|---|---|---|---|"]
    for r in results:
        note = re.sub(r"\(src/.*", "", r.error).replace("|", "/")[:110]
        wall = "reused" if r.reused else "—" if math.isnan(r.wall) else f"{r.wall:.1f}"
        if r.resumed_from is not None:
            wall += f" (resumed at step {r.resumed_from})"
        lines.append(f"| {r.job.tag} | {r.job.what} | {r.status} | {wall} | {r.loop_time:.1f} | {note} |")
    return lines


def write_report(out, mode, nprocs, results, wall, log=print):
    """Analyse results, draw the figures, write out/report.md and out/results.json; returns
    (the report's text, the figures)."""
    from .analysis import analyse
    a = analyse(results, mode)
    figs = draw_figures(out, a, log) if any(not r.job.tag.startswith("3d_") for r in results) else {}
    lines = [f"# Nugent & Posch (2000) reproduced: {mode} mode", "",
             f"{time.strftime('%Y-%m-%d %H:%M')}, "
             + (f"{len(results)} LAMMPS runs on {nprocs} MPI rank(s), {wall:.0f} s wall time in total.  "
                if wall is not None else f"{len(results)} earlier LAMMPS runs re-analysed (--analyse-only).  ")
             + ("Quick mode: the paper's set-ups with N = 625 (drops) and N = 400 (rotation) "
                "particles of rescaled mass, and short runs; see doc/validation.md for why its "
                "numbers differ from the paper's." if mode == "quick" else
                "Tiny mode: 100 particles and a few hundred steps per run, for tests; the numbers mean "
                "nothing." if mode == "tiny" else "Full mode: the paper's parameters."),
             "", "## Paper vs this run", "", paper_table(table_rows(a)),
             "Deviations are (this run − paper)/paper.  Fig. 5 rows compare with the vdW coexistence "
             "curve (Maxwell construction) at the measured drop-centre temperature, which is what the paper "
             "reports its drops follow; Fig. 10 rows compare with the paper's fit c/h² (c = 107100).", "",
             "## Figures", ""]
    lines += [f"- [{k}]({Path(p).name})" for k, p in sorted(figs.items(), key=lambda kv: figure_order(kv[0]))]
    lines += [""] + runs_section(results)
    text = "\n".join(lines) + "\n"
    (out / "report.md").write_text(text)
    (out / "results.json").write_text(json.dumps(jsonable(a.summary), indent=1) + "\n")
    return text, figs
