"""spam_analysis.figures: every figure is drawn from arrays of the right shapes (no LAMMPS)."""

from pathlib import Path

import numpy as np
import pytest

from spam_analysis import fits

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)

TC = 32 / 27     # the vdW critical temperature

# --- figures -------------------------------------------------------------------------------------

def _check_png(path):
    import matplotlib.image
    path = Path(path)
    assert path.exists() and path.stat().st_size > 5000
    img = matplotlib.image.imread(path)
    assert img.std() > 0.02  # not a blank canvas


def test_all_figures(tmp_path):
    from spam_analysis import figures
    rng = np.random.default_rng(0)
    th = rng.uniform(0, 2 * np.pi, 500)
    rr = 20 * np.sqrt(rng.uniform(0, 1, 500))
    x, y = 25 + rr * np.cos(th), 25 + rr * np.sin(th)
    box = ((0, 50), (0, 50))
    r = np.linspace(0, 35, 200)
    rho = 0.1 + 0.8 * (1 - np.tanh((r - 20) / 3))
    t = np.linspace(0, 600, 400)
    xe = 44 - 5 * np.exp(-t / 400) * np.cos(2 * np.pi * t / 168)
    ye = 44 + 5 * np.exp(-t / 400) * np.cos(2 * np.pi * t / 168)
    px = fits.fit_period_xy(t, xe, ye)
    curves = {n: (t, np.exp(-t / (300 + n / 10))) for n in (100, 400, 2500)}
    h = np.array([5.0, 10.0, 15.0])
    paths = [
        figures.fig1_drop_snapshots(tmp_path / "f1.png", [(x, y, rr / 20)] * 4,
                                    labels=["T = 0.2", "0.6", "0.87", "1.05"], box=box),
        figures.fig2_temperature_profile(tmp_path / "f2.png", r, 0.91 + 0.01 * np.sin(r), T_mean=0.91),
        figures.fig3_density_profile(tmp_path / "f3.png", r, rho, R_equimolar=20.0),
        figures.fig4_pressure_profile(tmp_path / "f4.png", r, 0.1 - 0.05 * np.sin(r / 3), p_tie=0.0937),
        figures.fig5_phase_diagram(tmp_path / "f5.png", [0.6, 0.8, 0.91], [1.63, 1.46, 1.34],
                                   [0.02, 0.07, 0.13]),
        figures.fig6_surface_tension(tmp_path / "f6.png",
                                     [("drops", [0.54, 0.8, 1.0], [4.2, 2.5, 1.0], [0.1, 0.05, 0.2]),
                                      ("slab", [0.8], [2.1], None)],
                                     theory=[("theory", [0.5, 1.0, 1.15], [4.5, 0.76, 0.07])],
                                     paper=([0.54], [4.2]), Tc=TC),
        figures.fig7_oscillation(tmp_path / "f7.png", t, xe, ye, px.fit_x, px.fit_y),
        figures.fig8_snapshot_sequence(tmp_path / "f8.png", [(x, y * s) for s in (1, 0.8, 0.6)],
                                       [0, 50, 100], box=box),
        figures.fig9_decay_vs_N(tmp_path / "f9.png", curves,
                                fits={n: fits.fit_exponential(*c) for n, c in curves.items()}),
        figures.fig10_decay_vs_h(tmp_path / "f10.png", {hh: (t, np.exp(-t * hh ** 2 / 1e5)) for hh in h}),
        figures.fig11_tau_vs_h(tmp_path / "f11.png", h, 1.07e5 / h ** 2, c=1.07e5,
                               tau_err=0.05 * 1.07e5 / h ** 2, paper_c=1.071e5),
    ]
    assert [p.name for p in paths] == [f"f{i}.png" for i in range(1, 12)]
    for p in paths:
        _check_png(p)


