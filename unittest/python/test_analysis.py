"""python/spam_analysis: the vdW theory, LAMMPS readers, fits, figures and the paper table.

Pure Python (no LAMMPS).  The vdW tests check physics with independent numerics: the critical
point from finite differences of p(rho), the Maxwell construction by direct integration of the
loop, the mean-field limits near T_c (including the 2/5 slope of the rectilinear diameter) and
at low T; equimolar radii of profiles whose answer is known in closed form.
"""
import gzip
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from spam_analysis import fits, lammpsio, paper, vdw  # noqa: E402
from conftest import setup_lines  # noqa: E402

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


# --- LAMMPS readers ------------------------------------------------------------------------------

LOG = """LAMMPS (4 Feb 2025)
OMP_NUM_THREADS environment is not set. Defaulting to 1 thread. (src/src/comm.cpp:99)
  using 1 OpenMP thread(s) per MPI task
units           lj
dimension       2
atom_style      sph
Created orthogonal box = (0 0 -0.5) to (50 50 0.5)
  1 by 1 by 1 MPI processor grid
Created 2500 atoms
pair_style      spam/vdw h 5.0 H 10.0
thermo_style    custom step time f_int[1] f_int[5]
thermo          100
run             200
Neighbor list info ...
  update: every = 1 steps, delay = 0 steps, check = yes
  master list distance cutoff = 11
Per MPI rank memory allocation (min/avg/max) = 6.805 | 6.805 | 6.805 Mbytes
   Step          Time         f_int[1]       f_int[5]
         0               0              0           0.54
       100               5      16.770878     0.62952636
WARNING: Communication cutoff adjusted to 11 (src/src/comm.cpp:739)
       200              10      27.323412     0.55698095
Loop time of 12.5 on 1 procs for 200 steps with 2500 atoms

Performance: 81153.380 tau/day, 18.786 timesteps/s, 46.964 katom-step/s
Total # of neighbors = 1207208
Neighbor list builds = 34
run             100 post no
Per MPI rank memory allocation (min/avg/max) = 6.805 | 6.805 | 6.805 Mbytes
   Step          Time         f_int[1]       f_int[5]
       200              10      27.323412     0.55698095
       300              15      -nan          1.2e+00
Loop time of 6.25 on 1 procs for 100 steps with 2500 atoms

run 100
   Step          Time         f_int[1]       f_int[5]
       300              15      29.501027     0.62257763
       400              20      23.25
"""


def test_read_log_blocks_warnings_and_truncation(tmp_path):
    blocks = lammpsio.read_log(LOG)
    assert len(blocks) == 3
    b0, b1, b2 = blocks
    assert b0.columns == ["Step", "Time", "f_int[1]", "f_int[5]"]
    np.testing.assert_array_equal(b0["Step"], [0, 100, 200])
    np.testing.assert_allclose(b0["f_int[5]"], [0.54, 0.62952636, 0.55698095])
    assert b0.warnings == ["WARNING: Communication cutoff adjusted to 11 (src/src/comm.cpp:739)"]
    assert b0.loop_time == 12.5 and b1.loop_time == 6.25 and b2.loop_time is None
    assert np.isnan(b1["f_int[1]"][1]) and b1["f_int[5]"][1] == 1.2
    assert len(b2["Step"]) == 1  # a half-written last row is dropped
    assert b0.data.shape == (3, 4)
    path = tmp_path / "log.lammps.gz"
    with gzip.open(path, "wt") as fh:
        fh.write(LOG)
    np.testing.assert_array_equal(lammpsio.read_log(path)[1].data, b1.data)


def test_read_log_matches_the_repository_reference_log():
    from conftest import REPO, thermo_table
    log = sorted((REPO / "examples" / "drop").glob("log.*.drop.g++.1"))[0]
    cols, data = thermo_table(log.read_text())[-1]
    block = lammpsio.read_log(log)[-1]
    assert block.columns == cols
    np.testing.assert_array_equal(block.data, data)


DUMP = """ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS pp pp pp
0.0000000000000000e+00 5.0000000000000000e+01
0.0000000000000000e+00 5.0000000000000000e+01
-5.0000000000000000e-01 5.0000000000000000e-01
ITEM: ATOMS id type x y c_spam[1] c_spam[2]
3 1 30.5 20.0 1.61 0.91
1 1 10.5 20.0 1.65 0.90
2 1 20.5 21.0 0.12 0.93
ITEM: TIMESTEP
200
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS xy xz yz ss ss pp
-1.0 51.0 0.5
0.0 50.0 0.0
-0.5 0.5 0.0
ITEM: ATOMS id type x y c_spam[1] c_spam[2]
2 1 20.7 21.1 0.13 0.94
1 1 10.6 20.1 1.66 0.91
"""


