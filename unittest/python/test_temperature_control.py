"""Setting and controlling the SPAM temperature the way LAMMPS users expect: the spam_temp
command (any group, independent of the integrator), compute spam/temp as the thermo
temperature, and the thermostat's ramp, equal-style variables and fix_modify."""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps, run_lmp, system, thermo_table
from helpers import two

START = "velocity all create 0.2 4928 dist gaussian loop geom\n"


def final_state(script, steps=20):
    lmp = new_lammps()
    commands(lmp, script)
    lmp.command(f"run {steps}")
    state = np.hstack([gather(lmp, "x", 3)[:, :2], gather(lmp, "v", 3)[:, :2], gather(lmp, "esph", 1)])
    lmp.close()
    return state


def test_spam_temp_sets_the_same_state_as_the_fix_temp_keyword():
    by_fix = final_state(system() + START + "fix int all spam/rk4 temp 0.54\n")
    by_command = final_state(system() + START + "spam_temp all 0.54\nfix int all spam/rk4\n")
    np.testing.assert_allclose(by_command, by_fix, rtol=1e-12, atol=1e-13)


def test_spam_temp_is_rank_independent(tmp_path):
    script = system() + "spam_temp all 0.54\nthermo_style custom step pe\n" \
        "thermo_modify norm no format float %.15g\nrun 0\n"
    energies = [thermo_table(run_lmp(script, tmp_path, nprocs=n).stdout)[-1][1][0, 1] for n in (1, 4)]
    assert energies[0] == pytest.approx(energies[1], rel=1e-12)
    assert energies[0] != 0.0


def test_frozen_atoms_keep_the_temperature_they_were_given():
    """A group left without an integrator (a frozen wall of fluid particles) keeps its position
    and, with spam_temp, a temperature near that of the fluid; unset, it would be at
    T = -e_coh/k = 2.6, far above T_c."""
    lmp = new_lammps()
    commands(lmp, system() + START + "group wall id <= 40\ngroup fluid subtract all wall\n"
             "velocity wall set 0 0 0\nspam_temp all 0.54\nfix int fluid spam/rk4\n"
             "compute spam all spam/atom temp\nrun 0")
    x0 = gather(lmp, "x", 3)[:40]
    lmp.command("run 40")
    np.testing.assert_array_equal(gather(lmp, "x", 3)[:40], x0)
    temp = gather(lmp, "c_spam", 1)[:, 0]
    assert 0.3 < temp[:40].min() and temp[:40].max() < 0.8
    lmp.close()


def test_compute_spam_temp_as_thermo_temp_keeps_ke_and_pressure():
    """thermo temp becomes the mass-weighted SPAM T (= f_int[5]); ke stays the flow's kinetic
    energy (= f_int[1]) and press, pxy the virial pressure with the flow's kinetic term."""
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, LMP_TYPE_VECTOR
    lmp = new_lammps()
    commands(lmp, system() + START + "fix int all spam/rk4 temp 0.54\ncompute spamT all spam/temp\n"
             "compute pflow all pressure thermo_temp\n"
             "thermo_style custom step temp ke press pxy c_pflow c_pflow[4]\n"
             "thermo_modify temp spamT norm no\nrun 10")
    temp, ke, press, pxy = (lmp.get_thermo(k) for k in ("temp", "ke", "press", "pxy"))
    assert temp == pytest.approx(lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 4), rel=1e-12)
    assert temp == pytest.approx(0.54, rel=0.1)     # the SPAM T, not the flow's 0.2
    assert ke == pytest.approx(lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0), rel=1e-12)
    assert ke > 1.0
    assert press == pytest.approx(lmp.extract_compute("pflow", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR), rel=1e-12)
    pflow = lmp.numpy.extract_compute("pflow", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    assert pxy == pytest.approx(pflow[3], rel=1e-10) and pxy != 0.0
    lmp.close()


# two particles farther apart than H: each feels only the thermostat
ISOLATED = two("eos vdw a 2.0 b 0.5 kB 1.0").replace("7.5 10.0", "2.0 10.0")


def thermostatted(fix_line, runs, before=""):
    lmp = new_lammps()
    commands(lmp, before + ISOLATED.replace("fix int all spam/rk4 temp 0.5", fix_line) + "run 0")
    for run in runs:
        lmp.command(run)
    temp = gather(lmp, "c_spam", 10)[:, 1]
    lmp.close()
    return temp


def relaxed(t, target, tdamp, t0):
    return target + (t0 - target) * np.exp(-t / tdamp)


def test_thermostat_ramps_the_target_over_the_run():
    """thermostat 0.5 0.9 2.0 over t = 5: dT/dt = (0.5 + r t - T)/tau with r = 0.08, solved
    exactly by T = 0.5 + r t - r tau (1 - exp(-t/tau)); the target at each RK4 stage's own
    time makes it 4th order (at the step's start it would be off by ~r dt)."""
    temp = thermostatted("fix int all spam/rk4 temp 0.5 thermostat 0.5 0.9 2.0", ["run 100"])
    r, tau, t = 0.4 / 5.0, 2.0, 5.0
    np.testing.assert_allclose(temp, 0.5 + r * t - r * tau * (1 - np.exp(-t / tau)), rtol=1e-8)


def test_thermostat_target_from_an_equal_style_variable_changes_between_runs():
    temp = thermostatted("fix int all spam/rk4 temp 0.5 thermostat v_Tt 2.0",
                         ["run 100", "variable Tt delete", "variable Tt equal 0.6", "run 100"],
                         before="variable Tt equal 0.8\n")
    first = relaxed(5.0, 0.8, 2.0, 0.5)
    np.testing.assert_allclose(temp, relaxed(5.0, 0.6, 2.0, first), rtol=1e-8)


def test_fix_modify_changes_and_switches_off_the_thermostat():
    temp = thermostatted("fix int all spam/rk4 temp 0.5 thermostat 0.8 2.0",
                         ["run 100", "fix_modify int thermostat 0.6 1.0", "run 100"])
    np.testing.assert_allclose(temp, relaxed(5.0, 0.6, 1.0, relaxed(5.0, 0.8, 2.0, 0.5)), rtol=1e-8)
    held = thermostatted("fix int all spam/rk4 temp 0.5 thermostat 0.8 2.0",
                         ["run 100", "fix_modify int thermostat off", "run 100"])
    np.testing.assert_allclose(held, relaxed(5.0, 0.8, 2.0, 0.5), rtol=1e-8)
