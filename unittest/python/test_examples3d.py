"""examples/{drop3d,oscillation3d,rotation3d}: the quick 3d examples against their reference logs
log.15Dec26.<name>.g++.1 and .g++.4, and the physics the reference logs record.

As test_paper_examples.py does for the 2d examples: a fresh serial run with the first stage
shortened reproduces the serial reference log to its 8 printed digits; the 1- and 4-rank logs
agree in the first stage; the microcanonical stages conserve energy; the drop is spherical at
the density of the vdW liquid compressed by its Laplace pressure; L_z decays.
"""
import numpy as np
import pytest

from test_paper_examples import column, compare, fresh, lz_scale, reference
import spam_analysis as sa

NAMES = ("drop3d", "oscillation3d", "rotation3d")
SHORT = {
    "drop3d": dict(nprep=200, nrun=100, nave=100, image="no"),
    "oscillation3d": dict(nprep=200, nrelax=100, nave=100, nosc=10),
    "rotation3d": dict(nprep=400, nsettle=0, nspin=10, ndecay=10),
}


@pytest.mark.parametrize("name", NAMES)
def test_first_stage_serial(name, tmp_path):
    ref = reference(name, 1)
    cols, want = ref[0]
    got_cols, got = fresh(name, tmp_path, 1, **SHORT[name])[0]
    assert got_cols == cols
    assert len(got) == 3
    compare(cols, got, want, lz_scale(ref, cols))


@pytest.mark.parametrize("name", NAMES)
def test_reference_logs_agree_in_first_stage(name):
    one, four = reference(name, 1), reference(name, 4)
    assert len(one) == len(four)
    cols, a = one[0]
    assert four[0][0] == cols and four[0][1].shape == a.shape
    compare(cols, four[0][1], a, lz_scale(one, cols))


@pytest.mark.parametrize("name,blocks", [("drop3d", [1]), ("oscillation3d", [1, 2]), ("rotation3d", [1, 3])])
def test_microcanonical_stages_conserve_energy(name, blocks):
    log = reference(name, 1)
    for b in blocks:
        e = column(log[b], "f_int[3]")
        assert np.abs(e - e[0]).max() < 1e-6 * np.abs(e[0]), (name, b)


def test_reference_drop_is_a_spherical_liquid_drop():
    """The quick 3d drop (T = 0.6, free of its periodic images) ends spherical.  Its core
    particles' own densities rho_i are those of the vdW liquid at the Laplace pressure
    p_sat + 2 gamma / R (measured: 0.4 % off, mean of the last 1000 steps; without the Laplace
    compression the comparison is 1.6 % off, with a factor 2 in the cohesion tens of per cent).
    The interpolated rho(0) lies 2.9 % higher: the particles' correlation hole, larger at the 72
    neighbours within h of this resolution than at the 120 of the 2d drops (doc/reproduce.md)."""
    last = reference("drop3d", 1)[-1]
    assert column(last, "c_shape[5]")[-1] < 1.1
    tail = slice(-10, None)    # t = 110 ... 200
    T = column(last, "f_int[5]")[tail].mean()
    rho_core, R, gamma = (column(last, c)[tail].mean() for c in ("c_rhocore", "c_rad[3]", "c_rad[6]"))
    assert gamma > 0 and 17.0 < R < 21.0
    p_in = sa.coexistence(T).p_sat + 2.0 * gamma / R
    assert rho_core == pytest.approx(sa.liquid_density(p_in, T), rel=0.01)
    assert column(last, "c_rad[1]")[tail].mean() > rho_core


def test_reference_rotation_decays():
    L = column(reference("rotation3d", 1)[-1], "c_shape[6]")
    assert L[0] > 0 and np.all(np.diff(L) < 0)
    assert L[-1] / L[0] < 0.5