def test_read_dump_sorts_by_id(tmp_path):
    (tmp_path / "dump.drop").write_text(DUMP)
    snaps = lammpsio.read_dump(tmp_path / "dump.drop")
    assert [s.timestep for s in snaps] == [100, 200]
    s0, s1 = snaps
    assert s0.natoms == 3 and s1.natoms == 2
    np.testing.assert_array_equal(s0["id"], [1, 2, 3])
    assert s0["id"].dtype.kind == "i"
    np.testing.assert_allclose(s0["x"], [10.5, 20.5, 30.5])
    np.testing.assert_allclose(s0["c_spam[1]"], [1.65, 0.12, 1.61])  # rows move with their id
    np.testing.assert_allclose(s0.box, [[0, 50], [0, 50], [-0.5, 0.5]])
    assert s0.boundary == "pp pp pp" and s1.boundary == "ss ss pp"
    assert s1.box.shape == (3, 3) and s1.box[0, 2] == 0.5
    np.testing.assert_allclose(s1["c_spam[2]"], [0.91, 0.94])
    assert "y" in s1 and "vx" not in s1


AVE_VECTOR = """# Time-averaged data for fix prof
# TimeStep Number-of-rows
# Row c_rad[1] c_rad[2]
1000 3
1 0.5 1.69
2 1.5 1.68
3 2.5 0.02
2000 3
1 0.5 1.70
2 1.5 1.67
3 2.5 0.03
3000 3
1 0.5 1.71
"""

AVE_CHUNK = """# Chunk-averaged data for fix ring and group all
# Timestep Number-of-chunks Total-count
# Chunk Coord1 Ncount density/mass
500 2 2500
  1 0.5 10 1.69
  2 1.5 30 1.68
"""

AVE_SCALAR = """# Time-averaged data for fix ext
# TimeStep v_xext v_yext
0 40.1 55.2
100 41.0 54.0
200 42.5 52.1
"""


def test_read_ave_time():
    blocks = lammpsio.read_ave_time(AVE_VECTOR)
    assert blocks.columns == ["Row", "c_rad[1]", "c_rad[2]"]
    assert [s for s, _ in blocks] == [1000, 2000]  # the unfinished third block is dropped
    np.testing.assert_allclose(blocks[1][1], [[1, 0.5, 1.70], [2, 1.5, 1.67], [3, 2.5, 0.03]])
    chunk = lammpsio.read_ave_time(AVE_CHUNK)
    assert chunk.columns[-1] == "density/mass" and chunk[0][0] == 500
    np.testing.assert_allclose(chunk[0][1][:, 3], [1.69, 1.68])
    scalar = lammpsio.read_ave_time_scalar(AVE_SCALAR)
    np.testing.assert_array_equal(scalar["TimeStep"], [0, 100, 200])
    np.testing.assert_allclose(scalar["v_yext"], [55.2, 54.0, 52.1])


# --- fits ----------------------------------------------------------------------------------------

def test_damped_cosine_fit_recovers_parameters():
    rng = np.random.default_rng(7)
    t = np.arange(0, 700, 1.0)
    true = dict(c=25.0, A=3.0, t_d=300.0, tau=168.0, phi=0.7)
    x = fits.damped_cosine(t, **true) + rng.normal(0, 0.1, t.size)
    f = fits.fit_damped_cosine(t, x)
    for name in true:
        assert abs(getattr(f, name) - true[name]) < 4 * f.err[name], name
    assert f.tau == pytest.approx(168, rel=3e-3) and f.t_d == pytest.approx(300, rel=0.05)
    assert f.rms == pytest.approx(0.1, rel=0.1)
    np.testing.assert_allclose(f(t), fits.damped_cosine(t, **true), atol=0.05)
    # strongly damped, negative amplitude (phase shifted by pi), less than 2 periods of data
    x2 = fits.damped_cosine(t[:300], 1.0, -2.0, 150.0, 168.0, 0.0) + rng.normal(0, 0.02, 300)
    f2 = fits.fit_damped_cosine(t[:300], x2)
    assert f2.A > 0 and abs(abs(f2.phi) - np.pi) < 0.05
    assert f2.tau == pytest.approx(168, rel=0.02) and f2.t_d == pytest.approx(150, rel=0.1)


def test_damped_cosine_fit_flags_a_wrong_model():
    """Two incommensurate modes are no single damped cosine: residuals far above the noise."""
    rng = np.random.default_rng(3)
    t = np.arange(0, 700, 1.0)
    x = np.cos(2 * np.pi * t / 168) + 0.6 * np.cos(2 * np.pi * t / 61) + rng.normal(0, 0.02, t.size)
    assert fits.fit_damped_cosine(t, x).rms > 10 * 0.02


