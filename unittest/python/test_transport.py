"""Heat conduction and shear viscosity against their exact discrete rates.

A periodic perfect lattice with eos quadratic (p = rho^2 - A does not depend on T and is
uniform, so no force acts) carries a sinusoidal temperature profile: only heat conduction acts,
and each Fourier mode decays exactly as exp(-lambda t) with lambda = kappa g^2 / (rho kB), where
g = -(m/rho) sum_j sin(k x_j) (dw/dr)/r x_j is the lattice's version of the wavenumber k
(derivation in doc/pair_spam_vdw.rst); with *conduction pairwise* it is
lambda = (2 kappa m / (kB rho^2)) sum_j F(r_j) (1 - cos(k x_j)), F = -(dw/dr)/r, which tends to
kappa k^2 / (rho kB) as well.  A small transverse shear wave v_y = d sin(k x) decays
likewise with lambda = eta g^2 / rho; there A = 1 makes p ~ 0, because a pressure acting on
the slowly shearing lattice adds a restoring force of its own (with A = 0 the fitted rate comes
out 3 % high and drifts).  Both rates fail if a sign or factor of kappa, eta or the
gradients is wrong; g itself is within 2 % of k here.
"""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps
from helpers import lucy_dw_over_r, square_lattice

L, H_SHORT = 40, 3.0
K = 2.0 * np.pi / L
SETUP = f"""
units lj
dimension 2
atom_style sph
atom_modify map array
boundary p p p
comm_modify vel yes
lattice sq 1.0
region box block 0 {L} 0 {L} -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass * 1.0
pair_style spam/vdw h {H_SHORT} H {H_SHORT}
neighbor 1.0 bin
timestep 0.05
"""


def lattice_wavenumber():
    x, _, r, rho = square_lattice(H_SHORT)
    return -(np.sin(K * x) * lucy_dw_over_r(r, H_SHORT) * x).sum() / rho, rho


def decay_rate(coeff, init, column, t_end=10.0):
    """Fit the decay rate of the sin(kx) amplitude of per-atom quantity `column`."""
    lmp = new_lammps()
    commands(lmp, SETUP)
    lmp.command(f"pair_coeff * * {coeff}")
    commands(lmp, "fix int all spam/rk4\ncompute spam all spam/atom")
    x = lmp.numpy.extract_atom("x")
    n = lmp.extract_global("nlocal")
    init(lmp, x[:n, 0], n)
    times, amps = [], []
    for k in range(6):
        lmp.command("run 0" if k == 0 else f"run {int(t_end / 5 / 0.05)} pre no post no")
        xs = gather(lmp, "x", 3)[:, 0]
        values = column(lmp)
        times.append(k * t_end / 5)
        amps.append(2.0 * np.mean(values * np.sin(K * xs)))
    lmp.close()
    assert amps[-1] > 0.0
    return -np.polyfit(times, np.log(amps), 1)[0], amps


def test_heat_conduction_rate():
    g, rho = lattice_wavenumber()
    kappa = 5.0

    def init(lmp, x, n):
        lmp.numpy.extract_atom("esph")[:n] = 0.5 + 0.1 * np.sin(K * x) + rho  # u = kB T + rho + A/rho, A = 0

    rate, amps = decay_rate(f"eos quadratic A 0.0 kB 1.0 kappa {kappa}", init,
                            lambda lmp: gather(lmp, "c_spam", 10)[:, 1])
    assert amps[0] == pytest.approx(0.1, rel=1e-12)
    assert rate == pytest.approx(kappa * g * g / rho, rel=1e-5)
    assert g == pytest.approx(K, rel=0.02)


def pairwise_lattice_rate(kappa):
    """The decay rate of sin(kx) under the pairwise conduction on the unit lattice (kB = 1)."""
    x, _, r, rho = square_lattice(H_SHORT)
    near = (r > 0) & (r < H_SHORT)
    F = -lucy_dw_over_r(r[near], H_SHORT)
    return 2.0 * kappa / rho**2 * (F * (1.0 - np.cos(K * x[near]))).sum(), rho


def test_pairwise_heat_conduction_rate():
    """Brookshaw's pair Laplacian: the exact lattice rate, within 2 % of the continuum's."""
    kappa = 5.0
    expected, rho = pairwise_lattice_rate(kappa)

    def init(lmp, x, n):
        lmp.numpy.extract_atom("esph")[:n] = 0.5 + 0.1 * np.sin(K * x) + rho

    rate, amps = decay_rate(f"eos quadratic A 0.0 kB 1.0 kappa {kappa} conduction pairwise", init,
                            lambda lmp: gather(lmp, "c_spam", 10)[:, 1])
    assert amps[0] == pytest.approx(0.1, rel=1e-12)
    assert rate == pytest.approx(expected, rel=1e-5)
    assert expected == pytest.approx(kappa * K * K / rho, rel=0.02)


def test_shear_viscosity_rate():
    g, rho = lattice_wavenumber()
    eta = 2.0

    def init(lmp, x, n):
        lmp.numpy.extract_atom("v")[:n, 1] = 1e-4 * np.sin(K * x)
        lmp.numpy.extract_atom("esph")[:n] = 1.0 + rho + 1.0 / rho

    rate, _ = decay_rate(f"eos quadratic A 1.0 kB 1.0 eta {eta} eta_v 0.5", init,
                         lambda lmp: gather(lmp, "v", 3)[:, 1])
    assert rate == pytest.approx(eta * g * g / rho, rel=1e-3)    # measured 2e-4
