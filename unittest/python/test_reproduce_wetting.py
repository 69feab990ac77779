"""The reproduction's wetting group (spam_analysis.reproduce.analysis_wetting) on a synthetic run:
a lattice cap of a known angle on a lattice wall, with the log lines the example writes; the
analysis must find the angle, read the theory's parameters from the run, and compare them."""
import itertools
import math

import numpy as np
import pytest

from spam_analysis import vdw, wall_theory
from spam_analysis.reproduce import analysis_wetting
from spam_analysis.reproduce.running import Result
from spam_analysis.reproduce.scripts import Job
from helpers import cap

NEEDS_LAMMPS = False

T, A_FW, THETA = 0.6, 1.0, 120.0
LOG = """dimension       {dim}
mass            1 {m}
mass            2 {m_w}
pair_style      spam/vdw h 5.0 H 10.0 kernel lucy
pair_coeff      1 1 eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
pair_coeff      2 2 wall
pair_coeff      1 2 wall a {aw}
timestep        0.05
fix             int fluid spam/rk4 temp {T} thermostat {T} 20.0
"""
# the examples' walls and fluids: (example, atom mass, wall atom mass, wall spacing, wall layers,
# wall atoms along a side, box height)
SETUPS = {2: ("wetting", 1.0, 1.04528, 0.8, 14, 125, 80.0),
          3: ("wetting3d", 12.0, 13.066, 2.0, 5, 40, 60.0)}


def synthetic_run(folder, dim):
    """The example's wall (rho_w = rho_l at 0.6) and a lattice cap of THETA on it, two snapshots."""
    example, m, m_w, a_w, layers, n_side, height = SETUPS[dim]
    wall = a_w * np.array(list(itertools.product(*[range(n_side)] * (dim - 1), range(layers))), float)
    surface = a_w * (layers - 0.5)
    side = a_w * n_side
    spacing = (m / vdw.coexistence(T).rho_liquid) ** (1.0 / dim)
    drop = cap(THETA, 20.0, spacing, dim) + np.array([0.5 * side] * (dim - 1) + [surface])
    types = np.r_[np.full(len(wall), 2), np.ones(len(drop), int)]
    xyz = np.r_[wall, drop]
    if dim == 2:
        xyz = np.c_[xyz, np.zeros(len(xyz))]
    bounds = [f"0 {side}"] * (dim - 1) + [f"0 {height}"] + (["-0.5 0.5"] if dim == 2 else [])
    lines = []
    for step in (0, 400):
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(xyz)),
                  "ITEM: BOX BOUNDS pp pp pp", *bounds, "ITEM: ATOMS id type " + " ".join("xyz"[:dim])]
        lines += [f"{i + 1} {t} " + " ".join(f"{c:.8g}" for c in r[:dim]) for i, (t, r) in enumerate(zip(types, xyz))]
    folder.mkdir()
    (folder / f"{example}.dump").write_text("\n".join(lines) + "\n")
    (folder / "log.lammps").write_text(LOG.format(dim=dim, m=m, m_w=m_w, aw=A_FW, T=T))
    return Result(Job(folder.name, example, {"aw": str(A_FW)}), folder, 0, 0.0)


@pytest.fixture(scope="module")
def analysed(tmp_path_factory):
    res = synthetic_run(tmp_path_factory.mktemp("wetting") / "wetting_aw1", 2)
    return analysis_wetting.analyse({res.job.tag: res})


def test_the_wetting_group_reads_the_model_and_the_wall_from_the_run(analysed):
    S, _ = analysed
    d = S["drops"]["wetting_aw1"]
    assert d["model"] == dict(T=T, a=2.0, b=0.5, k=1.0, a_fw=A_FW, h=5.0, H=10.0, dim=2,
                              kernel="lucy")
    assert d["rho_w"] == pytest.approx(1.04528 / 0.64, rel=1e-12)
    assert d["theta"] == pytest.approx(THETA, abs=1.0)      # the cap's angle (test_wetting.py)
    assert d["R"] == pytest.approx(20.0, rel=0.02)


def test_the_wetting_group_compares_with_the_theory_of_the_same_wall(analysed):
    S, rows = analysed
    d = S["drops"]["wetting_aw1"]
    young = wall_theory.young_angle(T, d["rho_w"], A_FW)
    assert d["theta_young"] == pytest.approx(young.theta, abs=1e-9)
    assert d["theta_of_R"] == pytest.approx(wall_theory.young_angle(T, d["rho_w"], A_FW,
                                                                    R=d["R"]).theta, abs=1e-9)
    assert [r[1] for r in rows] == [d["theta_of_R"], d["theta_young"]]
    assert all(r[0].startswith("wetting 2d: contact angle at a_fw = 1") for r in rows)
    assert all(r[2] == d["theta"] and r[3] == "wetting" for r in rows)
    assert list(S["young"]) == ["2d"]                       # one curve per dimension run
    curve = S["young"]["2d"]["theta"]
    assert len(curve) == len(analysis_wetting.THEORY_AW)
    assert all(a > b for a, b in zip(curve, curve[1:]))      # a stronger wall wets more


def test_the_wetting_group_reads_a_3d_drop_and_compares_it_at_its_laplace_pressure(tmp_path, monkeypatch):
    monkeypatch.setattr(analysis_wetting, "THEORY_AW", (A_FW,))          # one point of the curve
    res = synthetic_run(tmp_path / "wetting3d_aw1", 3)
    S, rows = analysis_wetting.analyse({res.job.tag: res})
    d = S["drops"]["wetting3d_aw1"]
    assert d["model"]["dim"] == 3
    assert d["rho_w"] == pytest.approx(13.066 / 8.0, rel=1e-12)
    assert d["theta"] == pytest.approx(THETA, abs=1.5)
    kw = dict(dim=3)
    assert d["theta_of_R"] == pytest.approx(wall_theory.young_angle(T, d["rho_w"], A_FW, R=d["R"], **kw).theta,
                                            abs=1e-9)
    assert d["theta_of_R"] > d["theta_young"] + 2.0          # a sphere's Laplace pressure: R = 20
    assert list(S["young"]) == ["3d"] and S["young"]["3d"]["theta"] == [pytest.approx(d["theta_young"])]
    assert [r[0].split(":")[0] for r in rows] == ["wetting 3d"] * 2
    assert "no line tension" in rows[0][0]