def test_period_of_x_and_y_extents_in_antiphase():
    rng = np.random.default_rng(11)
    t = np.arange(0, 600, 0.5)
    env = 6 * np.exp(-t / 400)
    x = 44 - env * np.cos(2 * np.pi * t / 168) + rng.normal(0, 0.3, t.size)
    y = 44 + 1.1 * env * np.cos(2 * np.pi * t / 168) + rng.normal(0, 0.3, t.size)
    p = fits.fit_period_xy(t, x, y)
    assert p.fit_x.tau == pytest.approx(168, rel=5e-3) and p.fit_y.tau == pytest.approx(168, rel=5e-3)
    assert p.tau == pytest.approx(0.5 * (p.fit_x.tau + p.fit_y.tau))
    assert abs(p.tau - 168) < 4 * p.tau_err
    assert p.antiphase and p.phase_difference == pytest.approx(np.pi, abs=0.05)


def test_exponential_fit_recovers_tau_and_detects_non_exponential_decay():
    rng = np.random.default_rng(5)
    t = np.linspace(0, 900, 300)
    L = 2.0 * np.exp(-t / 300) + rng.normal(0, 0.002, t.size)
    f = fits.fit_exponential(t, L)
    assert abs(f.tau - 300) < 4 * f.tau_err and f.tau == pytest.approx(300, rel=0.01)
    assert f.tau_loglin == pytest.approx(300, rel=0.01) and f.L0 == pytest.approx(2, rel=0.01)
    assert f.is_exponential() and abs(f.rate_drift) < 0.05
    # a decay that slows down (algebraic) and one that speeds up (Gaussian)
    slow = fits.fit_exponential(t, 2.0 / (1 + t / 150) ** 2)
    fast = fits.fit_exponential(t, 2.0 * np.exp(-(t / 500) ** 2))
    assert not slow.is_exponential() and slow.rate_drift < -0.5
    assert f.max_rel_residual < 5 * 0.002 / 2.0 and slow.max_rel_residual > 0.05
    assert not fast.is_exponential() and fast.rate_drift > 0.5


def test_control_subtraction_removes_a_torque_that_does_not_scale_with_the_spin():
    """a spun drop = the unspun control history + the spin's own exponential: the raw fit is
    biased by the control's drift (more at small spin), the subtracted one is exact"""
    t = np.linspace(0, 1500, 601)
    t_control = np.linspace(-10, 1510, 305)            # other sampling times: interpolated
    control = 0.3 * t_control + 40 * np.sin(t_control / 90)   # L of the flows of the preparation
    spun = 1700 * np.exp(-t / 1000) + np.interp(t, t_control, control)
    raw = fits.fit_exponential(t, spun)
    own = fits.fit_exponential(t, fits.subtract_control(t, spun, t_control, control))
    assert own.tau == pytest.approx(1000, rel=1e-4) and own.L0 == pytest.approx(1700, rel=1e-4)
    assert raw.tau > 1100                               # the bias the subtraction removes


def test_inverse_square_fit():
    h = np.array([5.0, 7.5, 10.0, 12.5, 15.0])
    exact = fits.fit_inverse_square(h, 107100 / h ** 2)
    assert exact.c == pytest.approx(107100, rel=1e-12) and exact.exponent == pytest.approx(2, rel=1e-8)
    rng = np.random.default_rng(2)
    tau = 107100 / h ** 2 * (1 + rng.normal(0, 0.03, h.size))
    f = fits.fit_inverse_square(h, tau, tau_err=0.03 * tau)
    assert abs(f.c - 107100) < 4 * f.c_err and f.c == pytest.approx(107100, rel=0.05)
    assert abs(f.exponent - 2) < 4 * f.exponent_err
    np.testing.assert_allclose(f(h), f.c / h ** 2)
    wrong = fits.fit_inverse_square(h, 2e4 / h * (1 + rng.normal(0, 0.01, h.size)))
    assert wrong.exponent == pytest.approx(1, abs=0.1)
    assert abs(wrong.exponent - 2) > 10 * wrong.exponent_err
    assert np.max(np.abs(wrong.rel_residuals)) > 0.2


# --- figures -------------------------------------------------------------------------------------

def _check_png(path):
    import matplotlib.image
    path = Path(path)
    assert path.exists() and path.stat().st_size > 5000
    img = matplotlib.image.imread(path)
    assert img.std() > 0.02  # not a blank canvas


