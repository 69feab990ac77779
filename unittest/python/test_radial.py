"""compute spam/radial: radial profiles by the SPAM sum of Eq. (1) and the Laplace analysis of
Eqs. (16)-(17).

- an independent numpy evaluation of the documented definition (centre, ring points, periodic
  skipping, far field, trapezoid), on a drop that straddles the periodic boundaries after a short
  run, and on free boundaries
- a perfect periodic lattice: every interpolated value lies within the lattice-sum bounds of
  Lucy's kernel, rings beyond the box corners are NaN
- a disk cut from a lattice: int rho dA = N m, so R^2 = N m / (pi rho_l) up to the quadrature,
  and R equals the disk radius within the lattice resolution; moving the disk across the
  periodic boundaries changes nothing
- 1 and 4 MPI ranks agree to round-off; a new run at the same step re-evaluates
- input errors
"""
import re
from functools import partial

import numpy as np
import pytest

from conftest import commands, gather, new_lammps, run_lmp, system, thermo_table
from helpers import extract, kernel_w

H = 3.0
RUN = """
fix             int all spam/rk4 temp 0.54
velocity        all create 0.3 4928 dist gaussian loop geom
compute         spam all spam/atom
compute         xu all property/atom xu yu
"""


def lucy_w(r, h):
    q = r / h
    return np.where(q < 1.0, 5.0 / (np.pi * h * h) * (1.0 + 3.0 * q) * (1.0 - q) ** 3, 0.0)


def reference(x, xu, m, rho, temp, press, box, h, rmax, nbins, nangle=None, far=None, w=lucy_w):
    """The documented definition of compute spam/radial, evaluated directly with the kernel w.
    box: per dimension the period, or None if not periodic."""
    period = np.array([np.inf if b is None else b for b in box])

    def minimg(d):
        fin = np.isfinite(period)
        d = d.copy()
        d[..., fin] -= period[fin] * np.round(d[..., fin] / period[fin])
        return d

    mass = m.sum()
    c = (m[:, None] * xu).sum(axis=0) / mass
    for _ in range(100):
        shift = (m[:, None] * minimg(x - c)).sum(axis=0) / mass
        c = c + shift
        if np.abs(shift).max() <= 1e-13 * max([b for b in box if b is not None], default=1.0):
            break
    d = minimg(x - c)
    weights = np.stack([m, m * temp / rho, m * press / rho], axis=1)

    def at(points):
        dist = np.linalg.norm(minimg(points[:, None, :] - d[None, :, :]), axis=2)
        return w(dist, h) @ weights

    dr = rmax / nbins
    r = (np.arange(nbins) + 0.5) * dr
    centre = at(np.zeros((1, 2)))[0]
    prof = np.full((nbins, 3), np.nan)
    npts, nvalid = np.zeros(nbins), np.zeros(nbins)
    for k in range(nbins):
        npts[k] = nangle if nangle else max(8, int(np.ceil(4.0 * (2 * np.pi) * r[k] / h)))
        theta = 2 * np.pi * np.arange(npts[k]) / npts[k]
        pts = r[k] * np.stack([np.cos(theta), np.sin(theta)], axis=1)
        ok = np.all(np.abs(pts) <= period / 2, axis=1)
        nvalid[k] = ok.sum()
        if ok.any():
            prof[k] = at(pts[ok]).mean(axis=0)
    far = max(0.0, rmax - h) if far is None else far
    use = ((np.arange(nbins) + 1) * dr > far) & (nvalid > 0)
    wk = r[use] * nvalid[use] / npts[use]
    rho_g, p_g = (wk @ prof[use][:, [0, 2]]) / wk.sum()
    ok = nvalid > 0
    rr = np.concatenate([[0.0], r[ok]])
    f = np.concatenate([[0.0], (prof[ok, 0] - rho_g) * r[ok]])
    radius = np.sqrt(2.0 * np.trapz(f, rr) / (centre[0] - rho_g))
    vec = np.array([centre[0], rho_g, radius, centre[2], p_g, (centre[2] - p_g) * radius])
    return vec, np.column_stack([r, prof]), c


def drop_state(boundary, displace, extra, kernel=None):
    """The standard square after 20 RK4 steps, moved across the boundaries if displace."""
    lmp = new_lammps()
    commands(lmp, system(boundary=boundary, h=H, H=2 * H, kernel=kernel))
    if displace:
        lmp.command("displace_atoms all move 15.3 12.7 0 units box")
    commands(lmp, RUN + extra + "\nrun 20")
    return lmp


