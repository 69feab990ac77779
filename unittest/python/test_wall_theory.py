"""spam_analysis.wall_theory: the mean-field fluid against a SPAM wall and Young's angle.

Exact cases: a wall of the liquid's mass density with the fluid's own cohesion continues the
liquid (the profile is the bulk's up to the wall, and its tension has a closed form); for the
free interface the mechanical tension is the variational one (an identity of the Euler-Lagrange
equation).  Then what must hold of any solution: the force balance the theory integrates, the
order of the angles, and the finite drop's approach to Young's angle."""
import math

import numpy as np
import pytest

from spam_analysis import theory, vdw, wall_theory

NEEDS_LAMMPS = False

T = 0.6
RHO_L = vdw.coexistence(T).rho_liquid


def first_moment(R, dim):
    """int_0^R y W_R(y) dy = int_0^inf S(y) dy, S the part of the kernel below a plane."""
    y, wq = theory._half_line_nodes(R)
    return float(np.sum(y * theory.planar_kernel(y, R, dim) * wq))


@pytest.mark.parametrize("dim", [2, 3])
def test_a_wall_that_continues_the_liquid_leaves_it_uniform(dim):
    s = wall_theory.wall_interface(T, RHO_L, theory.A, "liquid", dim=dim)
    # the wall's mass fills the fluid's kernels, the mirror pressure and the wall's cohesion
    # stand in for the missing liquid: rho = rho_l up to the wall (measured 2e-11)
    assert np.max(np.abs(s.rho / RHO_L - 1.0)) < 1e-9
    assert np.max(np.abs(s.rhobar / RHO_L - 1.0)) < 1e-9
    # the fluid pairs across y = 0 are missing from p_T: gamma_sl = rho^2 (psi' m1_h - a m1_H)
    # (measured 3.4e-5 and 3.8e-5 relative at dy = h/16, 2.3e-6 at h/32)
    h, H = 5.0, 10.0
    exact = RHO_L ** 2 * (theory._dpsi(RHO_L, T, theory.B, theory.K) * first_moment(h, dim)
                          - theory.A * first_moment(H, dim))
    assert s.gamma == pytest.approx(exact, rel=1e-4)
    assert s.adsorption == pytest.approx(0.0, abs=1e-8)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_mechanical_tension_of_the_free_interface_is_the_variational_one(dim):
    pi = theory.planar_interface(T, dim=dim)
    p_T = wall_theory.tangential_pressure(pi.rho, pi.rhobar, pi.rhobar, pi.rhoH, T)
    mechanical = float(np.sum(pi.box.dy * pi.box.tau * (pi.p_coex - p_T)))
    # measured 2e-9 (2d) and 4e-6 (3d: the filter's share of the stationarity)
    assert mechanical == pytest.approx(pi.gamma, rel=2e-5)


@pytest.mark.parametrize("a_fw, phase", [(0.5, "liquid"), (1.5, "liquid"), (1.0, "vapour")])
def test_the_wall_holds_up_the_fluid_with_its_pressure(a_fw, phase):
    """The theory solves the integrated balance E + U = mu.  Its sum rule: the fluid pairs'
    forces cancel, so the wall's forces on the fluid, the mirror -2 psi'(rhobar) d(W_h * rho_w)/dy
    and the cohesion 2 a_fw d(W_H * rho_w)/dy per mass, add up to the bulk's pressure."""
    s = wall_theory.wall_interface(T, RHO_L, a_fw, phase)
    dy = s.y[1] - s.y[0]
    d1 = theory._dpsi(s.rhobar, T, theory.B, theory.K)
    mirror = 2.0 * s.rho * d1 * s.rho_w * theory.planar_kernel(s.y, s.h, 2)
    cohesion = -2.0 * a_fw * s.rho * s.rho_w * theory.planar_kernel(s.y, s.H, 2)
    total = wall_theory._integral_from_wall(mirror + cohesion, dy)
    size = wall_theory._integral_from_wall(mirror, dy)
    # measured |total - p| / size = 0.0059, 0.0068, 0.0166: the short-wavelength filter's share
    # of the balance where the profile is sharp (doc/theory.md, "Walls"); the exact case
    # (a_fw = a) has 2e-5
    assert abs(total - s.p_bulk) < 3e-2 * size
    assert s.U[0] > 0.0 and s.U[s.y > s.h].max() == 0.0


