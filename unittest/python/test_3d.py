"""pair_style spam/vdw and fix spam/rk4 with dimension 3.

- conservation: linear momentum to round-off; total energy with an RK4 drift ~ dt^4 (and with
  conduction pairwise); with
  eta = 0 all three components of L conserved to the integration error (~ dt^4), with eta > 0
  they decay
- exact discrete identities on a simple cubic lattice (as test_gradients.py in 2d): grad v and
  grad T of linear fields, and the full 3d pressure tensor P = p 1 - eta (grad v + grad v^T -
  (2/3) div v 1) - eta_v div v 1 read back from the per-atom virial
- 1, 2 and 4 ranks, newton on/off, a restart mid-run and -sf omp agree to round-off
"""
import numpy as np
import pytest

from conftest import VDW, commands, gather, new_lammps, run_lmp, system3d, thermo_table
from helpers import SPIN, lucy3_w, run_cube

H3 = 2.5
DTS = (0.1, 0.05, 0.025)


# ---- Lucy's kernel in 3d, independent of the C++ code


def lucy3_dw_over_r(r, h):
    q = r / h
    return np.where(q < 1.0, -12.0 * 105.0 / (16.0 * np.pi * h**5) * (1.0 - q) ** 2, 0.0)


def lattice3(h):
    n = int(h) + 1
    g = np.arange(-n, n + 1, dtype=float)
    x, y, z = (a.ravel() for a in np.meshgrid(g, g, g))
    return x, y, z, np.sqrt(x * x + y * y + z * z)


def lattice_sum3(h):
    """M = -(m/rho) sum_j x x^T (dw/dr)/r over the infinite unit cubic lattice (m = 1), and rho."""
    x, y, z, r = lattice3(h)
    rho = lucy3_w(r, h).sum()
    f = lucy3_dw_over_r(r, h)
    pos = np.stack([x, y, z])
    return -(pos * f) @ pos.T / rho, rho


# ---- conservation


def max_drift(data, column):
    return np.abs(data[:, column] - data[0, column]).max()


def convergence_order(runs, column):
    dts = sorted(runs)
    return np.polyfit(np.log(dts), np.log([max_drift(runs[dt], column) for dt in dts]), 1)[0]


def test_linear_momentum_to_round_off():
    data = run_cube(0.05, kick=0.2, t_end=2.5)
    p = data[:, 7:10]
    assert np.abs(p[0]).max() > 20.0
    assert np.abs(p - p[0]).max() < 1e-12 * 512 * 0.3


@pytest.fixture(scope="module")
def energy_runs():
    return {dt: run_cube(dt, kick=0.2) for dt in DTS}


def test_total_energy_drift_scales_as_dt4(energy_runs):
    drift = max_drift(energy_runs[0.05], 2) / abs(energy_runs[0.05][0, 2])
    assert drift < 1e-6
    assert np.ptp(energy_runs[0.05][:, 0]) > 1e4 * max_drift(energy_runs[0.05], 2)
    assert 3.5 < convergence_order(energy_runs, 2) < 4.5


def test_pairwise_conduction_conserves_energy():
    """conduction pairwise in 3d: the kicked cube's energy to the RK4 error, as the gradient
    form's; its internal energy moves by far more"""
    data = run_cube(0.05, coeff=VDW + " conduction pairwise", kick=0.2)
    assert max_drift(data, 2) / abs(data[0, 2]) < 1e-6
    assert np.ptp(data[:, 1]) > 1e4 * max_drift(data, 2)


INVISCID = "eos vdw a 2.0 b 0.5 kB 1.0 eta 0.0 eta_v 0.1 kappa 5.0"


@pytest.fixture(scope="module")
def spin_runs():
    return {dt: run_cube(dt, coeff=INVISCID, boundary="s s s", spin=SPIN) for dt in DTS}


