"""Walls in the SPAM model (pair_coeff W W wall, pair_coeff F W wall a <a>).

The standard wall system: a film of 200 fluid particles (10 rows of the unit lattice) resting on
a wall of 120 particles (6 rows, thicker than H = 6) across a periodic box of width 20, with
random velocities and a drift of 0.05 along the wall.  The wall atoms have no integrator.

- energy: the wall's forces take their work from the fluid's internal energy, so kinetic +
  internal energy (the fluid-wall cohesion is in the internal energy) is conserved up to the RK4
  error, which falls as dt^4;
- momentum: each fluid-wall force acts on both atoms, so the forces on fluid and wall sum to
  zero in every evaluation, and the fluid's momentum changes only by what the wall takes up
  (the drift along the wall decays by friction);
- ranks, newton on/off, threads and a restart in the middle of a run do not change the result.
"""
import re

import numpy as np
import pytest

from conftest import VDW, commands, new_lammps, run_lmp
from helpers import TOL, final_state, lucy_dw_over_r, lucy_w, sampled_run
from spam_analysis import vdw
from spam_analysis.reproduce import lammpsrun

WALL_SYSTEM = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
newton          {newton}
lattice         sq 1.0
region          box block 0 20 0 40 -0.5 0.5 units box
create_box      2 box
region          wall block 0 19.9 0 5.9 -0.5 0.5 units box
create_atoms    2 region wall
region          film block 0 19.9 6.8 16.7 -0.5 0.5 units box
create_atoms    1 region film
mass            * 1.0
reset_atoms     id sort yes
group           fluid type 1
group           wall type 2
pair_style      spam/vdw h 3.0 H 6.0
pair_coeff      1 1 {coeff}
pair_coeff      2 2 wall
pair_coeff      1 2 wall a {a_wall}
neighbor        1.0 bin
timestep        {dt}
"""

MOTION = """
velocity        fluid create 0.3 4928 dist gaussian loop geom
velocity        fluid set 0.05 NULL NULL sum yes
fix             int fluid spam/rk4 temp 0.54
compute         e all property/atom esph
"""

DUMP = "write_dump all custom {name} id x y vx vy c_e fx fy modify sort id format float %.17g\n"
DTS = (0.1, 0.05, 0.025)
NFLUID = 200


def wall_system(newton="on", coeff=VDW, a_wall=2.0, dt=0.05):
    return WALL_SYSTEM.format(newton=newton, coeff=coeff, a_wall=a_wall, dt=dt)


def run_film(dt, t_end=20.0, nout=40, a_wall=2.0, coeff=VDW):
    """Returns per output time: E_kin + E_int of the fluid, E_kin, the fluid's momentum (x, y),
    the total force on the fluid and on the wall (x, y each), and sum |f| over the wall atoms."""
    lmp = new_lammps()
    commands(lmp, wall_system(dt=dt, a_wall=a_wall, coeff=coeff) + MOTION)

    def sample(lmp, n, types):
        fluid = types == 1
        v = lmp.numpy.extract_atom("v")[:n, :2]
        f = lmp.numpy.extract_atom("f")[:n, :2]
        ke, eint = (lmp.extract_fix("int", 0, 1, i) for i in range(2))
        return [ke + eint, ke, *v[fluid].sum(axis=0), *f[fluid].sum(axis=0),
                *f[~fluid].sum(axis=0), np.abs(f[~fluid]).sum()]
    return sampled_run(lmp, dt, t_end, nout, sample)


@pytest.fixture(scope="module")
def film_runs():
    return {dt: run_film(dt) for dt in DTS}


def max_drift(data, column):
    return np.abs(data[:, column] - data[0, column]).max()


def test_energy_conserved_against_a_fixed_wall(film_runs):
    data = film_runs[0.05]
    # measured 1.2e-7 over t = 20 (2.5e-5 of |E| = 200.6)
    assert max_drift(data, 0) / abs(data[0, 0]) < 2e-7
    # the energy that moves between kinetic and internal is far larger than the drift
    assert np.ptp(data[:, 1]) > 1e5 * max_drift(data, 0)


def test_energy_drift_against_a_fixed_wall_scales_as_dt4(film_runs):
    # measured ratios 13.3, 14.8 (and 15.4 for 0.025 -> 0.0125) per halving: order 3.8
    order = np.polyfit(np.log(DTS), np.log([max_drift(film_runs[dt], 0) for dt in DTS]), 1)[0]
    assert 3.5 < order < 4.5


def test_wall_takes_up_the_fluid_momentum_change(film_runs):
    data = film_runs[0.05]
    fluid_force, wall_force, wall_scale = data[:, 4:6], data[:, 6:8], data[:, 8]
    # every evaluation: the forces on the wall are those of the fluid reversed, to round-off
    assert np.all(np.abs(fluid_force + wall_force).max(axis=1) < 1e-12 * wall_scale)
    # and they matter: the wall holds the film up and the drift along it decays by friction
    assert np.abs(wall_force[:, 1]).max() > 1.0
    drift = data[:, 2] / NFLUID
    assert drift[0] == pytest.approx(0.05, rel=1e-12)
    assert drift[-1] < 0.8 * drift[0]


def test_pairwise_conduction_against_a_fixed_wall_conserves_energy():
    """The walls exchange no heat with either conduction form."""
    data = run_film(0.05, coeff=VDW + " conduction pairwise")
    assert max_drift(data, 0) / abs(data[0, 0]) < 2e-7
    assert np.ptp(data[:, 1]) > 1e5 * max_drift(data, 0)


def test_pairwise_conduction_estimate_counts_the_fluid_pairs_only(tmp_path):
    """fix spam/rk4's heat conduction entry, 1 / max_i sum_j 2 kappa m_j F(r_ij)/(kB rho_i rho_j),
    over fluid atoms i and their fluid neighbours j (the wall atoms carry no heat), as printed"""
    script = (wall_system(coeff=VDW + " conduction pairwise") + MOTION
              + "compute s fluid spam/atom rho\nrun 0\n"
              + "write_dump fluid custom fluid.dump id x y c_s modify sort id format float %.17g\n")
    out = run_lmp(script, tmp_path).stdout
    printed = re.search(r"stable timestep estimate \S+ \(sound \S+, viscosity \S+, heat conduction (\S+),",
                        out).group(1)
    _, x, y, rho = np.loadtxt(tmp_path / "fluid.dump", skiprows=9).T
    dx = x[:, None] - x[None, :]
    dx -= 20.0 * np.round(dx / 20.0)    # periodic along the wall
    F = -lucy_dw_over_r(np.hypot(dx, y[:, None] - y[None, :]), 3.0)
    np.fill_diagonal(F, 0.0)
    rate = 2.0 * 5.0 / rho * (F / rho[None, :]).sum(axis=1)
    assert printed == f"{1.0 / rate.max():.3g}"


def evolve(tmp_path, nprocs=1, newton="on", args=()):
    script = wall_system(newton=newton) + MOTION + "run 40\n" + DUMP.format(name="final.dump")
    run_lmp(script, tmp_path, nprocs=nprocs, args=args)
    return final_state(tmp_path / "final.dump")


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return evolve(tmp_path_factory.mktemp("serial"))


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "on"), (3, "off"), (4, "on")])
def test_walls_independent_of_ranks_and_newton(reference, tmp_path, nprocs, newton):
    state = evolve(tmp_path, nprocs, newton)
    assert np.array_equal(state[:, 0], reference[:, 0])
    np.testing.assert_allclose(state, reference, **TOL)


def test_walls_with_two_threads(reference, tmp_path):
    state = evolve(tmp_path, args=["-sf", "omp", "-pk", "omp", "2"])
    np.testing.assert_allclose(state, reference, **TOL)


def test_walls_run_really_moves_the_fluid_and_not_the_wall(reference, tmp_path):
    start = wall_system() + MOTION + "run 0\n" + DUMP.format(name="start.dump")
    run_lmp(start, tmp_path)
    before = final_state(tmp_path / "start.dump")
    wall = before[:, 0] <= 120      # IDs sorted by position: the wall's rows come first
    assert np.abs(before[~wall, 1:5] - reference[~wall, 1:5]).max() > 1e3 * TOL["atol"]
    assert np.array_equal(before[wall, 1:5], reference[wall, 1:5])


def test_a_list_rebuilt_at_a_repeated_step_is_partitioned_again(tmp_path):
    # run 5 builds the lists at step 0 only; after reset_timestep 0 the next run builds them at
    # step 0 again, from atoms that have moved: the wall pairs must be found anew (each run's
    # init forgets the partition as well, so a partition keyed by the step would pass too)
    (tmp_path / "plain").mkdir()
    (tmp_path / "reset").mkdir()
    dump = DUMP.format(name="final.dump")
    run_lmp(wall_system() + MOTION + "run 5\nrun 5\n" + dump, tmp_path / "plain")
    run_lmp(wall_system() + MOTION + "run 5\nreset_timestep 0\nrun 5\n" + dump, tmp_path / "reset")
    np.testing.assert_allclose(final_state(tmp_path / "reset/final.dump"),
                               final_state(tmp_path / "plain/final.dump"), **TOL)


def test_restart_with_walls_equals_uninterrupted_run(reference, tmp_path):
    run_lmp(wall_system() + MOTION + "run 20\nwrite_restart half.restart\n", tmp_path)
    # the restart holds which types are walls and the fluid-wall a (pair_style spam/vdw alone)
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 1.0 bin\n"
              "fix int fluid spam/rk4\ncompute e all property/atom esph\nrun 20\n"
              + DUMP.format(name="final.dump"))
    proc = run_lmp(second, tmp_path)
    assert "wall type 2: mass 1" in proc.stdout and "a = 2 with type 1" in proc.stdout
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), reference, **TOL)


def test_the_fluid_wall_cohesion_acts(reference, tmp_path):
    other = wall_system(a_wall=0.5) + MOTION + "run 40\n" + DUMP.format(name="final.dump")
    run_lmp(other, tmp_path)
    assert np.abs(final_state(tmp_path / "final.dump")[:, 1:5] - reference[:, 1:5]).max() > 1e-3


# a block of 20 x 20 atoms moving together at (0.1, 0.05), uniform T: its lower 6 rows fluid,
# or a wall of the same atoms with the fluid's a.  Such a wall continues the fluid: the atoms
# closer than h to it have the wall's density, the mirror gives the wall atoms their own P,
# which in a uniform state is the P the fluid atoms in their place would have, and the mirror's
# velocity is the common one; so the forces on the fluid are those of the all-fluid block
CONTINUED = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sq 1.0
region          box block 0 20 0 40 -0.5 0.5 units box
create_box      2 box
region          lower block 0 19.9 0 5.9 -0.5 0.5 units box
create_atoms    {lower} region lower
region          upper block 0 19.9 6 19.9 -0.5 0.5 units box
create_atoms    1 region upper
mass            * 1.0
reset_atoms     id sort yes
group           fluid type 1
pair_style      spam/vdw h 3.0 H 6.0
pair_coeff      1 1 {coeff}
pair_coeff      2 2 wall
pair_coeff      1 2 wall a 2.0
neighbor        1.0 bin
velocity        all set 0.1 0.05 0.0
fix             int fluid spam/rk4 temp 0.54
run             0
"""


