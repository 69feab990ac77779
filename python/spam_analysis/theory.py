"""Mean-field density functional of the SPAM van der Waals model: planar interface, surface
tension, Tolman length.  The derivation, the numerical method and the tables are in
doc/theory.md; this docstring is the summary.

Model (per unit mass, reduced units, d = 2 or 3): particle i carries rho_i = sum_j m_j w_h(r_ij)
(kernel w of range h, the same function for the range H; kernel="lucy", the paper's, by
default, or the pair style's "wendland/c2" and "wendland/c4": KERNELS, smoothing_kernel), the
short-range pressure p_h = rho kT/(1 - b rho), and the cohesion is
the pair potential -2a sum_{i<j} m_i m_j w_H(r_ij) (range H), whose force is the pair style's
2a m_i m_j grad w_H and whose share per particle is -a rho^H_i (doc/pair_spam_vdw.rst).  At
uniform T a static state (v = 0) is in force balance iff it is stationary for

    F = sum_i m_i psi(rho_i) - a sum_{i,j} m_i m_j w_H(r_ij),   psi(rho) = -kT ln(1/rho - b),

because -grad_i sum_k m_k psi(rho_k) is exactly the SPH pressure force with p = rho^2 psi'.
The continuum (mean-field) limit, rho(r) smooth and no correlations, is

    F[rho] = int rho psi(rhobar) dr - a int int rho(r) rho(r') w_H(|r - r'|) dr dr',
    rhobar = w_h * rho,

with the Euler-Lagrange equation (mu: Lagrange multiplier of the mass)

    mu = psi(rhobar) + w_h * (rho psi'(rhobar)) - 2a w_H * rho.

Uniform: p = rho^2 d(F/N)/drho = rho kT/(1 - b rho) - a rho^2 and mu = vdw.chemical_potential,
so the planar interface connects vdw.coexistence's Maxwell densities.  (The cohesion carries a,
not a/2: with the pair potential -a w_H per pair the bulk would have -a rho^2/2.)

Thermal motion of the particles (theta = T_kin/m > 0, planar_interface(..., theta=)): their
ideal-gas pressure theta rho adds theta (ln rho - 1) to psi, so the bulk is vdw's fluid with
theta (vdw.coexistence(T, theta=theta)).  It is put on rhobar, like the rest of psi; that is
exact in the bulk and a choice inside the interface (doc/theory.md).

Planar interface, rho = rho(y): the kernels act through their planar projections W(y), and
gamma = int [omega(y) + p_coex] dy, omega = rho psi(rhobar) - a rho (W_H * rho) - mu_coex rho.

Short wavelengths.  Lucy's kernel is not positive definite in 2d or 3d: its Fourier transform
W-hat(k) is negative for 15.79 < kh < 16.65 (2d, the first of several bands; it also nearly
vanishes, 8.6e-4 of W-hat(0), at kh = 9.83) and for 9.56 < kh < 11.22 (3d).  There the
second variation of F about a uniform fluid, 2 psi' W-hat_h + rho psi'' W-hat_h^2 - 2a W-hat_H,
is ~0 or < 0: rho (not rhobar) is undetermined or unstable on the scale 0.4-0.65 h, where the
continuum picture of the particles fails anyway.  So ln rho is expanded in the cosine modes of
a reflecting box (half a period of a symmetric slab) with kh < 12 (2d) or 9 (3d), and modes
above kh_c = 8 are damped smoothly by F_filter = (kT rho_l/2) sum_k (kh/kh_c)^12 int phi_k^2
(phi = ln rho), the stiffness of an ideal-gas entropy at kh = kh_c.  The filter energy is
< 1e-5 gamma for T >= 0.8; gamma moves by <= 1.2e-4 (T >= 0.7) and 0.2 % (T = 0.5) between
kh_c = 6 and 8 (doc/theory.md).  Without it a sharp band edge makes cold profiles depend on the
box size, and without any band the cold profiles fill with density waves of wavelength
0.4-0.65 h.

The Wendland functions C2 and C4 are positive definite in 2d and 3d (W-hat > 0; Wendland 1995,
Dehnen & Aly 2012), so the second variation about the coexisting bulks is > 0 at all k and the
problem without band or filter is well posed (the unfiltered gamma converges with the band;
at T = 0.6 in 3d its minimiser empties a thin layer on the vapour side).  They keep kh < 12 in
3d too: W-hat(9/h) is still 5-10 % of W-hat(0) for them (0.6 % for Lucy), and a band edge there
rings through the box (bulk ends off by up to 1e-5, gamma by 4e-5).  The filter is the same;
it raises gamma by <= 7.3e-4 (T = 0.6) and 1.4e-5 (T = 0.8) above the unfiltered value, and
gamma moves by <= 1.9e-3 (T = 0.6) between kh_c = 6 and 8 (doc/theory.md, "Other kernels").

Public: KERNELS, smoothing_kernel, lucy_kernel, planar_kernel, kernel_transform, second_moment,
planar_interface, surface_tension, tolman_length, gamma_of_radius, laplace_gamma_of_radius,
square_gradient_tension, square_gradient_coefficient, spherical_drop, bulk_chemical_potential (the pressure of the
uniform limit is vdw.pressure).  Those that
depend on the kernel take kernel= (a name of KERNELS; "lucy" by default; unknown names raise
ValueError); tolman_length uses the interface's.
"""
import math
from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np
from scipy.fft import dct, idct, dst, idst
from scipy.optimize import brentq
from scipy.integrate import quad

from . import vdw

A, B, K = vdw.A, vdw.B, vdw.K
KH_C = 8.0                       # filter scale, k h


# --- kernels --------------------------------------------------------------------------------

