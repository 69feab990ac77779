"""Velocity and temperature gradients, Eqs. (8) and (10), of linear fields on a perfect lattice.

Away from surfaces every particle of a square lattice has the same density, and Eq. (8) applied
to v = G r gives exactly grad v = M G, with M = -(m/rho) sum_j (r_ij r_ij^T) (dw/dr)/r the same
lattice sum for every interior particle.  The test checks the pair style against that identity
to round-off, for a non-symmetric G (so a transposed gradient fails), and checks that M is
isotropic and within the lattice-sum error of the identity (the continuum value).
"""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps, system
from helpers import lucy_dw_over_r, lucy_w, square_lattice

H_SHORT = 3.0
G = np.array([[0.013, -0.021], [0.034, 0.008]])    # v_beta = sum_alpha G[alpha, beta] x_alpha
GRAD_T = np.array([0.0017, -0.0029])


def lattice_sum(h):
    """M = -(m/rho) sum_j x x^T (dw/dr)/r over an infinite unit square lattice (m = 1)."""
    x, y, r, rho = square_lattice(h)
    f = lucy_dw_over_r(r, h)
    return -np.array([[(f * x * x).sum(), (f * x * y).sum()], [(f * y * x).sum(), (f * y * y).sum()]]) / rho


@pytest.fixture(scope="module")
def lattice_fields():
    lmp = new_lammps()
    # a = 0 makes u = k T exactly, so esph sets a linear temperature field directly
    commands(lmp, system(boundary="f f p", h=H_SHORT, H=2 * H_SHORT,
                         coeff="eos vdw a 0.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0"))
    commands(lmp, "compute spam all spam/atom")
    x = lmp.numpy.extract_atom("x")
    v = lmp.numpy.extract_atom("v")
    esph = lmp.numpy.extract_atom("esph")
    n = lmp.extract_global("nlocal")
    v[:n, :2] = x[:n, :2] @ G
    esph[:n] = 0.7 + x[:n, :2] @ GRAD_T
    lmp.command("run 0")
    xs = gather(lmp, "x", 3)[:, :2]
    fields = gather(lmp, "c_spam", 10)
    lmp.close()
    # interior: every neighbour within h has a complete neighbourhood itself
    lo, hi = xs.min(axis=0), xs.max(axis=0)
    interior = np.all((xs - lo > 2 * H_SHORT + 0.5) & (hi - xs > 2 * H_SHORT + 0.5), axis=1)
    assert interior.sum() >= 16
    return fields[interior]


def test_lattice_sum_is_isotropic_and_near_identity():
    m = lattice_sum(H_SHORT)
    assert m[0, 1] == pytest.approx(0.0, abs=1e-15)
    assert m[0, 0] == pytest.approx(m[1, 1], rel=1e-14)
    # particle error of Eq. (8) on the lattice: measured 2.1e-3 at h/a = 3 (9.2e-4 at h/a = 5)
    assert abs(m[0, 0] - 1.0) < 3e-3


def test_velocity_gradient_of_linear_field_is_exact(lattice_fields):
    m = lattice_sum(H_SHORT)[0, 0]
    grad_v = lattice_fields[:, 4:8]          # dvx/dx, dvx/dy, dvy/dx, dvy/dy
    expected = m * np.array([G[0, 0], G[1, 0], G[0, 1], G[1, 1]])
    np.testing.assert_allclose(grad_v, np.broadcast_to(expected, grad_v.shape), rtol=1e-11, atol=1e-15)


def test_temperature_gradient_of_linear_field_is_exact(lattice_fields):
    m = lattice_sum(H_SHORT)[0, 0]
    grad_t = lattice_fields[:, 8:10]
    np.testing.assert_allclose(grad_t, np.broadcast_to(m * GRAD_T, grad_t.shape), rtol=1e-11, atol=1e-15)


def test_interior_density_is_the_lattice_density(lattice_fields):
    rho = lattice_fields[:, 0]
    n = int(H_SHORT) + 1
    g = np.arange(-n, n + 1, dtype=float)
    x, y = np.meshgrid(g, g)
    np.testing.assert_allclose(rho, lucy_w(np.hypot(x, y), H_SHORT).sum(), rtol=1e-13)