def block(lower):
    """Positions, forces and esph of the block's atoms, by ID."""
    lmp = new_lammps()
    commands(lmp, CONTINUED.format(lower=lower, coeff=VDW))
    n = lmp.extract_global("nlocal")
    order = np.argsort(lmp.numpy.extract_atom("id")[:n])
    x = lmp.numpy.extract_atom("x")[:n, :2][order].copy()
    f = lmp.numpy.extract_atom("f")[:n, :2][order].copy()
    esph = lmp.numpy.extract_atom("esph")[:n][order].copy()
    lmp.close()
    return x, f, esph


def test_a_wall_that_continues_the_fluid_leaves_it_at_rest():
    x, with_wall, _ = block(lower=2)
    _, all_fluid, _ = block(lower=1)
    y = x[:, 1]
    wall = y < 5.5
    # the wall atoms take the fluid's one-sided pull: forces as large as at the free surface
    scale = np.abs(with_wall[wall]).max()
    assert scale > 0.1
    # the fluid rows within H of the wall, whose neighbours' state is uniform in both blocks
    near = (y > 5.5) & (y < 12.5)
    np.testing.assert_allclose(with_wall[near], all_fluid[near], rtol=0, atol=1e-12 * scale)


def test_the_mirror_velocity_continues_the_shear_into_the_wall():
    """The velocity gradient of the fluid atoms near a wall at rest, in a shear flow with random
    velocities on it, against a direct sum: fluid partners as in the bulk, and each wall atom with
    the mirror velocity 2 v_w - sum_f w_h v_f / sum_f w_h (Adami, Hu & Adams 2012)."""
    lmp = new_lammps()
    commands(lmp, CONTINUED.format(lower=2, coeff=VDW).replace(
        "velocity        all set 0.1 0.05 0.0",
        "velocity        fluid ramp vx 0.0 0.2 y 6 20 sum no units box\n"
        "velocity        fluid create 0.01 77 sum yes dist gaussian") + "compute spam all spam/atom\nrun 0\n")
    n = lmp.extract_global("nlocal")
    order = np.argsort(lmp.numpy.extract_atom("id")[:n])
    x = lmp.numpy.extract_atom("x")[:n, :2][order].copy()
    v = lmp.numpy.extract_atom("v")[:n, :2][order].copy()
    rho = lmp.numpy.extract_atom("rho")[:n][order].copy()
    grad = lmp.numpy.extract_compute("spam", 1, 2)[:n, 4:8][order].copy()
    lmp.close()
    h, box = 3.0, np.array([20.0, 40.0])
    wall = x[:, 1] < 5.5

    def separation(points, p):
        d = p - points
        return d - box * np.round(d / box)

    mirror = np.zeros_like(v)
    for w in np.flatnonzero(wall):
        d = separation(x[~wall], x[w])
        weight = lucy_w(np.hypot(d[:, 0], d[:, 1]), h)
        total = weight.sum()                                  # 0: no fluid within h
        mirror[w] = 2.0 * v[w] - (weight[:, None] * v[~wall]).sum(axis=0) / total if total else v[w]
    assert np.abs(mirror[wall][:, 0]).max() > 0.01          # the shear continues into the wall
    checked = 0
    for i in np.flatnonzero(~wall & (x[:, 1] < 9.0)):
        d = separation(x, x[i])                              # x_i - x_j
        r = np.hypot(d[:, 0], d[:, 1])
        near = (r < h) & (r > 0)
        gw = lucy_dw_over_r(r[near], h)[:, None] * d[near]   # grad_i w_ij
        partner = np.where(wall[near], mirror[near].T, v[near].T).T
        scale = np.where(wall[near], 1.0 / rho[i], 2.0 / (rho[i] + rho[near]))
        g = ((scale[:, None] * (partner - v[i]))[:, :, None] * gw[:, None, :]).sum(axis=0)
        np.testing.assert_allclose(grad[i], g.ravel(), rtol=1e-10, atol=1e-12)
        checked += 1
    assert checked == 60