# The pair style's kernels (keyword `kernel`, doc/pair_spam_vdw.rst), w = C_d f(q) for
# q = r/h < 1, support h, used for both ranges h and H.  One entry per kernel, the only copy of
# its formulas (doc/theory.md §3 derives them):
#   f        the polynomial, f(0) = 1
#   norm     {d: (n, m)}: C_d = n / (m pi h^d), so that int w d^d r = 1
#   planar   {2: W(t, s, lg, h), 3: W(t, h)}: the planar projection W(y) = int w d^{d-1} r_perp
#            for t = |y|/h <= 1, s = sqrt(1 - t^2), lg = ln((1 + s)/t) (0 at t = 0)
#   m2       {d: (n, m)}: second moment int y^2 W(y) dy = (1/d) int r^2 w d^d r = n h^2 / m
#   band     {d: kh}: the modes planar_interface keeps by default, k h < band (module docstring)
_Kernel = namedtuple("_Kernel", "f norm planar m2 band")
_KERNELS = {
    "lucy": _Kernel(                           # (1 + 3q)(1 - q)^3: the paper's Eq. (11)
        f=lambda q: (1.0 + 3.0 * q) * (1.0 - q) ** 3,
        norm={2: (5.0, 1.0), 3: (105.0, 16.0)},
        planar={
            2: lambda t, s, lg, h: (2.0 * s * (2.0 - 9.0 * t * t - 8.0 * t ** 4)
                                    + 30.0 * (t ** 4 * lg)) / (math.pi * h),
            3: lambda t, h: 21.0 / (16.0 * h) * (1.0 - t) ** 4 * (1.0 + t * (4.0 + 5.0 * t))},
        m2={2: (5.0, 56.0), 3: (1.0, 12.0)},
        band={2: 12.0, 3: 9.0}),              # below the first zero of W-hat (15.79, 9.56)
    "wendland/c2": _Kernel(                    # (1 - q)^4 (1 + 4q)
        f=lambda q: (1.0 - q) ** 4 * (1.0 + 4.0 * q),
        norm={2: (7.0, 1.0), 3: (21.0, 2.0)},
        planar={
            2: lambda t, s, lg, h: (7.0 / 6.0 * s * (4.0 - t * t * (28.0 + 81.0 * t * t))
                                    + 17.5 * (t ** 4 * (6.0 + t * t) * lg)) / (math.pi * h),
            3: lambda t, h: 1.5 / h * (1.0 - t) ** 5 * (1.0 + t * (5.0 + 8.0 * t))},
        m2={2: (5.0, 72.0), 3: (1.0, 15.0)},
        band={2: 12.0, 3: 12.0}),             # W-hat > 0 (positive definite)
    "wendland/c4": _Kernel(                    # (1 - q)^6 (1 + 6q + 35q^2/3)
        f=lambda q: (1.0 - q) ** 6 * (1.0 + q * (6.0 + 35.0 / 3.0 * q)),
        norm={2: (9.0, 1.0), 3: (495.0, 32.0)},
        planar={
            2: lambda t, s, lg, h: (
                s * (16.0 + t * t * (-136.0 + t * t * (690.0 + t * t * (2639.0 + 256.0 * t * t))))
                / 3.0 - 105.0 * (t ** 6 * (8.0 + 3.0 * t * t) * lg)) / (math.pi * h),
            3: lambda t, h: 55.0 / (32.0 * h) * (1.0 - t) ** 7
            * (1.0 + t * (7.0 + t * (19.0 + 21.0 * t)))},
        m2={2: (7.0, 132.0), 3: (2.0, 39.0)},
        band={2: 12.0, 3: 12.0}),
}
KERNELS = tuple(_KERNELS)        # the valid names of kernel=
KH_BAND = _KERNELS["lucy"].band  # modes kept by default for Lucy's kernel, k h


def _kernel(kernel):
    try:
        return _KERNELS[kernel]
    except (KeyError, TypeError):
        raise ValueError(f"unknown kernel {kernel!r}: valid are {', '.join(KERNELS)}") from None


def _check_dim(dim):
    if dim not in (2, 3):
        raise ValueError("dim must be 2 or 3")


def smoothing_kernel(r, h, dim=2, kernel="lucy"):
    """The kernel w(r) of range h normalised in `dim` dimensions (as src/SPAM/spam_kernel.h):
    w = C f(q) for q = r/h < 1, 0 beyond.

        lucy:        f = (1 + 3q)(1 - q)^3               C = 5/(pi h^2), 105/(16 pi h^3)
        wendland/c2: f = (1 - q)^4 (1 + 4q)              C = 7/(pi h^2), 21/(2 pi h^3)
        wendland/c4: f = (1 - q)^6 (1 + 6q + 35q^2/3)    C = 9/(pi h^2), 495/(32 pi h^3)

    (2d, 3d.)  Lucy's is the paper's Eq. (11) in 2d."""
    kn = _kernel(kernel)
    _check_dim(dim)
    n, m = kn.norm[dim]
    q = np.abs(np.asarray(r, float)) / h
    return np.where(q < 1.0, n / (m * math.pi * h ** dim) * kn.f(q), 0.0)


def lucy_kernel(r, h, dim=2):
    """Lucy's kernel normalised in `dim` dimensions: smoothing_kernel(r, h, dim, "lucy")."""
    return smoothing_kernel(r, h, dim, "lucy")


