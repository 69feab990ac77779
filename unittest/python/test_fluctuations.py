"""Thermal fluctuations of fix spam/rk4 (keyword fluctuations KB SEED).

After each RK4 step every pair of fluid atoms closer than h exchanges a central impulse, a
Crank-Nicolson friction plus a Gaussian random part, and a heat, conduction plus a random part;
the kinetic energy the impulses change goes into the two internal energies.  What is checked:

- equipartition in a uniform periodic liquid, 2d and 3d: <m v_a^2> = KB T*, with T* the harmonic
  mean of the particles' temperatures (the temperature of exp(S/KB) with S = sum_i C ln T_i);
  the arithmetic mean <T_i> exceeds it by the factor 1 + KB/C of a particle's heat capacity
  C = m k, so at KB << C both readings hold;
- energy: the stochastic step conserves kinetic + internal energy exactly, so the total drifts
  only by the RK4 error, which falls with dt; momentum exactly, angular momentum to the RK4 error
  (with fluctuations every force is central);
- random numbers keyed by atom IDs and the step: 1, 2, 4 ranks, newton on/off and a restart in
  the middle of a run give the same trajectory to round-off; KB = 0 is the deterministic SPAM;
- the friction takes the fluid's viscosities and conductivity out of the SPH terms (the log
  says so), and bad input is a clear error.
"""
import re

import numpy as np
import pytest

from conftest import VDW, commands, new_lammps, run_lmp, system, system3d
from helpers import sampled_run

SEED = 4711


def uniform_liquid(dim, n_side, mass=1.5, h=None, dt=0.05, coeff=VDW):
    """A periodic box filled with a lattice at density ~ mass (spacing 1): a liquid at
    T = 0.6 - 0.8 (vdW a = 2, b = 0.5), no interface."""
    h = h or (3.0 if dim == 2 else 2.5)
    lattice = "sq" if dim == 2 else "sc"
    zrange = "-0.5 0.5" if dim == 2 else f"0 {n_side}"
    return f"""
units           lj
dimension       {dim}
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         {lattice} 1.0
region          box block 0 {n_side} 0 {n_side} {zrange} units box
create_box      1 box
create_atoms    1 box
mass            * {mass}
pair_style      spam/vdw h {h} H {2 * h}
pair_coeff      * * {coeff}
neighbor        {0.3 * h} bin
timestep        {dt}
"""


