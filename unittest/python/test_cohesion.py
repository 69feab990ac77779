"""The long-range central forces (cohesion Eq. 14, attraction Eq. A4) exchange energy with the
potential part of u only: they never heat or cool a particle.

Two particles between h and H apart feel nothing but these forces (no neighbour within h), so
they accelerate towards each other while T_i must stay constant to the RK4 error; with the
printed prefactor 2a of Eq. (15) T would rise by the kinetic energy gained.
"""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps
from helpers import two


@pytest.mark.parametrize("kernel", ["lucy", "wendland/c2", "wendland/c4"])
@pytest.mark.parametrize("coeff", ["eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 kappa 5.0",
                                   "eos quadratic A 1.0 s 20.0 kB 1.0 eta 1.0 kappa 5.0"])
def test_long_range_forces_do_not_change_temperature(coeff, kernel):
    """With each kernel: the force 2a grad w_H (and -s/h^2 w_H r) is the gradient of the
    potential a w_H (and s/(2h^2) Omega_H) that the temperature is computed with."""
    lmp = new_lammps()
    # 5 apart for t = 10, or 4.5 for t = 7.5 for the Wendland kernels, whose cohesion is weaker
    # near H and stronger inside: they move as much and stay outside each other's h range
    half, chunk = (2.5, 20) if kernel == "lucy" else (2.25, 15)
    commands(lmp, two(coeff, kernel, half))
    lmp.command("run 0")
    e0 = lmp.extract_fix("int", 0, 1, 2)
    for _ in range(10):
        lmp.command(f"run {chunk} pre no post no")
        x = gather(lmp, "x", 3)[:, 0]
        assert x[1] - x[0] > 3.0                  # still outside each other's h range
        np.testing.assert_allclose(gather(lmp, "c_spam", 10)[:, 1], 0.5, rtol=1e-9)
    ke = lmp.extract_fix("int", 0, 1, 0)
    assert ke > 1e-4                              # they did move
    assert lmp.extract_fix("int", 0, 1, 2) == pytest.approx(e0, rel=1e-10, abs=1e-12)
    lmp.close()
