"""Mean-field theory of a SPAM wall (pair_coeff F W wall): the fluid next to a planar wall, its
wall tensions, and Young's contact angle.  The derivation is in doc/theory.md ("Walls"); this
docstring is the summary.

The wall fills y < 0 (its surface at y = 0; thickness D, infinite by default) with the mass
density rho_w; the fluid has the density rho(y) at y > 0 and none inside the wall.  A fluid atom
carries the SPH density rhobar = W_h * (rho + rho_w), and the pair style's forces (the fluid
pairs, the wall's mirror pressure -2 m_f m_w psi'(rho_f) grad w_h and its cohesion
2 a_fw m_f m_w grad w_H) give the static force per mass

    f(y) = -d/dy [ psi(rhobar) + W_h * (rho psi'(rhobar)) - 2a W_H * rho - 2 a_fw W_H * rho_w ]
           - psi'(rhobar) d(W_h * rho_w)/dy.

The mirror's last term is not the gradient of a functional of rho (doc/notes/walls.md), so
equilibrium is the force balance f = 0 where rho > 0, which integrates to

    E(y) + U(y) = mu,   E the bracket,   U(y) = int_y^inf psi'(rhobar) |d(W_h * rho_w)/dy'| dy',

with mu = mu_coex (the fluid far from the wall is the coexisting liquid or vapour).  The wall's
forces on the fluid are normal to it, so the tangential momentum balance of the fluid around a
contact line involves the fluid's own stress only, and Young's equation holds with the
mechanical wall tensions

    gamma_sx = int_0^inf (p_coex - p_T(y)) dy,   cos(theta) = (gamma_sv - gamma_sl) / gamma_lv,

p_T the tangential pressure of the fluid-fluid pair forces (Irving-Kirkwood), whose integral is
int p_T dy = int rho psi'(rhobar) (W_h * rho) dy - a int rho (W_H * rho) dy (the planar
projection of r_x^2/r (-w') is W itself).  For the free interface the same expression gives the
variational gamma of theory.planar_interface (test_wall_theory.py checks it).

Numerics: rho is piecewise linear on the nodes y_j = j dy of [0, L] (the fluid beyond L is the
mirror image of the box's end, bulk to round-off), the convolutions are integrals of the kernels
against those hat functions (Gauss-Legendre per cell, exact to ~1e-12 when h and H are
multiples of dy).  ln rho is expanded, as in theory.planar_interface, in cosine modes with
k h < kh_band and damped above kh_c (Lucy's kernel is not positive definite), here on [-h, L]
so that the slope of ln rho at the wall is free; the Galerkin equations are solved by Newton's
method with the exact Jacobian.

Public: wall_interface (a WallInterface), young_angle (a YoungAngle), laplace_dmu,
tangential_pressure.
"""
import functools
import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import theory, vdw

_GL8_X, _GL8_W = np.polynomial.legendre.leggauss(8)

PHASES = ("liquid", "vapour")


@dataclass
class WallInterface:
    """The fluid against a planar wall (surface at y = 0, fluid at y > 0).

    rho: the continuum fluid density on the nodes y; rhobar = W_h * (rho + rho_w): the SPH
    density a fluid atom carries there (what compute spam/atom reports); rho_wall_bar = W_h *
    rho_w; U: the mirror's field (module docstring).  p_T: the tangential pressure assigned to
    the nodes (its integral is exact, its distribution a choice).  gamma: the wall tension
    int (p_bulk - p_T) dy; adsorption: int (rho - rho_bulk) dy; rho_bulk, p_bulk: the fluid far
    from the wall (the phase at the chemical potential mu, mu_coex + dmu), rhobar_far: rhobar at
    the box's end (equals rho_bulk when the box is large enough)."""
    T: float
    phase: str
    rho_w: float
    a_fw: float
    D: float
    h: float
    H: float
    dim: int
    a: float
    b: float
    k: float
    kernel: str
    y: np.ndarray
    rho: np.ndarray
    rhobar: np.ndarray
    rho_wall_bar: np.ndarray
    U: np.ndarray
    p_T: np.ndarray
    gamma: float
    adsorption: float
    rho_bulk: float
    rhobar_far: float
    p_bulk: float
    mu: float
    mu_coex: float
    iterations: int
    residual: float
    filter_energy: float


