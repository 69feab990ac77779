"""pair_style spam/vdw ... kernel wendland/c2 | wendland/c4, in 2d and 3d.

The Lucy kernel's tests (test_gradients, test_conservation, test_3d, test_parallel, test_omp)
repeated for each Wendland kernel on the same systems:
- exact discrete identities on a lattice: the interior density is the lattice sum of w, and
  Eqs. (8) and (10) give grad v = M G and grad T = M g for linear fields, with M the lattice
  sum of -(m/rho) x x^T (dw/dr)/r; the kernels here are written independently of the C++;
- conservation: linear momentum to round-off, total energy (with the extra attraction s, so
  that omega_H acts too) and, with eta = 0, angular momentum, each with an RK4 error ~ dt^4;
- 1, 2 and 4 ranks, newton on/off, -sf omp and a restart mid-run agree to round-off, and the
  restart keeps the kernel;
- the keyword acts (a Wendland run is not Lucy's) and is echoed in the log.
compute spam/radial with a Wendland kernel: test_radial.py; the examples: test_kernel_examples.py.
"""
import numpy as np
import pytest

import helpers
from helpers import DYNAMICS, SHAPES, TOL, kernel_w
from conftest import VDW, commands, gather, new_lammps, run_lmp, system, system3d

KERNELS = ["wendland/c2", "wendland/c4"]


def kernel_dw_over_r(kernel, r, h, dim):
    _, dshape, norm = SHAPES[kernel]
    q = np.minimum(r / h, 1.0)
    return np.where(r < h, norm[dim] / h ** (dim + 2) * dshape(q), 0.0)


def lattice_sums(kernel, h, dim):
    """rho and M = -(m/rho) sum_j x x^T (dw/dr)/r over the infinite unit lattice (m = 1)."""
    n = int(h) + 1
    g = np.arange(-n, n + 1, dtype=float)
    pos = np.stack([a.ravel() for a in np.meshgrid(*[g] * dim)])
    r = np.sqrt((pos * pos).sum(axis=0))
    rho = kernel_w(kernel, r, h, dim).sum()
    return rho, -(pos * kernel_dw_over_r(kernel, r, h, dim)) @ pos.T / rho


# ---- exact lattice identities

G = {2: np.array([[0.013, -0.021], [0.034, 0.008]]),
     3: np.array([[0.013, -0.021, 0.007], [0.034, 0.008, -0.012], [-0.005, 0.019, 0.011]])}
GRAD_T = {2: np.array([0.0017, -0.0029]), 3: np.array([0.0017, -0.0029, 0.0011])}
H_LATTICE = {2: 3.0, 3: 2.5}
FREE = "eos vdw a 0.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0"   # a = 0: u = k T exactly


@pytest.fixture(scope="module", params=[(k, d) for k in KERNELS for d in (2, 3)],
                ids=lambda p: f"{p[0]}-{p[1]}d")
def lattice_fields(request):
    kernel, dim = request.param
    h = H_LATTICE[dim]
    lmp = new_lammps()
    if dim == 2:
        commands(lmp, system(boundary="f f p", h=h, H=2 * h, coeff=FREE, kernel=kernel))
    else:
        commands(lmp, system3d(boundary="f f f", side=15, coeff=FREE, kernel=kernel))
    commands(lmp, "compute spam all spam/atom")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n, :dim]
    lmp.numpy.extract_atom("v")[:n, :dim] = x @ G[dim]
    lmp.numpy.extract_atom("esph")[:n] = 0.7 + x @ GRAD_T[dim]
    lmp.command("run 0")
    xs = gather(lmp, "x", 3)[:, :dim]
    fields = gather(lmp, "c_spam", 4 + dim * (dim + 1))
    lmp.close()
    lo, hi = xs.min(axis=0), xs.max(axis=0)
    interior = np.all((xs - lo > 2 * h + 0.5) & (hi - xs > 2 * h + 0.5), axis=1)
    assert interior.sum() >= 16
    return kernel, dim, fields[interior]


def test_interior_density_is_the_lattice_density(lattice_fields):
    kernel, dim, fields = lattice_fields
    rho, _ = lattice_sums(kernel, H_LATTICE[dim], dim)
    np.testing.assert_allclose(fields[:, 0], rho, rtol=1e-13)


def test_gradients_of_linear_fields_are_exact(lattice_fields):
    kernel, dim, fields = lattice_fields
    _, m = lattice_sums(kernel, H_LATTICE[dim], dim)
    np.testing.assert_allclose(m, m[0, 0] * np.eye(dim), atol=1e-14)
    assert abs(m[0, 0] - 1.0) < 0.05      # the lattice-sum error of Eq. (8), a few per cent
    ncol = dim * dim
    # columns dv_a/dx_b (row a), then dT/dx_b; v_b = sum_a G[a, b] x_a, so grad v = G^T
    np.testing.assert_allclose(fields[:, 4:4 + ncol],
                               np.broadcast_to(m[0, 0] * G[dim].T.ravel(), (len(fields), ncol)),
                               rtol=1e-11, atol=1e-15)
    np.testing.assert_allclose(fields[:, 4 + ncol:],
                               np.broadcast_to(m[0, 0] * GRAD_T[dim], (len(fields), dim)),
                               rtol=1e-11, atol=1e-15)


# ---- conservation: the runs of test_conservation (2d) and test_3d (3d) with each kernel