def test_all_figures(tmp_path):
    from spam_analysis import figures
    rng = np.random.default_rng(0)
    th = rng.uniform(0, 2 * np.pi, 500)
    rr = 20 * np.sqrt(rng.uniform(0, 1, 500))
    x, y = 25 + rr * np.cos(th), 25 + rr * np.sin(th)
    box = ((0, 50), (0, 50))
    r = np.linspace(0, 35, 200)
    rho = 0.1 + 0.8 * (1 - np.tanh((r - 20) / 3))
    t = np.linspace(0, 600, 400)
    xe = 44 - 5 * np.exp(-t / 400) * np.cos(2 * np.pi * t / 168)
    ye = 44 + 5 * np.exp(-t / 400) * np.cos(2 * np.pi * t / 168)
    px = fits.fit_period_xy(t, xe, ye)
    curves = {n: (t, np.exp(-t / (300 + n / 10))) for n in (100, 400, 2500)}
    h = np.array([5.0, 10.0, 15.0])
    paths = [
        figures.fig1_drop_snapshots(tmp_path / "f1.png", [(x, y, rr / 20)] * 4,
                                    labels=["T = 0.2", "0.6", "0.87", "1.05"], box=box),
        figures.fig2_temperature_profile(tmp_path / "f2.png", r, 0.91 + 0.01 * np.sin(r), T_mean=0.91),
        figures.fig3_density_profile(tmp_path / "f3.png", r, rho, R_equimolar=20.0),
        figures.fig4_pressure_profile(tmp_path / "f4.png", r, 0.1 - 0.05 * np.sin(r / 3), p_tie=0.0937),
        figures.fig5_phase_diagram(tmp_path / "f5.png", [0.6, 0.8, 0.91], [1.63, 1.46, 1.34],
                                   [0.02, 0.07, 0.13]),
        figures.fig6_surface_tension(tmp_path / "f6.png",
                                     [("drops", [0.54, 0.8, 1.0], [4.2, 2.5, 1.0], [0.1, 0.05, 0.2]),
                                      ("slab", [0.8], [2.1], None)],
                                     theory=([0.5, 1.0, 1.15], [4.5, 0.76, 0.07]),
                                     paper=([0.54], [4.2]), Tc=TC),
        figures.fig7_oscillation(tmp_path / "f7.png", t, xe, ye, px.fit_x, px.fit_y),
        figures.fig8_snapshot_sequence(tmp_path / "f8.png", [(x, y * s) for s in (1, 0.8, 0.6)],
                                       [0, 50, 100], box=box),
        figures.fig9_decay_vs_N(tmp_path / "f9.png", curves,
                                fits={n: fits.fit_exponential(*c) for n, c in curves.items()}),
        figures.fig10_decay_vs_h(tmp_path / "f10.png", {hh: (t, np.exp(-t * hh ** 2 / 1e5)) for hh in h}),
        figures.fig11_tau_vs_h(tmp_path / "f11.png", h, 1.07e5 / h ** 2, c=1.07e5,
                               tau_err=0.05 * 1.07e5 / h ** 2, paper_c=1.071e5),
    ]
    assert [p.name for p in paths] == [f"f{i}.png" for i in range(1, 12)]
    for p in paths:
        _check_png(p)


def test_fig2b_planar_profile(tmp_path):
    from spam_analysis import figures
    n = np.linspace(-30, 30, 31)
    rho = 0.8 - 0.7 * np.tanh(n / 5)
    _check_png(figures.fig2b_planar_profile(tmp_path / "f2b.png", [("T = 0.8", n, rho, n, rho)]))


# --- Fig. 6 of the reproduction (analysis_fig6) ---------------------------------------------------

def _drop(T, gamma, state="circular drop", R=21.0, h=5.0):
    c = vdw.coexistence(T)
    return {"T_set": T, "T": T, "h": h, "H": 2 * h, "dim": 2, "kernel": "lucy", "state": state, "gamma": gamma,
            "R": R, "rho_l": c.rho_liquid, "rho_g": c.rho_gas, "p_l": c.p_sat + gamma / R, "p_g": c.p_sat}


def test_fig6_drops_mean_and_standard_error_over_histories():
    """Non-circular drops are left out; the error is std/sqrt(n) of the histories; the theory
    is the planar gamma, which (p_l - p_g) R_e estimates to first order (doc/theory.md)."""
    from spam_analysis.reproduce import analysis_fig6
    S = analysis_fig6.summarise_drops([_drop(0.8, 2.0), _drop(0.8, 2.2), _drop(0.8, 2.4),
                                       _drop(0.8, 9.0, state="not circular")])["0.8"]
    assert (S["histories"], S["circular"]) == (4, 3)
    assert S["gamma"] == pytest.approx(2.2)
    assert S["gamma_err"] == pytest.approx(0.2 / math.sqrt(3))
    assert S["maxwell_rho_g"] == pytest.approx(vdw.coexistence(0.8).rho_gas)
    assert S["gamma_theory"] == pytest.approx(2.146, abs=0.002)      # doc/theory.md
    assert S["delta"] == pytest.approx(-0.284, abs=0.002)