YoungAngle = namedtuple("YoungAngle", "theta cos_theta gamma_sv gamma_sl gamma_lv vapour liquid")
YoungAngle.__doc__ = """Young's angle from the mechanical wall tensions: theta in degrees (0 or
180 where |cos_theta| > 1: complete wetting or drying), the tensions, and the two
WallInterface solutions (vapour is None for an empty vapour side, gamma_sv = 0)."""


def _cell_quadrature(y):
    """Gauss-Legendre points u (cells x 8) of the cells [y_j, y_j+1] and the weights with which
    a point's value enters the left and right hat functions."""
    dy = y[1] - y[0]
    s = 0.5 * (_GL8_X + 1.0)
    u = y[:-1, None] + dy * s[None, :]
    wq = 0.5 * dy * _GL8_W
    return u, wq * (1.0 - s), wq * s


@functools.lru_cache(maxsize=8)
def _cached_convolution_matrix(n, dy, R, dim, kernel):
    m = _convolution_matrix(dy * np.arange(n + 1), R, dim, kernel)
    m.flags.writeable = False
    return m


def _convolution_matrix(y, R, dim, kernel):
    """C with (C f)_i = int_0^inf W_R(y_i - y') f(y') dy' for f piecewise linear on the nodes
    y and mirrored about the last node (f(2L - y) = f(y)), zero below y = 0."""
    L = y[-1]
    u, wl, wr = _cell_quadrature(y)
    C = np.zeros((y.size, y.size))
    for i, yi in enumerate(y):
        Wu = theory.planar_kernel(yi - u, R, dim, kernel) \
            + theory.planar_kernel(2.0 * L - u - yi, R, dim, kernel)
        C[i, :-1] += Wu @ wl
        C[i, 1:] += Wu @ wr
    return C


def _tail(y, R, dim, kernel):
    """S(y) = int_y^inf W_R(t) dt for y >= 0 (1/2 at 0, 0 beyond R): the fraction of a kernel
    at height y that lies below a plane at 0, hence W_R * (a unit half-space)."""
    y = np.asarray(y, float)
    out = np.zeros(y.shape)
    inside = y < R
    lo = y[inside]
    # 4 panels of 8 points on (y, R): the kernels are smooth on each
    hp = (R - lo) / 8.0
    for p in range(4):
        t = (lo + 2.0 * p * hp)[:, None] + hp[:, None] * (_GL8_X + 1.0)
        out[inside] += (theory.planar_kernel(t, R, dim, kernel) * _GL8_W).sum(axis=1) * hp
    return out


def _wall_fields(y, rho_w, D, h, H, dim, kernel):
    """W_h * rho_w and W_H * rho_w at the nodes."""
    def slab(R):
        s = _tail(y, R, dim, kernel)
        return s if D is None else s - _tail(y + D, R, dim, kernel)
    return rho_w * slab(h), rho_w * slab(H)


def tangential_pressure(rho, rhobar, rho_h, rho_H, T, a=theory.A, b=theory.B, k=theory.K):
    """p_T(y) = rho psi'(rhobar) rho_h - a rho rho_H, rho_h = W_h * rho and rho_H = W_H * rho
    (the fluid's own, without a wall's), rhobar the SPH density (with a wall's mass): the
    tangential pressure of the fluid-fluid pair forces in the mean field, assigned to the
    point of one atom of each pair.  Its integral over y is exact (module docstring), its
    distribution is not the Irving-Kirkwood one."""
    return rho * theory._dpsi(rhobar, T, b, k) * rho_h - a * rho * rho_H


def _trapezoid_weights(n, dy):
    w = np.full(n, dy)
    w[0] = w[-1] = 0.5 * dy
    return w


def _integral_from_wall(f, dy):
    """int_0^L f dy of a grid function that starts with a finite slope at the wall (y = 0) and
    ends flat (the box's mirror): the trapezoid rule with the Euler-Maclaurin end correction
    dy^2/12 f'(0), f'(0) from a one-sided second-order difference."""
    slope0 = (-3.0 * f[0] + 4.0 * f[1] - f[2]) / (2.0 * dy)
    return float(np.sum(_trapezoid_weights(f.size, dy) * f)) + dy * dy / 12.0 * slope0


