"""spam_analysis.vdw: the van der Waals theory of the paper, 2d and 3d (no LAMMPS).

The tests check physics with independent numerics: the critical point from finite differences of
p(rho), the Maxwell construction by direct integration of the loop, the mean-field limits near
T_c (including the 2/5 slope of the rectilinear diameter) and at low T; equimolar radii of
profiles whose answer is known in closed form; the 3d forms of Laplace and Rayleigh, the
vapour's inertia and a viscous drop's mode against their limits.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from spam_analysis import vdw

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)


TC, RHOC, PC = 32 / 27, 2 / 3, 8 / 27


# --- vdW theory ----------------------------------------------------------------------------------

def fd1(f, x, h):
    return (f(x + h) - f(x - h)) / (2 * h)


def fd2(f, x, h):
    return (f(x + h) - 2 * f(x) + f(x - h)) / h ** 2


@pytest.mark.parametrize("a,b,k", [(2.0, 0.5, 1.0), (1.0, 1.0, 2.0), (3.0, 0.25, 0.5)])
def test_critical_point_from_eos_derivatives(a, b, k):
    cp = vdw.critical_point(a, b, k)
    closed = (8 * a / (27 * b * k), 1 / (3 * b), a / (27 * b * b))
    np.testing.assert_allclose(cp, closed, rtol=1e-12)
    p = lambda rho: vdw.pressure(rho, cp.T, a, b, k)  # noqa: E731
    scale = cp.p / cp.rho
    assert abs(fd1(p, cp.rho, 1e-4 * cp.rho)) < 1e-7 * scale
    assert abs(fd2(p, cp.rho, 1e-3 * cp.rho)) < 1e-5 * scale / cp.rho
    assert abs(p(cp.rho) - cp.p) < 1e-14 * cp.p
    rho = np.linspace(0.01, 0.99, 2000) / b  # a loop (dp/drho < 0) only below T_c
    assert np.all(np.diff(vdw.pressure(rho, 1.001 * cp.T, a, b, k)) > 0)
    assert np.any(np.diff(vdw.pressure(rho, 0.999 * cp.T, a, b, k)) < 0)


@pytest.mark.parametrize("theta", [0.03, 0.2])
def test_critical_point_with_kinetic_pressure(theta):
    """With the particles' kinetic pressure theta rho the closed form rho_c = 1/(3b) +
    theta/(3a), k T_c = a (1 - b rho_c)^3 / b is where the isotherm is flat and inflected."""
    cp = vdw.critical_point_closed_form(theta=theta)
    p = lambda rho: vdw.pressure(rho, cp.T, theta=theta)  # noqa: E731
    scale = cp.p / cp.rho
    assert abs(fd1(p, cp.rho, 1e-4 * cp.rho)) < 1e-7 * scale
    assert abs(fd2(p, cp.rho, 1e-3 * cp.rho)) < 1e-5 * scale / cp.rho
    assert cp.T < TC and cp.rho > RHOC
    rho = np.linspace(0.01, 0.99, 2000) / 0.5
    assert np.all(np.diff(vdw.pressure(rho, 1.001 * cp.T, theta=theta)) > 0)
    assert np.any(np.diff(vdw.pressure(rho, 0.999 * cp.T, theta=theta)) < 0)


def test_paper_critical_point():
    np.testing.assert_allclose(vdw.critical_point(), (TC, RHOC, PC), rtol=1e-12)
    assert round(vdw.critical_point().T, 2) == 1.19  # Fig. 1 caption


@pytest.mark.parametrize("theta", [0.0, 0.056])     # 0.056: the particles' kinetic pressure
@pytest.mark.parametrize("rho,T", [(1e-3, 0.5), (0.3, 0.9), (1.2, 0.54), (1.8, 1.3)])
def test_free_energy_is_consistent_with_eqs_12_13(rho, T, theta):
    f = lambda r, t: float(vdw.helmholtz(r, t, theta=theta))  # noqa: E731
    P = lambda r: float(vdw.pressure(r, T, theta=theta))      # noqa: E731
    # p = rho^2 df/drho (Eq. 12), u = f - T df/dT (Eq. 13), g = f + p/rho, dg/drho = (dp/drho)/rho
    p = rho ** 2 * fd1(lambda r: f(r, T), rho, 1e-6 * rho)
    assert p == pytest.approx(P(rho), rel=1e-7, abs=1e-10)
    u = f(rho, T) - T * fd1(lambda t: f(rho, t), T, 1e-6)
    # theta (ln rho - 1) is an entropy at the motion's own temperature theta, not at T
    u_theta = theta * (math.log(rho) - 1.0)
    assert u == pytest.approx(float(vdw.internal_energy(rho, T)) + u_theta, rel=1e-7, abs=1e-10)
    g = lambda r: float(vdw.chemical_potential(r, T, theta=theta))  # noqa: E731
    assert g(rho) == pytest.approx(f(rho, T) + P(rho) / rho, rel=1e-13)
    assert fd1(g, rho, 1e-6 * rho) == pytest.approx(float(vdw.dp_drho(rho, T, theta=theta)) / rho, rel=1e-6)
    assert fd1(P, rho, 1e-6 * rho) == pytest.approx(float(vdw.dp_drho(rho, T, theta=theta)), rel=1e-6)


@pytest.mark.parametrize("theta", [0.0, 0.056])
@pytest.mark.parametrize("T", [0.2, 0.3, 0.54, 0.6, 0.8, 0.91, 1.0, 1.15])
def test_maxwell_equal_pressure_and_chemical_potential(T, theta):
    rho_g, rho_l, p_sat = vdw.coexistence(T, theta=theta)
    rho_1, rho_2 = vdw.spinodal(T, theta=theta)
    rho_c = vdw.critical_point_closed_form(theta=theta).rho
    P = lambda x: vdw.pressure(x, T, theta=theta)                 # noqa: E731
    g = lambda x: vdw.chemical_potential(x, T, theta=theta)       # noqa: E731
    assert 0 < rho_g < rho_1 < rho_c < rho_2 < rho_l < 2.0
    assert P(rho_g) == pytest.approx(p_sat, rel=1e-10)
    assert P(rho_l) == pytest.approx(p_sat, rel=1e-7, abs=1e-13)
    assert g(rho_l) == pytest.approx(g(rho_g), abs=1e-12)
    # the spinodals are where the isotherm is flat (finite differences of p only)
    for r in (rho_1, rho_2):
        assert abs(fd1(P, r, 1e-6)) < 1e-8


@pytest.mark.parametrize("theta", [0.0, 0.056])
@pytest.mark.parametrize("T", [0.3, 0.54, 0.8, 1.1])
def test_maxwell_equal_areas_by_direct_integration(T, theta):
    """int_{v_l}^{v_g} (p(v) - p_sat) dv = 0 in the p-v plane (v = 1/rho), integrated in ln v
    with the loop's extrema as break points; a 1 % wrong p_sat leaves a clear net area."""
    rho_g, rho_l, p_sat = vdw.coexistence(T, theta=theta)
    rho_1, rho_2 = vdw.spinodal(T, theta=theta)
    P = lambda r: vdw.pressure(r, T, theta=theta)                 # noqa: E731
    rho_mid = brentq(lambda r: P(r) - p_sat, rho_1, rho_2)  # the loop's middle crossing
    breaks = sorted(math.log(1 / r) for r in (rho_1, rho_mid, rho_2))

    def area(p0, absolute=False, epsabs=0.0):
        def f(s):
            d = (P(math.exp(-s)) - p0) * math.exp(s)
            return abs(d) if absolute else d
        return quad(f, math.log(1 / rho_l), math.log(1 / rho_g), points=breaks, limit=200,
                    epsabs=epsabs, epsrel=1e-10)[0]
    scale = area(p_sat, absolute=True)
    assert abs(area(p_sat, epsabs=1e-12 * scale)) < 1e-9 * scale
    assert abs(area(1.01 * p_sat, epsabs=1e-12 * scale)) > 1e-4 * scale


