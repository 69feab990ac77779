"""spam_analysis.reproduce.droppressure: the mechanical pressure of a drop's core from a rebuilt snapshot.

On a uniform rectangular lattice every atom carries the same per-atom stress, with
s_xx != s_yy: the core's pressure is the global virial pressure (up to the lattice count of the
disc, ~1/sqrt(n)), and the interior's anisotropy, int (P_rr - P_tt)/r dr, vanishes, because a
uniform stress, however anisotropic, has no divergence and adds nothing to a pressure jump.
"""
import numpy as np
import pytest

from spam_analysis import outputs
from spam_analysis.lammpsio import read_dump, read_setup
from spam_analysis.reproduce import droppressure

SPACING, NSIDE, T = 0.8, 48, 0.8      # rho = 1.5625: the vdW p = 0.83
STRETCH = 1.05                        # x spacing SPACING * STRETCH, y spacing SPACING / STRETCH
# what the log of a run of in.drops with N = 2500 (m = 1) says
RUN = outputs.Outputs(read_setup("dimension 2\nmass * 1\npair_style spam/vdw h 5.0 H 10.0\n"
                                 "compute spam all spam/atom\n"))


def lattice_dump():
    g = (np.arange(NSIDE) + 0.5) * SPACING - 0.5 * NSIDE * SPACING
    X, Y = np.meshgrid(g * STRETCH, g / STRETCH)
    half = 0.5 * NSIDE * SPACING
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(NSIDE * NSIDE),
             "ITEM: BOX BOUNDS pp pp pp", f"{-half * STRETCH} {half * STRETCH}",
             f"{-half / STRETCH} {half / STRETCH}", "-0.5 0.5",
             "ITEM: ATOMS id x y vx vy c_spam[1] c_spam[2] c_spam[3]"]
    lines += [f"{i + 1} {x} {y} 0 0 1.0 {T} 0.0" for i, (x, y) in enumerate(zip(X.ravel(), Y.ravel()))]
    return read_dump("\n".join(lines) + "\n")[0]


def test_core_pressure_of_a_uniform_lattice_is_the_virial_pressure():
    snap = lattice_dump()
    v = droppressure.script_vars({"N": 2500})                 # m = 1
    lmp = droppressure.rebuild(snap, v, RUN)
    snap.columns["c_spam[1]"] = droppressure.gather(lmp, "c_spam", 3)[:, 0]   # the dump's rho_i column
    lmp.command("compute pv all pressure NULL virial")
    lmp.command("run 0")
    p_global = lmp.extract_compute("pv", 0, 0)
    pxx, pyy = (lmp.extract_compute("pv", 0, 1)[k] for k in (0, 1))
    lmp.close()
    p = droppressure.pressures(snap, v, R=30.0, out=RUN, r90=26.0)     # interior 6 < r < 16
    assert p["rho_error"] < 1e-12
    assert p_global > 0.05 and abs(pxx - pyy) > 0.005 * p_global    # anisotropic
    assert p["p_core_mech"] == pytest.approx(p_global, rel=0.03)
    assert abs(p["interior_anisotropy"]) < 0.05 * abs(pxx - pyy)          # the lattice sum: 0.6 %
    assert np.isnan(p["p_vap_mech"])                           # no vapour beyond R + 2H in this box


@pytest.mark.parametrize("theta", [0.0, 0.3, 1.0, 2.2, -2.8])
def test_radial_minus_tangential_pressure_of_a_uniform_tensor(theta):
    """P_rr - P_tt of the tensor P (stress -P) rotated to polar axes at angle theta, against the
    rotation done by hand: e_r.P.e_r - e_t.P.e_t."""
    P = np.array([[0.7, 0.15], [0.15, 0.4]])
    er, et = np.array([np.cos(theta), np.sin(theta)]), np.array([-np.sin(theta), np.cos(theta)])
    stress = -np.array([[P[0, 0], P[1, 1], 0.3, P[0, 1], 0.0, 0.0]])
    d = 2.5 * er[None, :]
    got = droppressure.radial_minus_tangential(stress, d)[0]
    assert got == pytest.approx(er @ P @ er - et @ P @ et, abs=1e-14)


def test_interfacial_stress_of_a_ring_of_tangential_tension():
    """Atoms on a fine polar grid, each carrying the pressure p - tau(r) e_t e_t times its area
    (a ring of tangential tension tau = tau0 exp(-(r - r0)^2/2s^2) in an isotropic p): the
    interfacial stress int (P_rr - P_tt) dr is tau0 s sqrt(2 pi), the anisotropy term
    int (P_rr - P_tt)/r dr nearly that over r0; an annulus that misses the ring gives 0."""
    dr, r0, s, tau0, p = 0.05, 20.0, 1.5, 0.3, 0.15
    r = np.arange(dr / 2, 40, dr)
    rows, offsets = [], []
    for ri in r:
        n = max(8, int(2 * np.pi * ri / dr))
        th = 2 * np.pi * (np.arange(n) + 0.5) / n
        area = 2 * np.pi * ri * dr / n
        tau = tau0 * np.exp(-(ri - r0) ** 2 / (2 * s * s))
        et = np.column_stack([-np.sin(th), np.cos(th)])
        P = p * np.eye(2)[None] - tau * et[:, :, None] * et[:, None, :]
        rows.append(-area * np.column_stack([P[:, 0, 0], P[:, 1, 1], np.zeros(n), P[:, 0, 1],
                                             np.zeros(n), np.zeros(n)]))
        offsets.append(ri * np.column_stack([np.cos(th), np.sin(th)]))
    stress, d = np.vstack(rows), np.vstack(offsets)
    expect = tau0 * s * np.sqrt(2 * np.pi)
    assert droppressure.annulus_integral(stress, d, 5.0, 35.0, 0) == pytest.approx(expect, rel=1e-3)
    assert droppressure.annulus_integral(stress, d, 5.0, 35.0, 1) == pytest.approx(expect / r0, rel=1e-2)
    assert abs(droppressure.annulus_integral(stress, d, 30.0, 38.0, 0)) < 1e-6


def test_pair_coeff_is_the_scripts():
    assert droppressure.pair_coeff(droppressure.script_vars({})) == \
        "eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0 caloric pair work symmetric"