def planar_kernel(y, h, dim=2, kernel="lucy"):
    """Planar projection W(y) = int w(|r|) over the directions transverse to y; t = |y|/h < 1,
    s = sqrt(1 - t^2), L = ln((1 + s)/t):

        lucy        2d: W = [2 s (2 - 9t^2 - 8t^4) + 30 t^4 L] / (pi h)
                    3d: W = 2 pi int_|y|^h w(r) r dr = 21/(16 h) (1 - t)^4 (1 + 4t + 5t^2)
        wendland/c2 2d: W = [(7/6) s (4 - 28t^2 - 81t^4) + (35/2) t^4 (6 + t^2) L] / (pi h)
                    3d: W = 3/(2 h) (1 - t)^5 (1 + 5t + 8t^2)
        wendland/c4 2d: W = [(s/3)(16 - 136t^2 + 690t^4 + 2639t^6 + 256t^8)
                             - 105 t^6 (8 + 3t^2) L] / (pi h)
                    3d: W = 55/(32 h) (1 - t)^7 (1 + 7t + 19t^2 + 21t^3)

    All integrate to one over y; W(0) h = 4/pi, 14/(3 pi), 16/(3 pi) (2d) and 21/16, 3/2, 55/32
    (3d).  (The 2d forms: the odd powers of q leave the logarithm; doc/theory.md §3.)"""
    kn = _kernel(kernel)
    _check_dim(dim)
    t = np.minimum(np.abs(np.asarray(y, float)) / h, 1.0)
    if dim == 3:
        return kn.planar[3](t, h)
    s = np.sqrt(1.0 - t * t)
    tpos = np.where(t > 0.0, t, 1.0)
    lg = np.where(t > 0.0, np.log((1.0 + s) / tpos), 0.0)
    return kn.planar[2](t, s, lg, h)


def second_moment(h, dim=2, kernel="lucy"):
    """int y^2 W(y) dy = (1/d) int r^2 w d^d r: 5 h^2/56, 5 h^2/72, 7 h^2/132 (2d) and h^2/12,
    h^2/15, 2 h^2/39 (3d) for lucy, wendland/c2, wendland/c4."""
    kn = _kernel(kernel)
    _check_dim(dim)
    n, m = kn.m2[dim]
    return n * h * h / m


_GL_X, _GL_W = np.polynomial.legendre.leggauss(20)


def _half_line_nodes(h, panels=64):
    """Gauss-Legendre nodes and weights on (0, h), `panels` equal panels of 20 points."""
    e = np.linspace(0.0, h, panels + 1)
    half = 0.5 * (e[1:] - e[:-1])[:, None]
    mid = 0.5 * (e[1:] + e[:-1])[:, None]
    return (half * _GL_X + mid).ravel(), (half * _GL_W).ravel()


def kernel_transform(k, h, dim=2, derivative=False, kernel="lucy"):
    """W-hat(k) = int W(y) cos(k y) dy (= the d-dimensional Fourier transform of w at |k|),
    by Gauss-Legendre quadrature of planar_kernel (error ~1e-14).  With derivative=True,
    dW-hat/dk = -int y W(y) sin(k y) dy (used by tolman_length)."""
    y, wq = _half_line_nodes(h)
    wy = 2.0 * planar_kernel(y, h, dim, kernel) * wq
    if derivative:
        wy = -wy * y
    k = np.asarray(k, float)
    flat = k.ravel()
    out = np.empty(flat.shape)
    for i in range(0, flat.size, 256):
        arg = np.outer(flat[i:i + 256], y)
        out[i:i + 256] = (np.sin(arg) if derivative else np.cos(arg)) @ wy
    return out.reshape(k.shape)


# --- bulk -----------------------------------------------------------------------------------

def _psi(rho, T, b, k, theta=0.0):
    """psi(rho) = kT(1 - ln T) - kT ln(1/rho - b) (+ theta (ln rho - 1)): vdw.helmholtz without
    the cohesion.  The T-only constant makes mu equal vdw.chemical_potential, not only up to a
    constant."""
    return vdw.helmholtz(rho, T, 0.0, b, k, theta)


def _dpsi(rho, T, b, k, theta=0.0):
    return k * T / (rho * (1.0 - b * rho)) + theta / rho


def _d2psi(rho, T, b, k, theta=0.0):
    return -k * T * (1.0 - 2.0 * b * rho) / (rho * rho * (1.0 - b * rho) ** 2) - theta / (rho * rho)


def bulk_chemical_potential(rho, T, a=A, b=B, k=K, theta=0.0):
    """Uniform limit of the Euler-Lagrange equation: mu = psi + rho psi' - 2 a rho
    (= vdw.chemical_potential to round-off; the parameters are vdw's, k as there)."""
    rho = np.asarray(rho, float)
    return _psi(rho, T, b, k, theta) + rho * _dpsi(rho, T, b, k, theta) - 2.0 * a * rho


def _density_at_mu(mu, T, branch, a, b, k):
    """Bulk density on the gas (branch 0) or liquid (1) branch with chemical potential mu."""
    r1, r2 = vdw.spinodal(T, a, b, k)
    f = lambda r: float(bulk_chemical_potential(r, T, a, b, k)) - mu
    if branch == 0:
        return brentq(f, 1e-300, r1, xtol=1e-300, rtol=1e-15)
    return brentq(f, r2, (1.0 - 1e-15) / b, xtol=1e-300, rtol=1e-15)


def _check_T(T, a, b, k, theta=0.0):
    Tc = vdw.critical_point_closed_form(a, b, k, theta).T
    if not 0.0 < T < Tc:
        raise ValueError(f"needs 0 < T < T_c = {Tc}, got {T}")
    return Tc


# --- planar interface -----------------------------------------------------------------------