def test_the_fluid_wall_cohesive_energy_is_all_the_fluid_atoms():
    """At the same T, a fluid atom near the wall holds the whole energy -2 a m_f m_w w_H of each
    pair with a wall atom, where a fluid partner would hold half of it."""
    x, _, with_wall = block(lower=2)
    _, _, all_fluid = block(lower=1)
    wall = x[:, 1] < 5.5
    box = np.array([20.0, 40.0])
    extra = np.zeros(len(x))
    for i in np.flatnonzero(~wall):
        d = x[wall] - x[i]
        d -= box * np.round(d / box)
        extra[i] = -2.0 * lucy_w(np.hypot(d[:, 0], d[:, 1]), 6.0).sum()    # a = 2, masses 1
    assert np.abs(extra[~wall]).max() > 0.1
    np.testing.assert_allclose(with_wall[~wall] - all_fluid[~wall], extra[~wall], rtol=0, atol=1e-12)


def test_liquid_against_a_wall_that_continues_it_keeps_its_bulk_density():
    """A film of 30 rows settles for t = 200 (thermostat at T = 0.54) on a wall of the
    liquid's mass density (Maxwell's rho_l of the vdW fluid) with a_fw = a: the fluid stays out
    of the wall, and the density within h of it is the bulk's (measured: every atom within 0.2 %;
    examples/diagnostics/in.wall_layer gives the same for other walls)."""
    rho_l = vdw.coexistence(0.54).rho_liquid
    script = (wall_system().replace("mass            * 1.0", f"mass            1 1.0\nmass            2 {rho_l}")
              .replace("film block 0 19.9 6.8 16.7", "film block 0 19.9 6.8 36.7")
              .replace("box block 0 20 0 40", "box block 0 20 0 60")
              + "fix             int fluid spam/rk4 temp 0.54 thermostat 0.54 5.0\nrun 4000\n")
    lmp = new_lammps()
    commands(lmp, script)
    n = lmp.extract_global("nlocal")
    fluid = lmp.numpy.extract_atom("type")[:n] == 1
    y = lmp.numpy.extract_atom("x")[:n, 1][fluid]
    rho = lmp.numpy.extract_atom("rho")[:n][fluid]
    lmp.close()
    assert y.min() > 5.5                          # above the wall's top row, y = 5
    bulk = rho[(y > 10.0) & (y < y.max() - 5.0)].mean()     # 5: the free surface's width
    assert bulk == pytest.approx(rho_l, rel=0.01)
    near = rho[y < 5.0 + 3.0]
    assert np.abs(near / bulk - 1.0).max() < 0.005