@pytest.mark.parametrize("boundary,displace,options,nangle,far,kernel", [
    ("p p p", True, "rmax 30 nbins 30", None, None, None),   # rings beyond L/2 and the corners
    ("p p p", True, "rmax 18 nbins 24 nangle 40 far 8", 40, 8.0, None),
    ("s s p", False, "rmax 25 nbins 20 far 3", None, 3.0, None),
    ("s s p", False, "rmax 25 nbins 20", None, None, "wendland/c4"),   # the pair style's kernel
])
def test_matches_direct_evaluation(boundary, displace, options, nangle, far, kernel):
    lmp = drop_state(boundary, displace, f"compute rad all spam/radial {options}", kernel)
    vec, arr = extract(lmp, "rad")
    x = gather(lmp, "x", 3)[:, :2]
    xu = gather(lmp, "c_xu", 2)
    fields = gather(lmp, "c_spam", 10)
    boxlo, boxhi, *_, periodic, _ = lmp.extract_box()
    box = [boxhi[k] - boxlo[k] for k in range(2)]
    lmp.close()
    opts = dict(zip(options.split()[::2], options.split()[1::2]))
    ref_vec, ref_arr, _ = reference(x, xu, np.ones(len(x)), fields[:, 0], fields[:, 1], fields[:, 2],
                                    [box[k] if periodic[k] else None for k in range(2)], H,
                                    float(opts["rmax"]), int(opts["nbins"]), nangle, far,
                                    w=lucy_w if kernel is None else partial(kernel_w, kernel, dim=2))
    # the test system is not trivial: T and rho vary, the far field is not empty everywhere
    assert np.ptp(fields[:, 1]) > 1e-3 and np.ptp(fields[:, 0]) > 0.1
    np.testing.assert_array_equal(np.isnan(arr), np.isnan(ref_arr))
    np.testing.assert_allclose(arr, ref_arr, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(vec, ref_vec, rtol=1e-10, atol=1e-12)
    if far is None:    # far field outside the drop: a sane equimolar radius
        assert 9.0 < vec[2] < 14.0


def lattice_sum_bounds(h):
    """min, max over the unit cell of sum_j w_h(|P - x_j|) on the unit square lattice, and the
    value at a lattice site (the per-atom density)."""
    g = np.arange(-int(h) - 2, int(h) + 3, dtype=float)
    gx, gy = (a.ravel() for a in np.meshgrid(g, g))
    s = np.linspace(0.0, 1.0, 41)
    vals = np.array([lucy_w(np.hypot(gx - px, gy - py), h).sum() for px in s for py in s])
    return vals.min(), vals.max(), lucy_w(np.hypot(gx, gy), h).sum()


def test_uniform_periodic_lattice():
    lmp = new_lammps()
    commands(lmp, system(h=H, H=2 * H).replace("region          square block 10 29.9 10 29.9",
                                                "region          square block 0 39.9 0 39.9"))
    commands(lmp, "fix int all spam/rk4 temp 0.54\ncompute spam all spam/atom\n"
                  "compute rad all spam/radial rmax 30 nbins 30\nrun 0")
    vec, arr = extract(lmp, "rad")
    fields = gather(lmp, "c_spam", 10)
    lmp.close()
    lo, hi, site = lattice_sum_bounds(H)
    rho_i, t_i, p_i = fields[0, :3]
    np.testing.assert_allclose(fields[:, :3] - fields[0, :3], 0.0, atol=1e-12)
    assert rho_i == pytest.approx(site, rel=1e-12)
    # rings beyond the corners of the minimum-image cell (r > 20 sqrt 2) have no valid point
    beyond = arr[:, 0] > 20.0 * np.sqrt(2.0)
    assert beyond.sum() == 2 and np.isnan(arr[beyond, 1:]).all()
    prof = arr[~beyond]
    assert (prof[:, 0] > 20.0).sum() == 8    # rings beyond L/2 sample the corners only
    # rho(P) = sum_j w, T(P) = T_i sum_j w / rho_i, p(P) = p_i sum_j w / rho_i
    eps = 1e-12
    assert np.all((prof[:, 1] >= lo - eps) & (prof[:, 1] <= hi + eps))
    assert np.all((prof[:, 2] >= t_i * lo / site - eps) & (prof[:, 2] <= t_i * hi / site + eps))
    assert np.all((prof[:, 3] <= p_i * lo / site + eps) & (prof[:, 3] >= p_i * hi / site - eps))    # p < 0
    # the per-atom rho_i = sum_j w(r_ij) (self term included) is the largest lattice sum; the
    # ring averages are much closer to the mean of the lattice sum over a cell, m / a^2 = 1
    np.testing.assert_allclose(prof[3:, 1], 1.0, rtol=(hi - lo) / 4)
    rho_l, rho_g, _, p_l, p_g, _ = vec
    assert lo - eps <= rho_l <= hi + eps and lo - eps <= rho_g <= hi + eps
    assert p_l == pytest.approx(p_i * rho_l / rho_i, rel=1e-12)
    assert abs(p_l - p_g) < abs(p_i) * (hi - lo) / site


DISK = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sq 1.0
region          box block 0 60 0 60 -0.5 0.5 units box
create_box      1 box
region          disk cylinder z 30 30 {radius} -0.5 0.5 units box
create_atoms    1 region disk
mass            * 1.0
pair_style      spam/vdw h 3.0 H 6.0
pair_coeff      * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
neighbor        1.0 bin
fix             int all spam/rk4 temp 0.54
compute         spam all spam/atom
compute         rad all spam/radial rmax 25 nbins 100
"""


@pytest.fixture(scope="module")
def disk():
    def run(move):
        lmp = new_lammps()
        commands(lmp, DISK.format(radius=12.0))
        if move:
            lmp.command("displace_atoms all move 28.6 -29.3 0 units box")
        lmp.command("run 0")
        vec, arr = extract(lmp, "rad")
        fields = gather(lmp, "c_spam", 10)
        natoms = lmp.get_natoms()
        lmp.close()
        return vec, arr, fields, natoms
    return run(False), run(True)


def test_disk_equimolar_radius(disk):
    vec, arr, fields, natoms = disk[0]
    rho_l, rho_g, radius, p_l, p_g, gamma = vec
    # the COM (30, 30) is a lattice site: rho_l is the density of the (interior) atom there
    assert rho_l == pytest.approx(fields[:, 0].max(), rel=1e-12)
    assert rho_g == 0.0 and p_g == 0.0    # nothing within h of the far rings
    # int rho dA = N m exactly; the trapezoid on 100 bins is accurate to (dr/h)^2
    assert radius == pytest.approx(np.sqrt(natoms / (np.pi * rho_l)), rel=2e-3)
    assert abs(radius - 12.0) < 0.5    # lattice resolution
    assert gamma == pytest.approx((p_l - p_g) * radius, rel=1e-14)
    # inside, rho(P) = sum_j w and T(P) = T sum_j w / rho_j lie within the lattice-sum bounds
    # (the per-atom rho_j, self term included, is the largest lattice sum: T(P) <= T)
    lo, hi, site = lattice_sum_bounds(3.0)
    assert rho_l == pytest.approx(site, rel=1e-12)
    inner = arr[:, 0] < 12.0 - 2 * 3.0
    eps = 1e-12
    assert np.all((arr[inner, 1] >= lo - eps) & (arr[inner, 1] <= hi + eps))
    assert np.all((arr[inner, 2] >= 0.54 * lo / site - eps) & (arr[inner, 2] <= 0.54 + eps))
    assert arr[arr[:, 0] > 12.0 + 3.0 + 1.0, 1:].max() == 0.0


def test_disk_across_periodic_boundaries(disk):
    (vec, arr, _, _), (vec_moved, arr_moved, _, _) = disk
    np.testing.assert_allclose(arr_moved, arr, rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(vec_moved, vec, rtol=1e-10, atol=1e-13)


RANKS = system(h=H, H=2 * H) + """
displace_atoms  all move 15.3 12.7 0 units box
""" + RUN + """
compute         rad all spam/radial rmax 26 nbins 26 far 10
compute         shape all spam/shape rhomin 0.5
thermo_style    custom step c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] c_rad[1][2] c_rad[8][2] &
                c_rad[12][3] c_rad[16][4] c_rad[24][2] c_shape[1] c_shape[2] c_shape[3] c_shape[4] &
                c_shape[5] c_shape[6] c_shape[7] c_shape[8] c_shape[9]