def test_fig6_drops_of_half_the_h_in_units_of_h_5():
    """A drop with h, H halved is the drop twice as large in units of h (similarity): its gamma,
    like the theory's (gamma ~ H at fixed h/H), doubles in the units of h = 5."""
    from spam_analysis.reproduce import analysis_fig6
    S = analysis_fig6.summarise_drops([_drop(0.8, 1.05, R=10.5, h=2.5), _drop(0.8, 1.15, R=10.5, h=2.5)])
    S = S["0.8, h = 2.5"]
    assert (S["gamma_h5"], S["gamma_err_h5"], S["R_h5"]) == (pytest.approx(2.2), pytest.approx(0.1),
                                                             pytest.approx(21.0))
    assert 2 * S["gamma_theory"] == pytest.approx(analysis_fig6.theory_gamma(0.8)[0], rel=1e-3)


def test_fig6_rows_compare_drops_with_the_slab_in_the_units_of_h_5():
    from spam_analysis.reproduce import analysis_fig6
    S = analysis_fig6.summarise_drops([_drop(0.8, 2.0), _drop(0.8, 2.2), _drop(0.8, 1.1, R=10.5, h=2.5)])
    slab = {"slab_T0.8": {"T_set": 0.8, "gamma_excess": 2.1}}
    rows = analysis_fig6.rows({"drops": S, "oscillation": {}}, slab)
    vs_slab = [r[1:3] for r in rows if "slab" in r[0]]
    assert sorted(vs_slab) == [(2.1, pytest.approx(2.1)), (2.1, pytest.approx(2.2))]
    vs_theory = [r[1] for r in rows if "planar mean field" in r[0]]
    assert vs_theory == [pytest.approx(analysis_fig6.theory_gamma(0.8)[0])] * 2


# --- paper table ---------------------------------------------------------------------------------

def test_paper_values_are_consistent():
    P = {k: v["value"] for k, v in paper.PAPER.items()}
    np.testing.assert_allclose([P["T_c"], P["rho_c"], P["p_c"]], vdw.critical_point(), rtol=1e-12)
    assert P["sec4_dp"] * P["sec4_R"] == pytest.approx(P["sec4_gamma"], abs=0.05)  # Laplace
    assert P["sec4_R_mass"] == pytest.approx(21.70, abs=0.01)
    # the T = 0.54 drop centre: Eq. (12) at rho_l = 1.69 is close to the printed p_l = 0.19,
    # and above coexistence (the Laplace excess compresses the liquid)
    assert vdw.pressure(P["sec4_rho_l"], P["sec4_T"]) == pytest.approx(P["sec4_dp"], abs=0.02)
    assert vdw.coexistence(P["sec4_T"]).rho_liquid < P["sec4_rho_l"]
    assert P["appendix_c"] == pytest.approx(P["fig11_c"], rel=0.05)
    assert 900 * P["appendix_m_900"] == pytest.approx(2500, rel=1e-3)
    # Eq. (19) with the printed tau, rho and R gives 4.31, not the printed 4.1 (noted in PAPER)
    assert vdw.gamma_tau(168, 22.2, 1.69) == pytest.approx(4.31, abs=0.005)
    assert vdw.gamma_tau(168, P["sec4_R_mass"], 1.69) == pytest.approx(4.03, abs=0.005)
    assert "4.31" in paper.PAPER["fig7_gamma_tau"]["note"]
    assert all(set(v) == {"value", "where", "note"} for v in paper.PAPER.values())


def test_paper_table():
    text = paper.paper_table([
        paper.row("sec4_gamma", 4.41, "γ (T = 0.54)"),
        ("τ (Fig. 7)", 168.0, None),
        paper.row("sec4_p_g", 0.001),
        ("ρ_l", 1.69, float("nan")),
        ("n", 2, 2),
    ])
    lines = text.strip().splitlines()
    assert lines[0] == "| quantity | paper | this run | deviation | where |"
    assert lines[1] == "|---|---|---|---|---|"
    assert lines[2] == "| γ (T = 0.54) | 4.2 | 4.41 | +5.0 % | Sec. IV |"
    assert lines[3] == "| τ (Fig. 7) | 168 | — | — |  |"
    assert lines[4] == "| sec4_p_g | 0 | 0.001 | Δ = +0.001 | Sec. IV |"
    assert lines[5] == "| ρ_l | 1.69 | — | — |  |"
    assert lines[6] == "| n | 2 | 2 | +0.0 % |  |"
    assert paper.deviation(4.0, 3.0) == pytest.approx(-25.0)
    plain = paper.paper_table([("a", 1.0, 1.1)]).splitlines()
    assert plain[0] == "| quantity | paper | this run | deviation |" and plain[2].endswith("+10.0 % |")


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
    solution of the Stokes equations (doc/oscillation.md), whose l = 2 value 20/19 is also the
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


