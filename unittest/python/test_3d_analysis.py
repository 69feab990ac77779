"""compute spam/radial and compute spam/shape with dimension 3.

- spam/radial against an independent numpy evaluation of its documented 3d definition
  (Fibonacci points on spherical shells, periodic skipping, the r^2-weighted far field, the
  equimolar radius R^3 = 3/(rho_l - rho_g) int (rho - rho_g) r^2 dr, gamma = (p_l - p_g) R / 2)
- a ball cut from a lattice: int rho dV = N m, so R^3 = 3 N m / (4 pi rho_l) up to the
  quadrature; moving it across the periodic boundaries changes nothing
- spam/shape on a rigid rotation about an oblique axis: L = I omega, extents along x, y, z
- 3d input errors
"""
import re

import numpy as np
import pytest

from conftest import commands, gather, new_lammps, run_lmp, system3d
from helpers import extract, lucy3_w

H3 = 2.5
GOLDEN = np.pi * (3.0 - np.sqrt(5.0))
RUN = """
fix             int all spam/rk4 temp 0.54
velocity        all create 0.3 4928 dist gaussian loop geom
compute         spam all spam/atom
compute         xu all property/atom xu yu zu
"""


def shell_points(r, n):
    z = 1.0 - (2.0 * np.arange(n) + 1.0) / n
    rxy = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = GOLDEN * np.arange(n)
    return r * np.stack([rxy * np.cos(phi), rxy * np.sin(phi), z], axis=1)


def reference3d(x, xu, m, rho, temp, press, box, h, rmax, nbins, npoints=None, far=None):
    """The documented 3d definition of compute spam/radial, evaluated directly; box: the
    period per dimension (all periodic here)."""
    period = np.asarray(box, dtype=float)

    def minimg(d):
        return d - period * np.round(d / period)

    mass = m.sum()
    c = (m[:, None] * xu).sum(axis=0) / mass
    for _ in range(100):
        shift = (m[:, None] * minimg(x - c)).sum(axis=0) / mass
        c = c + shift
        if np.abs(shift).max() <= 1e-13 * period.max():
            break
    d = minimg(x - c)
    weights = np.stack([m, m * temp / rho, m * press / rho], axis=1)

    def at(points):
        dist = np.linalg.norm(minimg(points[:, None, :] - d[None, :, :]), axis=2)
        return lucy3_w(dist, h) @ weights

    dr = rmax / nbins
    r = (np.arange(nbins) + 0.5) * dr
    centre = at(np.zeros((1, 3)))[0]
    prof = np.full((nbins, 3), np.nan)
    npts, nvalid = np.zeros(nbins), np.zeros(nbins)
    for k in range(nbins):
        npts[k] = npoints if npoints else max(32, int(np.ceil(16.0 * np.pi * r[k] ** 2 / h**2)))
        pts = shell_points(r[k], int(npts[k]))
        ok = np.all(np.abs(pts) <= period / 2, axis=1)
        nvalid[k] = ok.sum()
        if ok.any():
            prof[k] = at(pts[ok]).mean(axis=0)
    far = max(0.0, rmax - h) if far is None else far
    use = ((np.arange(nbins) + 1) * dr > far) & (nvalid > 0)
    wk = r[use] ** 2 * nvalid[use] / npts[use]
    rho_g, p_g = (wk @ prof[use][:, [0, 2]]) / wk.sum()
    ok = nvalid > 0
    rr = np.concatenate([[0.0], r[ok]])
    f = np.concatenate([[0.0], (prof[ok, 0] - rho_g) * r[ok] ** 2])
    radius = np.cbrt(3.0 * np.trapz(f, rr) / (centre[0] - rho_g))
    vec = np.array([centre[0], rho_g, radius, centre[2], p_g, (centre[2] - p_g) * radius / 2.0])
    return vec, np.column_stack([r, prof])