@dataclass
class PlanarInterface:
    """A solved planar interface; liquid at y < 0, equimolar surface at y = 0.

    rho: the continuum particle (mass) density; rhobar = W_h * rho: the SPH density the
    particles carry (what compute spam/atom reports); rhoH = W_H * rho.  omega_excess =
    omega + p_coex, whose integral is gamma.  width: 10-90 width of rhobar (width_rho: of
    rho).  rho_l, rho_g: the profile's bulk values (rhobar at the two ends of the box; they
    are not imposed); mu: the Lagrange multiplier of the mass; mu_coex and coexistence:
    vdw's Maxwell values (omega uses mu_coex, which makes gamma variational).
    filter_energy: F_filter at the solution (not part of gamma; module docstring).  theta: the
    particles' kinetic pressure per density (module docstring).  kernel: the name of w
    (KERNELS)."""
    T: float
    h: float
    H: float
    dim: int
    a: float
    b: float
    k: float
    y: np.ndarray
    rho: np.ndarray
    rhobar: np.ndarray
    rhoH: np.ndarray
    omega_excess: np.ndarray
    gamma: float
    width: float
    width_rho: float
    rho_l: float
    rho_g: float
    p_coex: float
    mu: float
    mu_coex: float
    coexistence: tuple
    kh_c: float
    kh_band: float
    filter_energy: float
    dy: float
    L: float
    iterations: int
    residual: float
    box: object = field(repr=False, default=None)
    theta: float = 0.0
    kernel: str = "lucy"


def width_10_90(y, f, lo, hi):
    """Distance between the outermost crossings of lo + 0.1(hi - lo) and lo + 0.9(hi - lo) of a
    profile that falls from hi (small y) to lo (large y); linear interpolation."""
    def crossing(level, outermost_right):
        above = f >= level
        idx = np.nonzero(above[:-1] != above[1:])[0]
        i = idx[-1] if outermost_right else idx[0]
        return y[i] + (level - f[i]) * (y[i + 1] - y[i]) / (f[i + 1] - f[i])
    return float(crossing(lo + 0.1 * (hi - lo), True) - crossing(lo + 0.9 * (hi - lo), False))


def _default_L(T, Tc, H):
    """Half-width of the box: the tails decay on the bulk correlation length, ~ H/sqrt(t)."""
    return 12.0 * H + 4.0 * H / math.sqrt(1.0 - T / Tc)


class _Box:
    """The reflecting box [-L, L] on the grid y_j = -L + j dy, j = 0 .. N-1 = 2n, and its cosine
    modes cos(k_m (y + L)), k_m = m pi/(2L) (the DCT-I basis; a reflecting box is half a period
    of a symmetric slab).  The kernels act as multipliers W-hat(k_m) on all N modes (exact for
    the trigonometric interpolant); the unknowns are the modes with k_m < kh_band/h."""

    def __init__(self, h, H, dim, dy, L, kh_band, kernel="lucy"):
        self.n = n = int(math.ceil(L / dy))
        self.N = N = 2 * n + 1
        self.L = n * dy
        self.dy = dy
        self.y = -self.L + dy * np.arange(N)
        self.k = math.pi * np.arange(N) / (2.0 * self.L)
        self.K = int(np.searchsorted(self.k, kh_band / h))
        self.Wh = kernel_transform(self.k, h, dim, kernel=kernel)
        self.WH = kernel_transform(self.k, H, dim, kernel=kernel)
        self.Wh[0] = self.WH[0] = 1.0          # exact; the quadrature gives 1 +- 1e-15
        self.tau = np.ones(N)                  # trapezoid weights: dy * sum(tau f) = int f
        self.tau[0] = self.tau[-1] = 0.5
        self.basis = idct(np.eye(N)[:, :self.K], type=1, axis=0)    # N x K: mode m on the grid

    def conv(self, W, f):
        """W * f for grid functions f (columns of a 2d array too), spectrally."""
        return idct(W[:, None] * dct(f, type=1, axis=0), type=1, axis=0) if f.ndim == 2 \
            else idct(W * dct(f, type=1), type=1)


def _minimise(F_grad_hess, x, ok, tol, max_iter):
    """Newton's method for a minimum: the step -H^-1 g (H shifted by sigma 1 until it is
    positive definite, so the step goes downhill), halved until the state is admissible (ok)
    and F falls (Armijo; within round-off of F).  Returns (x, iterations, max |g|)."""
    for it in range(max_iter):
        F, g, Hs = F_grad_hess(x)
        ng = float(np.max(np.abs(g)))
        if ng < tol:
            return x, it, ng
        sigma = 0.0
        scale = float(np.max(np.abs(np.diag(Hs))))
        while True:
            try:
                c = np.linalg.cholesky(Hs + sigma * np.eye(len(x)))
                break
            except np.linalg.LinAlgError:
                sigma = max(2.0 * sigma, 1e-8 * scale)
        d = -np.linalg.solve(c.T, np.linalg.solve(c, g))
        slope = float(g @ d)
        lam = 1.0
        while True:
            xn = x + lam * d
            if ok(xn):
                Fn = F_grad_hess(xn, value_only=True)
                if Fn <= F + 1e-4 * lam * slope + 1e-13 * abs(F):
                    break
                if lam == 1.0 and ng < 1e-8 and \
                        float(np.max(np.abs(F_grad_hess(xn)[1]))) < 0.5 * ng:
                    break              # F is flat to round-off here: the gradient decides
            lam *= 0.5
            if lam < 1e-12:
                return x, it, ng
        x = xn
    return x, max_iter, float(np.max(np.abs(F_grad_hess(x)[1])))