def equipartition(dim, temp, kb, n_side, mass=1.5, settle=1000, sample=3000, every=10):
    """<m v_a^2>/KB over the run, with the arithmetic and the harmonic mean of T_i."""
    lmp = new_lammps()
    commands(lmp, uniform_liquid(dim, n_side, mass))
    commands(lmp, f"fix int all spam/rk4 temp {temp} fluctuations {kb} {SEED}\n"
                  "compute tp all spam/atom temp")
    if dim == 2:
        lmp.command("fix 2d all enforce2d")
    lmp.command(f"run {settle}")
    n = lmp.extract_global("nlocal")
    kinetic, arithmetic, harmonic = [], [], []
    for _ in range(sample // every):
        lmp.command(f"run {every} pre no post no")
        v = lmp.numpy.extract_atom("v")[:n, :dim]
        t = lmp.numpy.extract_compute("tp", 1, 1)[:n]
        kinetic.append(mass * (v ** 2).mean())
        arithmetic.append(t.mean())
        harmonic.append(1.0 / np.mean(1.0 / t))
    lmp.close()
    kinetic = np.mean(kinetic) / kb
    return kinetic / np.mean(arithmetic), kinetic / np.mean(harmonic)


@pytest.mark.parametrize("dim,temp,kb,n_side", [(2, 0.6, 0.01, 20), (2, 0.8, 0.01, 20),
                                                 (2, 0.6, 0.05, 20), (3, 0.6, 0.05, 7)])
def test_equipartition_in_a_uniform_liquid(dim, temp, kb, n_side):
    by_mean, by_harmonic = equipartition(dim, temp, kb, n_side, sample=3000 if dim == 2 else 1000)
    heat_capacity = 1.5 * 1.0    # C = m k
    assert by_harmonic == pytest.approx(1.0, abs=0.012)
    assert by_mean == pytest.approx(1.0 / (1.0 + kb / heat_capacity), abs=0.012)


def drop_run(dt, t_end=10.0, kb=0.05, nout=10, dim=2):
    """The standard drop (2d square or 3d cube) with fluctuations and no thermostat: the fix's
    energies and L, and the total momentum, at nout+1 times."""
    lmp = new_lammps()
    commands(lmp, system(dt=dt) if dim == 2 else system3d(dt=dt, side=6))
    commands(lmp, f"fix int all spam/rk4 temp 0.54 fluctuations {kb} {SEED}")
    return sampled_run(lmp, dt, t_end, nout, lambda lmp, n, _: [
        lmp.extract_fix("int", 0, 1, i) for i in range(7)] + list(lmp.numpy.extract_atom("v")[:n].sum(axis=0)))


@pytest.fixture(scope="module")
def energy_runs():
    return {dt: drop_run(dt) for dt in (0.05, 0.025)}


def test_total_energy_drift_is_small_and_falls_with_dt(energy_runs):
    """The noise moves energy from the internal energies into the motion (the drop starts at
    rest); the total changes only by the RK4 error (KB/C = 0.05 here, C = m k: much more and the
    random heat can drive a particle's T below 0)."""
    coarse, fine = (np.abs(energy_runs[dt][:, 2] - energy_runs[dt][0, 2]).max() for dt in (0.05, 0.025))
    kinetic = energy_runs[0.025][-1, 0]
    assert kinetic > 3.0    # the noise has given the particles their thermal motion
    assert fine < 1e-5 * kinetic
    assert fine < 0.25 * coarse


def test_momentum_and_angular_momentum(energy_runs):
    data = energy_runs[0.05]
    momentum = data[:, 7:10]
    assert np.abs(momentum - momentum[0]).max() < 1e-11
    lz = data[:, 3]
    assert np.abs(lz - lz[0]).max() < 1e-6


def test_3d_drop_conserves_momentum_and_angular_momentum():
    data = drop_run(0.05, t_end=2.0, nout=4, dim=3)
    assert np.abs(data[:, 7:10] - data[0, 7:10]).max() < 1e-11
    angular = data[:, [5, 6, 3]]
    assert np.abs(angular - angular[0]).max() < 1e-6
    assert np.abs(data[:, 2] - data[0, 2]).max() < 1e-5 * data[-1, 0]


# ranks, newton and restart: the trajectory after 100 steps, sorted by atom ID
FLUCTUATING = f"""
fix             int all spam/rk4 temp 0.54 fluctuations 0.05 {SEED}
compute         e all property/atom esph
"""
DUMP = "write_dump all custom {name} id x y vx vy c_e modify sort id format float %.17g\n"
TOL = dict(rtol=1e-10, atol=1e-11)


def evolve(tmp_path, nprocs=1, newton="on", fix=FLUCTUATING, steps=100, args=()):
    tmp_path.mkdir(parents=True, exist_ok=True)
    script = system(newton=newton) + fix + f"run {steps}\n" + DUMP.format(name="final.dump")
    run_lmp(script, tmp_path, nprocs=nprocs, args=args)
    return np.loadtxt(tmp_path / "final.dump", skiprows=9)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return evolve(tmp_path_factory.mktemp("serial"))


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "on"), (2, "off"), (4, "on"), (4, "off")])
def test_independent_of_ranks_and_newton(reference, tmp_path, nprocs, newton):
    np.testing.assert_allclose(evolve(tmp_path, nprocs, newton), reference, **TOL)


def test_omp_threads_give_the_same_trajectory(reference, tmp_path):
    threaded = evolve(tmp_path, args=("-sf", "omp", "-pk", "omp", "2"))
    np.testing.assert_allclose(threaded, reference, **TOL)


def test_restart_mid_run_equals_uninterrupted_run(reference, tmp_path):
    first = system() + FLUCTUATING + "run 50\nwrite_restart half.restart\n"
    run_lmp(first, tmp_path, nprocs=2)
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 1.0 bin\n" + FLUCTUATING
              + "run 50\n" + DUMP.format(name="final.dump"))
    run_lmp(second, tmp_path, nprocs=2)
    np.testing.assert_allclose(np.loadtxt(tmp_path / "final.dump", skiprows=9), reference, **TOL)


def test_another_seed_gives_another_trajectory(reference, tmp_path):
    other = evolve(tmp_path, fix=FLUCTUATING.replace(f" {SEED}", " 4712"))
    assert np.abs(other[:, 3:5] - reference[:, 3:5]).max() > 1e-3


