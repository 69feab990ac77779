"""spam_analysis.fits: the damped-cosine, exponential and c/h^2 fits on synthetic records
whose parameters are known (no LAMMPS)."""

import numpy as np
import pytest

from spam_analysis import fits

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)


def test_damped_cosine_fit_recovers_parameters():
    rng = np.random.default_rng(7)
    t = np.arange(0, 700, 1.0)
    true = dict(c=25.0, A=3.0, t_d=300.0, tau=168.0, phi=0.7)
    x = fits.damped_cosine(t, **true) + rng.normal(0, 0.1, t.size)
    f = fits.fit_damped_cosine(t, x)
    for name in true:
        assert abs(getattr(f, name) - true[name]) < 4 * f.err[name], name
    assert f.tau == pytest.approx(168, rel=3e-3) and f.t_d == pytest.approx(300, rel=0.05)
    assert f.rms == pytest.approx(0.1, rel=0.1)
    np.testing.assert_allclose(f(t), fits.damped_cosine(t, **true), atol=0.05)
    # strongly damped, negative amplitude (phase shifted by pi), less than 2 periods of data
    x2 = fits.damped_cosine(t[:300], 1.0, -2.0, 150.0, 168.0, 0.0) + rng.normal(0, 0.02, 300)
    f2 = fits.fit_damped_cosine(t[:300], x2)
    assert f2.A > 0 and abs(abs(f2.phi) - np.pi) < 0.05
    assert f2.tau == pytest.approx(168, rel=0.02) and f2.t_d == pytest.approx(150, rel=0.1)


def test_damped_cosine_fit_flags_a_wrong_model():
    """Two incommensurate modes are no single damped cosine: residuals far above the noise."""
    rng = np.random.default_rng(3)
    t = np.arange(0, 700, 1.0)
    x = np.cos(2 * np.pi * t / 168) + 0.6 * np.cos(2 * np.pi * t / 61) + rng.normal(0, 0.02, t.size)
    assert fits.fit_damped_cosine(t, x).rms > 10 * 0.02


def test_period_of_x_and_y_extents_in_antiphase():
    rng = np.random.default_rng(11)
    t = np.arange(0, 600, 0.5)
    env = 6 * np.exp(-t / 400)
    x = 44 - env * np.cos(2 * np.pi * t / 168) + rng.normal(0, 0.3, t.size)
    y = 44 + 1.1 * env * np.cos(2 * np.pi * t / 168) + rng.normal(0, 0.3, t.size)
    p = fits.fit_period_xy(t, x, y)
    assert p.fit_x.tau == pytest.approx(168, rel=5e-3) and p.fit_y.tau == pytest.approx(168, rel=5e-3)
    assert p.tau == pytest.approx(0.5 * (p.fit_x.tau + p.fit_y.tau))
    assert abs(p.tau - 168) < 4 * p.tau_err
    assert p.antiphase and p.phase_difference == pytest.approx(np.pi, abs=0.05)


def test_exponential_fit_recovers_tau_and_detects_non_exponential_decay():
    rng = np.random.default_rng(5)
    t = np.linspace(0, 900, 300)
    L = 2.0 * np.exp(-t / 300) + rng.normal(0, 0.002, t.size)
    f = fits.fit_exponential(t, L)
    assert abs(f.tau - 300) < 4 * f.tau_err and f.tau == pytest.approx(300, rel=0.01)
    assert f.tau_loglin == pytest.approx(300, rel=0.01) and f.L0 == pytest.approx(2, rel=0.01)
    assert f.is_exponential() and abs(f.rate_drift) < 0.05
    # a decay that slows down (algebraic) and one that speeds up (Gaussian)
    slow = fits.fit_exponential(t, 2.0 / (1 + t / 150) ** 2)
    fast = fits.fit_exponential(t, 2.0 * np.exp(-(t / 500) ** 2))
    assert not slow.is_exponential() and slow.rate_drift < -0.5
    assert f.max_rel_residual < 5 * 0.002 / 2.0 and slow.max_rel_residual > 0.05
    assert not fast.is_exponential() and fast.rate_drift > 0.5


def test_control_subtraction_removes_a_torque_that_does_not_scale_with_the_spin():
    """a spun drop = the unspun control history + the spin's own exponential: the raw fit is
    biased by the control's drift (more at small spin), the subtracted one is exact"""
    t = np.linspace(0, 1500, 601)
    t_control = np.linspace(-10, 1510, 305)            # other sampling times: interpolated
    control = 0.3 * t_control + 40 * np.sin(t_control / 90)   # L of the flows of the preparation
    spun = 1700 * np.exp(-t / 1000) + np.interp(t, t_control, control)
    raw = fits.fit_exponential(t, spun)
    own = fits.fit_exponential(t, fits.subtract_control(t, spun, t_control, control))
    assert own.tau == pytest.approx(1000, rel=1e-4) and own.L0 == pytest.approx(1700, rel=1e-4)
    assert raw.tau > 1100                               # the bias the subtraction removes


def test_inverse_square_fit():
    h = np.array([5.0, 7.5, 10.0, 12.5, 15.0])
    exact = fits.fit_inverse_square(h, 107100 / h ** 2)
    assert exact.c == pytest.approx(107100, rel=1e-12) and exact.exponent == pytest.approx(2, rel=1e-8)
    rng = np.random.default_rng(2)
    tau = 107100 / h ** 2 * (1 + rng.normal(0, 0.03, h.size))
    f = fits.fit_inverse_square(h, tau, tau_err=0.03 * tau)
    assert abs(f.c - 107100) < 4 * f.c_err and f.c == pytest.approx(107100, rel=0.05)
    assert abs(f.exponent - 2) < 4 * f.exponent_err
    np.testing.assert_allclose(f(h), f.c / h ** 2)
    wrong = fits.fit_inverse_square(h, 2e4 / h * (1 + rng.normal(0, 0.01, h.size)))
    assert wrong.exponent == pytest.approx(1, abs=0.1)
    assert abs(wrong.exponent - 2) > 10 * wrong.exponent_err
    assert np.max(np.abs(wrong.rel_residuals)) > 0.2
