"""Two-dimensional van der Waals fluid in the paper's per-mass reduced units.

Nugent & Posch, Phys. Rev. E 62, 4968 (2000), Eqs. (12), (13), (16), (17), (19).
All quantities are per unit mass: k = k_B/m, a = a_vdW/m^2, b = b_vdW/m, and the defaults
a = 2, b = 1/2, k = 1 are the paper's (m = 1).

    p(rho, T) = rho k T / (1 - b rho) - a rho^2                          (Eq. 12)
    u(rho, T) = k T - a rho                                              (Eq. 13)
    f(rho, T) = k T (1 - ln T) - k T ln(1/rho - b) - a rho   (Helmholtz free energy per mass)
    g(rho, T) = f + p / rho                                  (chemical potential per mass)

f is fixed (up to a constant times T) by p = rho^2 df/drho and u = f - T df/dT.

theta (default 0) adds the ideal-gas pressure theta rho of the particles' own thermal motion,
when they have one (dpd/tstat in in.oscillation3d): theta = T_kin/m, the kinetic temperature
of compute temp (force->boltz = 1) per particle mass.  Then f gains theta (ln rho - 1), g gains
theta ln rho, and the critical point moves to rho_c = 1/(3b) + theta/(3a),
k T_c = a (1 - b rho_c)^3 / b (doc/theory.md, "The particles' thermal motion").
"""
import math
from collections import namedtuple

import numpy as np
from scipy.optimize import brentq

A, B, K = 2.0, 0.5, 1.0

Coexistence = namedtuple("Coexistence", "rho_gas rho_liquid p_sat")
DropCoexistence = namedtuple("DropCoexistence", "rho_gas rho_liquid p_gas")
CriticalPoint = namedtuple("CriticalPoint", "T rho p")


# --- equations of state ------------------------------------------------------------------------

def pressure(rho, T, a=A, b=B, k=K, theta=0.0):
    """Eq. (12), p = rho k T / (1 - b rho) - a rho^2 (+ theta rho; written so that tiny rho
    keeps its digits)."""
    rho = np.asarray(rho, dtype=float)
    return rho * (k * T / (1.0 - b * rho) - a * rho + theta)


def dp_drho(rho, T, a=A, b=B, k=K, theta=0.0):
    return k * T / (1.0 - b * np.asarray(rho, float)) ** 2 - 2.0 * a * np.asarray(rho, float) + theta


def d2p_drho2(rho, T, a=A, b=B, k=K):
    return 2.0 * b * k * T / (1.0 - b * np.asarray(rho, float)) ** 3 - 2.0 * a


def internal_energy(rho, T, a=A, k=K):
    """Eq. (13), internal energy per mass u = k T - a rho."""
    return k * T - a * np.asarray(rho, float)


def helmholtz(rho, T, a=A, b=B, k=K, theta=0.0):
    """Helmholtz free energy per mass, f = kT(1 - ln T) - kT ln(1/rho - b) - a rho
    (+ theta (ln rho - 1))."""
    rho = np.asarray(rho, float)
    f = k * T * (1.0 - np.log(T)) - k * T * (np.log1p(-b * rho) - np.log(rho)) - a * rho
    return f + theta * (np.log(rho) - 1.0) if theta else f


def chemical_potential(rho, T, a=A, b=B, k=K, theta=0.0):
    """Chemical potential (Gibbs free energy) per mass, g = f + p/rho."""
    rho = np.asarray(rho, float)
    return helmholtz(rho, T, a, b, k, theta) + k * T / (1.0 - b * rho) - a * rho + theta


# --- critical point and spinodals --------------------------------------------------------------

def spinodal_temperature(rho, a=A, b=B, k=K, theta=0.0):
    """The temperature at which dp/drho = 0 at density rho: k T = (2 a rho - theta) (1 - b rho)^2."""
    rho = np.asarray(rho, float)
    return (2.0 * a * rho - theta) * (1.0 - b * rho) ** 2 / k


def critical_point(a=A, b=B, k=K):
    """The critical point (T_c, rho_c, p_c), found numerically: along the spinodal dp/drho = 0,
    the density where also d2p/drho2 = 0.  Closed forms: 8a/(27bk), 1/(3b), a/(27b^2)."""
    def curvature_on_spinodal(rho):
        return d2p_drho2(rho, spinodal_temperature(rho, a, b, k), a, b, k)
    eps = 1e-9
    rho_c = brentq(curvature_on_spinodal, eps / b, (1.0 - eps) / b, xtol=1e-15, rtol=1e-15)
    T_c = float(spinodal_temperature(rho_c, a, b, k))
    return CriticalPoint(T_c, rho_c, float(pressure(rho_c, T_c, a, b, k)))