def _solve_planar(T, h, H, dim, a, b, k, theta, dy, L, kh_c, kh_band, tol, max_iter, guess,
                  kernel="lucy"):
    """Minimise F + F_filter at fixed mass over rho = M exp(phi) / int exp(phi), phi in the
    cosine modes 1 .. K-1 of the box with k < kh_band/h.  rho > 0 and the mass M (equimolar
    surface at y = 0) hold by construction.  F_filter = (kT rho_l / 2) int [(k h/kh_c)^6 phi_k]^2
    (summed over modes) leaves kh < 6 alone and suppresses kh > 8 smoothly (module docstring).
    The gradient of F is dy sum_j tau_j rho_j (E_j - mu) cos_m(y_j), E the Euler-Lagrange
    expression and mu = int rho E / M the Lagrange multiplier."""
    co = vdw.coexistence(T, a, b, k, theta)
    rl, rg = co.rho_liquid, co.rho_gas
    psi = lambda r: _psi(r, T, b, k, theta)      # noqa: E731
    dpsi = lambda r: _dpsi(r, T, b, k, theta)    # noqa: E731
    bx = _Box(h, H, dim, dy, L, kh_band, kernel)
    y, tau, Kb = bx.y, bx.tau, bx.K
    Phi = bx.basis[:, 1:]                      # mode 0 (a constant in phi) drops out
    alpha = 1.0 / (bx.N - 1)                   # phi_m = alpha x_m cos_m, int phi_m^2 = .. L
    stiff = k * T * rl * bx.L * alpha ** 2 * (bx.k[1:Kb] * h / kh_c) ** 12
    step = np.where(y < 0.0, rl, rg)
    step[bx.n] = 0.5 * (rl + rg)
    w = dy * tau
    M0 = float(np.sum(w * step))

    def state(x):
        e = Phi @ x
        e = np.exp(e - np.max(e))
        rho = M0 * e / np.sum(w * e)
        return rho, bx.conv(bx.Wh, rho), bx.conv(bx.WH, rho)

    def euler_lagrange(rho, rb, rH):
        E = psi(rb) + bx.conv(bx.Wh, rho * dpsi(rb)) - 2.0 * a * rH
        return E, float(np.sum(w * rho * E)) / M0

    def F_grad_hess(x, value_only=False):
        rho, rb, rH = state(x)
        F = float(np.sum(w * (rho * psi(rb) - a * rho * rH))) \
            + 0.5 * float(np.sum(stiff * x * x))
        if value_only:
            return F
        E, mu = euler_lagrange(rho, rb, rH)
        d1 = dpsi(rb)[:, None]
        P = Phi - (w * rho) @ Phi / M0                           # d ln rho / d x
        B = rho[:, None] * P                                     # d rho / d x
        CB = bx.conv(bx.Wh, B)                                   # d rhobar / d x
        dE = d1 * CB + bx.conv(bx.Wh, d1 * B + (rho * _d2psi(rb, T, b, k, theta))[:, None] * CB) \
            - 2.0 * a * bx.conv(bx.WH, B)
        g = P.T @ (w * rho * (E - mu)) + stiff * x
        Hs = P.T @ ((w * rho)[:, None] * dE + (w * rho * (E - mu))[:, None] * P)
        Hs = 0.5 * (Hs + Hs.T) + np.diag(stiff)
        return F, g / M0, Hs / M0

    def ok(x):
        rb = state(x)[1]
        return bool(np.all(rb > 0.0) and np.all(rb < 1.0 / b))

    x0 = dct(np.log(guess(y, rl, rg)), type=1)[1:Kb]
    x, it, res = _minimise(F_grad_hess, x0, ok, tol, max_iter)
    rho, rb, rH = state(x)
    E, mu = euler_lagrange(rho, rb, rH)
    # omega with the constant mu_coex, not the state's multiplier mu: then gamma = F - mu_coex M
    # + p V is stationary in the profile (errors of second order; mu - mu_coex ~ e^-L)
    mu_c = float(vdw.chemical_potential(rl, T, a, b, k, theta))
    om = rho * psi(rb) - a * rho * rH - mu_c * rho + co.p_sat
    return dict(co=co, y=y, rho=rho, rb=rb, rH=rH, om=om, gamma=float(np.sum(w * om)), mu=mu,
                filter_energy=0.5 * float(np.sum(stiff * x * x)), it=it, res=res, L=bx.L, box=bx,
                converged=res < tol)


def _rescaled(prev):
    """Initial guess from a solution at another temperature: same shape, new bulk densities."""
    c = prev["co"]
    shape = (prev["rho"] - c.rho_gas) / (c.rho_liquid - c.rho_gas)
    return lambda y, rl, rg: np.maximum(rg + (rl - rg) * shape, 1e-3 * rg)


