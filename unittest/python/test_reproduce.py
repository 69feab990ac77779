"""`python3 -m spam_analysis.reproduce quick`: every figure and the paper table from the quick
variants of the examples (17 LAMMPS runs, about 2.5 minutes on one core), with physical
checks of the results.  The tolerances come from physics, not from the numbers of one run:

- drop-centre density vs the vdW coexistence (Maxwell) density at the drop-centre
  temperature: within 3 %.  The Laplace pressure gamma/R compresses the liquid by
  (gamma/R)/(dp/drho), 0.7 % at T = 0.54 and about 1.5 % at T = 0.87; a wrong cohesion
  (factor 2 in a = 2) moves the coexistence densities by tens of per cent.
- gamma(T = 0.54) between 0.7 x 4.2 (the paper, less twice its stated 15 % uncertainty) and the
  mean-field value of a sharp interface, 2 a rho_l^2 int_0^H w(r, H) r^2 dr = 2.42 rho_l^2 for
  H = 10, an upper bound (a diffuse interface costs less); gamma decreasing with T.
- oscillation period within 30 % of Rayleigh's, Eq. (19), with this run's gamma, R, rho_l
  (the interface is 10 wide on a radius of 22, so the sharp-interface theory is approximate),
  and within 30 % of the paper's 168; the x and y extents in antiphase.
- angular momentum: the decay time at h = 15 within a factor 2 of the paper's c/h^2 = 476;
  tau(eta = 2.5)/tau(eta = 5) = 2 within 20 % (tau proportional to 1/eta); smaller h decays
  more slowly; each decay exponential within 2 %.
- H = h: the microcanonical run from T = 0.3 stops with a negative particle temperature, and at
  T = 0.54 there is no surface tension (gamma below a tenth of the H = 2h value).
- the paper's periodic box L = 50 at T = 0.54: the drop bridges to its images.
- T = 0.2: with the work of Eq. (5) shared half and half the drop stops with a negative
  particle temperature; with work own it is a circular drop at the coexistence density
  (within 3 %, as above).
"""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import BUILD, LMP, REPO, clean_env

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    env = clean_env()
    env["PYTHONPATH"] = os.pathsep.join([str(REPO / "python"), str(BUILD / "python")])
    env["SPAM_LMP"] = str(LMP)
    proc = subprocess.run([sys.executable, "-m", "spam_analysis.reproduce", "quick", "--out", str(out)],
                          cwd=out, capture_output=True, text=True, timeout=1200, env=env)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    return out, json.loads((out / "results.json").read_text()), proc.stdout


def test_report_and_figures(quick):
    out, S, stdout = quick
    report = (out / "report.md").read_text()
    assert "| quantity | paper | this run | deviation |" in report
    assert report in stdout                                   # printed as well
    for i in range(1, 12):
        assert (out / f"fig{i}.png").stat().st_size > 10000, i
    for key in ("Sec. IV: γ (Laplace)", "Fig. 7: period τ", "Fig. 11: c of τ = c/h²", "H = h"):
        assert key in report
    # quick mode's Fig. 6 is the drops group's: its rows say what the points are
    fig6 = [line for line in report.splitlines() if line.startswith("| Fig. 6: γ at T =")]
    assert fig6 and all("(one drop, empty box, no error bar)" in line for line in fig6)


def test_liquid_density_follows_coexistence(quick):
    import spam_analysis as sa
    _, S, _ = quick
    drops = [S[k] for k in S if k.startswith("drops_T") and k != "drops_T0.2"] + [S["oscillation"]]
    checked = 0
    for d in drops:
        if d.get("T") is not None and d["T"] < 0.9 and d.get("state", "circular drop") == "circular drop":
            assert d["rho_l"] == pytest.approx(sa.coexistence(d["T"]).rho_liquid, rel=0.03), d
            checked += 1
    assert checked >= 4
    for d in drops:                                           # circular drops at all T <= 1.05
        assert d.get("state", "circular drop") == "circular drop"