@pytest.mark.parametrize("column", [5, 6, 3])    # L_x, L_y, L_z
def test_angular_momentum_conserved_without_shear_viscosity(spin_runs, column):
    lvec = spin_runs[0.05][:, column]
    assert abs(lvec[0]) > 5.0
    assert max_drift(spin_runs[0.05], column) < 1e-6 * abs(lvec[0])
    assert 3.0 < convergence_order(spin_runs, column) < 4.8


def test_fix_angular_momentum_entries():
    """fix spam/rk4 [4], [6], [7] are L_z, L_x, L_y about the centre of mass: I omega for a
    rigid rotation (plus a drift, which they must not see)."""
    lmp = new_lammps()
    commands(lmp, system3d() + "fix int all spam/rk4 temp 0.54")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n].copy()
    d = x - x.mean(axis=0)
    lmp.numpy.extract_atom("v")[:n] = np.cross(np.asarray(SPIN), d) + np.array([0.3, -0.1, 0.2])
    lmp.command("run 0")
    lvec = [lmp.extract_fix("int", 0, 1, i) for i in (5, 6, 3)]
    lmp.close()
    inertia = (d * d).sum() * np.eye(3) - d.T @ d
    np.testing.assert_allclose(lvec, inertia @ np.asarray(SPIN), rtol=1e-12)


def test_angular_momentum_decays_with_shear_viscosity(spin_runs):
    viscous = run_cube(0.05, boundary="s s s", spin=SPIN)
    l0, l1 = viscous[0, [5, 6, 3]], viscous[-1, [5, 6, 3]]
    assert np.linalg.norm(l1) < np.linalg.norm(l0) - 1e4 * max_drift(spin_runs[0.05], 3)


# ---- exact lattice identities

G = np.array([[0.013, -0.021, 0.007], [0.034, 0.008, -0.012], [-0.005, 0.019, 0.011]])
GRAD_T = np.array([0.0017, -0.0029, 0.0011])
ETA, ETA_V = 1.3, 0.4


@pytest.fixture(scope="module")
def lattice_fields():
    lmp = new_lammps()
    # a = 0: u = k T exactly, so esph sets a linear temperature field directly; no H-range force
    commands(lmp, system3d(boundary="f f f", side=15, coeff=f"eos vdw a 0.0 b 0.5 kB 1.0 eta {ETA} "
                                                            f"eta_v {ETA_V} kappa 5.0"))
    commands(lmp, "compute spam all spam/atom\ncompute sa all stress/atom NULL pair")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n]
    lmp.numpy.extract_atom("v")[:n] = x @ G
    lmp.numpy.extract_atom("esph")[:n] = 0.7 + x @ GRAD_T
    lmp.command("run 0")
    xs = gather(lmp, "x", 3)
    fields = gather(lmp, "c_spam", 16)
    stress = gather(lmp, "c_sa", 6)
    lmp.close()
    lo, hi = xs.min(axis=0), xs.max(axis=0)
    interior = np.all((xs - lo > 2 * H3 + 0.5) & (hi - xs > 2 * H3 + 0.5), axis=1)
    assert interior.sum() == 27
    return fields[interior], stress[interior]


def test_lattice_sum_is_isotropic():
    m, _ = lattice_sum3(H3)
    np.testing.assert_allclose(m, m[0, 0] * np.eye(3), atol=1e-14)
    assert abs(m[0, 0] - 1.0) < 0.05    # lattice-sum error of Eq. (8): measured 3.3 % at h/a = 2.5


def test_interior_density_is_the_lattice_density(lattice_fields):
    _, rho = lattice_sum3(H3)
    np.testing.assert_allclose(lattice_fields[0][:, 0], rho, rtol=1e-13)


def test_velocity_and_temperature_gradients_of_linear_fields_are_exact(lattice_fields):
    m = lattice_sum3(H3)[0][0, 0]
    fields = lattice_fields[0]
    # columns dv_a/dx_b (row a), then dT/dx_b; v_b = sum_a G[a, b] x_a, so grad v = G^T
    np.testing.assert_allclose(fields[:, 4:13], np.broadcast_to(m * G.T.ravel(), (27, 9)), rtol=1e-11,
                               atol=1e-15)
    np.testing.assert_allclose(fields[:, 13:16], np.broadcast_to(m * GRAD_T, (27, 3)), rtol=1e-11,
                               atol=1e-15)