def planar_interface(T, h=5.0, H=None, dim=2, a=A, b=B, k=K, dy=None, L=None,
                     kh_c=KH_C, kh_band=None, tol=1e-14, max_iter=40, theta=0.0, kernel="lucy"):
    """Solve the mean-field planar liquid-vapour interface at temperature T.

    A reflecting box [-L, L] (half a period of a symmetric slab; liquid at y < 0) at fixed
    mass, with the equimolar surface at y = 0: the mass pins the interface, and the bulk
    densities and mu come out of the solution, they are not imposed.  gamma = int (omega +
    p_coex) dy.  ln rho is expanded in the box's cosine modes with kh < kh_band (12 in 2d, 9
    in 3d for Lucy's kernel, 12 for the Wendland kernels), damped above kh_c (module
    docstring); F is minimised at fixed mass by Newton's method.  Should that fail from the
    tanh guess, the profile is continued down from 0.85 T_c.  dy defaults to h/8 (the error is
    spectrally small), L to 12 H + 4 H/sqrt(1 - T/T_c) (the tails decay on the bulk correlation
    length ~ H/sqrt(1 - T/T_c)).  theta > 0 adds the particles' kinetic pressure theta rho
    (module docstring).  kernel: w_h and w_H (KERNELS).
    Returns a PlanarInterface."""
    H = 2.0 * h if H is None else float(H)
    if not theta >= 0.0:
        raise ValueError(f"theta = T_kin/m must be >= 0, got {theta}")
    Tc = _check_T(T, a, b, k, theta)
    _kernel(kernel)
    _check_dim(dim)
    dy = h / 8.0 if dy is None else float(dy)
    L = _default_L(T, Tc, H) if L is None else float(L)
    kh_band = _kernel(kernel).band[dim] if kh_band is None else float(kh_band)
    if 2.0 * kh_band / h >= math.pi / dy:
        raise ValueError("dy too coarse for the band: need dy < pi h / (2 kh_band)")

    def solve(Tk, guess):
        return _solve_planar(Tk, h, H, dim, a, b, k, theta, dy, L, kh_c, kh_band, tol, max_iter,
                             guess, kernel)

    s = solve(T, lambda y, rl, rg: rg + (rl - rg) * 0.5 * (1.0 - np.tanh(y / (0.5 * H))))
    if not s["converged"]:                     # continue down from 0.85 T_c in steps <= 0.02 T_c
        T0 = max(T, 0.85 * Tc)
        ladder = np.linspace(T0, T, max(2, int(math.ceil((T0 - T) / (0.02 * Tc))) + 1))
        s = solve(ladder[0], lambda y, rl, rg: rg + (rl - rg) * 0.5 * (1.0 - np.tanh(y / H)))
        for Tk in ladder[1:]:
            if not s["converged"]:
                break
            s = solve(Tk, _rescaled(s))
    if not s["converged"]:
        raise RuntimeError(f"planar_interface: no convergence at T = {T} (gradient "
                           f"{s['res']:.1e})")
    co = s["co"]
    return PlanarInterface(
        T=T, h=h, H=H, dim=dim, a=a, b=b, k=k, y=s["y"], rho=s["rho"], rhobar=s["rb"],
        rhoH=s["rH"], omega_excess=s["om"], gamma=s["gamma"],
        width=width_10_90(s["y"], s["rb"], co.rho_gas, co.rho_liquid),
        width_rho=width_10_90(s["y"], s["rho"], co.rho_gas, co.rho_liquid),
        rho_l=float(s["rb"][0]), rho_g=float(s["rb"][-1]), p_coex=co.p_sat, mu=s["mu"],
        mu_coex=float(vdw.chemical_potential(co.rho_liquid, T, a, b, k, theta)), coexistence=co,
        kh_c=kh_c, kh_band=kh_band, filter_energy=s["filter_energy"], dy=dy, L=s["L"],
        iterations=s["it"], residual=s["res"], box=s["box"], theta=theta, kernel=kernel)


def surface_tension(T, h=5.0, H=None, dim=2, kernel="lucy", **kw):
    """gamma of the mean-field planar interface (planar_interface(...).gamma)."""
    return planar_interface(T, h, H, dim, kernel=kernel, **kw).gamma


# --- square-gradient limit -------------------------------------------------------------------

def square_gradient_coefficient(rho, T, h=5.0, H=None, dim=2, a=A, b=B, k=K, kernel="lucy"):
    """K(rho) of the gradient expansion F = int [f(rho) + K(rho) rho'^2 / 2]: with
    rhobar = rho + (m2/2) rho'' + ..., m2 = second_moment,
        K = a m2(H) - m2(h) kT b/(1 - b rho)^2.
    The cohesion stiffens the interface; smoothing the repulsion softens it (the second term is
    m2(h) d(rho psi')/drho).  At the critical point kT b/(1 - b rho)^2 = 2a/3."""
    H = 2.0 * h if H is None else float(H)
    rho = np.asarray(rho, float)
    return a * second_moment(H, dim, kernel) \
        - second_moment(h, dim, kernel) * k * T * b / (1.0 - b * rho) ** 2


def square_gradient_tension(T, h=5.0, H=None, dim=2, a=A, b=B, k=K, kernel="lucy"):
    """van der Waals' square-gradient surface tension of the same functional,
    gamma_sg = int_{rho_g}^{rho_l} sqrt(2 K(rho) domega(rho)) drho, domega = rho psi - a rho^2
    - mu_coex rho + p_coex >= 0.  The limit of planar_interface's gamma as T -> T_c, where the
    interface is much wider than H (relative corrections O(1 - T/T_c))."""
    co = vdw.coexistence(T, a, b, k)
    mu = float(vdw.chemical_potential(co.rho_liquid, T, a, b, k))

    def integrand(r):
        dom = float(r * _psi(r, T, b, k) - a * r * r - mu * r + co.p_sat)
        kk = float(square_gradient_coefficient(r, T, h, H, dim, a, b, k, kernel))
        if kk <= 0.0:
            raise ValueError(f"square-gradient coefficient K <= 0 at rho = {r:.4g}, T = {T}")
        return math.sqrt(2.0 * kk * max(dom, 0.0))
    return quad(integrand, co.rho_gas, co.rho_liquid, epsabs=0.0, epsrel=1e-12, limit=200)[0]


# --- Tolman length ---------------------------------------------------------------------------

Tolman = namedtuple("Tolman", "delta delta_mechanical z_tension moment smoothing_h "
                               "smoothing_H gamma")


def _first_moment_conv(it, kernel_range):
    """F(y) = int (y' - y) rho(y') W(y - y') dy' = -int u W(u) rho(y - u) du, spectrally:
    W1 * cos(k (y + L)) = -W-hat'(k) sin(k (y + L)) for W1(u) = u W(u)."""
    bx = it.box
    X = dct(it.rho, type=1)
    alpha = np.full(bx.N, 1.0 / (bx.N - 1))
    alpha[0] = alpha[-1] = 0.5 / (bx.N - 1)
    dW = kernel_transform(bx.k, kernel_range, it.dim, derivative=True, kernel=it.kernel)
    return np.sin(np.outer(it.y + bx.L, bx.k)) @ (alpha * X * dW)