def test_surface_tension(quick):
    _, S, _ = quick
    o = S["oscillation"]
    assert o["T"] == pytest.approx(0.54, abs=0.02)
    upper = 2 * 2.0 * (20 * 10.0 / (105 * np.pi)) * o["rho_l"] ** 2     # sharp interface, H = 10
    assert 0.7 * 4.2 < o["gamma"] < upper
    assert o["p_g"] == 0 and o["p_l"] > 0
    # equimolar radius = the radius of the mass at the liquid density (no vapour)
    assert o["R"] == pytest.approx(np.sqrt(2500 / (np.pi * o["rho_l"])), rel=0.02)
    g = {k: S[k]["gamma"] for k in ("drops_T0.6", "drops_T0.75", "drops_T0.87")}
    assert g["drops_T0.6"] < o["gamma"] and g["drops_T0.87"] < g["drops_T0.6"]
    assert g["drops_T0.87"] > 0


def test_slab_against_the_mean_field(quick):
    """the slab group: gamma_excess at T = 0.8 near the mean field of the model (2.146; the
    runs of doc/notes/slab.md give 2.07-2.12), P_N near p_sat: a factor 2 in either route fails"""
    out, S, _ = quick
    d = S["slab"]["slab_T0.8"]
    assert d["gamma_theory"] == pytest.approx(2.146, rel=1e-3)
    assert d["gamma_excess"] == pytest.approx(d["gamma_theory"], rel=0.08)
    assert d["p_normal"] == pytest.approx(d["p_sat"], rel=0.1)
    assert d["rho_l"] == pytest.approx(1.4573, rel=0.03)
    assert "slab: γ_excess at T = 0.8" in (out / "report.md").read_text()


def test_oscillation_period(quick):
    _, S, _ = quick
    o = S["oscillation"]
    assert o["antiphase"] and o["cycles"] > 1.2
    assert o["tau"] == pytest.approx(o["tau_rayleigh"], rel=0.3)
    assert o["tau"] == pytest.approx(168, rel=0.3)


def test_squeeze(quick):
    _, S, _ = quick
    q = S["squeeze"]
    assert q["aspect_release"] == pytest.approx(5, rel=0.2)
    # released, the drop passes through a circle and overshoots into an elongation along y
    assert 10 < q["t_round"] < 150 and q["aspect_min_after"] < -1.5


def test_angular_momentum_decay(quick):
    _, S, _ = quick
    r = S["rotation"]
    base = r["rotation_N400_h15"]
    assert 476 / 2 < base["tau"] < 476 * 2
    assert S["rotation_eta_ratio"] == pytest.approx(2.0, rel=0.2)
    assert r["rotation_N400_h10"]["tau"] > 1.5 * base["tau"]
    for d in r.values():
        assert d["exp_residual"] < 0.02, d


def test_h_equal_H_fails_and_periodic_images(quick):
    _, S, _ = quick
    assert "unphysical" in S["drops_Hh_T0.3"]["error"] and "T = -" in S["drops_Hh_T0.3"]["error"]
    assert S["drops_Hh_T0.54"]["gamma"] < 0.1 * S["oscillation"]["gamma"]
    assert S["drops_L50_T0.54"]["state"].startswith("bridged")


def test_cold_drop_stops_with_symmetric_work_and_runs_with_work_own(quick):
    import spam_analysis as sa
    _, S, _ = quick
    assert "unphysical" in S["drops_T0.2"]["error"] and "T = -" in S["drops_T0.2"]["error"]
    d = S["drops_T0.2_own"]
    assert not d["error"] and d["state"] == "circular drop" and d["variant"] == "work own"
    assert d["T"] == pytest.approx(0.2, abs=0.01)
    assert d["rho_l"] == pytest.approx(sa.coexistence(d["T"]).rho_liquid, rel=0.03)