def test_pressure_tensor_from_the_per_atom_virial(lattice_fields):
    """With uniform P_i (the linear T adds an odd term that the lattice sum cancels), the pair
    forces of Eq. (4) give atom i the virial stress s = -(m M / rho) P_i."""
    m, rho = lattice_sum3(H3)
    m = m[0, 0]
    fields, stress = lattice_fields
    grad_v = m * G.T
    div = np.trace(grad_v)
    shear = ETA * (grad_v + grad_v.T - (2.0 / 3.0) * div * np.eye(3))
    for row, s in zip(fields, stress):
        p = row[2]
        tensor = p * np.eye(3) - shear - ETA_V * div * np.eye(3)
        expected = -(m / rho) * tensor[[0, 1, 2, 0, 0, 1], [0, 1, 2, 1, 2, 2]]
        np.testing.assert_allclose(s, expected, rtol=1e-10, atol=1e-14)
    assert np.abs(shear).max() > 0.01 * abs(p)    # the viscous part is not negligible


# ---- ranks, newton, restart, OpenMP

DYNAMICS = """
fix             int all spam/rk4 temp 0.54
velocity        all create 0.3 4928 dist gaussian loop geom
compute         e all property/atom esph
"""
DUMP = "write_dump all custom {name} id x y z vx vy vz c_e modify sort id format float %.17g\n"
THERMO = """
thermo_style    custom step pe press pxy pyz f_int[3] f_int[6]
thermo_modify   format float %.17g
thermo          10
"""
TOL = dict(rtol=1e-10, atol=1e-11)


def evolve(tmp_path, nprocs=1, newton="on", args=(), steps=30):
    script = system3d(newton=newton) + DYNAMICS + THERMO + f"run {steps}\n" + DUMP.format(name="final.dump")
    run_lmp(script, tmp_path, nprocs=nprocs, args=args)
    rows = thermo_table((tmp_path / "log.lammps").read_text())[-1][1]
    return np.loadtxt(tmp_path / "final.dump", skiprows=9), rows


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return evolve(tmp_path_factory.mktemp("serial3d"))


@pytest.mark.parametrize("nprocs,newton,omp", [(1, "off", 0), (2, "on", 0), (4, "on", 0), (4, "off", 0),
                                               (1, "on", 2), (2, "off", 2)])
def test_independent_of_ranks_newton_and_threads(reference, tmp_path, nprocs, newton, omp):
    args = ["-sf", "omp", "-pk", "omp", str(omp)] if omp else []
    state, thermo = evolve(tmp_path, nprocs, newton, args)
    assert np.array_equal(state[:, 0], reference[0][:, 0])
    np.testing.assert_allclose(state, reference[0], **TOL)
    np.testing.assert_allclose(thermo, reference[1], rtol=1e-9, atol=1e-11)


def test_the_run_really_moves(reference, tmp_path):
    start, _ = evolve(tmp_path, steps=0)
    assert np.abs(start[:, 1:7] - reference[0][:, 1:7]).max() > 1e-3
    assert np.abs(reference[1][:, 4]).min() > 1e-5    # pyz (measured 1.7e-4): the 3d virial is not trivially zero


@pytest.mark.parametrize("nprocs", [1, 2])
def test_restart_mid_run_equals_uninterrupted_run(reference, tmp_path, nprocs):
    run_lmp(system3d() + DYNAMICS + "run 15\nwrite_restart half.restart\n", tmp_path, nprocs=nprocs)
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.8 bin\n"
              "fix int all spam/rk4 temp 0.54\ncompute e all property/atom esph\nrun 15\n"
              + DUMP.format(name="final.dump"))
    run_lmp(second, tmp_path, nprocs=nprocs)
    np.testing.assert_allclose(np.loadtxt(tmp_path / "final.dump", skiprows=9), reference[0], **TOL)