def critical_point_closed_form(a=A, b=B, k=K, theta=0.0):
    """(8a/(27bk), 1/(3b), a/(27b^2)); with theta, where the spinodal temperature peaks:
    rho_c = 1/(3b) + theta/(3a), k T_c = a (1 - b rho_c)^3 / b."""
    if not theta:
        return CriticalPoint(8.0 * a / (27.0 * b * k), 1.0 / (3.0 * b), a / (27.0 * b * b))
    rho_c = 1.0 / (3.0 * b) + theta / (3.0 * a)
    T_c = a * (1.0 - b * rho_c) ** 3 / (b * k)
    return CriticalPoint(T_c, rho_c, float(pressure(rho_c, T_c, a, b, k, theta)))


def spinodal(T, a=A, b=B, k=K, theta=0.0):
    """The two spinodal densities (rho_1 < rho_c < rho_2) at T < T_c, where dp/drho = 0."""
    T_c, rho_c, _ = critical_point_closed_form(a, b, k, theta)
    if not 0.0 < T < T_c:
        raise ValueError(f"spinodal needs 0 < T < T_c = {T_c}, got {T}")

    def f(rho):
        return spinodal_temperature(rho, a, b, k, theta) - T
    rho_1 = brentq(f, 0.0, rho_c, xtol=1e-300, rtol=1e-14)  # f(0) = -theta/k - T < 0
    rho_2 = brentq(f, rho_c, 1.0 / b, xtol=1e-300, rtol=1e-14)
    return rho_1, rho_2


def spinodal_curve(Ts, a=A, b=B, k=K):
    """Arrays (rho_1, rho_2) of the spinodal densities at each temperature in Ts."""
    pairs = np.array([spinodal(T, a, b, k) for T in np.atleast_1d(Ts)])
    return pairs[:, 0], pairs[:, 1]


# --- Maxwell construction ------------------------------------------------------------------------

def _gas_density(p, T, rho_1, a, b, k, theta):
    """The gas-branch (0 < rho <= rho_1) density at pressure p > 0, solved in ln(rho)."""
    if p >= pressure(rho_1, T, a, b, k, theta):
        return rho_1
    # on this branch p < rho (1.6 k T + theta) (b rho_1 < b rho_c < 3/8 for theta < a/(8b),
    # which coexistence checks), so rho = p/(3kT + 4 theta) has a pressure below p
    s = brentq(lambda s: math.log(pressure(math.exp(s), T, a, b, k, theta)) - math.log(p),
               math.log(p / (3.0 * k * T + 4.0 * theta)), math.log(rho_1), xtol=1e-15, rtol=1e-15)
    return math.exp(s)


def _liquid_density(p, T, rho_2, a, b, k, theta):
    """The liquid-branch (rho_2 <= rho < 1/b) density at pressure p."""
    if p <= pressure(rho_2, T, a, b, k, theta):
        return rho_2
    x = 1.0 - b * rho_2  # 1 - b rho, shrunk until the pressure exceeds p
    while pressure((1.0 - x) / b, T, a, b, k, theta) <= p:
        x *= 0.5
    return brentq(lambda r: pressure(r, T, a, b, k, theta) - p, rho_2, (1.0 - x) / b,
                  xtol=1e-300, rtol=1e-15)


def coexistence(T, a=A, b=B, k=K, theta=0.0):
    """Coexisting vapour and liquid at T < T_c by Maxwell's rule: equal pressure and equal
    chemical potential (equivalently, equal areas of the p(1/rho) loop above and below p_sat).

    Solved as one equation in ln p between the spinodal pressures, each branch density solved
    separately, so that it works from very low T (vapour densities ~1e-30 at T = 0.05) up to
    1 - T/T_c ~ 1e-6.  Returns Coexistence(rho_gas, rho_liquid, p_sat)."""
    if not 0.0 <= theta < a / (8.0 * b):
        raise ValueError(f"coexistence: theta = {theta:g} outside [0, a/(8b) = {a / (8.0 * b):g}), "
                         "where the vapour branch's bracket holds")
    rho_1, rho_2 = spinodal(T, a, b, k, theta)
    p_hi = float(pressure(rho_1, T, a, b, k, theta))
    p_lo = float(pressure(rho_2, T, a, b, k, theta))
    ln_lo = math.log(p_lo) if p_lo > 0.0 else -700.0

    def branches(p):
        return (_liquid_density(p, T, rho_2, a, b, k, theta),
                _gas_density(p, T, rho_1, a, b, k, theta))

    def dg(ln_p):  # g_liquid - g_gas: > 0 below p_sat, < 0 above
        rl, rg = branches(math.exp(ln_p))
        return float(chemical_potential(rl, T, a, b, k, theta)
                     - chemical_potential(rg, T, a, b, k, theta))
    p = math.exp(brentq(dg, ln_lo, math.log(p_hi), xtol=1e-14, rtol=1e-15))
    rl, rg = branches(p)
    return Coexistence(rg, rl, p)