def test_late_period_of_a_3d_oscillation_sees_the_fast_late_swings():
    """A large, slow first swing (period 120, damped within t = 40) on top of small, fast
    swings (period 60): the fit over the last 60 % of the record finds the fast ones.  Noise
    alone, even in antiphase, and x and z swinging in phase give no period."""
    from spam_analysis.reproduce.analysis3d import late_period
    rng = np.random.default_rng(5)
    t = np.arange(0, 300, 1.0)
    mode = lambda s: (40 * np.exp(-t / 20) * np.cos(2 * np.pi * t / 120)
                      + 4 * np.exp(-t / 150) * np.cos(2 * np.pi * t / 60)) * s
    x = 71 + mode(1.0) + rng.normal(0, 0.05, t.size)
    z = 71 + mode(-2.0) + rng.normal(0, 0.05, t.size)
    late = late_period(t, x, z)
    assert late["tau_late"] == pytest.approx(60, rel=0.01)
    assert late["tau_late_err"] < 0.02 * late["tau_late"]
    noise = rng.normal(0, 0.05, t.size)     # antiphase noise, no oscillation: below the rms
    assert late_period(t, 71 + noise, 71 - 2 * noise + rng.normal(0, 0.01, t.size)) == {}
    assert late_period(t, x, 71 + mode(2.0)) == {}     # in phase: not the l = 2 mode


def test_3d_report_rows_name_the_resolution_and_the_stretch(tmp_path):
    """analysis3d.analyse on drop and oscillation folders: each row names its m (and the
    oscillation's stretch s); the late period of a clean synthetic record is reported; a drop
    in a seeded vapour has a row for its vapour density."""
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    header = "# TimeStep c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] f_int[5] v_Tc\n"
    row = "3000 1.66 0.0 19.0 0.38 0.0 3.6 0.6 0.6\n"
    drop, osc = tmp_path / "drop", tmp_path / "osc"
    for folder, name in ((drop, "drop3d.laplace"), (osc, "osc3d.laplace")):
        folder.mkdir()
        (folder / name).write_text(header + row)
        (folder / "log.lammps").write_text(setup_lines(3, m=6.0 if folder == drop else 12.0))
    t = np.arange(0, 300, 1.0)
    swing = 4 * np.exp(-t / 150) * np.cos(2 * np.pi * t / 60)
    rows = "\n".join(f"{10 * i} {ti:g} {71 + s:.6f} {71 - 2 * s:.6f}" for i, (ti, s) in enumerate(zip(t, swing)))
    (osc / "log.lammps").write_text(setup_lines(3, m=12.0) + f"Step Time v_gxx v_gzz\n{rows}\n"
                                    "Loop time of 1 on 1 procs\n")
    vapour = tmp_path / "vapour"
    vapour.mkdir()
    (vapour / "log.lammps").write_text(setup_lines(3, m=3.0))
    (vapour / "drop3d.laplace").write_text(header + "3000 1.52 0.08 19.0 0.30 0.06 2.2 0.8 0.8\n")
    results = {"3d_drop_T0.6_m6": Result(Job("3d_drop_T0.6_m6", "drop3d", {"T": "0.6", "m": "6.0"}), drop, 0, 0.0),
               "3d_drop_T0.8_m3_vapour": Result(Job("3d_drop_T0.8_m3_vapour", "drop3d",
                                                    {"T": "0.8", "m": "3.0", "rhog": "0.0717"}), vapour, 0, 0.0),
               "3d_oscillation_T0.6_s1.03": Result(Job("3d_oscillation_T0.6_s1.03", "oscillation3d",
                                                       {"T": "0.6", "s": "1.03"}), osc, 0, 0.0)}
    summary, report_rows = analysis3d.analyse(results)
    names = [r[0] for r in report_rows]
    assert any("ρ_l at T = 0.6, m = 6 (" in n for n in names)
    assert any("l = 2 period at T = 0.6, m = 12, s = 1.03 (" in n for n in names)
    # the vapour's row only where one was seeded, against Maxwell's rho_g at the drop's T
    gas = [r for r in report_rows if "vapour ρ_g" in r[0]]
    assert len(gas) == 1 and "T = 0.8, m = 3 " in gas[0][0]
    assert gas[0][1] == pytest.approx(0.07169633, rel=1e-6) and gas[0][2] == 0.08
    late = [r for r in report_rows if "late swings" in r[0]]
    assert len(late) == 1 and late[0][2] == pytest.approx(60, rel=0.01)
    assert summary["3d_oscillation_T0.6_s1.03"]["s"] == 1.03