DTS = (0.1, 0.05, 0.025)
ATTRACTION = VDW + " s 0.3"       # the extra attraction (A4): its energy is omega_H
INVISCID = "eos vdw a 2.0 b 0.5 kB 1.0 eta 0.0 eta_v 0.1 kappa 5.0"


def run(dim, kernel, dt, **kw):
    """The Lucy tests' runs (2d t = 20, 3d t = 10): shorter ones show RK4's order less clearly"""
    if dim == 2:
        return helpers.run_drop(dt, kernel=kernel, nout=50, **kw)
    return helpers.run_cube(dt, kernel=kernel, nout=25, **kw)


def max_drift(data, column):
    return np.abs(data[:, column] - data[0, column]).max()


def convergence_order(runs, column):
    dts = sorted(runs)
    return np.polyfit(np.log(dts), np.log([max_drift(runs[dt], column) for dt in dts]), 1)[0]


@pytest.fixture(scope="module", params=[(k, d) for k in KERNELS for d in (2, 3)],
                ids=lambda p: f"{p[0]}-{p[1]}d")
def energy_runs(request):
    kernel, dim = request.param
    return dim, {dt: run(dim, kernel, dt, coeff=ATTRACTION, kick=0.2) for dt in DTS}


def test_momentum_and_energy_are_conserved(energy_runs):
    dim, runs = energy_runs
    data = runs[0.05]
    p = data[:, 5:7] if dim == 2 else data[:, 7:10]
    assert np.abs(p[0]).max() > 10.0
    assert np.abs(p - p[0]).max() < 1e-12 * len(p) * 400
    drift = max_drift(data, 2) / abs(data[0, 2])
    assert drift < 1e-6
    assert np.ptp(data[:, 0]) > 1e4 * max_drift(data, 2)    # energy does move between forms
    assert 3.5 < convergence_order(runs, 2) < 4.5


@pytest.fixture(scope="module", params=[(k, d) for k in KERNELS for d in (2, 3)],
                ids=lambda p: f"{p[0]}-{p[1]}d")
def spin_runs(request):
    kernel, dim = request.param
    if dim == 2:
        spin = dict(boundary="s s p", spin=0.01)
    else:
        spin = dict(boundary="s s s", spin=helpers.SPIN)
    return dim, {dt: run(dim, kernel, dt, coeff=INVISCID, **spin) for dt in DTS}


def test_angular_momentum_is_conserved_without_shear_viscosity(spin_runs):
    dim, runs = spin_runs
    for column in ([3] if dim == 2 else [5, 6, 3]):
        lvec = runs[0.05][:, column]
        assert abs(lvec[0]) > 1.0
        assert max_drift(runs[0.05], column) < 1e-6 * abs(lvec[0])
        assert 3.0 < convergence_order(runs, column) < 4.8


# ---- ranks, newton, threads, restart

DUMP = "write_dump all custom final.dump id x y z vx vy vz c_e modify sort id format float %.17g\n"


def setup_text(dim, kernel, newton="on"):
    return (system(newton=newton, kernel=kernel) if dim == 2
            else system3d(newton=newton, kernel=kernel)) + DYNAMICS


def evolve(tmp_path, dim, kernel, nprocs=1, newton="on", args=(), steps=30):
    run_lmp(setup_text(dim, kernel, newton) + f"run {steps}\n" + DUMP, tmp_path, nprocs=nprocs,
            args=args)
    return np.loadtxt(tmp_path / "final.dump", skiprows=9)


@pytest.fixture(scope="module", params=[(k, d) for k in KERNELS for d in (2, 3)],
                ids=lambda p: f"{p[0]}-{p[1]}d")
def reference(request, tmp_path_factory):
    kernel, dim = request.param
    return kernel, dim, evolve(tmp_path_factory.mktemp("reference"), dim, kernel)


@pytest.mark.parametrize("nprocs,newton,omp", [(1, "off", 0), (2, "on", 0), (4, "off", 0),
                                               (2, "on", 2)])
def test_independent_of_ranks_newton_and_threads(reference, tmp_path, nprocs, newton, omp):
    kernel, dim, state0 = reference
    args = ["-sf", "omp", "-pk", "omp", str(omp)] if omp else []
    state = evolve(tmp_path, dim, kernel, nprocs, newton, args)
    assert np.array_equal(state[:, 0], state0[:, 0])
    np.testing.assert_allclose(state, state0, **TOL)


def test_the_kernel_keyword_acts(reference, tmp_path):
    kernel, dim, state = reference
    lucy = evolve(tmp_path, dim, None)
    assert np.abs(lucy[:, 1:7] - state[:, 1:7]).max() > 1e-4
    assert "Pair spam/vdw: kernel lucy, h = " in (tmp_path / "log.lammps").read_text()


def test_restart_mid_run_keeps_the_kernel(reference, tmp_path):
    kernel, dim, state0 = reference
    run_lmp(setup_text(dim, kernel) + "run 15\nwrite_restart half.restart\n", tmp_path, nprocs=2)
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 1.0 bin\n"
              "fix int all spam/rk4 temp 0.54\ncompute e all property/atom esph\nrun 15\n" + DUMP)
    run_lmp(second, tmp_path, nprocs=2)
    assert f"Pair spam/vdw: kernel {kernel}, h = " in (tmp_path / "log.lammps").read_text()
    np.testing.assert_allclose(np.loadtxt(tmp_path / "final.dump", skiprows=9), state0, **TOL)
