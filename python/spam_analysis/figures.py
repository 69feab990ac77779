"""The paper's Figs. 1-11 drawn with matplotlib (Agg) from plain numpy arrays (and Fig. 12, the
contact angles of sessile drops on a SPAM wall, not in the paper).

Every function takes the output path first, writes a PNG there and returns the path.
Optional `paper=` arguments overlay the paper's reported values where it gives numbers.
"""
import itertools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import vdw  # noqa: E402


def _save(fig, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")      # a legend outside the axes stays in
    plt.close(fig)
    return path


def _particles(ax, x, y, c, box, vmin, vmax, cmap="viridis", s=4):
    sc = ax.scatter(x, y, c=c, s=s, cmap=cmap, vmin=vmin, vmax=vmax, linewidths=0)
    if box is not None:
        (xlo, xhi), (ylo, yhi) = box[0][:2], box[1][:2]
        ax.set_xlim(xlo, xhi)
        ax.set_ylim(ylo, yhi)
    ax.set_aspect("equal")
    return sc


def fig1_drop_snapshots(path, snapshots, labels=None, color_label="T", box=None):
    """Fig. 1: equilibrated drops, one panel per snapshot (the paper: T = 0.2, 0.6, 0.87, 1.05).
    snapshots: list of (x, y, c) arrays, c the colour value (T or rho) of each particle;
    box: ((xlo, xhi), (ylo, yhi)) shared by all panels, or None."""
    n = len(snapshots)
    ncol = 2 if n > 1 else 1
    nrow = -(-n // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 4 * nrow), squeeze=False)
    cs = np.concatenate([np.asarray(s[2], float) for s in snapshots])
    vmin, vmax = np.nanmin(cs), np.nanmax(cs)
    for i, (ax, (x, y, c)) in enumerate(zip(axes.flat, snapshots)):
        sc = _particles(ax, x, y, c, box, vmin, vmax)
        ax.set_title(labels[i] if labels else f"({chr(97 + i)})")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.colorbar(sc, ax=axes.ravel().tolist(), label=color_label, shrink=0.8)
    path = Path(path)  # no tight_layout: it fights the shared colourbar
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _profile(path, r, values, ylabel, title, hlines=()):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(r, values, "-", lw=1.5)
    for y, style, label in hlines:
        ax.axhline(y, ls=style, color="gray", lw=1, label=label)
    if hlines:
        ax.legend()
    ax.set_xlabel("r")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    return _save(fig, path)


def fig2_temperature_profile(path, r, T, T_mean=None):
    """Fig. 2: smoothed T(r) around the centre of mass (the paper: a drop at T = 0.91)."""
    h = [(T_mean, ":", f"mean T = {T_mean:.3g}")] if T_mean is not None else []
    return _profile(path, r, T, "T", "Fig. 2: temperature profile", h)


def fig3_density_profile(path, r, rho, R_equimolar=None):
    """Fig. 3: smoothed rho(r); the equimolar radius as a vertical line if given."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(r, rho, "-", lw=1.5)
    if R_equimolar is not None:
        ax.axvline(R_equimolar, ls="--", color="gray", lw=1, label=f"equimolar R = {R_equimolar:.3g}")
        ax.legend()
    ax.set_xlabel("r")
    ax.set_ylabel(r"$\rho$")
    ax.set_title("Fig. 3: density profile")
    return _save(fig, path)


def fig4_pressure_profile(path, r, p, p_tie=None):
    """Fig. 4: smoothed p(r), with the Maxwell tie-line pressure p_sat (dashed) if given."""
    h = [(p_tie, "--", f"Maxwell tie line p = {p_tie:.3g}")] if p_tie is not None else []
    return _profile(path, r, p, "p", "Fig. 4: pressure profile", h)


def fig5_phase_diagram(path, T_sim, rho_liquid, rho_vapour, a=vdw.A, b=vdw.B, k=vdw.K,
                       T_min=0.2):
    """Fig. 5: T versus rho. Symbols: drop-centre and vapour densities at each simulated T;
    line: the vdW coexistence curve (Maxwell construction); star: the critical point."""
    Tc, rhoc, _ = vdw.critical_point(a, b, k)
    Ts = Tc * (1 - np.geomspace(1 - T_min / Tc, 1e-5, 150))
    coex = vdw.coexistence_curve(Ts, a, b, k)
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    ax.plot(np.concatenate([coex.rho_gas, [rhoc], coex.rho_liquid[::-1]]),
            np.concatenate([Ts, [Tc], Ts[::-1]]), "-", color="k", lw=1.2, label="vdW coexistence")
    ax.plot(rhoc, Tc, "*", color="k", ms=10, label="critical point")
    ax.plot(rho_liquid, T_sim, "o", mfc="none", label="SPAM drop centre")
    ax.plot(rho_vapour, T_sim, "s", mfc="none", label="SPAM vapour")
    ax.set_xlabel(r"$\rho$")
    ax.set_ylabel("T")
    ax.set_xlim(0, 1 / b)
    ax.legend(fontsize=8)
    ax.set_title("Fig. 5: phase diagram")
    return _save(fig, path)


# the markers of the series of a figure, in turn (a figure may have more series than markers)
SERIES_MARKERS = "osD^vp<>h*"


def fig6_surface_tension(path, series, theory=(), paper=None, Tc=None,
                         title="Fig. 6: surface tension"):
    """Fig. 6: gamma(T).  series: (label, T, gamma, err) tuples, err the measured uncertainty
    of each point (None: no error bar, e.g. one history each); theory: (label, T, gamma) curves
    drawn as lines (the mean field of each kernel); paper = (T, gamma) points to overlay; T is
    plotted as T/T_c if Tc is given; title says what the points are when the labels alone would
    not."""
    if any(len(curve) != 3 for curve in theory):
        raise ValueError("fig6_surface_tension: theory takes (label, T, gamma) curves")
    scale = 1.0 if Tc is None else 1.0 / Tc
    fig, ax = plt.subplots(figsize=(6, 6.5))
    for (label, T, gamma), style in zip(theory, itertools.cycle(("-", "--", ":", "-."))):
        ax.plot(np.asarray(T) * scale, gamma, style, color="gray", lw=1.5, label=label)
    for i, (label, T, gamma, err) in enumerate(series):
        mk = SERIES_MARKERS[i % len(SERIES_MARKERS)]
        ax.errorbar(np.asarray(T) * scale, gamma, yerr=None if err is None else np.asarray(err, float),
                    fmt=mk, ms=5, capsize=3, label=label)
    if paper is not None:
        ax.plot(np.asarray(paper[0]) * scale, paper[1], "kx", ms=8, label="paper")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("T" if Tc is None else r"$T/T_c$")
    ax.set_ylabel(r"$\gamma$")
    # below the axes: the reproduction's Fig. 6 has a dozen series
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    ax.set_title(title)
    return _save(fig, path)


def fig12_contact_angles(path, drops, young):
    """Contact angles of sessile drops on a SPAM wall against the fluid-wall a_fw (not in the
    paper).  drops = {label: (a_fw, theta, err, theta_of_R)} for each set of drops (label "2d",
    "3d"): measured (err the standard error of the snapshots) and the mean-field theory's for a
    drop of each run's radius; young = {label: (a_fw, theta)}, Young's curve of each set."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for (label, (aw, theta, err, theta_of_R)), colour in zip(sorted(drops.items()), ("C0", "C3", "C2")):
        if label in young:
            ax.plot(*young[label], "-" if label == "2d" else "--", color="gray", lw=1.2,
                    label=f"Young's angle, {label} (mean-field theory)")
        ax.plot(aw, theta_of_R, "s", mfc="none", ms=7, color=colour,
                label=f"theory for a {label} drop of the measured radius")
        ax.errorbar(aw, theta, yerr=np.asarray(err, float), fmt="o", ms=5, capsize=3, color=colour,
                    label=f"simulated sessile drops, {label}")
    ax.set_xlabel(r"fluid-wall cohesion $a_{fw}$ (fluid: $a$ = 2)")
    ax.set_ylabel(r"contact angle $\theta$ (degrees)")
    ax.set_ylim(0.0, 180.0)
    ax.legend(fontsize=7)
    ax.set_title("Contact angle on a SPAM wall, T = 0.6 (not in the paper)")
    return _save(fig, path)


def fig2b_planar_profile(path, profiles):
    """The planar interface's Fig. 2: density profiles rho(n) of slabs beside the theory's;
    profiles = [(label, n, rho, n_theory, rho_theory)], each with its equimolar surface at n = 0
    and the liquid at n < 0."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    lo, hi = 0.0, 0.0
    for (label, n, rho, nt, rt), c in zip(profiles, plt.rcParams["axes.prop_cycle"].by_key()["color"]):
        ax.plot(n, rho, "o", ms=3, color=c, label=f"slab, {label}")
        ax.plot(nt, rt, "-", lw=1.2, color=c, label=f"theory, {label}")
        lo, hi = min(lo, np.min(n)), max(hi, np.max(n))
    ax.set_xlim(lo, hi)
    ax.set_xlabel("distance from the equimolar surface")
    ax.set_ylabel(r"$\rho$")
    ax.legend(fontsize=7)
    ax.set_title("Planar interface: slab against mean-field theory")
    return _save(fig, path)


def fig7_oscillation(path, t, x_extent, y_extent, fit_x=None, fit_y=None):
    """Fig. 7: the drop's x and y extents versus t, with fitted damped cosines (callables,
    e.g. fits.DampedCosineFit) drawn over them if given."""
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, x_extent, ".", ms=3, label="x extent")
    ax.plot(t, y_extent, ".", ms=3, label="y extent")
    tt = np.linspace(np.min(t), np.max(t), 1000)
    for f, name in ((fit_x, "x"), (fit_y, "y")):
        if f is not None:
            lab = f"fit {name}" + (f", τ = {f.tau:.1f}" if hasattr(f, "tau") else "")
            ax.plot(tt, f(tt), "-", lw=1, label=lab)
    ax.set_xlabel("t")
    ax.set_ylabel("extent")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7: small-amplitude oscillation")
    return _save(fig, path)


def fig8_snapshot_sequence(path, snapshots, times, box=None):
    """Fig. 8: a row-wise sequence of drop shapes, snapshots = list of (x, y) (or (x, y, c))."""
    n = len(snapshots)
    ncol = min(n, 4)
    nrow = -(-n // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3 * ncol, 3 * nrow), squeeze=False)
    for ax, snap, t in zip(axes.flat, snapshots, times):
        c = snap[2] if len(snap) > 2 else "C0"
        ax.scatter(snap[0], snap[1], c=c, s=2, linewidths=0)
        if box is not None:
            ax.set_xlim(*box[0][:2])
            ax.set_ylim(*box[1][:2])
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g}")
        ax.set_xticks([])
        ax.set_yticks([])
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    return _save(fig, path)


def _decay(path, curves, title, fits=None):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for i, (label, (t, L)) in enumerate(curves.items()):
        t = np.asarray(t, float)
        L = np.asarray(L, float)
        ax.semilogy(t, L / L[0], "-", color=f"C{i}", label=str(label))
        if fits and label in fits:
            ax.semilogy(t, fits[label](t) / L[0], ":", color=f"C{i}")
    ax.set_xlabel("t")
    ax.set_ylabel(r"$L(t)/L_0$")
    ax.legend(fontsize=8)
    ax.set_title(title)
    return _save(fig, path)


def fig9_decay_vs_N(path, curves, fits=None):
    """Fig. 9: L(t)/L0 (log scale) at h = 15 for several N; curves = {N: (t, L)};
    fits = {N: callable} dotted over them."""
    return _decay(path, {f"N = {n}": c for n, c in curves.items()},
                  "Fig. 9: angular momentum decay, several N",
                  {f"N = {n}": f for n, f in (fits or {}).items()})


def fig10_decay_vs_h(path, curves, fits=None):
    """Fig. 10: L(t)/L0 (log scale) at N = 900 for several h; curves = {h: (t, L)}."""
    return _decay(path, {f"h = {h:g}": c for h, c in curves.items()},
                  "Fig. 10: angular momentum decay, several h",
                  {f"h = {h:g}": f for h, f in (fits or {}).items()})


def fig11_tau_vs_h(path, h, tau, c=None, tau_err=None, paper_c=None):
    """Fig. 11: decay time tau versus h with the fit c/h^2 (dashed) and, if given, the
    paper's c/h^2 (dotted)."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.errorbar(h, tau, yerr=tau_err, fmt="o", capsize=3, label="this run")
    hh = np.linspace(0.9 * np.min(h), 1.1 * np.max(h), 200)
    if c is not None:
        ax.plot(hh, c / hh ** 2, "--", label=f"c/h² fit, c = {c:.4g}")
    if paper_c is not None:
        ax.plot(hh, paper_c / hh ** 2, ":", color="k", label=f"paper, c = {paper_c:.4g}")
    ax.set_xlabel("h")
    ax.set_ylabel(r"$\tau$")
    ax.legend()
    ax.set_title("Fig. 11: decay time versus h")
    return _save(fig, path)