def moving_lid(dt):
    """The film between its wall and a second wall above it that moves along x at 0.2 (fix
    spam/rk4 walls), no thermostat."""
    return (wall_system(dt=dt)
              .replace("create_atoms    1 region film",
                       "create_atoms    1 region film\nregion          lid block 0 19.9 17.5 23.4 -0.5 0.5 "
                       "units box\ncreate_atoms    2 region lid")
              + "group           lid region lid\nvelocity        lid set 0.2 0.0 0.0\n"
              "compute         lid lid com\n"
              "velocity        fluid create 0.3 4928 dist gaussian loop geom\n"
              "fix             int fluid spam/rk4 temp 0.54 walls lid\n")


def run_moving_walls(dt, t_end=10.0, nout=20):
    """Per output: the fluid's energy (entry 3), its momentum, the walls' impulse (x, y) and
    work (entries 9, 10, 12), the lid's centre x (unwrapped)."""
    lmp = new_lammps()
    commands(lmp, moving_lid(dt))

    def sample(lmp, n, types):
        p = lmp.numpy.extract_atom("v")[:n, :2][types == 1].sum(axis=0)
        vec = [lmp.extract_fix("int", 0, 1, i) for i in (2, 8, 9, 11)]
        return [vec[0], *p, *vec[1:], lmp.numpy.extract_compute("lid", 0, 1)[0]]
    return sampled_run(lmp, dt, t_end, nout, sample)