@pytest.mark.parametrize("eps", [1e-3, 1e-4, 1e-5])
def test_coexistence_near_critical_point_is_mean_field(eps):
    """Near T_c: rho_l - rho_g = 4 rho_c sqrt(1 - T/T_c) (1 + O(eps)), the rectilinear diameter
    (rho_l + rho_g)/2 = rho_c (1 + (2/5) eps), and p_sat = p_c - (4 p_c/T_c)(T_c - T)."""
    c = vdw.coexistence(TC * (1 - eps))
    assert (c.rho_liquid - c.rho_gas) / (4 * RHOC * math.sqrt(eps)) == pytest.approx(1, abs=0.5 * eps)
    assert ((c.rho_liquid + c.rho_gas) / (2 * RHOC) - 1) / eps == pytest.approx(0.4, abs=0.05 + 3 * eps)
    assert (PC - c.p_sat) / (4 * PC * eps) == pytest.approx(1, abs=2 * eps)


@pytest.mark.parametrize("T", [0.05, 0.1, 0.2])
def test_coexistence_at_low_temperature(T):
    """At low T the vapour is an ideal gas of tiny density and the liquid sits at the upper
    root of p = 0, k T = a rho (1 - b rho)."""
    rho_g, rho_l, p_sat = vdw.coexistence(T)
    assert 0 < rho_g < 1e-6
    assert p_sat == pytest.approx(rho_g * T, rel=2 * rho_g)  # p = rho k T (1 + O(rho))
    rho_zero = (1 + math.sqrt(1 - 4 * 0.5 * T / 2.0)) / (2 * 0.5)
    assert abs(rho_l - rho_zero) < 2 * p_sat / float(vdw.dp_drho(rho_zero, T)) + 1e-13
    assert vdw.chemical_potential(rho_l, T) == pytest.approx(vdw.chemical_potential(rho_g, T), abs=1e-12)