def test_fig6_draws_every_series(tmp_path, monkeypatch):
    """The full report's Fig. 6 has more series (drops of two sizes, their mechanical readings,
    oscillations, slabs) than there are markers: every one is drawn and in the legend."""
    from spam_analysis import figures
    drawn, save = {}, figures._save

    def keep_legend(fig, path):
        drawn["labels"] = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
        return save(fig, path)
    monkeypatch.setattr(figures, "_save", keep_legend)
    series = [(f"series {i}", [0.6, 0.8], [3.7 - 0.1 * i, 2.1], None) for i in range(len(figures.SERIES_MARKERS) + 2)]
    _check_png(figures.fig6_surface_tension(tmp_path / "f6.png", series))
    assert drawn["labels"] == [s[0] for s in series]


def test_fig12_contact_angles(tmp_path):
    from spam_analysis import figures
    young = ([0.25, 0.5, 1.0, 1.5], [163, 146, 114, 80])
    _check_png(figures.fig12_contact_angles(
        tmp_path / "f12.png", {"2d": ([0.5, 1.0, 1.5], [161, 117, 81], [0.2, 0.1, 0.2], [161, 118, 82]),
                               "3d": ([1.0, 1.5], [123, 79], [0.2, 0.05], [122, 84])},
        {"2d": young, "3d": young}))


def test_fig2b_planar_profile(tmp_path):
    from spam_analysis import figures
    n = np.linspace(-30, 30, 31)
    rho = 0.8 - 0.7 * np.tanh(n / 5)
    _check_png(figures.fig2b_planar_profile(tmp_path / "f2b.png", [("T = 0.8", n, rho, n, rho)]))


def test_fig6_of_the_report_draws_each_kernel_with_its_own_theory_and_slab(tmp_path, monkeypatch):
    """The report's Fig. 6 with Lucy's slab (the slab group) and the fig6 group's C2 drops and
    slab: the C2 drops, their mechanical readings, a slab series per kernel and a mean-field
    curve per kernel, each curve that kernel's theory."""
    from spam_analysis import figures, theory
    from spam_analysis.reproduce import report
    from spam_analysis.reproduce.analysis import Analysis
    drawn = {}
    monkeypatch.setattr(figures, "fig6_surface_tension",
                        lambda path, series, theory, **kw: drawn.update(series=series, theory=theory) or path)
    c2 = "wendland/c2"
    drop = {"series": "fig6_drop", "kernel": c2, "h": 5.0, "T": 0.9, "gamma": 1.2, "gamma_h5": 1.2,
            "gamma_err_h5": 0.01, "gamma_mech_h5": 1.1, "gamma_mech_err_h5": 0.02, "gamma_jump_h5": 1.2,
            "gamma_jump_err_h5": 0.002}
    slab = lambda kernel, g: {"T_set": 0.9, "gamma_excess": g, "gamma_excess_err": 0.01,  # noqa: E731
                              "model": {"h": 5.0, "H": 10.0, "dim": 2, "kernel": kernel}}
    S = {"slab": {"slab_T0.9": slab("lucy", 1.34)},
         "fig6": {"drops": {"0.9, wendland/c2": drop}, "oscillation": {}, "slabs": {"fig6_slab_T0.9": slab(c2, 1.2)}}}
    report.surface_tension_figures(tmp_path, Analysis([], {}, {}, [], 0, S, []), [])
    labels = [s[0] for s in drawn["series"]]
    assert [s[2] for s in drawn["series"]] == [[1.2], [1.1], [1.2], [1.34], [1.2]]
    assert all(c2 in label for label in labels[:3]) and labels[3].startswith("lucy slab") and \
        labels[4].startswith(f"{c2} slab")
    assert [c[0] for c in drawn["theory"]] == ["mean-field theory (planar), lucy", f"mean-field theory (planar), {c2}"]
    for (_, T, gamma), kernel in zip(drawn["theory"], ("lucy", c2)):
        assert gamma[T.index(0.9)] == pytest.approx(theory.surface_tension(0.9, h=5.0, H=10.0, dim=2, kernel=kernel))