@pytest.fixture(scope="module")
def moving_runs():
    return {dt: run_moving_walls(dt) for dt in DTS}


def test_a_moving_wall_changes_the_fluid_energy_by_its_work(moving_runs):
    data = moving_runs[0.05]
    energy, work = data[:, 0], data[:, 5]
    assert np.abs(work).max() > 1.0                      # the lid drags the fluid along
    balance = lambda d: np.abs(d[:, 0] - d[0, 0] - d[:, 5]).max()
    assert balance(data) < 1e-6 * np.abs(energy).max()
    order = np.polyfit(np.log(DTS), np.log([balance(moving_runs[dt]) for dt in DTS]), 1)[0]
    assert 3.5 < order < 4.5


def test_the_walls_take_up_the_fluid_momentum_change_over_a_run(moving_runs):
    data = moving_runs[0.05]
    momentum, impulse = data[:, 1:3], data[:, 3:5]
    assert np.abs(impulse[:, 0]).max() > 1.0
    np.testing.assert_allclose(momentum - momentum[0], -impulse, rtol=0, atol=1e-11)


def fluid_after(dt, t_end=2.0):
    lmp = new_lammps()
    commands(lmp, moving_lid(dt) + f"run {int(round(t_end / dt))}")
    n = lmp.extract_global("nlocal")
    order = np.argsort(lmp.numpy.extract_atom("id")[:n])
    x = lmp.numpy.extract_atom("x")[:n, :2][order].copy()
    lmp.close()
    return x


