"""pair_coeff keyword caloric: which cohesive energy the internal energy u holds.

caloric pair (default): k T_i = u_i - e_i with e_i = -a rho^H_i, atom i's share of the
H-range pair energy.  caloric local: k T_i = u_i + a rho^h_i (Eq. 13 with the density of
Eq. 3).  The same u therefore gives temperatures that differ by a (rho^h_i - rho^H_i) / k,
computed here independently from the positions.  Energy conservation with caloric local:
test_conservation.py; the bad value: test_errors.py.
"""
import numpy as np

from conftest import VDW, commands, gather, new_lammps, system

A, KB, h, H = 2.0, 1.0, 3.0, 6.0


def lucy_w(r, rng):
    q = r / rng
    return np.where(q < 1.0, 5.0 / (np.pi * rng * rng) * (1.0 + 3.0 * q) * (1.0 - q) ** 3, 0.0)


def temperatures(caloric):
    """T of every atom of the standard square (free boundaries), with u set from T = 0.54
    under caloric pair, evaluated with the given caloric; also the positions."""
    lmp = new_lammps()
    commands(lmp, system(boundary="s s p", h=h, H=H))
    commands(lmp, "fix int all spam/rk4 temp 0.54\ncompute s all spam/atom\nrun 0")
    if caloric != "pair":
        commands(lmp, f"pair_coeff * * {VDW} caloric {caloric}\nrun 0")
    T = gather(lmp, "c_s", 10)[:, 1]   # columns rho, T, p, u, gradients
    x = gather(lmp, "x", 3)[:, :2]
    lmp.close()
    return T, x


def test_local_temperature_differs_by_the_density_difference():
    T_pair, x = temperatures("pair")
    T_local, _ = temperatures("local")
    np.testing.assert_allclose(T_pair, 0.54, rtol=1e-12)
    r = np.hypot(*(x[:, None, :] - x[None, :, :]).transpose(2, 0, 1))
    rho_h, rho_H = lucy_w(r, h).sum(axis=1), lucy_w(r, H).sum(axis=1)
    np.testing.assert_allclose(T_local - T_pair, A * (rho_h - rho_H) / KB, rtol=1e-9, atol=1e-12)
    # the difference is real: surface atoms see less of the H range than of the h range
    assert np.ptp(T_local - T_pair) > 0.1
