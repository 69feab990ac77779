"""pair_coeff keyword work: how a pair of particles shares the work of the pressure tensor.

work symmetric (default, Eq. 5): each particle of a pair takes half of f_ij . v_ij from its
internal energy.  work own: each takes the part of its own P_i/rho_i^2, so that
du_i/dt = (P_i/rho_i^2) : sum_j m_j v_ij grad_i w_ij, which for an isotropic P is exactly
(p_i/rho_i^2) d rho_i/dt.  Without viscosity and conduction every particle then follows its
own adiabat: with caloric pair and eos vdw, k dT = -p^h d(1/rho) = p^h d rho / rho^2 gives
T_i (1/rho_i - b) = const per particle, so no particle can cool below T = 0 by compression.
Both forms conserve the total energy (test_conservation.py); the bad value: test_errors.py.
"""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps, system

B = 0.5
ADIABATIC = "eos vdw a 2.0 b 0.5 kB 1.0 eta 0.0 eta_v 0.0 kappa 0.0"


def adiabat_change(work, steps=400, kernel=None, dt=0.02):
    """Largest relative change of T_i (1/rho_i - b) over any particle, for a square at
    T = 0.54 given random velocities (compression and expansion everywhere)."""
    lmp = new_lammps()
    commands(lmp, system(boundary="s s p", coeff=f"{ADIABATIC} work {work}", dt=dt, kernel=kernel))
    commands(lmp, "fix int all spam/rk4 temp 0.54\ncompute s all spam/atom")
    n = lmp.extract_global("nlocal")
    v = lmp.numpy.extract_atom("v")
    rng = np.random.default_rng(3)
    v[:n, :2] = 0.3 * rng.standard_normal((n, 2))
    commands(lmp, "run 0")

    def entropy_measure():
        s = gather(lmp, "c_s", 10)
        return s[:, 1] * (1.0 / s[:, 0] - B), s[:, 0]

    s0, rho0 = entropy_measure()
    commands(lmp, f"run {steps}")
    s1, rho1 = entropy_measure()
    lmp.close()
    # the density did change: the test compares adiabats of particles that were compressed
    assert np.abs(rho1 / rho0 - 1.0).max() > 0.05
    return np.abs(s1 / s0 - 1.0).max()


def test_work_own_keeps_every_particle_on_its_adiabat():
    # measured 2.1e-7 at dt = 0.02, t = 8: RK4 error (2.5e-6 at dt = 0.04, 2.6e-8 at 0.01)
    assert adiabat_change("own") < 1e-6


@pytest.mark.parametrize("kernel", ["wendland/c2", "wendland/c4"])
def test_work_own_keeps_the_adiabat_with_each_kernel(kernel):
    """d rho_i/dt = sum_j m_j v_ij . grad_i w_ij holds only if the kernel's gradient is the
    derivative of the w that sums the density: a wrong w'(r) leaves the adiabat.  Measured at
    dt = 0.04, 0.02, 0.01 (t = 8): c2 1.5e-5, 5.9e-7, 2.5e-8; c4 7.8e-5, 2.8e-6, 1.0e-7, the
    RK4 error of the stiffer kernels."""
    assert adiabat_change("own", kernel=kernel, dt=0.01, steps=800) < 1e-6


def test_work_symmetric_does_not():
    # Eq. (5) weighs each particle's pressure with its neighbours': measured 0.78
    assert adiabat_change("symmetric") > 1e-2