def test_the_fluid_beside_a_moving_wall_keeps_its_order():
    # the wall atoms are where their motion puts them in every stage, so the fluid's positions
    # converge as beside a wall at rest: measured order 3.75 from dt = 0.1 to 0.05 against
    # dt = 0.0125 (3.17 with the lid at rest, 3.20 without it: positions converge at about 3
    # here, the energy at 3.8)
    reference = fluid_after(0.0125)
    box = np.array([20.0, 40.0])

    def error(dt):
        d = fluid_after(dt) - reference
        return np.abs(d - box * np.round(d / box)).max()      # an atom may wrap in one run only

    errors = [error(dt) for dt in (0.1, 0.05)]
    assert errors[1] > 1e-12
    assert np.log2(errors[0] / errors[1]) > 2.5


def test_moving_walls_move_at_their_velocity(moving_runs):
    data = moving_runs[0.05]
    np.testing.assert_allclose(np.diff(data[:, 6]), 0.2 * 0.5, rtol=1e-10)    # 0.5 per output


# 3d: a film of 5 layers of the unit cubic lattice on a wall of 6 (thicker than H = 5)
WALL_SYSTEM3D = """
units           lj
dimension       3
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
newton          {newton}
lattice         sc 1.0
region          box block 0 10 0 10 0 30 units box
create_box      2 box
region          wall block 0 9.9 0 9.9 0 5.9 units box
create_atoms    2 region wall
region          film block 0 9.9 0 9.9 6.8 10.7 units box
create_atoms    1 region film
mass            * 1.0
reset_atoms     id sort yes
group           fluid type 1
group           wall type 2
pair_style      spam/vdw h 2.5 H 5.0
pair_coeff      1 1 {coeff}
pair_coeff      2 2 wall
pair_coeff      1 2 wall a 1.5
neighbor        0.8 bin
timestep        {dt}
velocity        fluid create 0.3 4928 dist gaussian loop geom
velocity        fluid set 0.05 NULL NULL sum yes
fix             int fluid spam/rk4 temp 0.54
compute         e all property/atom esph
"""


def run_film3d(dt, t_end=2.0, nout=10):
    lmp = new_lammps()
    commands(lmp, WALL_SYSTEM3D.format(newton="on", coeff=VDW, dt=dt))

    def sample(lmp, n, types):
        fluid = types == 1
        f = lmp.numpy.extract_atom("f")[:n]
        return [lmp.extract_fix("int", 0, 1, 2), *f[fluid].sum(axis=0), *f[~fluid].sum(axis=0),
                np.abs(f[~fluid]).sum()]
    return sampled_run(lmp, dt, t_end, nout, sample)


