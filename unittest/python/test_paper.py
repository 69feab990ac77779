"""spam_analysis.paper: the paper's numbers and the "paper vs this run" table (no LAMMPS)."""

import numpy as np
import pytest

from spam_analysis import paper, vdw

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)


def test_paper_values_are_consistent():
    P = {k: v["value"] for k, v in paper.PAPER.items()}
    np.testing.assert_allclose([P["T_c"], P["rho_c"], P["p_c"]], vdw.critical_point(), rtol=1e-12)
    assert P["sec4_dp"] * P["sec4_R"] == pytest.approx(P["sec4_gamma"], abs=0.05)  # Laplace
    assert P["sec4_R_mass"] == pytest.approx(21.70, abs=0.01)
    # the T = 0.54 drop centre: Eq. (12) at rho_l = 1.69 is close to the printed p_l = 0.19,
    # and above coexistence (the Laplace excess compresses the liquid)
    assert vdw.pressure(P["sec4_rho_l"], P["sec4_T"]) == pytest.approx(P["sec4_dp"], abs=0.02)
    assert vdw.coexistence(P["sec4_T"]).rho_liquid < P["sec4_rho_l"]
    assert P["appendix_c"] == pytest.approx(P["fig11_c"], rel=0.05)
    assert 900 * P["appendix_m_900"] == pytest.approx(2500, rel=1e-3)
    # Eq. (19) with the printed tau, rho and R gives 4.31, not the printed 4.1 (noted in PAPER)
    assert vdw.gamma_tau(168, 22.2, 1.69) == pytest.approx(4.31, abs=0.005)
    assert vdw.gamma_tau(168, P["sec4_R_mass"], 1.69) == pytest.approx(4.03, abs=0.005)
    assert "4.31" in paper.PAPER["fig7_gamma_tau"]["note"]
    assert all(set(v) == {"value", "where", "note"} for v in paper.PAPER.values())


def test_paper_table():
    text = paper.paper_table([
        paper.row("sec4_gamma", 4.41, "γ (T = 0.54)"),
        ("τ (Fig. 7)", 168.0, None),
        paper.row("sec4_p_g", 0.001),
        ("ρ_l", 1.69, float("nan")),
        ("n", 2, 2),
    ])
    lines = text.strip().splitlines()
    assert lines[0] == "| quantity | paper | this run | deviation | where |"
    assert lines[1] == "|---|---|---|---|---|"
    assert lines[2] == "| γ (T = 0.54) | 4.2 | 4.41 | +5.0 % | Sec. IV |"
    assert lines[3] == "| τ (Fig. 7) | 168 | — | — |  |"
    assert lines[4] == "| sec4_p_g | 0 | 0.001 | Δ = +0.001 | Sec. IV |"
    assert lines[5] == "| ρ_l | 1.69 | — | — |  |"
    assert lines[6] == "| n | 2 | 2 | +0.0 % |  |"
    assert paper.deviation(4.0, 3.0) == pytest.approx(-25.0)
    plain = paper.paper_table([("a", 1.0, 1.1)]).splitlines()
    assert plain[0] == "| quantity | paper | this run | deviation |" and plain[2].endswith("+10.0 % |")