def drop_coexistence(T, jump, a=A, b=B, k=K, theta=0.0):
    """The vapour and the liquid in equilibrium across a curved interface whose pressure jump
    p_l - p_g is jump >= 0 (a drop's Laplace jump (d - 1) gamma / R): equal chemical potentials,
    pressures jump apart (Kelvin's equation in the van der Waals fluid; jump = 0 is Maxwell's
    coexistence).  To first order the vapour's pressure rises by rho_g jump / (rho_l - rho_g)
    (Gibbs-Duhem: dp = rho dmu in each phase).  Returns DropCoexistence(rho_gas, rho_liquid,
    p_gas), p_gas the vapour's pressure (p_sat at jump = 0).  Raises ValueError where the vapour
    would be past its spinodal."""
    if jump < 0.0:
        raise ValueError(f"drop_coexistence: jump = {jump:g} < 0 (a bubble's vapour is not on the gas branch)")
    flat = coexistence(T, a, b, k, theta)
    if jump == 0.0:
        return DropCoexistence(*flat)
    rho_1, rho_2 = spinodal(T, a, b, k, theta)
    p_hi = float(pressure(rho_1, T, a, b, k, theta))

    def dg(ln_pg):  # g_liquid(p_g + jump) - g_gas(p_g): > 0 at p_sat, falls as p_g rises
        pg = math.exp(ln_pg)
        rl = _liquid_density(pg + jump, T, rho_2, a, b, k, theta)
        rg = _gas_density(pg, T, rho_1, a, b, k, theta)
        return float(chemical_potential(rl, T, a, b, k, theta) - chemical_potential(rg, T, a, b, k, theta))
    if dg(math.log(p_hi)) > 0.0:
        raise ValueError(f"drop_coexistence: no vapour at T = {T:g} across a jump of {jump:g} "
                         f"(its pressure would pass the gas spinodal's {p_hi:g})")
    pg = math.exp(brentq(dg, math.log(flat.p_sat), math.log(p_hi), xtol=1e-15, rtol=1e-15))
    return DropCoexistence(_gas_density(pg, T, rho_1, a, b, k, theta),
                           _liquid_density(pg + jump, T, rho_2, a, b, k, theta), pg)


def coexistence_curve(Ts, a=A, b=B, k=K):
    """Coexistence(rho_gas, rho_liquid, p_sat) with one array entry per temperature in Ts."""
    rows = np.array([coexistence(T, a, b, k) for T in np.atleast_1d(Ts)])
    return Coexistence(rows[:, 0], rows[:, 1], rows[:, 2])


# --- surface tension ---------------------------------------------------------------------------

def gamma_laplace(p_liquid, p_gas, R, dim=2):
    """Laplace relation, p_l - p_g = (d - 1) gamma / R: Eq. (16), gamma = (p_l - p_g) R, in 2d;
    gamma = (p_l - p_g) R / 2 for a sphere."""
    return (p_liquid - p_gas) * R / (dim - 1)


def rayleigh_factor(dim=2, l=2):
    """omega^2 rho R^3 / gamma of the mode l of an inviscid drop: l (l^2 - 1) in 2d (Eq. 19 has
    6 for l = 2), l (l - 1) (l + 2) in 3d (Rayleigh; 8 for l = 2)."""
    return l * (l * l - 1) if dim == 2 else l * (l - 1) * (l + 2)


def inertial_density(rho, rho_outer=0.0, dim=2, l=2):
    """The density that carries the inertia of the mode l of a drop of density rho in an
    inviscid fluid of density rho_outer (Lamb, Hydrodynamics, Sec. 275, and its 2d analogue).
    The potential flows r^l cos(l phi) inside and r^-l outside (2d), r^l Y_l and r^-(l+1) Y_l
    (3d), have the kinetic energies rho/l, and rho_outer/l (2d) or rho_outer/(l+1) (3d), times
    the same R^d (da/dt)^2 / 2 for a surface amplitude a; the surface energy does not
    depend on rho_outer.  So rho + rho_outer in 2d, rho + l rho_outer/(l+1) in 3d."""
    return rho + rho_outer * (1.0 if dim == 2 else l / (l + 1.0))


