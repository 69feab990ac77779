"""spam_analysis.wetting: contact angles from the SPH density of sessile drops.

Exact cases: lattices of unit-mass particles filling a circular (2d) or spherical (3d) cap of a
known angle on the wall y = 0 (z = 0), so that the mid-density contour is the cap's boundary to
within the lattice's roughness; the analysis must return the cap's angle, also when the drop
straddles a periodic boundary along the wall."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO
from helpers import cap
from spam_analysis import wetting

NEEDS_LAMMPS = False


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


def wall_rows(width, spacing, rows, top):
    xs = np.arange(0.0, width, spacing)
    return np.array([(x, top - k * spacing) for k in range(rows) for x in xs])


def test_wall_surface_is_half_a_spacing_above_the_top_row():
    assert wetting.wall_surface(wall_rows(10.0, 0.8, 4, 2.0)) == pytest.approx(2.4)
    with pytest.raises(ValueError, match="one layer"):
        wetting.wall_surface(wall_rows(10.0, 0.8, 1, 2.0))


def test_sessile_drop_finds_the_wall_and_the_liquid_density():
    # a 90 degree cap (spacing 0.5, so rho_l = 4) whose wall surface is 0: rows at -0.25, -0.75, ..
    drop = cap(90.0, 25.0, 0.5, 2)
    wall = wall_rows(80.0, 0.5, 6, -0.25) - [40.0, 0.0]
    positions = np.r_[drop, wall]
    types = np.r_[np.ones(len(drop), int), np.full(len(wall), 2)]
    res, surface, rho_l = wetting.sessile_drop(positions, types, {1: 1.0, 2: 1.0}, h=3.0)
    assert surface == pytest.approx(0.0)
    assert rho_l == pytest.approx(4.0, rel=0.01)
    assert res.theta == pytest.approx(90.0, abs=0.5)


def test_command_line_reads_the_run(tmp_path):
    drop = cap(120.0, 20.0, 0.5, 2) + [50.0, 0.0]
    wall = wall_rows(100.0, 0.5, 6, -0.25)
    atoms = np.r_[drop, wall]
    types = np.r_[np.ones(len(drop), int), np.full(len(wall), 2)]
    lines = []
    for step in (0, 100):
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(atoms)),
                  "ITEM: BOX BOUNDS pp pp pp", "0 100", "-5 60", "-0.5 0.5", "ITEM: ATOMS id type x y"]
        lines += [f"{k + 1} {t} {x:.8g} {y:.8g}" for k, (t, (x, y)) in enumerate(zip(types, atoms))]
    (tmp_path / "sessile.dump").write_text("\n".join(lines) + "\n")
    (tmp_path / "log.lammps").write_text("dimension       2\nmass            1 1.0\nmass            2 1.0\n"
                                         "pair_style      spam/vdw h 3.0 H 6.0\n")
    env = dict(os.environ, PYTHONPATH=str(REPO / "python"))
    proc = subprocess.run([sys.executable, "-m", "spam_analysis.wetting", "log.lammps", "sessile.dump"],
                          cwd=tmp_path, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    theta = float(proc.stdout.split("contact angle: ")[1].split()[0])
    assert theta == pytest.approx(120.0, abs=0.5)
    assert "(2 snapshots)" in proc.stdout


def bridge_sites(half_width, tilt, bow, gap, spacing):
    """Lattice sites (spacing apart, half a spacing from the walls y = 0 and y = gap) between the
    menisci x = +-half_width + tilt s +- bow s^2, s = y - gap/2: a bridge leaning by tilt and
    widening (bow > 0) towards the walls."""
    g = np.arange(-3 * half_width, 3 * half_width, spacing) + 0.5 * spacing
    ys = np.arange(0.5 * spacing, gap, spacing)
    X, Y = np.meshgrid(g, ys, indexing="ij")
    s = Y - 0.5 * gap
    keep = np.abs(X - tilt * s) < half_width + bow * s * s
    return np.c_[X[keep], Y[keep]]


@pytest.mark.parametrize("lean", [0.0, 10.0])
def test_a_tilted_bridge_advances_and_recedes_by_its_tilt(lean):
    """A parallelogram leaning by `lean` degrees towards +x at the top: its sides meet the walls
    at 90 + lean (bottom right, top left) and 90 - lean (bottom left, top right)."""
    sites = bridge_sites(15.0, math.tan(math.radians(lean)), 0.0, 30.0, 0.5)
    res = wetting.bridge_angles(sites, 1.0, 3.0, (0.0, 30.0), rho_l=4.0)
    # measured 90.0 and 99.90 / 80.10
    np.testing.assert_allclose(res.advancing, [90.0 + lean] * 2, atol=0.5)
    np.testing.assert_allclose(res.receding, [90.0 - lean] * 2, atol=0.5)


def test_a_concave_bridge_meets_both_walls_at_the_angle_of_its_menisci():
    """Menisci x = +-(15 + c s^2) meet the walls at s = +-15 with the slope 30 c: all four angles
    are 90 - atan(30 c); with tan(15 degrees) = 30 c, 75 degrees."""
    c = math.tan(math.radians(15.0)) / 30.0
    res = wetting.bridge_angles(bridge_sites(15.0, 0.0, c, 30.0, 0.5), 1.0, 3.0, (0.0, 30.0), rho_l=4.0)
    # measured 74.34: the lattice's edge is not quite the mid-density contour where it curves
    np.testing.assert_allclose(list(res.angles.values()), [75.0] * 4, atol=0.75)


def test_bridge_finds_both_walls_across_the_periodic_boundary():
    """bridge(): the walls' surfaces half a spacing beyond their rows next to the fluid, rho_l
    from the bridge's middle, the bridge straddling x = 0 of a periodic box; single fluid atoms
    on the walls beside the bridge (as in examples/sheared_drop) move neither."""
    sites = bridge_sites(15.0, math.tan(math.radians(10.0)), 0.0, 30.0, 0.5) + [50.0, 0.0]
    lone = np.array([(x, y) for x in np.arange(2.0, 28.0, 2.0) for y in (0.25, 29.75)])
    sites = np.r_[sites, lone, lone + [70.0, 0.0]]
    walls = np.r_[wall_rows(100.0, 0.5, 6, -0.25), wall_rows(100.0, 0.5, 6, 30.25 + 2.5)]
    atoms = np.r_[sites, walls]
    atoms[:, 0] = (atoms[:, 0] + 50.0) % 100.0                   # the bridge now at x = 0 = 100
    types = np.r_[np.ones(len(sites), int), np.full(len(walls), 2)]
    res = wetting.bridge(atoms, types, {1: 1.0, 2: 1.0}, 3.0, periodic=100.0)
    assert res.walls == pytest.approx((0.0, 30.0))
    assert res.rho_l == pytest.approx(4.0, rel=0.01)
    np.testing.assert_allclose(res.advancing + res.receding, [100.0, 100.0, 80.0, 80.0], atol=0.5)


def test_a_fluid_that_does_not_bridge_the_walls_is_an_error():
    with pytest.raises(ValueError, match="closer than twice"):
        wetting.bridge_angles(bridge_sites(15.0, 0.0, 0.0, 5.0, 0.5), 1.0, 3.0, (0.0, 5.0), rho_l=4.0)
    drop, wall = cap(90.0, 10.0, 0.5, 2) + [50.0, 0.0], wall_rows(100.0, 0.5, 4, -0.25)
    with pytest.raises(ValueError, match="a wall below and a wall above"):          # a sessile drop
        wetting.bridge(np.r_[drop, wall], np.r_[np.ones(len(drop), int), np.full(len(wall), 2)],
                       {1: 1.0, 2: 1.0}, 3.0)