def test_3d_thermal_oscillation_is_compared_with_the_mechanical_laplace_gamma(tmp_path):
    """An oscillation with thermal motion (-var kTnoise) gets a γ_τ row against the Laplace γ from
    the mechanical pressures of the core and of the vapour, which hold the kinetic pressure the
    EOS route leaves out, and its rows name the drop's kinetic temperature.  A synthetic record
    at Rayleigh's period for that γ gives γ_τ = γ_mech; a run without noise gets no such row."""
    from spam_analysis import vdw
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    rho, R, p_eos, p_core, pg_eos, p_vap = 1.64, 19.27, 0.33, 0.36, 0.05, 0.07
    gamma_mech = (p_core - p_vap) * R / 2.0
    tau = vdw.rayleigh_period(R, rho, gamma_mech, dim=3)
    header = ("# TimeStep c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] f_int[5] v_Tc v_pcore "
              "c_tkin v_pvap\n")
    t = np.arange(0, 300, 1.0)
    swing = 4 * np.exp(-t / 250) * np.cos(2 * np.pi * t / tau)
    rows = "\n".join(f"{10 * i} {ti:g} {71 + s:.6f} {71 - 2 * s:.6f}" for i, (ti, s) in enumerate(zip(t, swing)))
    results = {}
    for noise in ("3.0", "0.0"):
        folder = tmp_path / noise
        folder.mkdir()
        (folder / "osc3d.laplace").write_text(header + f"3000 {rho} 0.08 {R} {p_eos} {pg_eos} "
                                              f"{(p_eos - pg_eos) * R / 2} 0.61 0.62 {p_core} 0.6 {p_vap}\n")
        (folder / "log.lammps").write_text(setup_lines(3, m=12.0) + f"Step Time v_gxx v_gzz\n{rows}\n"
                                           "Loop time of 1 on 1 procs\n")
        tag = f"3d_oscillation_T0.6_noise{noise}"
        vapour = {"rhog": "0.08", "L": "64"} if noise != "0.0" else {}
        results[tag] = Result(Job(tag, "oscillation3d", {"T": "0.6", "s": "1.03", "kTnoise": noise, **vapour}),
                              folder, 0, 0.0)
    summary, report_rows = analysis3d.analyse(results)
    # the drop in its seeded vapour moves it: gamma_tau with rho_l + 2 rho_g / 3 (Lamb), against
    # the mechanical Laplace gamma and the mean field with the kinetic pressure
    lamb = [r for r in report_rows if "inertia of the vapour" in r[0]]
    viscous = [r for r in report_rows if "of a viscous drop" in r[0]]
    damped = [r for r in report_rows if "of a damped oscillator" in r[0]]
    report_rows = [r for r in report_rows if r not in lamb + viscous + damped]
    # the record's exact period and decay (t_d = 250; the fit finds both to 1e-7) as a viscous
    # drop's and a damped oscillator's: against the mechanical Laplace gamma in the vapour,
    # against the EOS one without (2 rows each, with the mean field)
    quiet = summary["3d_oscillation_T0.6_noise0.0"]
    assert len(viscous) == 4 and sum("ρ_g = 0.080" in r[0] for r in viscous) == 2
    for run, outer, laplace_gamma in ((summary["3d_oscillation_T0.6_noise3.0"], 0.08, gamma_mech),
                                      (quiet, 0.0, (p_eos - pg_eos) * R / 2)):
        expected = vdw.gamma_tau_viscous(tau, 250.0, R, rho, 3, rho_outer=outer)
        assert (run["gamma_tau_viscous"], run["nu_tau"]) == pytest.approx(expected, rel=1e-5)
        assert [r[1] for r in viscous if r[2] == run["gamma_tau_viscous"]][0] == pytest.approx(laplace_gamma, rel=1e-9)
        # the record swings at Rayleigh's period for gamma_mech, so as a damped oscillator's
        inertia = vdw.inertial_density(rho, outer, 3) / rho
        assert run["gamma_tau_damped"] == pytest.approx(gamma_mech * inertia * (1 + (tau / (2 * np.pi * 250)) ** 2),
                                                        rel=1e-5)
        assert [r[1] for r in damped if r[2] == run["gamma_tau_damped"]][0] == pytest.approx(laplace_gamma, rel=1e-9)
    assert len(damped) == 4 and sum("ρ_g = 0.080" in r[0] for r in damped) == 2
    noisy = summary["3d_oscillation_T0.6_noise3.0"]
    assert noisy["gamma_tau_vapour"] == pytest.approx(noisy["gamma_tau"] * (1 + 2 * 0.08 / (3 * rho)), rel=1e-12)
    assert len(lamb) == 2 and "ρ_g = 0.080" in lamb[0][0] and "gamma_tau_vapour" not in summary["3d_oscillation_T0.6_noise0.0"]
    assert lamb[0][1:3] == pytest.approx((gamma_mech, noisy["gamma_tau_vapour"]), rel=1e-12)
    assert lamb[1][1] == pytest.approx(noisy["gamma_theory_kinetic"], rel=1e-12)
    mech = [r for r in report_rows if r[0].startswith("3d: γ_τ") and "mechanical pressure" in r[0]]
    assert len(mech) == 1 and "thermal motion T_kin = 0.60" in mech[0][0]
    assert mech[0][1] == pytest.approx(gamma_mech, rel=1e-9)
    assert mech[0][2] == pytest.approx(gamma_mech, rel=0.01)
    assert summary["3d_oscillation_T0.6_noise3.0"]["tau_rayleigh_mech"] == pytest.approx(tau, rel=1e-9)
    # both against the mean field at the drop's T (v_Tc = 0.62); the thermal one also with the
    # particles' kinetic pressure rho T_kin/m (T_kin = 0.6, the script's m = 12)
    from spam_analysis import theory
    plain = [r for r in report_rows if r[0].startswith("3d: γ_τ") and "mean-field planar γ at the drop's T = 0.620" in r[0]]
    kinetic = [r for r in report_rows if "kinetic pressure ρ T_kin/m" in r[0]]
    assert len(plain) == 2 and len(kinetic) == 1 and "T_kin = 0.60" in kinetic[0][0]
    assert plain[0][1] == pytest.approx(theory.surface_tension(0.62, dim=3), rel=1e-12)
    assert kinetic[0][1] == pytest.approx(theory.surface_tension(0.62, dim=3, theta=0.05), rel=1e-12)
    assert kinetic[0][1] < plain[0][1]
    # the mechanical Laplace gamma, too, against the mean field with the kinetic pressure
    laplace = [r for r in report_rows if r[0].startswith("3d: Laplace γ from the core's mechanical pressure")]
    assert len(laplace) == 1 and "with ρ T_kin/m" in laplace[0][0]
    assert laplace[0][1:3] == pytest.approx((kinetic[0][1], gamma_mech), rel=1e-12)