def _mirror_field_matrix(y, rho_w, D, h, dim, kernel):
    """M with (M f)_i = int_{y_i}^inf f(y) |d(W_h * rho_w)/dy| dy for f piecewise linear on
    the nodes: the mirror's field U = M psi'(rhobar).  |d(W_h * rho_w)/dy| = rho_w (W_h(y) -
    W_h(y + D)) is integrated exactly against the hat functions (Gauss-Legendre per cell)."""
    u, wl, wr = _cell_quadrature(y)
    g = theory.planar_kernel(u, h, dim, kernel)
    if D is not None:
        g = g - theory.planar_kernel(u + D, h, dim, kernel)
    left, right = rho_w * (g * wl).sum(axis=1), rho_w * (g * wr).sum(axis=1)
    M = np.zeros((y.size, y.size))
    for i in range(y.size - 1):
        M[i, i:-1] += left[i:]
        M[i, i + 1:] += right[i:]
    return M


def _solve(T, phase, rho_w, a_fw, D, h, H, dim, a, b, k, kernel, dy, L, kh_c, kh_band, tol,
           max_iter, guess=None, dmu=0.0):
    co = vdw.coexistence(T, a, b, k)
    mu_coex = float(vdw.chemical_potential(co.rho_liquid, T, a, b, k))
    mu = mu_coex + dmu
    rho_bulk = theory._density_at_mu(mu, T, 1 if phase == "liquid" else 0, a, b, k)
    p_bulk = float(vdw.pressure(rho_bulk, T, a, b, k))
    psi = lambda r: theory._psi(r, T, b, k)         # noqa: E731
    dpsi = lambda r: theory._dpsi(r, T, b, k)       # noqa: E731
    d2psi = lambda r: theory._d2psi(r, T, b, k)     # noqa: E731

    n = int(math.ceil(L / dy))
    y = dy * np.arange(n + 1)
    Ch = _cached_convolution_matrix(n, dy, h, dim, kernel)
    CH = _cached_convolution_matrix(n, dy, H, dim, kernel)
    rbw, rHw = _wall_fields(y, rho_w, D, h, H, dim, kernel)
    w = _trapezoid_weights(y.size, dy)
    M = _mirror_field_matrix(y, rho_w, D, h, dim, kernel)

    # ln rho in cos(k_m (y + h)) on [-h, L]: the slope at the wall is free
    Ltot = y[-1] + h
    km = math.pi * np.arange(int(kh_band / h * Ltot / math.pi) + 1) / Ltot
    km = km[km * h < kh_band]
    Phi = np.cos(np.outer(y + h, km))
    stiff = k * T * co.rho_liquid * 0.5 * Ltot * (km * h / kh_c) ** 12
    stiff[0] = 0.0

    def fields(x):
        rho = np.exp(Phi @ x)
        rb = Ch @ rho + rbw
        return rho, rb

    def residual(rho, rb):
        d1 = dpsi(rb)
        E = psi(rb) + Ch @ (rho * d1) - 2.0 * a * (CH @ rho) - 2.0 * a_fw * rHw
        U = M @ d1
        return E + U - mu, U

    def galerkin(x):
        rho, rb = fields(x)
        e, _ = residual(rho, rb)
        return Phi.T @ (w * rho * e) + stiff * x

    def jacobian(x):
        rho, rb = fields(x)
        e, _ = residual(rho, rb)
        d1, d2 = dpsi(rb), d2psi(rb)
        B = rho[:, None] * Phi
        CB = Ch @ B
        dE = d1[:, None] * CB + Ch @ (d1[:, None] * B + (rho * d2)[:, None] * CB) \
            - 2.0 * a * (CH @ B) + M @ (d2[:, None] * CB)
        return Phi.T @ ((w * rho)[:, None] * dE + (w * rho * e)[:, None] * Phi) + np.diag(stiff)

    def admissible(x):
        with np.errstate(over="ignore", invalid="ignore"):
            rb = fields(x)[1]
            return bool(np.all(np.isfinite(rb)) and np.all(rb > 0.0) and np.all(rb < 1.0 / b))

    def fitted(rho):
        return np.linalg.lstsq(Phi, np.log(rho), rcond=None)[0]

    if guess is None:
        x = np.zeros(km.size)
        x[0] = math.log(rho_bulk)
        if not admissible(x):
            # a wall denser than the liquid: its mass and the bulk's would exceed 1/b at the
            # wall, so start from a fluid that fades out towards the wall over h
            x = fitted(rho_bulk * (1e-3 + (1.0 - 1e-3) * (1.0 - 2.0 * _tail(y, h, dim, kernel))))
    else:
        x = fitted(guess(y))
    g = galerkin(x)
    scale = float(np.sum(w)) * rho_bulk
    res = float(np.max(np.abs(g))) / scale
    it = 0
    while res > tol and it < max_iter:
        d = -np.linalg.solve(jacobian(x), g)
        step, lam = None, 1.0
        while step is None and lam > 1e-10:      # halve until admissible and |g| falls
            xn = x + lam * d
            if admissible(xn):
                gn = galerkin(xn)
                if np.linalg.norm(gn) < (1.0 - 1e-4 * lam) * np.linalg.norm(g) or lam < 1e-6:
                    step = xn, gn
            lam *= 0.5
        if step is None:
            break
        x, g = step
        res = float(np.max(np.abs(g))) / scale
        it += 1
    rho, rb = fields(x)
    _, U = residual(rho, rb)
    p_T = tangential_pressure(rho, rb, Ch @ rho, CH @ rho, T, a, b, k)
    return WallInterface(
        T=T, phase=phase, rho_w=rho_w, a_fw=a_fw, D=D, h=h, H=H, dim=dim, a=a, b=b, k=k,
        kernel=kernel, y=y, rho=rho, rhobar=rb, rho_wall_bar=rbw, U=U, p_T=p_T,
        gamma=_integral_from_wall(p_bulk - p_T, dy),
        adsorption=_integral_from_wall(rho - rho_bulk, dy), rho_bulk=rho_bulk,
        rhobar_far=float(rb[-1]), p_bulk=p_bulk, mu=mu, mu_coex=mu_coex, iterations=it,
        residual=res,
        filter_energy=0.5 * float(np.sum(stiff * x * x)))


