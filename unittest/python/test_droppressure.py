"""spam_analysis.droppressure: the mechanical pressure of a drop's core from a rebuilt snapshot.

On a uniform rectangular lattice every atom carries the same per-atom stress, with
s_xx != s_yy: the core's pressure is the global virial pressure (up to the lattice count of the
disc, ~1/sqrt(n)), and the interior's anisotropy, int (P_rr - P_tt)/r dr, vanishes, because a
uniform stress, however anisotropic, has no divergence and adds nothing to a pressure jump.
"""
import numpy as np
import pytest

from spam_analysis import droppressure
from spam_analysis.lammpsio import read_dump

SPACING, NSIDE, T = 0.8, 48, 0.8      # rho = 1.5625: the vdW p = 0.83
STRETCH = 1.05                        # x spacing SPACING * STRETCH, y spacing SPACING / STRETCH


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
    v = dict(droppressure.run_vars_defaults(), N=2500)       # m = 1
    p = droppressure.pressures(snap, v, R=30.0)
    lmp = droppressure.rebuild(snap, v)
    lmp.command("compute pv all pressure NULL virial")
    lmp.command("run 0")
    p_global = lmp.extract_compute("pv", 0, 0)
    pxx, pyy = (lmp.extract_compute("pv", 0, 1)[k] for k in (0, 1))
    lmp.close()
    assert p_global > 0.05 and abs(pxx - pyy) > 0.005 * p_global    # anisotropic
    assert p["p_core_mech"] == pytest.approx(p_global, rel=0.03)
    assert abs(p["interior_anisotropy"]) < 0.05 * abs(pxx - pyy)          # the lattice sum: 0.6 %
    assert np.isnan(p["p_vap_mech"])                           # no vapour beyond R + 2H in this box