def test_coexistence_curve_and_errors():
    Ts = np.linspace(0.2, 1.18, 30)
    c = vdw.coexistence_curve(Ts)
    assert c.rho_gas.shape == Ts.shape
    assert np.all(np.diff(c.rho_liquid) < 0) and np.all(np.diff(c.rho_gas) > 0)
    assert np.all(np.diff(c.p_sat) > 0)
    np.testing.assert_allclose(c.rho_liquid[7], vdw.coexistence(Ts[7]).rho_liquid, rtol=1e-14)
    s1, s2 = vdw.spinodal_curve(Ts)
    assert np.all(c.rho_gas < s1) and np.all(s2 < c.rho_liquid)
    for T in (TC, 1.3, 0.0):
        with pytest.raises(ValueError):
            vdw.coexistence(T)
    for theta in (-0.01, vdw.A / (8.0 * vdw.B)):    # outside where its vapour bracket holds
        with pytest.raises(ValueError, match="coexistence: theta"):
            vdw.coexistence(0.8, theta=theta)


@pytest.mark.parametrize("T", [0.6, 0.9, 1.05])
def test_drop_coexistence_is_kelvins_equilibrium(T):
    """Across a Laplace jump the two phases keep equal chemical potentials with pressures the
    jump apart; the vapour's pressure rises by rho_g jump / (rho_l - rho_g) to first order
    (Gibbs-Duhem), the error second order in the jump; no jump is Maxwell's coexistence."""
    flat = vdw.coexistence(T)
    assert tuple(vdw.drop_coexistence(T, 0.0)) == tuple(flat)
    errors = []
    for jump in (0.004, 0.002):
        c = vdw.drop_coexistence(T, jump)
        assert float(vdw.pressure(c.rho_liquid, T) - vdw.pressure(c.rho_gas, T)) == pytest.approx(jump, rel=1e-9)
        assert float(vdw.pressure(c.rho_gas, T)) == pytest.approx(c.p_gas, rel=1e-12)
        assert vdw.chemical_potential(c.rho_liquid, T) == pytest.approx(vdw.chemical_potential(c.rho_gas, T),
                                                                        abs=1e-12)
        assert c.rho_gas > flat.rho_gas and c.rho_liquid > flat.rho_liquid
        errors.append(c.p_gas - flat.p_sat - flat.rho_gas * jump / (flat.rho_liquid - flat.rho_gas))
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)
    with pytest.raises(ValueError, match="jump"):
        vdw.drop_coexistence(T, -0.001)
    with pytest.raises(ValueError, match="spinodal"):
        vdw.drop_coexistence(T, 10.0)


def test_laplace_and_rayleigh():
    assert vdw.gamma_laplace(0.19, 0.0, 22.2) == pytest.approx(4.218)
    for R, rho, g in [(22.2, 1.69, 4.2), (10.0, 1.0, 0.5)]:
        tau = vdw.rayleigh_period(R, rho, g)
        assert vdw.gamma_tau(tau, R, rho) == pytest.approx(g, rel=1e-14)
        # omega^2 = 6 gamma / (rho R^3), the n = 2 mode of Rayleigh's n (n^2 - 1) gamma / (rho R^3)
        assert (2 * np.pi / tau) ** 2 == pytest.approx(2 * (4 - 1) * g / (rho * R ** 3), rel=1e-14)
    assert vdw.rayleigh_period(22.2, 1.69, 4.2 * 4) == pytest.approx(vdw.rayleigh_period(22.2, 1.69, 4.2) / 2)