def test_the_contact_angle_falls_as_the_wall_attracts_more():
    angles = [wall_theory.young_angle(T, RHO_L, a_fw).theta for a_fw in (0.5, 1.0, 1.5)]
    assert angles[0] > angles[1] > angles[2]
    assert 90.0 < angles[1] < angles[0] < 180.0 and 0.0 < angles[2] < 90.0


def test_an_empty_vapour_side_moves_the_angle_little_at_low_vapour_density():
    full = wall_theory.young_angle(T, RHO_L, 1.0)
    empty = wall_theory.young_angle(T, RHO_L, 1.0, vapour="empty")
    assert empty.vapour is None and empty.gamma_sv == 0.0
    assert full.vapour.rho_bulk == pytest.approx(vdw.coexistence(T).rho_gas, rel=1e-10)
    # rho_g = 0.016: gamma_sv = 0.015 against gamma_lv = 3.7 (measured 0.25 degrees)
    assert abs(empty.theta - full.theta) < 1.0
    assert full.cos_theta == pytest.approx((full.gamma_sv - full.gamma_sl) / full.gamma_lv)


@pytest.mark.parametrize("dim, radii", [(2, (20.0, 40.0)), (3, (40.0,))])
def test_a_finite_drop_approaches_young_angle_as_gibbs_adsorption_says(dim, radii):
    """At the drop's Laplace pressure the liquid's wall tension changes by -Gamma_sl dmu
    (Gibbs), so cos(theta_R) - cos(theta) ~ Gamma_sl dmu / gamma_lv, -> 0 as 1/R; a sphere's
    Laplace pressure is twice a circle's."""
    young = wall_theory.young_angle(T, RHO_L, 0.5, dim=dim)
    shifts = []
    for R in radii:
        drop = wall_theory.young_angle(T, RHO_L, 0.5, R=R, dim=dim)
        dmu = drop.liquid.mu - drop.liquid.mu_coex
        # p_l - p_v = (dim - 1) gamma/R, dp = (rho_l - rho_g) dmu to first order (measured 0.4 % off)
        assert dmu == pytest.approx((dim - 1) * young.gamma_lv / (R * (RHO_L - vdw.coexistence(T).rho_gas)),
                                    rel=0.01)
        gibbs = (young.liquid.adsorption - young.vapour.adsorption) * dmu / young.gamma_lv
        # the adsorption changes with mu too: measured 6.1 % off at R = 20, 2.3 % at R = 40 (2d),
        # 6.1 % at R = 40 (3d)
        assert drop.cos_theta - young.cos_theta == pytest.approx(gibbs, rel=0.1)
        shifts.append(drop.cos_theta - young.cos_theta)
    assert all(s < 0.0 for s in shifts)                      # a depleted wall: larger angles
    if len(shifts) == 2:
        assert shifts[0] / shifts[1] == pytest.approx(2.0, rel=0.1)        # measured 1.92


def test_a_wall_denser_than_the_excluded_volume_allows_keeps_the_fluid_off():
    # rho_w = 2.5 > 1/b: the fluid cannot sit at the wall's surface and leaves a gap
    s = wall_theory.wall_interface(0.54, 2.5, 2.0, "liquid", h=3.0)
    assert s.rho[0] < 0.02 * s.rho_bulk
    assert np.all(s.rhobar < 1.0 / theory.B)
    assert s.rhobar_far == pytest.approx(s.rho_bulk, rel=1e-7)


@pytest.mark.parametrize("call, message", [
    (lambda: wall_theory.wall_interface(T, RHO_L, 1.0, "gas"), "phase"),
    (lambda: wall_theory.wall_interface(T, -1.0, 1.0), "rho_w"),
    (lambda: wall_theory.wall_interface(T, RHO_L, 1.0, D=0.0), "D must"),
    (lambda: wall_theory.wall_interface(T, RHO_L, 1.0, kernel="gauss"), "unknown kernel"),
    (lambda: wall_theory.young_angle(T, RHO_L, 1.0, vapour="none"), "vapour"),
    (lambda: wall_theory.laplace_dmu(T, 20.0, 3.0, dim=1), "dim must"),
    (lambda: wall_theory.young_angle(T, RHO_L, 1.0, R=-1.0), "R must"),
])
def test_bad_arguments_are_refused(call, message):
    with pytest.raises(ValueError, match=message):
        call()