def tolman_length(interface, **kw):
    """Tolman length delta = R_e - R_s from a planar profile (liquid at y < 0, equimolar
    surface at y = 0), to first order in the curvature kappa = (d - 1)/R:

        delta = -[ int y (omega + p) dy + G_h + G_H ] / gamma,
        G_h = 1/2 int rho psi'(rhobar) F_h dy,   G_H = -a/2 int rho F_H dy,
        F(y) = int (y' - y) rho(y') W(y - y') dy'   (~ m2 rho'(y): localised at the interface).

    Derivation (doc/theory.md): wrap the planar profile at radius R and expand the grand
    potential per area of the equimolar surface.  A local term gains the weight 1 + kappa y;
    the smoothed densities themselves change, rhobar -> rhobar + (kappa/2) F (3d exactly, from
    w * rho = (1/r) int r' rho(r') W(r - r') dr'; 2d with sqrt(r'/r)); the first-order changes
    of the profile and of mu do not contribute (the planar profile is stationary, and at the
    equimolar surface the excess mass vanishes).  So gamma_e = gamma (1 - kappa delta), and
    gamma_s = gamma_e to this order.  The term G_H is not zero although it looks antisymmetric
    in (y, y'): the double integral converges only conditionally (it is ~ (a m2_H/4)
    (rho_l^2 - rho_g^2)).  The first term alone, delta_mechanical = z_e - z_s with the
    surface of tension z_s = int y (omega + p) dy / gamma, is the usual planar ("mechanical")
    estimate (Tolman 1949; Rowlinson & Widom, Molecular Theory of Capillarity); for a nonlocal
    functional it depends on where the energy density is put, the sum does not.
    spherical_drop checks the sum against drops of the 3d functional.

    Returns Tolman(delta, delta_mechanical, z_tension, moment, smoothing_h = G_h,
    smoothing_H = G_H, gamma).  `interface` is a PlanarInterface (its kernel is used), or a
    temperature (then planar_interface(T, **kw) is solved first, kernel= among kw)."""
    it = interface if isinstance(interface, PlanarInterface) else planar_interface(interface, **kw)
    w = it.box.dy * it.box.tau
    moment = float(np.sum(w * it.y * it.omega_excess))
    G_h = 0.5 * float(np.sum(w * it.rho * _dpsi(it.rhobar, it.T, it.b, it.k, it.theta)
                             * _first_moment_conv(it, it.h)))
    G_H = -0.5 * it.a * float(np.sum(w * it.rho * _first_moment_conv(it, it.H)))
    return Tolman(-(moment + G_h + G_H) / it.gamma, -moment / it.gamma, moment / it.gamma,
                  moment, G_h, G_H, it.gamma)


def gamma_of_radius(gamma_inf, delta, R, dim=2):
    """Tolman's first-order curvature correction, gamma(R) = gamma_inf (1 - (d - 1) delta/R)
    for a drop of radius R (2d: a disc, 1 - delta/R; 3d: a sphere, 1 - 2 delta/R)."""
    return gamma_inf * (1.0 - (dim - 1) * delta / np.asarray(R, float))


def laplace_gamma_of_radius(gamma_inf, delta, R, dim=2):
    """What the Laplace route of compute spam/radial measures, (p_l - p_g) R_e/(d - 1) with the
    equimolar radius R_e = R, to first order in delta/R: gamma_inf (1 - (d - 2) delta/R).

    Laplace's Delta p = (d - 1) gamma_s/R_s holds at the surface of tension, with Tolman's
    gamma_s = gamma_inf (1 - (d - 1) delta/R_s); the equimolar radius is R_e = R_s + delta, so
    Delta p R_e/(d - 1) = gamma_s (1 + delta/R) = gamma_inf (1 - (d - 2) delta/R + O(delta^2/R^2)).
    In 2d the two corrections cancel (the Laplace gamma estimates the planar one), in 3d half of
    gamma_of_radius's remains.  Checked against the critical drops of spherical_drop."""
    return gamma_inf * (1.0 - (dim - 2) * delta / np.asarray(R, float))


# --- a spherical drop in 3d (check of the Tolman length) ---------------------------------------

Drop = namedtuple("Drop", "mu R_e R_s gamma_s delta d_omega dp rho_l rho_g r rho rhobar "
                          "iterations residual")