def test_3d_walls_conserve_energy_and_momentum():
    runs = {dt: run_film3d(dt) for dt in (0.1, 0.05)}
    drift = {dt: np.abs(d[:, 0] - d[0, 0]).max() for dt, d in runs.items()}
    # measured: drift 3.4e-7 of |E| at 0.05 over t = 2; ratios 15.9, 16.0 per halving of dt
    assert drift[0.05] < 1e-6 * abs(runs[0.05][0, 0])
    assert np.log2(drift[0.1] / drift[0.05]) > 3.5
    d = runs[0.05]
    assert np.abs(d[:, 3]).max() > 1.0                  # the wall holds the film up along z
    assert np.all(np.abs(d[:, 1:4] + d[:, 4:7]).max(axis=1) < 1e-12 * d[:, 7])


def test_3d_walls_independent_of_ranks_and_newton(tmp_path):
    states = []
    for nprocs, newton in ((1, "on"), (4, "off")):
        run = tmp_path / f"{nprocs}{newton}"
        run.mkdir()
        script = (WALL_SYSTEM3D.format(newton=newton, coeff=VDW, dt=0.05) + "run 20\n"
                  + "write_dump all custom final.dump id x y z vx vy vz c_e modify sort id format float %.17g\n")
        run_lmp(script, run, nprocs=nprocs)
        states.append(final_state(run / "final.dump"))
    np.testing.assert_allclose(states[1], states[0], **TOL)
    assert np.abs(states[0][:, 4:7]).max() > 0.01


BASE = wall_system()


def base_with(old, new):
    assert old in BASE
    return BASE.replace(old, new)


ERRORS = {
    "a missing": (base_with("wall a 2.0", "wall"),
                  r"pair_coeff 1 2 spam/vdw wall needs the keyword a"),
    "a value missing": (base_with("wall a 2.0", "wall a"),
                        r"Illegal pair_coeff 1 2 spam/vdw wall a command: missing argument"),
    "a twice": (base_with("wall a 2.0", "wall a 2.0 a 1.0"), r"keyword a is given twice"),
    "a negative": (base_with("wall a 2.0", "wall a -1"), r"wall a must be >= 0, got -1"),
    "unknown keyword": (base_with("wall a 2.0", "wall a 2.0 b 0.5"),
                        r"Unknown pair_coeff 1 2 spam/vdw wall keyword: b"),
    "a on a wall type": (base_with("pair_coeff      2 2 wall", "pair_coeff      2 2 wall a 1"),
                         r"pair_coeff 2 2 spam/vdw wall makes types 2 walls and takes no keyword"),
    "two fluid types": (base_with("pair_coeff      2 2 wall", "pair_coeff      2 2 " + VDW)
                        + "run 0", r"needs one fluid type .* types 1 and 2 are both fluid"),
    "caloric local": (base_with(f"1 1 {VDW}", f"1 1 {VDW} caloric local") + "run 0",
                      r"walls need caloric pair"),
    "wall in the fix group": (BASE + "fix int all spam/rk4 temp 0.54\nrun 0",
                              r"Fix spam/rk4: group all holds 120 wall atoms"),
    "walls group with fluid atoms": (BASE + "fix int fluid spam/rk4 temp 0.54 walls all\nrun 0",
                                     r"Fix spam/rk4 walls: group all holds 200 atoms that are not of "
                                     r"a wall type"),
    "walls group missing": (BASE + "fix int fluid spam/rk4 walls lid\nrun 0",
                            r"Fix spam/rk4 walls: group lid does not exist"),
    "walls twice": (BASE + "fix int fluid spam/rk4 walls wall walls wall\nrun 0",
                    r"Fix spam/rk4 keyword walls is given twice"),
    "wall integrated by another fix": (BASE + "fix int fluid spam/rk4 temp 0.54\n"
                                       "fix move wall nve\nrun 0",
                                       r"cannot be combined with time integrator fix move"),
}


@pytest.mark.parametrize("name", ERRORS)
def test_bad_wall_input_gives_clear_error(tmp_path, name):
    script, message = ERRORS[name]
    proc = run_lmp(script + "\n", tmp_path, check=False)
    assert proc.returncode != 0
    errors = lammpsrun.errors(proc.stdout)
    assert errors, proc.stdout[-2000:]
    assert re.search(message, errors[0]), errors[0]
