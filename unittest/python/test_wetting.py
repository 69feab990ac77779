"""spam_analysis.wetting: contact angles from the SPH density of sessile drops.

Exact cases: lattices of unit-mass particles filling a circular (2d) or spherical (3d) cap of a
known angle on the wall y = 0 (z = 0), so that the mid-density contour is the cap's boundary to
within the lattice's roughness; the analysis must return the cap's angle, also when the drop
straddles a periodic boundary along the wall."""
import math

import numpy as np
import pytest

from spam_analysis import wetting

NEEDS_LAMMPS = False


def cap(theta, R, spacing, dim):
    """Lattice sites (spacing apart, offset by half a spacing from the wall) inside the cap of
    radius R and contact angle theta (degrees) on the wall at 0."""
    yc = -R * math.cos(math.radians(theta))
    g = np.arange(-R - spacing, R + spacing, spacing) + 0.5 * spacing
    up = np.arange(0.5 * spacing, R + yc + spacing, spacing)
    grids = np.meshgrid(*([g] * (dim - 1) + [up]), indexing="ij")
    sites = np.column_stack([a.ravel() for a in grids])
    centre = np.zeros(dim)
    centre[-1] = yc
    return sites[np.linalg.norm(sites - centre, axis=1) < R]


@pytest.mark.parametrize("theta", [45.0, 90.0, 135.0])
def test_2d_cap_angle_recovered(theta):
    sites = cap(theta, 30.0, 0.5, 2)
    res = wetting.contact_angle(sites, 1.0, h=3.0, wall=0.0, rho_l=4.0, dim=2)
    # measured 45.14, 90.17, 134.78; the fit sees only the interface farther than h from the wall
    assert res.theta == pytest.approx(theta, abs=0.5)
    assert res.R == pytest.approx(30.0, rel=0.01)
    assert np.all(res.points[:, 1] > 3.0)


@pytest.mark.parametrize("theta,R,spacing", [(45.0, 30.0, 1.0), (90.0, 15.0, 0.75), (135.0, 15.0, 0.75)])
def test_3d_cap_angle_recovered(theta, R, spacing):
    sites = cap(theta, R, spacing, 3)
    res = wetting.contact_angle(sites, 1.0, h=3.0, wall=0.0, rho_l=spacing ** -3, dim=3, rays=400)
    # measured 45.5, 90.1, 135.5: a cap needs a height of a few h (at R = 15 the 45 degree cap,
    # 1.5 h high, comes out at 48)
    assert res.theta == pytest.approx(theta, abs=1.0)


def test_drop_across_the_periodic_boundary():
    sites = cap(60.0, 20.0, 0.5, 2)
    whole = wetting.contact_angle(sites, 1.0, h=3.0, wall=0.0, rho_l=4.0)
    split = sites.copy()
    split[:, 0] = (split[:, 0] + 35.0) % 50.0          # centred at x = 35 of 50: part wraps
    assert (split[:, 0] < 10.0).any() and (split[:, 0] > 40.0).any()
    wrapped = wetting.contact_angle(split, 1.0, h=3.0, wall=0.0, rho_l=4.0, periodic=(50.0,))
    assert wrapped.theta == pytest.approx(whole.theta, abs=1e-6)


def test_a_satellite_droplet_is_not_the_drop():
    sites = cap(60.0, 20.0, 0.5, 2)
    alone = wetting.contact_angle(sites, 1.0, h=3.0, wall=0.0, rho_l=4.0)
    g = np.arange(0.25, 4.0, 0.5)
    blob = np.array([(x, y) for x in g + 10.0 for y in g + 20.0])   # beyond the cap's top
    res = wetting.contact_angle(np.r_[sites, blob], 1.0, h=3.0, wall=0.0, rho_l=4.0)
    assert res.theta == pytest.approx(alone.theta, abs=1.0)


def test_wall_plane_moves_the_angle_as_the_geometry_says():
    sites = cap(90.0, 30.0, 0.5, 2)
    raised = wetting.contact_angle(sites, 1.0, h=3.0, wall=1.0, rho_l=4.0)
    # the same circle cut 1 higher: cos(theta) = 1/R
    assert raised.theta == pytest.approx(math.degrees(math.acos(1.0 / 30.0)), abs=0.5)


def test_a_cap_too_thin_for_the_exclusion_is_an_error():
    sites = cap(20.0, 20.0, 0.5, 2)                     # 1.2 high: all of it within h of the wall
    with pytest.raises(ValueError, match="too few for a fit"):
        wetting.contact_angle(sites, 1.0, h=3.0, wall=0.0, rho_l=4.0)


def test_blocks_give_the_mean_and_its_standard_error():
    snaps = [(cap(theta, 30.0, 0.5, 2), 1.0) for theta in (80.0, 90.0, 100.0)]
    res = wetting.contact_angle_blocks(snaps, h=3.0, wall=0.0, rho_l=4.0)
    assert res.n == 3
    assert res.theta == pytest.approx(np.mean(res.angles))
    assert res.theta_err == pytest.approx(np.std(res.angles, ddof=1) / math.sqrt(3))
    assert res.theta == pytest.approx(90.0, abs=0.5) and res.theta_err == pytest.approx(10 / math.sqrt(3), rel=0.05)