thermo_modify   format float %.17g
thermo          10
run             20
"""


def test_independent_of_rank_count(tmp_path):
    tables = []
    for n in (1, 4):
        (tmp_path / str(n)).mkdir()
        run_lmp(RANKS, tmp_path / str(n), nprocs=n)
        tables.append(thermo_table((tmp_path / str(n) / "log.lammps").read_text())[-1][1])
    one, four = tables
    assert one.shape == (3, 21) and np.isfinite(one).all()
    np.testing.assert_allclose(four, one, rtol=1e-10, atol=1e-13)


def test_new_run_at_same_step_reevaluates():
    lmp = new_lammps()
    commands(lmp, system(h=H, H=2 * H) + "fix int all spam/rk4 temp 0.54\n"
             "compute rad all spam/radial rmax 20 nbins 20\nthermo_style custom step c_rad[3]\nrun 0")
    first = extract(lmp, "rad")[1].copy()
    commands(lmp, "displace_atoms all random 0.3 0.3 0 4827 units box\nrun 0")
    second = extract(lmp, "rad")[1].copy()
    commands(lmp, "compute again all spam/radial rmax 20 nbins 20\nrun 0")
    fresh = extract(lmp, "again")[1]
    lmp.close()
    assert np.abs(second[:, 1] - first[:, 1]).max() > 1e-3
    np.testing.assert_array_equal(second, fresh)


BASE = system(h=H, H=2 * H) + "fix int all spam/rk4 temp 0.54\n"
THERMO = "thermo_style custom step c_rad[1]\nrun 0\n"
ERRORS = {
    "rmax missing": ("compute rad all spam/radial nbins 10", r"needs the keyword rmax"),
    "nbins missing": ("compute rad all spam/radial rmax 10", r"needs the keyword nbins"),
    "rmax value missing": ("compute rad all spam/radial nbins 10 rmax",
                           r"Illegal compute spam/radial rmax command: missing argument"),
    "rmax not a number": ("compute rad all spam/radial rmax ten nbins 10", r"Expected floating point.*ten"),
    "rmax <= 0": ("compute rad all spam/radial rmax -1 nbins 10", r"rmax must be > 0, got -1"),
    "nbins 0": ("compute rad all spam/radial rmax 10 nbins 0", r"nbins must be >= 1, got 0"),
    "nbins not an integer": ("compute rad all spam/radial rmax 10 nbins 2.5", r"Expected integer.*2\.5"),
    "far < 0": ("compute rad all spam/radial rmax 10 nbins 10 far -1", r"far must be >= 0, got -1"),
    "far >= rmax": ("compute rad all spam/radial rmax 10 nbins 10 far 10",
                    r"far must be < rmax, got far = 10 >= rmax = 10"),
    "nangle 0": ("compute rad all spam/radial rmax 10 nbins 10 nangle 0", r"nangle must be >= 1, got 0"),
    "unknown keyword": ("compute rad all spam/radial rmax 10 bins 10",
                        r"Unknown compute spam/radial keyword: bins"),
    "empty group": ("group none empty\ncompute rad none spam/radial rmax 10 nbins 10\n" + THERMO,
                    r"Compute spam/radial group none has no atoms"),
    "triclinic": ("change_box all triclinic\ncompute rad all spam/radial rmax 10 nbins 10\n" + THERMO,
                  r"does not support triclinic boxes"),
}


@pytest.mark.parametrize("name", ERRORS)
def test_bad_input_gives_clear_error(tmp_path, name):
    commands_text, message = ERRORS[name]
    proc = run_lmp(BASE + commands_text + "\n", tmp_path, check=False)
    assert proc.returncode != 0
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    assert errors, proc.stdout[-2000:]
    assert re.search(message, errors[0]), errors[0]


def test_requires_spam_pair(tmp_path):
    script = (BASE.replace("pair_style      spam/vdw h 3.0 H 6.0", "pair_style zero 6.0")
              .replace("pair_coeff      * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0", "pair_coeff * *")
              .replace("fix int all spam/rk4 temp 0.54\n", "")
              + "compute rad all spam/radial rmax 10 nbins 10\n" + THERMO)
    proc = run_lmp(script, tmp_path, check=False)
    assert "ERROR: Compute spam/radial requires pair_style spam/vdw" in proc.stdout


def test_box_shorter_than_2h(tmp_path):
    script = (system(h=21.0, H=21.0) + "fix int all spam/rk4 temp 0.54\n"
              + "compute rad all spam/radial rmax 10 nbins 10\n" + THERMO)
    proc = run_lmp(script, tmp_path, check=False)
    assert "ERROR: Compute spam/radial needs periodic box lengths >= 2h = 42, got 40" in proc.stdout


def test_needs_force_evaluation():
    lmp = new_lammps()
    commands(lmp, BASE + "compute rad all spam/radial rmax 10 nbins 10")
    with pytest.raises(Exception, match=r"needs a force evaluation of pair spam/vdw first \(run 0\)"):
        extract(lmp, "rad")
    lmp.close()