def wall_interface(T, rho_w, a_fw, phase="liquid", D=None, h=5.0, H=None, dim=2, a=theory.A,
                   b=theory.B, k=theory.K, kernel="lucy", dy=None, L=None, kh_c=theory.KH_C,
                   kh_band=None, tol=1e-12, max_iter=60, guess=None, dmu=0.0):
    """Solve the fluid against a planar SPAM wall at temperature T (module docstring).

    rho_w: the wall's mass density (m_w times its number density); a_fw: the fluid-wall
    cohesion (pair_coeff F W wall a); phase: the coexisting "liquid" or "vapour" far from the
    wall; D: the wall's thickness (None: thicker than H, which is the same).  dy defaults to
    h/16, L (the box, from the wall's surface) to theory's planar box half-width.  guess: a
    function of y for the initial rho (the bulk by default; should Newton's method fail from
    the bulk, the profile is continued from a quarter weaker wall).  dmu: the fluid's chemical
    potential above coexistence (the bulk far from the wall is then the liquid or the vapour at
    mu_coex + dmu).  Raises RuntimeError if Newton's method does not converge."""
    H = 2.0 * h if H is None else float(H)
    if phase not in PHASES:
        raise ValueError(f"phase must be one of {PHASES}, got {phase!r}")
    if not rho_w >= 0.0:
        raise ValueError(f"rho_w must be >= 0, got {rho_w}")
    if D is not None and not D > 0.0:
        raise ValueError(f"D must be > 0 or None, got {D}")
    theory._check_dim(dim)
    kn = theory._kernel(kernel)
    Tc = theory._check_T(T, a, b, k)
    dy = h / 16.0 if dy is None else float(dy)
    L = theory._default_L(T, Tc, H) if L is None else float(L)
    kh_band = kn.band[dim] if kh_band is None else float(kh_band)
    def solve(a_k, start):
        return _solve(T, phase, float(rho_w), a_k, D, h, H, dim, a, b, k, kernel, dy, L, kh_c,
                      kh_band, tol, max_iter, start, float(dmu))

    s = solve(float(a_fw), guess)
    if not s.residual <= tol and guess is None:
        # continue from a quarter weaker wall in steps <= a/20, each from the last profile (a
        # strongly attracting wall's adsorbed film is far from the bulk that Newton starts from)
        ladder = np.linspace(0.75 * a_fw, a_fw,
                             max(2, int(math.ceil(0.25 * abs(a_fw) / (0.05 * a))) + 1))
        s = solve(float(ladder[0]), None)
        for a_k in ladder[1:]:
            if not s.residual <= tol:
                break
            s = solve(float(a_k), lambda y, prev=s: np.interp(y, prev.y, prev.rho))
    if not s.residual <= tol:
        raise RuntimeError(f"wall_interface: no convergence at T = {T}, rho_w = {rho_w}, "
                           f"a_fw = {a_fw}, {phase} (residual {s.residual:.1e})")
    return s