def rayleigh_period(R, rho, gamma, dim=2, rho_outer=0.0):
    """Rayleigh's period of the l = 2 shape oscillation, tau = 2 pi sqrt(R^3 rho / (f gamma)),
    f = 6 in 2d (Eq. 19), 8 in 3d; in a vapour of density rho_outer, rho -> inertial_density."""
    rho_eff = inertial_density(rho, rho_outer, dim)
    return 2.0 * np.pi * np.sqrt(R ** 3 * rho_eff / (rayleigh_factor(dim) * gamma))


def gamma_tau(tau, R, rho, dim=2, rho_outer=0.0, t_d=np.inf):
    """Surface tension from the l = 2 period, rayleigh_period inverted:
    gamma = 4 pi^2 R^3 rho / (f tau^2) (rho -> inertial_density in a vapour of rho_outer).
    With a decay time t_d of the amplitude, the undamped frequency of a damped oscillator,
    omega_0^2 = (2 pi / tau)^2 + 1 / t_d^2, stands for 2 pi / tau: a friction on the mode
    proportional to its velocity, whatever its origin (gamma_tau_viscous: that of a viscous
    drop, which shifts the frequency more)."""
    rho_eff = inertial_density(rho, rho_outer, dim)
    omega0_sq = (2.0 * np.pi / tau) ** 2 + 1.0 / t_d ** 2
    return omega0_sq * R ** 3 * rho_eff / rayleigh_factor(dim)


def _viscous_mode_matrix(s, nu, R, dim, l, rho_ratio):
    """The linear modes of a viscous drop (radius R, kinematic viscosity nu) in an inviscid
    fluid of rho_ratio times its density, time dependence exp(s t): u = grad phi (phi ~ r^l) plus
    a vortical flow with the radial function f = I_l(qr) (2d) or i_l(qr) (3d), q^2 = s/nu.  Rows:
    the tangential stress and the normal stress at r = R; columns: the potential and the vortical
    amplitudes.  The normal-stress row is P + omega_0^2 Q, omega_0 Rayleigh's frequency in vacuum
    (rayleigh_factor gamma / (rho R^3)).  Derivation and checks: doc/notes/oscillation.md."""
    from scipy.special import ive
    x = np.sqrt(complex(s) / nu) * R
    order = l + 0.5 * (dim - 2)                      # i_l(x) = sqrt(pi / 2x) I_(l+1/2)(x)
    g = ive(order - 1.0, x) / ive(order, x) - (l + dim - 2) / x     # f'(x) / f(x)
    n_out = l if dim == 2 else l + 1                 # the outer potential goes as r^-n_out
    TA = 2.0 * l * (l - 1) * R ** l                  # u_r = (l A r^(l-1) + l B f / r) Y
    if dim == 2:
        TB = (x * x + 2.0 * l * l) - 2.0 * x * g
    else:                                            # the poloidal field, B scaled by 1/(l + 1)
        TB = l / (l + 1.0) * ((x * x + 2.0 * (l * l + l - 1)) - 2.0 * x * g)
    UA, UB = l * R ** (l - 1), l / R                 # u_r(R), B per unit f(x)
    dUA, dUB = l * (l - 1) * R ** (l - 2), l * (x * g - 1.0) / R ** 2
    PA = s * s * R ** l + 2.0 * nu * s * dUA + rho_ratio * s * s * R * UA / n_out
    PB = 2.0 * nu * s * dUB + rho_ratio * s * s * R * UB / n_out
    QA, QB = R * UA / l, R * UB / l
    return TA, TB, PA, PB, QA, QB


def _viscous_omega0_sq(s, nu, R, dim, l, rho_ratio):
    """omega_0^2 for which exp(s t) is a mode: the determinant is linear in omega_0^2"""
    TA, TB, PA, PB, QA, QB = _viscous_mode_matrix(s, nu, R, dim, l, rho_ratio)
    return -(TA * PB - TB * PA) / (TA * QB - TB * QA)