@pytest.mark.parametrize("options,npoints,far", [
    ("rmax 11 nbins 11", None, None),
    ("rmax 9 nbins 12 nangle 60 far 3", 60, 3.0),
])
def test_radial_matches_direct_evaluation(options, npoints, far):
    lmp = new_lammps()
    commands(lmp, system3d())
    # a short run, then the cube straddles three periodic boundaries
    commands(lmp, "displace_atoms all move 10.3 -9.7 11.1 units box\n" + RUN +
             f"compute rad all spam/radial {options}\nrun 10")
    vec, arr = extract(lmp, "rad")
    x = gather(lmp, "x", 3)
    xu = gather(lmp, "c_xu", 3)
    fields = gather(lmp, "c_spam", 16)
    lmp.close()
    opts = dict(zip(options.split()[::2], options.split()[1::2]))
    ref_vec, ref_arr = reference3d(x, xu, np.ones(len(x)), fields[:, 0], fields[:, 1], fields[:, 2],
                                   [24.0] * 3, H3, float(opts["rmax"]), int(opts["nbins"]), npoints, far)
    assert np.ptp(fields[:, 1]) > 1e-3 and np.ptp(fields[:, 0]) > 0.1
    assert ref_vec[1] > 0.0 if far else True    # the far field is not empty with far 3
    np.testing.assert_allclose(arr, ref_arr, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(vec, ref_vec, rtol=1e-10, atol=1e-12)


BALL = """
units           lj
dimension       3
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sc 1.0
region          box block 0 30 0 30 0 30 units box
create_box      1 box
region          ball sphere 15 15 15 8.0 units box
create_atoms    1 region ball
mass            * 1.0
pair_style      spam/vdw h 2.5 H 5.0
pair_coeff      * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
neighbor        0.8 bin
fix             int all spam/rk4 temp 0.54
compute         spam all spam/atom
compute         rad all spam/radial rmax 14 nbins 56
"""


@pytest.fixture(scope="module")
def ball():
    def run(move):
        lmp = new_lammps()
        commands(lmp, BALL)
        if move:
            lmp.command("displace_atoms all move 14.6 -13.3 15.2 units box")
        lmp.command("run 0")
        vec, arr = extract(lmp, "rad")
        fields = gather(lmp, "c_spam", 16)
        natoms = lmp.get_natoms()
        lmp.close()
        return vec, arr, fields, natoms
    return run(False), run(True)


def test_ball_equimolar_radius_and_laplace_factor(ball):
    vec, arr, fields, natoms = ball[0]
    rho_l, rho_g, radius, p_l, p_g, gamma = vec
    assert rho_l == pytest.approx(fields[:, 0].max(), rel=1e-12)    # the centre is a lattice site
    assert rho_g == 0.0 and p_g == 0.0
    # int rho dV = N m; the trapezoid on 56 bins is accurate to (dr/h)^2
    assert radius == pytest.approx(np.cbrt(3.0 * natoms / (4.0 * np.pi * rho_l)), rel=3e-3)
    assert abs(radius - 8.0) < 0.4
    assert gamma == pytest.approx((p_l - p_g) * radius / 2.0, rel=1e-14)
    assert arr[arr[:, 0] > 8.0 + 2.5 + 1.0, 1:].max() == 0.0


def test_ball_across_periodic_boundaries(ball):
    (vec, arr, _, _), (vec_moved, arr_moved, _, _) = ball
    np.testing.assert_allclose(arr_moved, arr, rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(vec_moved, vec, rtol=1e-10, atol=1e-13)


OMEGA = np.array([0.004, -0.006, 0.01])


def test_shape_of_a_rotating_box_of_atoms():
    """A 6 x 8 x 10 block turning rigidly about an oblique axis (and drifting): L about the
    centre is I omega with the block's inertia tensor, the extents are 5, 7, 9."""
    lmp = new_lammps()
    commands(lmp, system3d().replace("region          cube block 8 15.9 8 15.9 8 15.9",
                                     "region          cube block 8 13.9 8 15.9 8 17.9"))
    commands(lmp, "compute shape all spam/shape")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n].copy()
    c = x.mean(axis=0)
    lmp.numpy.extract_atom("v")[:n] = np.cross(OMEGA, x - c) + np.array([0.1, -0.2, 0.05])
    lmp.command("displace_atoms all move 12.0 12.0 12.0 units box")    # across the boundaries
    lmp.command("spam_temp all 0.6")
    lmp.command("run 0")
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    vec = np.array(lmp.numpy.extract_compute("shape", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))
    lmp.close()
    assert vec.shape == (13,)
    d = x - c
    inertia = (d * d).sum() * np.eye(3) - d.T @ d
    lvec = inertia @ OMEGA
    np.testing.assert_allclose(vec[[11, 12, 5]], lvec, rtol=1e-10)
    np.testing.assert_allclose(vec[6], inertia[2, 2], rtol=1e-12)
    assert vec[7] == pytest.approx(lvec[2] / inertia[2, 2], rel=1e-10)
    np.testing.assert_allclose(vec[[2, 3, 10]], [5.0, 7.0, 9.0], atol=1e-9)
    assert vec[4] == pytest.approx(9.0 / 5.0, rel=1e-10)
    np.testing.assert_allclose((vec[[0, 1, 9]] - (c + 12.0) + 12.0) % 24.0 - 12.0, 0.0, atol=1e-9)
    assert vec[8] == n


ERRORS3D = {
    "rmax beyond half the box": ("compute rad all spam/radial rmax 12.5 nbins 10",
                                 r"Compute spam/radial rmax = 12\.5 exceeds half the periodic box "
                                 r"length 24 along x"),
}


@pytest.mark.parametrize("name", ERRORS3D)
def test_bad_3d_input_gives_clear_error(tmp_path, name):
    text, message = ERRORS3D[name]
    script = system3d() + "fix int all spam/rk4 temp 0.54\n" + text + "\nthermo_style custom step c_rad[1]\nrun 0\n"
    proc = run_lmp(script, tmp_path, check=False)
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    assert proc.returncode != 0 and errors, proc.stdout[-2000:]
    assert re.search(message, errors[0]), errors[0]