def spherical_drop(T, R, h=5.0, H=None, a=A, b=B, k=K, dr=None, margin=None,
                   kh_band=None, planar=None, tol=1e-12, max_iter=40, kernel=None):
    """The critical drop of the 3d functional at the chemical potential where Laplace's
    p_l - p_g = 2 gamma/R holds with the planar gamma (a saddle point of the grand potential,
    found by Newton's method from the planar profile wrapped at radius R).

    Radial functions act through the planar kernel: for u(r) = r (rho - rho_g), odd in r,
    w * rho = rho_g + (W * u)(r) / r; u is expanded in sin(k_m r) on [0, R + margin] with
    k < kh_band/h (no filter: for the warm drops this is used at, it changes gamma by < 1e-6).
    From the excess grand potential d_omega = Omega + p_g V and dp = p_l(mu) - p_g(mu) at the
    drop's mu (bulk values): gamma_s = (3 d_omega dp^2 / 16 pi)^(1/3), R_s = 2 gamma_s/dp, the
    equimolar R_e from the excess mass, and delta(R) = R_e - R_s.  kernel: the kernel's name
    (KERNELS); by default planar's, or Lucy's without it."""
    H = 2.0 * h if H is None else float(H)
    _check_T(T, a, b, k)
    if kernel is None:
        kernel = "lucy" if planar is None else planar.kernel
    _kernel(kernel)
    if planar is not None and planar.kernel != kernel:
        raise ValueError(f"spherical_drop: kernel {kernel!r} but planar has {planar.kernel!r}")
    kh_band = _kernel(kernel).band[3] if kh_band is None else float(kh_band)
    dr = h / 8.0 if dr is None else float(dr)
    planar = planar_interface(T, h, H, 3, a, b, k, kh_c=math.inf, kh_band=kh_band,
                              kernel=kernel) if planar is None else planar
    margin = 12.0 * H if margin is None else float(margin)
    co = planar.coexistence
    dp_target = 2.0 * planar.gamma / R
    dp_of_mu = lambda m: float(vdw.pressure(_density_at_mu(m, T, 1, a, b, k), T, a, b, k)
                               - vdw.pressure(_density_at_mu(m, T, 0, a, b, k), T, a, b, k))
    mu_c = planar.mu_coex
    dmu = dp_target / (co.rho_liquid - co.rho_gas)
    mu_spinodal = float(bulk_chemical_potential(vdw.spinodal(T, a, b, k)[0], T, a, b, k))
    mu_hi = min(mu_c + 5.0 * dmu, mu_c + (1.0 - 1e-9) * (mu_spinodal - mu_c))
    mu = brentq(lambda m: dp_of_mu(m) - dp_target, mu_c + 1e-3 * dmu, mu_hi,
                xtol=1e-15, rtol=1e-15)
    rl, rg = _density_at_mu(mu, T, 1, a, b, k), _density_at_mu(mu, T, 0, a, b, k)

    n = int(math.ceil((R + margin) / dr))
    r = dr * np.arange(n + 1)
    Rb = r[-1]
    q = math.pi * np.arange(1, n) / Rb                      # DST-I modes on r_1 .. r_{n-1}
    Kb = int(np.searchsorted(q, kh_band / h))
    Wh, WH = kernel_transform(q, h, 3, kernel=kernel), kernel_transform(q, H, 3, kernel=kernel)
    ri = r[1:-1]
    S = np.sin(np.outer(ri, q[:Kb]))                        # interior points x band modes
    norm = 2.0 * n                                          # dst(idst(x)) = x; dst = norm/2 S^T

    def radial_conv(Wk, f_minus_inf):
        """(W * (r f)) / r on the interior points for f decaying to 0."""
        return idst(Wk * dst(ri * f_minus_inf, type=1), type=1) / ri

    g_inf = rg * float(_dpsi(rg, T, b, k))

    def fields(beta):
        u = S @ beta
        rho = rg + u / ri
        rb = rg + (S @ (Wh[:Kb] * beta)) / ri
        rH = rg + (S @ (WH[:Kb] * beta)) / ri
        return rho, rb, rH

    def el(beta):
        rho, rb, rH = fields(beta)
        g = rho * _dpsi(rb, T, b, k)
        return _psi(rb, T, b, k) + g_inf + radial_conv(Wh, g - g_inf) - 2.0 * a * rH, rho, rb, rH

    scale = dr * float(np.sum(ri * ri))

    def resid(beta):
        E = el(beta)[0]
        return dr * (S.T @ (ri * (E - mu))) / scale

    def jac(beta):
        rho, rb, _ = fields(beta)
        d1 = _dpsi(rb, T, b, k)
        d2 = rho * _d2psi(rb, T, b, k)
        S1 = S.T @ (d1[:, None] * S)
        S2 = S.T @ (d2[:, None] * S)
        wv, wH = Wh[:Kb], WH[:Kb]
        J = (wv[None, :] + wv[:, None]) * S1 + wv[:, None] * wv[None, :] * S2
        J[np.arange(Kb), np.arange(Kb)] -= a * wH * n      # -2a W_H (n/2) on the diagonal
        return dr * J / scale

    def ok(beta):
        rb = fields(beta)[1]
        return bool(np.all(rb > 0.0) and np.all(rb < 1.0 / b))

    c = planar.coexistence
    shape = np.interp(ri - R, planar.y, (planar.rho - c.rho_gas) / (c.rho_liquid - c.rho_gas),
                      left=1.0, right=0.0)
    beta0 = (dst(ri * (rl - rg) * shape, type=1) / norm * 2.0)[:Kb]
    beta, it, res = _newton(resid, jac, beta0, ok, tol, max_iter)
    if res >= tol:
        raise RuntimeError(f"spherical_drop: no convergence at T = {T}, R = {R} (residual "
                           f"{res:.1e}); large cold drops are nearly marginal saddles")
    E, rho, rb, rH = el(beta)
    om = rho * _psi(rb, T, b, k) - a * rho * rH - mu * rho
    p_g = float(vdw.pressure(rg, T, a, b, k))
    dp = float(vdw.pressure(rl, T, a, b, k)) - p_g
    d_omega = 4.0 * math.pi * dr * float(np.sum(ri * ri * (om + p_g)))
    gamma_s = (3.0 * d_omega * dp * dp / (16.0 * math.pi)) ** (1.0 / 3.0)
    R_s = 2.0 * gamma_s / dp
    R_e = (3.0 * dr * float(np.sum(ri * ri * (rho - rg))) / (rl - rg)) ** (1.0 / 3.0)
    return Drop(mu, R_e, R_s, gamma_s, R_e - R_s, d_omega, dp, rl, rg, ri, rho, rb, it, res)


def _newton(resid, jac, x, ok, tol, max_iter):
    """Damped Newton for a stationary point that need not be a minimum (the critical drop):
    halve the step until the state is admissible (ok) and |residual|_2 falls."""
    for it in range(max_iter):
        R = resid(x)
        nr = float(np.max(np.abs(R)))
        if nr < tol:
            return x, it, nr
        n2 = float(R @ R)
        dx = np.linalg.solve(jac(x), -R)
        lam = 1.0
        while True:
            xn = x + lam * dx
            if ok(xn):
                Rn = resid(xn)
                if float(Rn @ Rn) < (1.0 - 1e-4 * lam) * n2:
                    break
            lam *= 0.5
            if lam < 1e-10:
                return x, it, nr
        x = xn
    return x, max_iter, float(np.max(np.abs(resid(x))))