def test_equimolar_radius_of_a_step():
    rho_l, rho_g, R0 = 1.7, 0.05, 20.0
    r = (np.arange(600) + 0.5) * 0.1  # bin centres, the step half-way between two of them
    rho = np.where(r < R0, rho_l, rho_g)
    assert vdw.equimolar_radius(r, rho) == pytest.approx(R0, abs=1e-4)
    # a profile that starts at r = 3: the flat core inside must still be counted
    r3 = 3.0 + np.arange(0, 5000) * 0.01 + 0.005
    assert vdw.equimolar_radius(r3, np.where(r3 < R0, rho_l, rho_g)) == pytest.approx(R0, abs=1e-4)
    r0 = np.concatenate(([0.0], r))
    assert vdw.equimolar_radius(r0, np.where(r0 < R0, rho_l, rho_g)) == pytest.approx(R0, abs=1e-4)
    # explicit rho_l, rho_g: a noisy centre value does not matter
    noisy = rho.copy()
    noisy[0] = 1.9
    assert vdw.equimolar_radius(r, noisy, rho_liquid=rho_l, rho_gas=rho_g) == pytest.approx(R0, abs=2e-4)
    with pytest.raises(ValueError):
        vdw.equimolar_radius(r[::-1], rho)


def test_equimolar_radius_of_a_tanh_profile():
    """rho_g + (rho_l - rho_g)/2 (1 - tanh((r - R0)/w)): in 2d the equimolar radius is not R0
    but sqrt(R0^2 + pi^2 w^2 / 12) (Sommerfeld), the equimolar line of a curved interface lying
    outside its midpoint."""
    R0, rho_l, rho_g = 20.0, 1.69, 0.01
    r = np.linspace(0, 60, 6001)
    for w in (0.5, 2.0, 4.0):
        rho = rho_g + 0.5 * (rho_l - rho_g) * (1 - np.tanh((r - R0) / w))
        R = vdw.equimolar_radius(r, rho, rho_liquid=rho_l, rho_gas=rho_g)
        assert R == pytest.approx(math.sqrt(R0 ** 2 + np.pi ** 2 * w ** 2 / 12), abs=2e-5)
        assert R > R0


def lucy(r, h):
    q = np.clip(r / h, 0, 1)
    return 5 / (np.pi * h * h) * (1 + 3 * q) * (1 - q) ** 3


