"""The reproduction's wetting group (spam_analysis.reproduce.analysis_wetting) on a synthetic run:
a lattice cap of a known angle on a lattice wall, with the log lines the example writes; the
analysis must find the angle, read the theory's parameters from the run, and compare them."""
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
LOG = """dimension       2
mass            1 1.0
mass            2 1.04528
pair_style      spam/vdw h 5.0 H 10.0 kernel lucy
pair_coeff      1 1 eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
pair_coeff      2 2 wall
pair_coeff      1 2 wall a {aw}
timestep        0.05
fix             int fluid spam/rk4 temp {T} thermostat {T} 20.0
"""


def synthetic_run(folder):
    """The example's wall (14 rows of spacing 0.8, atom mass 1.04528: rho_w = rho_l at 0.6) and
    a lattice cap of THETA on it, two snapshots."""
    wall = np.array([(0.8 * i, 0.8 * j) for i in range(125) for j in range(14)])
    surface = 0.8 * 13 + 0.4
    spacing = 1.0 / math.sqrt(vdw.coexistence(T).rho_liquid)
    drop = cap(THETA, 20.0, spacing, 2) + np.array([50.0, surface])
    types = np.r_[np.full(len(wall), 2), np.ones(len(drop), int)]
    xy = np.r_[wall, drop]
    lines = []
    for step in (0, 400):
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(xy)),
                  "ITEM: BOX BOUNDS pp pp pp", "0 100", "0 80", "-0.5 0.5", "ITEM: ATOMS id type x y"]
        lines += [f"{i + 1} {t} {x:.8g} {y:.8g}" for i, (t, (x, y)) in enumerate(zip(types, xy))]
    folder.mkdir()
    (folder / "wetting.dump").write_text("\n".join(lines) + "\n")
    (folder / "log.lammps").write_text(LOG.format(aw=A_FW, T=T))
    return Result(Job("wetting_aw1", "wetting", {"aw": str(A_FW)}), folder, 0, 0.0)


@pytest.fixture(scope="module")
def analysed(tmp_path_factory):
    res = synthetic_run(tmp_path_factory.mktemp("wetting") / "wetting_aw1")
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
    assert all(r[2] == d["theta"] and r[3] == "wetting" for r in rows)
    curve = S["young"]["theta"]
    assert len(curve) == len(analysis_wetting.THEORY_AW)
    assert all(a > b for a, b in zip(curve, curve[1:]))      # a stronger wall wets more
