"""spam_analysis.theory: the mean-field density functional of the SPAM model (no LAMMPS).

Each test checks the solver against something computed another way: the kernels against
direct quadrature and the d-dimensional Fourier transform of w; the bulk ends of the profile
against vdw.coexistence (they are not imposed); gamma near T_c against van der Waals' square-
gradient theory of the same functional (a separate quadrature over rho) and its exponent 3/2;
the exact scaling gamma(2h, 2H) = 2 gamma(h, H); the Euler-Lagrange equation by quadrature at
points of the interface; the Tolman length against critical drops of the 3d functional.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.fft import dct
from scipy.integrate import quad
from scipy.linalg import cho_factor, cho_solve
from scipy.special import j0

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from spam_analysis import theory, vdw  # noqa: E402

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)

TC = 32 / 27
H_, HH = 5.0, 10.0


# --- kernels -------------------------------------------------------------------------------

@pytest.mark.parametrize("dim", [2, 3])
def test_planar_kernel_integrates_to_one(dim):
    total = 2 * quad(lambda y: theory.planar_kernel(y, H_, dim), 0, H_, epsabs=0, epsrel=1e-13,
                     limit=200)[0]
    assert abs(total - 1) < 1e-12
    w0 = {2: 4 / (math.pi * H_), 3: 21 / (16 * H_)}[dim]
    assert theory.planar_kernel(0.0, H_, dim) == pytest.approx(w0, rel=1e-14)
    assert theory.planar_kernel(H_ * 1.0001, H_, dim) == 0.0
    # and w itself is normalised in d dimensions (the 3d constant 105/(16 pi h^3))
    shell = {2: lambda r: 2 * math.pi * r, 3: lambda r: 4 * math.pi * r * r}[dim]
    norm = quad(lambda r: theory.lucy_kernel(r, H_, dim) * shell(r), 0, H_, epsrel=1e-13)[0]
    assert abs(norm - 1) < 1e-12


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("t", [0.0, 0.05, 0.3, 0.6, 0.9, 0.99])
def test_planar_kernel_is_the_projection_of_w(dim, t):
    """W(y) against the integral of w over the transverse line (2d) or plane (3d, in polar
    coordinates of that plane: not the r dr substitution the closed form uses)."""
    y = t * H_
    s_max = math.sqrt(H_ * H_ - y * y)
    if dim == 2:
        direct = 2 * quad(lambda x: theory.lucy_kernel(math.hypot(x, y), H_, 2), 0, s_max,
                          epsabs=0, epsrel=1e-13)[0]
    else:
        direct = 2 * math.pi * quad(lambda s: theory.lucy_kernel(math.hypot(s, y), H_, 3) * s,
                                    0, s_max, epsabs=0, epsrel=1e-13)[0]
    assert theory.planar_kernel(y, H_, dim) == pytest.approx(direct, rel=1e-10, abs=1e-15)


@pytest.mark.parametrize("dim", [2, 3])
def test_kernel_transform_and_second_moment(dim):
    """W-hat(k) of the planar kernel is the d-dimensional Fourier transform of w at |k|
    (Hankel transform in 2d, sinc transform in 3d); it is negative in a band, which is why the
    solver filters short wavelengths."""
    def ft(k):
        if dim == 2:
            weight = lambda r: 2 * math.pi * r * j0(k * r)  # noqa: E731
        else:
            weight = lambda r: 4 * math.pi * r * r * np.sinc(k * r / math.pi)  # noqa: E731
        return quad(lambda r: weight(r) * theory.lucy_kernel(r, H_, dim), 0, H_, epsabs=1e-14,
                    epsrel=1e-12, limit=400)[0]
    kh = np.array([0.0, 0.5, 3.0, 9.83, 10.2, 16.2])
    got = theory.kernel_transform(kh / H_, H_, dim)
    want = np.array([ft(k) for k in kh / H_])
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    negative_at = {2: 16.2, 3: 10.2}[dim]
    assert got[list(kh).index(negative_at)] < 0
    m2 = 2 * quad(lambda y: y * y * theory.planar_kernel(y, H_, dim), 0, H_, epsrel=1e-13)[0]
    assert theory.second_moment(H_, dim) == pytest.approx(m2, rel=1e-10)


# --- bulk ----------------------------------------------------------------------------------

@pytest.mark.parametrize("theta", [0.0, 0.056])   # 0.056: the particles' kinetic pressure
@pytest.mark.parametrize("T", [0.5, 0.9, 1.1])
def test_uniform_limit_is_the_vdw_fluid(T, theta):
    """rho^2 psi' = p_h (+ theta rho), rho^2 psi'' = dp_h/drho - 2 p_h/rho, and the
    functional's uniform p and mu are the vdW ones (Eq. 12)."""
    rho = np.linspace(0.01, 1.9, 40)
    p_h = rho * T / (1 - 0.5 * rho) + theta * rho
    np.testing.assert_allclose(rho * rho * theory._dpsi(rho, T, 0.5, 1.0, theta), p_h, rtol=1e-13)
    dp_h = T / (1 - 0.5 * rho) ** 2 + theta
    np.testing.assert_allclose(rho * rho * theory._d2psi(rho, T, 0.5, 1.0, theta),
                               dp_h - 2 * p_h / rho, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(rho * rho * theory._dpsi(rho, T, 0.5, 1.0, theta) - 2.0 * rho * rho,
                               vdw.pressure(rho, T, theta=theta), rtol=1e-12)    # p = rho^2 psi' - a rho^2
    np.testing.assert_allclose(theory.bulk_chemical_potential(rho, T, theta=theta),
                               vdw.chemical_potential(rho, T, theta=theta), rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize("dim,T,theta", [(2, 0.8, 0.0), (3, 0.7, 0.0), (3, 0.8, 0.056)])
def test_bulk_ends_of_the_profile_are_maxwell_coexistence(dim, T, theta):
    """The reflecting box fixes only the mass: the bulk densities and mu come out of the
    Euler-Lagrange equation, and must be vdw.coexistence's (with the particles' kinetic
    pressure theta rho, too)."""
    p = theory.planar_interface(T, dim=dim, theta=theta)
    co = vdw.coexistence(T, theta=theta)
    assert abs(p.rho_l - co.rho_liquid) < 1e-7
    assert abs(p.rho_g - co.rho_gas) < 1e-7
    assert abs(p.mu - float(vdw.chemical_potential(co.rho_liquid, T, theta=theta))) < 1e-7
    outer = np.abs(p.y) > 0.6 * p.L                    # both bulk regions are flat
    step = np.where(p.y < 0, co.rho_liquid, co.rho_gas)
    assert np.max(np.abs(p.rhobar - step)[outer]) < 1e-6
    step[p.y == 0] = 0.5 * (co.rho_liquid + co.rho_gas)
    w = p.box.dy * p.box.tau                            # equimolar surface at y = 0
    assert abs(np.sum(w * (p.rho - step))) < 1e-9 * p.L
    assert p.gamma > 0 and p.filter_energy < 1e-4 * p.gamma


def trig_interpolant(p, f):
    """The cosine series of grid values f on the box (DCT-I), evaluated anywhere: exact for the
    band-limited ln rho, spectrally accurate for smooth f."""
    N = p.y.size
    X = dct(f, type=1) / (N - 1)
    X[0] /= 2
    X[-1] /= 2
    k = np.pi * np.arange(N) / (2 * p.L)
    return lambda y: float(np.cos(k * (y + p.L)) @ X)


def test_profile_solves_the_euler_lagrange_equation():
    """mu = psi(rhobar) + W_h*(rho psi') - 2a W_H*rho, with every convolution redone by
    quadrature of planar_kernel against the profile, at points of the interface.  Without the
    short-wavelength filter (kh_c = inf) the band kh < 12 holds the whole profile at T = 0.9,
    so the equation holds pointwise; the filter leaves a residual ~1e-4 there."""
    T = 0.9
    p = theory.planar_interface(T, dim=2, kh_c=math.inf)
    ln_rho = trig_interpolant(p, np.log(p.rho))
    rho = lambda y: math.exp(ln_rho(y))  # noqa: E731
    g = trig_interpolant(p, p.rho * theory._dpsi(p.rhobar, T, 0.5, 1.0))

    def conv(f, rng, y):
        return quad(lambda u: theory.planar_kernel(u, rng, 2) * f(y - u), -rng, rng,
                    points=[0.0], epsabs=1e-12, epsrel=1e-12, limit=200)[0]
    for j in np.searchsorted(p.y, [-12.0, -4.0, 0.0, 3.0, 10.0]):
        y = p.y[j]
        rb = conv(rho, H_, y)
        assert rb == pytest.approx(p.rhobar[j], abs=1e-10)
        E = theory._psi(rb, T, 0.5, 1.0) + conv(g, H_, y) - 2 * 2.0 * conv(rho, HH, y)
        assert E == pytest.approx(p.mu, abs=1e-6)


# --- gamma ---------------------------------------------------------------------------------

_near_tc = {}


def near_tc(dim, t):
    """Interfaces near T_c, shared by the exponent and square-gradient tests: wide and smooth,
    so a smaller band (kh < 4.5) and dy = h/4 suffice (at t = 0.02 they change gamma by 3e-7)."""
    if (dim, t) not in _near_tc:
        _near_tc[dim, t] = theory.planar_interface(TC * (1 - t), dim=dim, kh_c=3.0,
                                                   kh_band=4.5, dy=H_ / 4)
    return _near_tc[dim, t]


def test_gamma_vanishes_at_tc_with_the_mean_field_exponent():
    ts = np.array([0.0025, 0.005, 0.01])
    gammas = np.array([near_tc(2, t).gamma for t in ts])
    exponent = np.polyfit(np.log(ts), np.log(gammas), 1)[0]
    assert exponent == pytest.approx(1.5, abs=0.01)
    assert np.all(np.diff(gammas) > 0)


@pytest.mark.parametrize("dim", [2, 3])
def test_square_gradient_limit_near_tc(dim):
    """Near T_c the interface is many H wide and the nonlocal functional reduces to
    int [f + K rho'^2/2], K = a m2(H) - m2(h) kT b/(1 - b rho)^2: gamma/gamma_sg -> 1 with
    a deviation linear in t = 1 - T/T_c."""
    dev = {}
    for t in (0.005, 0.01):
        sg = theory.square_gradient_tension(TC * (1 - t), H_, HH, dim)
        dev[t] = near_tc(dim, t).gamma / sg - 1
    assert abs(dev[0.01]) < 2e-3
    assert dev[0.01] / dev[0.005] == pytest.approx(2.0, rel=0.15)


def test_gamma_scales_with_the_kernel_ranges():
    """At fixed T, F is invariant under y -> 2y, h -> 2h, H -> 2H except for the area: gamma
    doubles.  With dy, L and the band in units of h the discrete problems are similar (exact to
    round-off); with the same dy for both, to the grid accuracy."""
    T = 0.9
    g1 = theory.surface_tension(T, H_, HH, 2)
    g2 = theory.surface_tension(T, 2 * H_, 2 * HH, 2)
    assert g2 == pytest.approx(2 * g1, rel=1e-10)
    g2_same_dy = theory.surface_tension(T, 2 * H_, 2 * HH, 2, dy=H_ / 8)
    assert g2_same_dy == pytest.approx(2 * g1, rel=1e-8)


def test_grid_and_box_convergence():
    """The convolutions are exact multipliers on the cosine modes, so dy only enters through
    the pointwise nonlinear terms: gamma converges spectrally in dy.  The tails decay
    exponentially, so a larger box changes nothing."""
    T = 0.7
    g = {n: theory.surface_tension(T, dim=2, dy=H_ / n) for n in (8, 12, 16)}
    assert abs(g[8] - g[16]) < 1e-9 and abs(g[12] - g[16]) < 1e-9
    assert theory.surface_tension(T, dim=2, L=1.3 * 190.0) == pytest.approx(g[8], abs=1e-8)


def test_short_wavelength_filter_does_not_matter_when_warm():
    T = 0.8
    g8 = theory.planar_interface(T, dim=2)
    g6 = theory.planar_interface(T, dim=2, kh_c=6.0)
    assert g6.gamma == pytest.approx(g8.gamma, rel=3e-5)
    assert g8.filter_energy < 1e-5 * g8.gamma


# --- Tolman length -------------------------------------------------------------------------

def test_tolman_length_against_spherical_drops():
    """delta from the planar profile against critical drops of the 3d functional: gamma_s(R)
    from d_omega and p_l - p_g, delta(R) = (1 - gamma_s/gamma) R_s/2 -> delta + O(1/R),
    extrapolated from R = 120 and 240.  The 'mechanical' z_e - z_s alone is far off."""
    T = 1.0
    p = theory.planar_interface(T, dim=3, kh_c=math.inf)  # unfiltered, as spherical_drop
    tl = theory.tolman_length(p)
    m2 = theory.second_moment(HH, 3)
    co = p.coexistence
    assert tl.smoothing_H == pytest.approx(2.0 * m2 / 4 * (co.rho_liquid ** 2 - co.rho_gas ** 2),
                                           rel=1e-8)
    d = {R: theory.spherical_drop(T, R, planar=p) for R in (120.0, 240.0)}
    delta_R = {R: (1 - dr.gamma_s / p.gamma) * dr.R_s / 2 for R, dr in d.items()}
    extrapolated = 2 * delta_R[240.0] - delta_R[120.0]
    assert extrapolated == pytest.approx(tl.delta, abs=0.01)
    assert abs(tl.delta) < 0.05 * HH and abs(tl.delta_mechanical - tl.delta) > 0.3 * HH


def test_laplace_gamma_of_radius_against_spherical_drops():
    """The Laplace gamma of a drop with its equimolar radius, (p_l - p_g) R_e/2 in 3d, of the
    functional's own critical drops (T = 1.0, R = 120 and 240) is gamma (1 - delta/R_e) to
    second order in delta/R, not Tolman's surface-of-tension gamma (1 - 2 delta/R)."""
    T = 1.0
    p = theory.planar_interface(T, dim=3, kh_c=math.inf)  # unfiltered, as spherical_drop
    delta = theory.tolman_length(p).delta
    for R in (120.0, 240.0):
        d = theory.spherical_drop(T, R, planar=p)
        measured = d.dp * d.R_e / 2
        first_order = theory.laplace_gamma_of_radius(p.gamma, delta, d.R_e, dim=3)
        assert measured == pytest.approx(first_order, rel=0.05 * abs(delta) / R)
        assert abs(measured - theory.gamma_of_radius(p.gamma, delta, d.R_e, dim=3)) > \
            0.5 * abs(delta) / R * p.gamma
    # in 2d the surface-of-tension correction and R_e/R_s cancel to first order
    assert theory.laplace_gamma_of_radius(2.0, 0.5, 10.0, 2) == 2.0


def test_gamma_of_radius():
    assert theory.gamma_of_radius(2.0, 0.5, 10.0, 2) == pytest.approx(2.0 * (1 - 0.05))
    assert theory.gamma_of_radius(2.0, 0.5, 10.0, 3) == pytest.approx(2.0 * (1 - 0.10))


# --- the Wendland kernels (kernel=) ----------------------------------------------------------

WENDLAND = ["wendland/c2", "wendland/c4"]
SHELL = {2: lambda r: 2 * math.pi * r, 3: lambda r: 4 * math.pi * r * r}


def test_kernel_names():
    assert theory.KERNELS == ("lucy", "wendland/c2", "wendland/c4")
    calls = [lambda k: theory.smoothing_kernel(1.0, H_, 2, k),
             lambda k: theory.planar_kernel(1.0, H_, 3, k),
             lambda k: theory.second_moment(H_, 2, k),
             lambda k: theory.kernel_transform(0.3, H_, 3, kernel=k),
             lambda k: theory.planar_interface(0.8, kernel=k),
             lambda k: theory.surface_tension(0.8, kernel=k),
             lambda k: theory.square_gradient_tension(1.1, kernel=k),
             lambda k: theory.spherical_drop(1.0, 60.0, kernel=k)]
    for call in calls:
        with pytest.raises(ValueError, match="lucy, wendland/c2, wendland/c4"):
            call("wendland")


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", theory.KERNELS)
def test_kernel_normalisation(kernel, dim):
    """int w d^d r = 1 by quadrature, w(0) h^d (the self-density; 2d: 5/pi, 7/pi, 9/pi; 3d:
    105/16 pi, 21/2 pi, 495/32 pi), and the support: w(h^-) -> 0, w = 0 beyond."""
    w = lambda r: float(theory.smoothing_kernel(r, H_, dim, kernel))  # noqa: E731
    norm = quad(lambda r: w(r) * SHELL[dim](r), 0, H_, epsabs=0, epsrel=1e-13)[0]
    assert abs(norm - 1) < 1e-12
    self_density = {("lucy", 2): 1.5915, ("wendland/c2", 2): 2.2282, ("wendland/c4", 2): 2.8648,
                    ("lucy", 3): 2.0889, ("wendland/c2", 3): 3.3423, ("wendland/c4", 3): 4.9239}
    assert w(0.0) * H_ ** dim == pytest.approx(self_density[kernel, dim], abs=6e-5)
    assert abs(w(H_ * (1 - 1e-4))) < 1e-9 * w(0.0) and w(H_ * 1.0001) == 0.0
    if kernel == "lucy":
        assert w(1.7) == pytest.approx(float(theory.lucy_kernel(1.7, H_, dim)), rel=1e-15)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", theory.KERNELS)
def test_planar_kernel_of_every_kernel(kernel, dim):
    """W(y) of each kernel against the integral of w over the transverse line (2d) or plane
    (3d, in polar coordinates of that plane); W integrates to one, W(0) = 2 int_0^h w dx (2d),
    2 pi int_0^h w r dr (3d), and W = 0 beyond h."""
    w = lambda r: float(theory.smoothing_kernel(r, H_, dim, kernel))  # noqa: E731
    for t in (0.0, 0.05, 0.3, 0.6, 0.9, 0.99):
        y = t * H_
        s_max = math.sqrt(H_ * H_ - y * y)
        if dim == 2:
            direct = 2 * quad(lambda x: w(math.hypot(x, y)), 0, s_max, epsabs=0, epsrel=1e-13)[0]
        else:
            direct = 2 * math.pi * quad(lambda s: w(math.hypot(s, y)) * s, 0, s_max, epsabs=0,
                                        epsrel=1e-13)[0]
        # abs: the 2d closed forms cancel to ~1e-13/h near t = 1 (W ~ (1 - t)^6.5 for C4)
        assert theory.planar_kernel(y, H_, dim, kernel) == pytest.approx(direct, rel=1e-10,
                                                                         abs=2e-14)
    total = 2 * quad(lambda y: theory.planar_kernel(y, H_, dim, kernel), 0, H_, epsabs=0,
                     epsrel=1e-13, limit=200)[0]
    assert abs(total - 1) < 1e-12
    assert theory.planar_kernel(-H_ * 1.0001, H_, dim, kernel) == 0.0
    y = np.linspace(-1.2 * H_, 1.2 * H_, 49)
    np.testing.assert_array_equal(theory.planar_kernel(y, H_, dim, kernel),
                                  theory.planar_kernel(-y, H_, dim, kernel))


def _fourier_transform_of_w(k, kernel, dim):
    """The d-dimensional Fourier transform of w at |k|: the Hankel (2d) or sinc (3d) transform."""
    if dim == 2:
        weight = lambda r: 2 * math.pi * r * j0(k * r)  # noqa: E731
    else:
        weight = lambda r: 4 * math.pi * r * r * np.sinc(k * r / math.pi)  # noqa: E731
    return quad(lambda r: weight(r) * theory.smoothing_kernel(r, H_, dim, kernel), 0, H_,
                epsabs=1e-14, epsrel=1e-12, limit=400)[0]


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", theory.KERNELS)
def test_fourier_transform_sign(kernel, dim):
    """kernel_transform is the d-dimensional Fourier transform of w (to 1e-12 of W-hat(0) = 1,
    up to kh = 60).  Lucy's is negative for 15.79 <= kh <= 16.65 (2d) and 9.56 <= kh <= 11.22
    (3d) and positive just outside; the Wendland functions of the dimension are positive
    definite (Wendland 1995): W-hat > 0 up to kh = 60, where its power-law tail (2d C2 3e-6,
    3d C4 4e-8) is still far above the quadrature's error (~1e-14)."""
    kh = np.array([0.0, 0.5, 3.0, 9.83, 10.2, 16.2, 25.6, 40.0, 60.0])
    got = theory.kernel_transform(kh / H_, H_, dim, kernel=kernel)
    want = np.array([_fourier_transform_of_w(k, kernel, dim) for k in kh / H_])
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    scan = theory.kernel_transform(np.linspace(0.0, 60.0, 3001) / H_, H_, dim, kernel=kernel)
    if kernel == "lucy":
        lo, hi = {2: (15.79, 16.65), 3: (9.56, 11.22)}[dim]
        band = theory.kernel_transform(np.linspace(lo, hi, 50) / H_, H_, dim)
        assert np.all(band < 0) and band.min() < {2: -6e-5, 3: -1.7e-3}[dim]
        outside = theory.kernel_transform(np.array([lo - 0.02, hi + 0.02]) / H_, H_, dim)
        assert np.all(outside > 0)
    else:
        assert np.all(scan > 1e-9)
        assert np.all(np.diff(scan[:500]) < 0)          # decreasing up to kh = 10


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", theory.KERNELS)
def test_second_moment_of_every_kernel(kernel, dim):
    """int y^2 W dy (from the planar projection) = (1/d) int r^2 w d^d r (from w itself)."""
    m2_planar = 2 * quad(lambda y: y * y * theory.planar_kernel(y, H_, dim, kernel), 0, H_,
                         epsabs=0, epsrel=1e-13)[0]
    m2_w = quad(lambda r: r * r * theory.smoothing_kernel(r, H_, dim, kernel) * SHELL[dim](r),
                0, H_, epsabs=0, epsrel=1e-13)[0] / dim
    assert theory.second_moment(H_, dim, kernel) == pytest.approx(m2_planar, rel=1e-10)
    assert theory.second_moment(H_, dim, kernel) == pytest.approx(m2_w, rel=1e-10)


@pytest.mark.parametrize("dim,T", [(2, 0.8), (3, 0.7)])
@pytest.mark.parametrize("kernel", WENDLAND)
def test_wendland_bulk_ends_are_maxwell_coexistence(kernel, dim, T):
    """The coexistence densities do not depend on the kernel: the profile's free bulk ends are
    vdw.coexistence's; gamma is below Lucy's (the Wendland kernels are narrower: smaller m2)."""
    p = theory.planar_interface(T, dim=dim, kernel=kernel)
    co = vdw.coexistence(T)
    assert p.kernel == kernel
    assert abs(p.rho_l - co.rho_liquid) < 1e-7 and abs(p.rho_g - co.rho_gas) < 1e-7
    assert abs(p.mu - float(vdw.chemical_potential(co.rho_liquid, T))) < 1e-7
    outer = np.abs(p.y) > 0.6 * p.L
    step = np.where(p.y < 0, co.rho_liquid, co.rho_gas)
    assert np.max(np.abs(p.rhobar - step)[outer]) < 1e-6
    assert 0 < p.gamma < theory.surface_tension(T, dim=dim)
    assert p.filter_energy < 5e-4 * p.gamma     # 1.3e-4 for C4 in 3d at T = 0.7


def test_wendland_gamma_scales_with_the_kernel_ranges():
    """gamma(2h, 2H) = 2 gamma(h, H) exactly (dy and L in units of h), as for Lucy's kernel."""
    T = 0.8
    g1 = theory.surface_tension(T, H_, HH, 3, kernel="wendland/c4")
    g2 = theory.surface_tension(T, 2 * H_, 2 * HH, 3, kernel="wendland/c4")
    assert g2 == pytest.approx(2 * g1, rel=1e-10)


def test_wendland_square_gradient_limit_near_tc():
    """Near T_c gamma -> the square-gradient gamma_sg, whose K = a m2(H) - m2(h) kT b/(1 -
    b rho)^2 holds the kernel's second moments: both scale with the kernel's m2/h^2, so
    gamma_sg(C2)/gamma_sg(Lucy) = sqrt((5/72)/(5/56)) at every T (2d)."""
    T = TC * (1 - 0.01)
    p = theory.planar_interface(T, dim=2, kh_c=3.0, kh_band=4.5, dy=H_ / 4, kernel="wendland/c2")
    sg = theory.square_gradient_tension(T, H_, HH, 2, kernel="wendland/c2")
    assert abs(p.gamma / sg - 1) < 2e-3
    assert sg / theory.square_gradient_tension(T, H_, HH, 2) == pytest.approx(math.sqrt(56 / 72),
                                                                              rel=1e-10)


def test_wendland_tolman_length_uses_the_interfaces_kernel():
    """G_H = (a m2(H)/4)(rho_l^2 - rho_g^2) holds for any kernel, with that kernel's m2."""
    p = theory.planar_interface(1.0, dim=3, kh_c=math.inf, kernel="wendland/c4")
    tl = theory.tolman_length(p)
    co = p.coexistence
    m2 = theory.second_moment(HH, 3, "wendland/c4")
    assert tl.smoothing_H == pytest.approx(2.0 * m2 / 4 * (co.rho_liquid ** 2 - co.rho_gas ** 2),
                                           rel=1e-8)
    assert abs(tl.delta) < 0.05 * HH


# --- an independent solution in real space ------------------------------------------------

def _projection_by_quadrature(u, rng, dim, kernel):
    """W(u) = int w over the line (2d) or plane (3d) transverse to u, by adaptive quadrature of
    w (not planar_kernel's closed forms)."""
    s_max = math.sqrt(max(rng * rng - u * u, 0.0))
    w = lambda r: float(theory.smoothing_kernel(r, rng, dim, kernel))  # noqa: E731
    if s_max == 0.0:
        return 0.0
    if dim == 2:
        return 2 * quad(lambda x: w(math.hypot(x, u)), 0, s_max, epsabs=0, epsrel=1e-12)[0]
    return 2 * math.pi * quad(lambda s: w(math.hypot(s, u)) * s, 0, s_max, epsabs=0,
                              epsrel=1e-12)[0]


def _mirror_convolution(N, dy, rng, dim, kernel):
    """The trapezoid rule for W * f on the grid, f mirrored at both ends (a reflecting box), the
    weights summed to one (a uniform state stays uniform).  Self-adjoint with the trapezoid
    weights, so the gradient of the discrete F is the Euler-Lagrange expression."""
    m = int(round(rng / dy))
    c = dy * np.array([_projection_by_quadrature(n * dy, rng, dim, kernel) for n in range(m + 1)])
    c /= c[0] + 2 * c[1:].sum()
    M = np.zeros((N, N))
    i = np.arange(N)
    for n in range(-m, m + 1):
        j = np.abs(i + n)
        np.add.at(M, (i, np.where(j > N - 1, 2 * (N - 1) - j, j)), c[abs(n)])
    return M


def real_space_gamma(T, dim, kernel, h=H_, H=HH, dy=None, tol=1e-11, max_iter=100, a=2.0, b=0.5):
    """gamma of the planar interface by a direct minimisation of the discretised functional in
    real space: rho at every point of a grid (dy = h/8), no band, no filter, the convolutions by
    the trapezoid rule with W from quadrature of w, F minimised at fixed mass (equimolar
    surface at y = 0) by Newton's method in ln rho.  Shares with planar_interface only the
    functional (psi written out here) and vdw.coexistence.  Well posed for the Wendland kernels
    only (their W-hat > 0); at T = 0.6 in 3d the minimiser empties a thin layer on the vapour
    side (rho -> 0; the gradient there vanishes with rho).  Returns (gamma, iterations)."""
    dy = h / 8 if dy is None else dy
    L = 12 * H + 4 * H / math.sqrt(1 - T / TC)
    n = int(math.ceil(L / dy))
    N = 2 * n + 1
    y = dy * (np.arange(N) - n)
    wq = np.full(N, dy)
    wq[0] = wq[-1] = dy / 2
    Mh, MH = (_mirror_convolution(N, dy, r, dim, kernel) for r in (h, H))
    psi = lambda r: T * (1 - math.log(T)) - T * np.log(1 / r - b)     # noqa: E731
    d1 = lambda r: T / (r * (1 - b * r))                               # noqa: E731
    d2 = lambda r: -T * (1 - 2 * b * r) / (r * r * (1 - b * r) ** 2)   # noqa: E731
    co = vdw.coexistence(T)
    rl, rg = co.rho_liquid, co.rho_gas
    step = np.where(y < 0, rl, rg)
    step[n] = 0.5 * (rl + rg)
    M0 = wq @ step

    def state(phi):
        e = np.exp(phi - phi.max())
        rho = M0 * e / (wq @ e)
        return rho, Mh @ rho, MH @ rho

    def F(phi):
        rho, rb, rH = state(phi)
        return wq @ (rho * psi(rb) - a * rho * rH)

    phi = np.log(rg + (rl - rg) * 0.5 * (1 - np.tanh(y / (0.5 * H))))
    for it in range(max_iter):
        rho, rb, rH = state(phi)
        E = psi(rb) + Mh @ (rho * d1(rb)) - 2 * a * rH
        g = wq * rho * (E - wq @ (rho * E) / M0)                       # dF/dphi
        if np.max(np.abs(g)) < tol:
            break
        A = d1(rb)[:, None] * Mh + Mh * d1(rb) + Mh @ ((rho * d2(rb))[:, None] * Mh) - 2 * a * MH
        v = wq * rho / M0                                               # dln rho/dphi = 1 - 1 v^T
        X = (wq * rho)[:, None] * (A * rho - np.outer(A @ rho, v)) + np.diag(g) - np.outer(g, v)
        Hs = X - np.outer(v, X.sum(axis=0))
        Hs = 0.5 * (Hs + Hs.T)[:-1, :-1]                  # phi at the vapour end fixed (gauge)
        sigma = 0.0
        while True:
            try:
                d = -cho_solve(cho_factor(Hs + sigma * np.eye(N - 1)), g[:-1])
                break
            except np.linalg.LinAlgError:
                sigma = max(10 * sigma, 1e-8 * np.max(np.abs(np.diag(Hs))))
        d = np.append(d, 0.0)
        F0, lam = F(phi), 1.0
        while not (np.all(state(phi + lam * d)[1] < 1 / b)
                   and F(phi + lam * d) <= F0 + 1e-4 * lam * (g @ d) + 1e-14 * abs(F0)):
            lam /= 2
            assert lam > 1e-12, f"line search failed (gradient {np.max(np.abs(g)):.1e})"
        phi = phi + lam * d
    else:
        raise AssertionError(f"no convergence (gradient {np.max(np.abs(g)):.1e})")
    rho, rb, rH = state(phi)
    om = rho * psi(rb) - a * rho * rH - float(vdw.chemical_potential(rl, T)) * rho + co.p_sat
    return float(wq @ om), it


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", WENDLAND)
def test_wendland_gamma_against_a_real_space_minimisation(kernel, dim):
    """The spectral solver (band kh < 12 or 9, filter above kh_c = 8, exact multipliers from
    planar_kernel) against real_space_gamma (every grid point free, no filter, W by quadrature
    of w).  Required: 0.5 %; they agree to ~1e-5 at T = 0.8 (the filter's bias, doc/theory.md,
    and the trapezoid rule's error at dy = h/8)."""
    T = 0.8
    g, _ = real_space_gamma(T, dim, kernel)
    assert g == pytest.approx(theory.surface_tension(T, dim=dim, kernel=kernel), rel=1e-4)


@pytest.mark.parametrize("kernel", WENDLAND)
def test_wendland_tolman_length_against_spherical_drops(kernel):
    """As test_tolman_length_against_spherical_drops, with the Wendland kernel in the planar
    profile, tolman_length and spherical_drop (T = 1.0, R = 120 and 240 extrapolated)."""
    T = 1.0
    p = theory.planar_interface(T, dim=3, kh_c=math.inf, kernel=kernel)
    tl = theory.tolman_length(p)
    d = {R: theory.spherical_drop(T, R, planar=p) for R in (120.0, 240.0)}
    delta_R = {R: (1 - dr.gamma_s / p.gamma) * dr.R_s / 2 for R, dr in d.items()}
    assert 2 * delta_R[240.0] - delta_R[120.0] == pytest.approx(tl.delta, abs=0.01)
    assert abs(tl.delta) < 0.05 * HH and abs(tl.delta_mechanical - tl.delta) > 0.3 * HH
    with pytest.raises(ValueError, match="kernel"):
        theory.spherical_drop(T, 120.0, planar=p, kernel="lucy")