def test_equimolar_radius_of_a_kernel_smoothed_disk():
    """A uniform disk of radius R0 smoothed with Lucy's 2d kernel (range H = 10, as the SPAM
    density profile of Fig. 3): smoothing conserves mass and leaves the centre at rho_l, so
    the equimolar radius is exactly R0."""
    R0, H, rho_l, rho_g = 22.0, 10.0, 1.69, 0.02
    s = np.linspace(0, H, 801)  # kernel radius
    r = np.linspace(0, 45, 901)[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        cosmax = (R0 ** 2 - r ** 2 - s ** 2) / (2 * r * s)
    inside = np.where(r ** 2 + s ** 2 < R0 ** 2, 2 * np.pi, 0.0)  # r = 0 or s = 0
    angle = np.where((r > 0) & (s > 0), 2 * np.arccos(np.clip(-cosmax, -1, 1)), inside)
    frac = np.trapz(lucy(s, H) * s * angle, s, axis=1)
    assert frac[0] == pytest.approx(1, abs=1e-5) and frac[-1] == 0
    rho = rho_g + (rho_l - rho_g) * frac
    assert vdw.equimolar_radius(r[:, 0], rho) == pytest.approx(R0, abs=1e-3)


# ---- 3d forms of the drop relations

def test_laplace_and_rayleigh_in_3d():
    assert vdw.gamma_laplace(1.2, 0.2, 10.0, dim=3) == pytest.approx(5.0)
    assert vdw.gamma_laplace(1.2, 0.2, 10.0) == pytest.approx(10.0)
    # omega^2 = l (l - 1) (l + 2) gamma / (rho R^3) = 8 gamma / (rho R^3) for l = 2
    tau = vdw.rayleigh_period(19.0, 1.7, 4.2, dim=3)
    assert (2 * np.pi / tau) ** 2 == pytest.approx(8 * 4.2 / (1.7 * 19.0 ** 3), rel=1e-12)
    assert vdw.gamma_tau(tau, 19.0, 1.7, dim=3) == pytest.approx(4.2, rel=1e-12)
    # a damped oscillator x'' + 2 x'/t_d + omega_0^2 x = 0 swings at omega^2 = omega_0^2 - 1/t_d^2
    t_d = 90.0
    damped = 2 * np.pi / np.sqrt((2 * np.pi / tau) ** 2 - 1 / t_d ** 2)
    assert vdw.gamma_tau(damped, 19.0, 1.7, dim=3, t_d=t_d) == pytest.approx(4.2, rel=1e-12)
    assert vdw.rayleigh_factor(2) == 6 and vdw.rayleigh_factor(3) == 8


@pytest.mark.parametrize("dim,l", [(2, 2), (3, 2), (3, 3)])
def test_vapour_inertia_from_the_kinetic_energy_of_the_potential_flows(dim, l):
    """A drop's mode l in a vapour (Lamb): the outer potential flow's kinetic energy against
    the inner one's, for the same radial surface velocity (df/dr = 1 at r = R), by quadrature
    of |grad phi|^2 = f'^2 + l(l + d - 2) f^2 / r^2 over r^(d-1) dr, is what inertial_density
    adds per unit rho_outer; the period scales as its square root."""
    from scipy.integrate import quad
    R, n = 7.0, l + dim - 2                     # r^l inside, r^-n outside
    inner = (lambda r: r ** l / (l * R ** (l - 1)), lambda r: r ** (l - 1) / R ** (l - 1))
    outer = (lambda r: -R ** (n + 1) * r ** -n / n, lambda r: R ** (n + 1) * r ** (-n - 1))

    def energy(f, lo, hi):
        return quad(lambda r: (f[1](r) ** 2 + l * (l + dim - 2) * f[0](r) ** 2 / r ** 2) * r ** (dim - 1),
                    lo, hi)[0]
    ratio = energy(outer, R, np.inf) / energy(inner, 0.0, R)
    assert vdw.inertial_density(1.5, 0.1, dim, l) == pytest.approx(1.5 + 0.1 * ratio, rel=1e-9)
    if l == 2:
        tau0, tau = (vdw.rayleigh_period(19.0, 1.5, 1.8, dim, rho_outer=g) for g in (0.0, 0.1))
        assert tau / tau0 == pytest.approx(np.sqrt(1.0 + 0.1 * ratio / 1.5), rel=1e-12)
        assert vdw.gamma_tau(tau, 19.0, 1.5, dim, rho_outer=0.1) == pytest.approx(1.8, rel=1e-12)


@pytest.mark.parametrize("dim,l", [(2, 2), (2, 3), (3, 2), (3, 3)])
def test_viscous_drop_mode_tends_to_lamb_at_small_viscosity(dim, l):
    """As nu -> 0 the mode of the viscous drop is Rayleigh's frequency (with the vapour's
    inertia) and Lamb's damping rate from the dissipation of the potential flow,
    (l - 1)(2l + 1) nu / R^2 in 3d (Lamb, Sec. 355), 2 l (l - 1) nu / R^2 in 2d (the same
    integral, eta times the flux of grad |u|^2 through the circle, over twice the energy),
    slowed by rho / rho_eff in a vapour.  The boundary layer corrects the rate by a relative
    O(sqrt(nu / (omega R^2))): 3e-5 here."""
    R, rho, gamma, nu, rho_g = 19.0, 1.5, 1.8, 1e-8, 0.1
    lamb = ((l - 1) * (2 * l + 1) if dim == 3 else 2 * l * (l - 1)) * nu / R ** 2
    for outer in (0.0, rho_g):
        rho_eff = vdw.inertial_density(rho, outer, dim, l)
        s = vdw.viscous_mode(R, rho, gamma, nu, dim, rho_outer=outer, l=l)
        omega = np.sqrt(vdw.rayleigh_factor(dim, l) * gamma / (rho_eff * R ** 3))
        assert s.imag == pytest.approx(omega, rel=1e-10)
        assert -s.real == pytest.approx(lamb * rho / rho_eff, rel=1e-4)


@pytest.mark.parametrize("dim,l,rate", [(2, 2, 1.0), (2, 3, 1.5), (2, 4, 2.0),
                                         (3, 2, 20.0 / 19.0), (3, 3, 35.0 / 22.0)])
def test_viscous_drop_relaxes_as_stokes_at_large_viscosity(dim, l, rate):
    """As nu -> oo the mode l relaxes without inertia at s = -rate gamma / (eta R): in 2d
    l/2, from the biharmonic stream function (r^l + c r^(l+2)) sin(l phi) with a free
    tangential stress; in 3d l(l + 2)(2l + 1) / (2(2l^2 + 4l + 3)), from Lamb's general
    solution of the Stokes equations (doc/notes/oscillation.md), whose l = 2 value 20/19 is also the
    lambda -> oo limit of Taylor's 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16)) for a
    drop of lambda times the outer viscosity."""
    from scipy.optimize import brentq
    R, rho, gamma, nu = 19.0, 1.5, 1.8, 1e5
    w0sq = vdw.rayleigh_factor(dim, l) * gamma / (rho * R ** 3)
    scale = gamma / (rho * nu * R)
    s = brentq(lambda x: vdw._viscous_omega0_sq(-x * scale, nu, R, dim, l, 0.0).real - w0sq,
               0.5 * rate, 1.5 * rate, xtol=1e-12)
    assert s == pytest.approx(rate, rel=1e-4)


@pytest.mark.parametrize("dim", [2, 3])
def test_gamma_tau_viscous_inverts_the_mode(dim):
    """The period and decay time of viscous_mode give back its gamma and nu, in a vapour too;
    a heavily damped mode (t_d / tau = 0.6, as the T = 0.8 drops) means a larger gamma than
    the damped oscillator's reading, whose frequency falls less."""
    R, rho, rho_g = 18.6, 1.47, 0.11
    for gamma, nu in ((1.8, 0.9), (1.8, 0.01), (4.0, 0.2)):
        s = vdw.viscous_mode(R, rho, gamma, nu, dim, rho_outer=rho_g)
        tau, t_d = 2 * np.pi / s.imag, -1.0 / s.real
        g, n = vdw.gamma_tau_viscous(tau, t_d, R, rho, dim, rho_outer=rho_g)
        assert (g, n) == pytest.approx((gamma, nu), rel=1e-8)
    g, _ = vdw.gamma_tau_viscous(176.2, 106.0, 18.65, 1.474, 3, rho_outer=0.111)
    damped = vdw.gamma_tau(176.2, 18.65, 1.474, 3, rho_outer=0.111, t_d=106.0)
    assert g > 1.03 * damped > 1.03 * vdw.gamma_tau(176.2, 18.65, 1.474, 3, rho_outer=0.111)
    with pytest.raises(ValueError, match="no viscosity"):
        vdw.gamma_tau_viscous(176.2, np.inf, 18.65, 1.474, 3)


def test_equimolar_radius_of_a_ball():
    r = np.linspace(0.05, 30.0, 600)
    rho = np.where(r < 12.0, 1.6, 0.02)
    assert vdw.equimolar_radius(r, rho, dim=3) == pytest.approx(12.0, abs=0.05)
    # a linear ramp from 1.6 to 0.02 over 10 <= r <= 14 has R^3 = 3 int (rho - rho_g) r^2 dr / drho
    ramp = np.interp(r, [10.0, 14.0], [1.6, 0.02])
    expected = np.cbrt(10.0 ** 3 + 3 * np.trapz(np.interp(r, [10.0, 14.0], [1.0, 0.0])[(r >= 10) & (r <= 14)]
                                                 * r[(r >= 10) & (r <= 14)] ** 2, r[(r >= 10) & (r <= 14)]))
    assert vdw.equimolar_radius(r, ramp, dim=3) == pytest.approx(expected, rel=2e-3)


def test_liquid_density_at_pressure():
    c = vdw.coexistence(0.6)
    assert vdw.liquid_density(c.p_sat, 0.6) == pytest.approx(c.rho_liquid, rel=1e-10)
    rho = vdw.liquid_density(c.p_sat + 0.44, 0.6)
    assert vdw.pressure(rho, 0.6) == pytest.approx(c.p_sat + 0.44, rel=1e-10) and rho > c.rho_liquid