def laplace_dmu(T, R, gamma_lv, vapour="coexistence", a=theory.A, b=theory.B, k=theory.K, dim=2):
    """The chemical potential above coexistence, mu - mu_coex, of a drop of radius R (a disc in
    2d, a sphere in 3d): p_l(mu) - p_v(mu) = (dim - 1) gamma_lv / R, p_v the vapour's pressure
    at mu ("coexistence") or 0 ("empty": no vapour)."""
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim}")
    jump = (dim - 1) * gamma_lv / R
    co = vdw.coexistence(T, a, b, k)
    mu_coex = float(vdw.chemical_potential(co.rho_liquid, T, a, b, k))

    def excess(dmu):
        pl = vdw.pressure(theory._density_at_mu(mu_coex + dmu, T, 1, a, b, k), T, a, b, k)
        pv = 0.0 if vapour == "empty" else \
            vdw.pressure(theory._density_at_mu(mu_coex + dmu, T, 0, a, b, k), T, a, b, k)
        return float(pl - pv) - jump
    # to first order dmu = (jump - p_v)/(rho_l - rho_v); bracket it generously (near T_c the
    # bracket may leave the spinodals, and _density_at_mu raises)
    first = jump / (co.rho_liquid - co.rho_gas)
    lo = 0.0 if vapour == "coexistence" else -2.0 * co.p_sat / co.rho_liquid
    return brentq(excess, lo, 2.0 * first, xtol=1e-15)


def young_angle(T, rho_w, a_fw, vapour="coexistence", R=None, **kw):
    """Young's contact angle of the fluid on a SPAM wall from the mechanical wall tensions
    (module docstring); keywords as wall_interface (h, H, dim, a, b, k, kernel, D, ...).
    vapour="coexistence" solves the vapour against the wall; "empty" takes gamma_sv = 0, a
    vapour side without fluid (a drop in an empty box, whose vapour is not represented).
    gamma_lv is theory.planar_interface's at the same T, h, H, dim, kernel.

    R=None: the macroscopic angle, both phases at coexistence.  R: the angle of a drop of radius
    R (a circle in 2d, a spherical cap in 3d) where it meets the wall's surface; the liquid and
    the vapour are then at the chemical potential of the drop's Laplace pressure (laplace_dmu),
    and the angle is gamma_lv cos(theta) = gamma_sv(mu) - gamma_sl(mu), the tensions taken from
    the surface y = 0 against each phase's own pressure.  In 2d the tangential balance around
    the contact point makes that exact (doc/theory.md, "Walls").  In 3d it is the modified
    Young equation without the contact line's tension (the -kappa/r_base that a finite 3d drop
    also feels, which this theory does not give)."""
    if vapour not in ("coexistence", "empty"):
        raise ValueError(f"vapour must be 'coexistence' or 'empty', got {vapour!r}")
    planar = {key: kw[key] for key in ("h", "H", "dim", "a", "b", "k", "kernel", "kh_c", "kh_band")
              if key in kw}
    g_lv = theory.planar_interface(T, **planar).gamma
    dmu = 0.0
    if R is not None:
        if not R > 0.0:
            raise ValueError(f"R must be > 0, got {R}")
        dmu = laplace_dmu(T, R, g_lv, vapour, *(kw.get(key, d) for key, d in
                                                (("a", theory.A), ("b", theory.B),
                                                 ("k", theory.K))), dim=kw.get("dim", 2))
    liq = wall_interface(T, rho_w, a_fw, "liquid", dmu=dmu, **kw)
    vap = wall_interface(T, rho_w, a_fw, "vapour", dmu=dmu, **kw) \
        if vapour == "coexistence" else None
    g_sv = vap.gamma if vap is not None else 0.0
    c = (g_sv - liq.gamma) / g_lv
    theta = 0.0 if c >= 1.0 else 180.0 if c <= -1.0 else math.degrees(math.acos(c))
    return YoungAngle(theta, c, g_sv, liq.gamma, g_lv, vap, liq)
