"""How fix spam/rk4 behaves inside LAMMPS: repeated runs, a changed timestep, other fixes in
the RK4 stages, the thermostat.  (Plain fix nve on fluid atoms is refused: test_errors.py.)"""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps, system

START = "velocity all create 0.2 4928 dist gaussian loop geom\n"


def evolve(script, runs):
    lmp = new_lammps()
    commands(lmp, script)
    for run in runs:
        lmp.command(run)
    state = np.hstack([gather(lmp, "x", 3)[:, :2], gather(lmp, "v", 3)[:, :2]])
    time = lmp.get_thermo("time")
    lmp.close()
    return state, time


RK4 = system() + "fix int all spam/rk4 temp 0.54\n" + START


def test_split_runs_equal_one_run():
    one, _ = evolve(RK4, ["run 20"])
    split, _ = evolve(RK4, ["run 7", "run 13"])
    np.testing.assert_allclose(split, one, rtol=1e-10, atol=1e-12)


def test_changed_timestep_is_used():
    coarse, t1 = evolve(RK4, ["run 10", "run 10"])
    fine, t2 = evolve(RK4, ["run 10", "timestep 0.025", "run 20"])
    assert t1 == pytest.approx(1.0) and t2 == pytest.approx(1.0)
    # the same physical time with dt/2 in the second half: equal to the RK4 error, ~1e-7
    np.testing.assert_allclose(fine, coarse, atol=1e-5)
    assert np.abs(fine - coarse).max() > 1e-12


def momentum(lmp):
    return gather(lmp, "v", 3)[:, :2].sum(axis=0)


def test_addforce_acts_in_every_stage():
    # a constant force changes the momentum by N F t exactly under RK4, only if every stage sees it
    lmp = new_lammps()
    commands(lmp, RK4 + "fix push all addforce 0.01 -0.02 0.0\nrun 0")
    p0 = momentum(lmp)
    lmp.command("run 40")
    np.testing.assert_allclose(momentum(lmp) - p0, 400 * np.array([0.01, -0.02]) * 2.0, rtol=1e-10)
    lmp.close()


def test_setforce_holds_a_group_in_every_stage():
    lmp = new_lammps()
    commands(lmp, RK4 + "group left id <= 40\nvelocity left set 0 0 0\nfix hold left setforce 0.0 0.0 0.0\nrun 0")
    x0 = gather(lmp, "x", 3)[:40]
    lmp.command("run 40")
    np.testing.assert_array_equal(gather(lmp, "x", 3)[:40], x0)
    lmp.close()


def test_addtorque_spins_up_the_drop():
    lmp = new_lammps()
    commands(lmp, system(boundary="s s p") + "fix int all spam/rk4 temp 0.54\n"
             "fix spin all addtorque 0.0 0.0 2.0\nrun 0")
    lmp.command("run 40")
    # dL/dt ~ 2: fix addtorque subtracts a gyroscopic term from the torque it applies, which
    # costs 3e-4 here; applied in only one of the four stages it would give 2/6
    assert lmp.extract_fix("int", 0, 1, 3) == pytest.approx(2.0 * 2.0, rel=2e-3)
    lmp.close()


def test_wall_reflect_keeps_particles_inside():
    script = system(boundary="f f p") + "fix int all spam/rk4 temp 0.54\n" + \
        "variable vx atom 0.3*(x-20)\nvariable vy atom 0.3*(y-20)\nvelocity all set v_vx v_vy 0\n" + \
        "fix walls all wall/reflect xlo 8 xhi 32 ylo 8 yhi 32\n"
    state, _ = evolve(script, ["run 100"])
    assert state[:, :2].min() >= 8.0 and state[:, :2].max() <= 32.0


def test_thermostat_relaxes_each_particle_exponentially():
    # two particles farther apart than H feel nothing but the thermostat:
    # T(t) = Tt + (T0 - Tt) exp(-t/Tdamp), in every RK4 stage (else the rate would be 1/6)
    from helpers import two
    script = two("eos vdw a 2.0 b 0.5 kB 1.0").replace("7.5 10.0", "2.0 10.0")
    script = script.replace("spam/rk4 temp 0.5", "spam/rk4 temp 0.5 thermostat 0.8 2.0")
    lmp = new_lammps()
    commands(lmp, script + "run 0")
    lmp.command("run 100")
    expected = 0.8 + (0.5 - 0.8) * np.exp(-5.0 / 2.0)
    np.testing.assert_allclose(gather(lmp, "c_spam", 10)[:, 1], expected, rtol=1e-8)
    assert lmp.extract_fix("int", 0, 1, 4) == pytest.approx(expected, rel=1e-8)
    lmp.close()