def test_kb_zero_is_the_deterministic_run(tmp_path):
    plain = evolve(tmp_path / "plain", fix=FLUCTUATING.replace(f" fluctuations 0.05 {SEED}", ""),
                   steps=40)
    zero = evolve(tmp_path / "zero", fix=FLUCTUATING.replace("0.05", "0.0"), steps=40)
    assert np.array_equal(plain, zero)


def test_log_says_where_the_transport_went(tmp_path):
    run_lmp(system() + FLUCTUATING + "run 0\n", tmp_path)
    log = (tmp_path / "log.lammps").read_text()
    assert re.search(r"Fix spam/rk4 fluctuations: KB = 0.05, seed 4711; pair friction of shear "
                     r"viscosity 1 and bulk viscosity 2, pair conduction kappa 5; SPH eta now 0, "
                     r"eta_v 0, kappa 0", log)
    assert re.search(r"thermostat -, friction \d\.\d+, random heat \d\.\d+\); timestep 0.05", log)


ERRORS = {
    "negative KB": ("fluctuations -1 5", r"Fix spam/rk4 fluctuations KB must be >= 0, got -1"),
    "seed missing": ("fluctuations 0.1", r"Illegal fix spam/rk4 fluctuations command: missing argument"),
    "seed zero": ("fluctuations 0.1 0", r"Fix spam/rk4 fluctuations seed must be a positive integer, got 0"),
    "seed negative": ("fluctuations 0.1 -3", r"seed must be a positive integer, got -3"),
    "friction alone": ("friction 1.0", r"Fix spam/rk4 friction needs the fluctuations keyword with KB > 0"),
    "friction zero": ("fluctuations 0.1 5 friction 0", r"Fix spam/rk4 friction must be > 0, got 0"),
}


@pytest.mark.parametrize("name", sorted(ERRORS))
def test_bad_fluctuation_input_is_an_error(tmp_path, name):
    words, message = ERRORS[name]
    proc = run_lmp(system() + f"fix int all spam/rk4 temp 0.54 {words}\nrun 0\n", tmp_path, check=False)
    assert proc.returncode != 0
    assert re.search(message, proc.stdout + proc.stderr), (proc.stdout + proc.stderr)[-2000:]


def test_reset_timestep_is_refused_while_the_noise_is_keyed_by_the_step(tmp_path):
    proc = run_lmp(system() + FLUCTUATING + "run 2\nreset_timestep 0\n", tmp_path, check=False)
    assert "Cannot reset timestep with time-dependent fix spam/rk4 defined" in proc.stdout
    (tmp_path / "plain").mkdir()
    plain = FLUCTUATING.replace(f" fluctuations 0.05 {SEED}", "")
    assert run_lmp(system() + plain + "run 2\nreset_timestep 0\n", tmp_path / "plain").returncode == 0


def test_group_smaller_than_the_fluid_is_an_error(tmp_path):
    script = (system() + "region left block INF 20 INF INF INF INF units box\n"
              "group left region left\n"
              f"fix int left spam/rk4 temp 0.54 fluctuations 0.1 {SEED}\nrun 0\n")
    proc = run_lmp(script, tmp_path, check=False)
    assert re.search(r"Fix spam/rk4 fluctuations: 180 atoms of the SPAM fluid are not in group "
                     r"left", proc.stdout + proc.stderr)


def test_inviscid_fluid_needs_a_friction(tmp_path):
    coeff = VDW.replace("eta 1.0 eta_v 0.1", "eta 0.0 eta_v 0.0")
    proc = run_lmp(system(coeff=coeff) + f"fix int all spam/rk4 fluctuations 0.1 {SEED}\nrun 0\n",
                   tmp_path, check=False)
    assert re.search(r"Fix spam/rk4 fluctuations need a friction: the fluid's shear viscosity eta "
                     r"is 0", proc.stdout + proc.stderr)
    (tmp_path / "friction").mkdir()
    proc = run_lmp(system(coeff=coeff) + f"fix int all spam/rk4 temp 0.54 fluctuations 0.1 {SEED} friction 0.5\n"
                   "run 0\n", tmp_path / "friction", check=False)
    assert proc.returncode == 0, proc.stdout[-2000:]