def test_3d_rotation_rows_are_grouped_by_drop_size(tmp_path):
    """Two drop sizes, three h each, exact exponential decays with tau = c/h^2 (c = 6e3 and
    5.4e4) at eta = 5 and one eta = 10 run: the rows name N, give c = tau h^2 per size against
    its smallest h, the exponent 2 of tau(h), and tau eta against eta = 5 of the same size."""
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    results = {}
    for n, c in ((10, 6.0e3), (20, 5.4e4)):
        for h, eta in ((6.0, 5.0), (7.5, 5.0), (10.0, 5.0), (7.5, 10.0)):
            tag = f"3d_rotation_n{n}_h{h:g}_eta{eta:g}"
            tau = c / h ** 2 * 5.0 / eta
            t = np.linspace(0.0, 2 * tau, 200)
            rows = "\n".join(f"{i} {ti:.6g} {1e5 * np.exp(-ti / tau):.10g}" for i, ti in enumerate(t))
            folder = tmp_path / tag
            folder.mkdir()
            (folder / "log.lammps").write_text(setup_lines(3, m=8.0, h=h, H=2 * h) +
                                               f"Step Time c_shape[6]\n{rows}\nLoop time of 1 on 1 procs\n")
            job = Job(tag, "rotation3d", {"n": str(n), "h": str(h), "eta": str(eta)})
            results[tag] = Result(job, folder, 0, 0.0)
    summary, report_rows = analysis3d.analyse(results)
    by_name = {r[0]: r for r in report_rows}
    for N, c in ((1000, 6.0e3), (8000, 5.4e4)):
        assert by_name[f"3d rotation, N = {N}: c = τh² at h = 10 (h = 6)"][1:3] == pytest.approx((c, c), rel=1e-4)
        assert by_name[f"3d rotation, N = {N}: exponent n of τ ∝ h^−n (c = τh²: 2)"][2] == pytest.approx(2.0, abs=1e-3)
        assert by_name[f"3d rotation, N = {N}: τη at η = 10 (η = 5)"][2] == pytest.approx(5 * c / 7.5 ** 2, rel=1e-4)
    assert len(report_rows) == 2 * 5
    assert summary["3d_rotation_n20_h6_eta5"]["n"] == 20