def viscous_mode(R, rho, gamma, nu, dim=2, rho_outer=0.0, l=2):
    """The complex rate s = -1/t_d + i 2 pi / tau of the oscillating mode l (the root nearest
    Lamb's) of a viscous drop (Lamb, Sec. 355; Chandrasekhar, Hydrodynamic and Hydromagnetic Stability,
    Sec. 98) in an inviscid fluid of density rho_outer.  Tends to Rayleigh's (with
    inertial_density) as nu -> 0, with the damping rate (l - 1)(2l + 1) nu / R^2 (3d) or
    2 l (l - 1) nu / R^2 (2d) over rho_eff / rho."""
    from scipy.optimize import fsolve
    w0sq = rayleigh_factor(dim, l) * gamma / (rho * R ** 3)
    ratio = rho_outer / rho
    lamb = ((l - 1) * (2 * l + 1) if dim == 3 else 2 * l * (l - 1)) * nu / R ** 2

    def residual(v):
        r = _viscous_omega0_sq(complex(v[0], v[1]), nu, R, dim, l, ratio) / w0sq - 1.0
        return [r.real, r.imag]
    rho_eff = inertial_density(rho, rho_outer, dim, l) / rho
    v, _, ok, msg = fsolve(residual, [-lamb / rho_eff, np.sqrt(w0sq / rho_eff)], xtol=1e-13, full_output=True)
    if ok != 1:
        raise ValueError(f"viscous_mode: no oscillating mode found ({msg})")
    return complex(v[0], v[1])


def gamma_tau_viscous(tau, t_d, R, rho, dim=2, rho_outer=0.0, l=2):
    """(gamma, nu) of the viscous drop whose mode l has the period tau and the amplitude decay
    time t_d: viscous_mode inverted.  For a given nu the mode equation fixes a complex
    omega_0^2; nu is where it is real (one root below the overdamped limit), and gamma follows from
    it.  Raises ValueError if no nu in 1e-8 ... 1e4 R^2 / tau fits."""
    s = complex(-1.0 / t_d, 2.0 * np.pi / tau)
    ratio = rho_outer / rho
    scale = R * R / tau

    def imag(ln_nu):
        w = _viscous_omega0_sq(s, scale * math.exp(ln_nu), R, dim, l, ratio)
        return w.imag / abs(w)
    grid = np.linspace(math.log(1e-8), math.log(1e4), 241)
    values = [imag(x) for x in grid]
    for lo, hi, f_lo, f_hi in zip(grid, grid[1:], values, values[1:]):
        if f_lo * f_hi < 0.0:
            ln_nu = brentq(imag, lo, hi, xtol=1e-14)
            if abs(imag(ln_nu)) > 1e-8:    # a sign change across a pole, not a root
                continue
            nu = scale * math.exp(ln_nu)
            w0sq = _viscous_omega0_sq(s, nu, R, dim, l, ratio).real
            return w0sq * rho * R ** 3 / rayleigh_factor(dim, l), nu
    raise ValueError(f"gamma_tau_viscous: no viscosity gives tau = {tau:g} and t_d = {t_d:g}")


def liquid_density(p, T, a=A, b=B, k=K):
    """The liquid-branch density at pressure p and temperature T < T_c (e.g. the Laplace-
    compressed liquid inside a drop, p = p_sat + (d - 1) gamma / R)."""
    return _liquid_density(p, T, spinodal(T, a, b, k)[1], a, b, k, 0.0)


def equimolar_radius(r, rho, rho_liquid=None, rho_gas=None, dim=2):
    """Equimolar radius of a radial density profile, first equality of Eq. (17):
    R^2 = 2/(rho_l - rho_g) * int_0^inf (rho(r) - rho_g) r dr; in 3d
    R^3 = 3/(rho_l - rho_g) * int_0^inf (rho(r) - rho_g) r^2 dr.

    r must be increasing and reach the vapour; rho_liquid and rho_gas default to rho[0] and
    rho[-1] (the paper's rho(0) and rho(inf)).  The trapezoid rule runs from r = 0: if r[0] > 0,
    the point r = 0 (where the integrand r (rho - rho_g) vanishes) is added, which makes the
    innermost interval exact for a flat core.  Beyond r[-1], rho = rho_gas is assumed."""
    r = np.asarray(r, float)
    rho = np.asarray(rho, float)
    if r.ndim != 1 or r.shape != rho.shape or r.size < 2:
        raise ValueError("r and rho must be 1d arrays of the same length >= 2")
    if np.any(np.diff(r) <= 0) or r[0] < 0:
        raise ValueError("r must be non-negative and strictly increasing")
    rho_l = rho[0] if rho_liquid is None else rho_liquid
    rho_g = rho[-1] if rho_gas is None else rho_gas
    integrand = (rho - rho_g) * (r if dim == 2 else r * r)
    if r[0] > 0:
        r = np.concatenate(([0.0], r))
        integrand = np.concatenate(([0.0], integrand))
    integral = np.sum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(r))
    power = dim * integral / (rho_l - rho_g)
    return float(np.sqrt(power) if dim == 2 else np.cbrt(power))
