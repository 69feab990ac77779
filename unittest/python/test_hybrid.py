"""spam/vdw on a subset of types beside another pair style (pair_style hybrid/overlay): a fluid
(type 1) on a frozen wall (type 2) coupled by lj/cut, as in examples/wall.  The densities sum
over the fluid only; the total energy (kinetic + internal + lj) is conserved; the result does
not depend on the rank count, newton, or a restart in the middle."""
import numpy as np
import pytest

from conftest import VDW, commands, gather, new_lammps, run_lmp

MIXED = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        p s p
comm_modify     vel yes
newton          {newton}
lattice         sq 1.5625
region          box block 0 40 0 30 -0.5 0.5 units box
create_box      2 box
region          wall block 0 39.9 0 1.5 -0.5 0.5 units box
create_atoms    2 region wall
region          square block 14 23.9 2.4 12.3 -0.5 0.5 units box
create_atoms    1 region square
mass            * 1.0
reset_atoms     id sort yes
group           fluid type 1
group           wall type 2
velocity        fluid create 0.1 4928 dist gaussian loop geom
pair_style      hybrid/overlay spam/vdw h 3.0 H 6.0 lj/cut 2.0
pair_coeff      1 1 spam/vdw {coeff}
pair_coeff      1 2 lj/cut 1.0 0.8 2.0
pair_coeff      2 2 none
pair_modify     shift yes
neighbor        0.8 bin
fix             int fluid spam/rk4 temp 0.54
timestep        {dt}
"""


def mixed(newton="on", coeff=VDW, dt=0.05):
    return MIXED.format(newton=newton, coeff=coeff, dt=dt)


def test_densities_sum_over_the_fluid_only():
    """The fluid's rho_i and T_i beside the wall equal those of the fluid alone (wall deleted)."""
    def fluid_fields(script):
        lmp = new_lammps()
        commands(lmp, script + "compute spam all spam/atom rho temp\nrun 0")
        fields, x = gather(lmp, "c_spam", 2), gather(lmp, "x", 3)
        types = np.array(lmp.gather("type", 0, 1))
        lmp.close()
        order = np.lexsort((x[:, 1], x[:, 0]))     # by position: the IDs differ
        return fields[order], types[order]
    with_wall, types = fluid_fields(mixed())
    alone, _ = fluid_fields(mixed().replace("create_atoms    2 region wall\n", ""))
    assert (types == 2).sum() >= 100
    np.testing.assert_allclose(with_wall[types == 1], alone, rtol=1e-12)
    assert np.all(with_wall[types == 2] == 0.0)     # compute spam/atom: not fluid


def energy_drift(dt, time=10.0):
    lmp = new_lammps()
    commands(lmp, mixed(dt=dt) + "thermo_modify norm no\nrun 0")
    e0 = lmp.get_thermo("etotal")
    lmp.command(f"run {int(round(time / dt))}")
    e1 = lmp.get_thermo("etotal")
    ke = lmp.get_thermo("ke")
    lmp.close()
    return abs(e1 - e0) / abs(e0), ke


def test_total_energy_with_the_wall_is_conserved_to_rk4_order():
    """etotal = kinetic + sum m u + lj energy; the frozen wall is a static potential.  The
    fluid hits the wall: the lj repulsion (sigma = 0.8) needs dt = 0.025 for RK4's order to
    show (measured drifts 7e-3, 3.4e-4, 1.7e-5 at dt = 0.05, 0.025, 0.0125); without
    pair_modify shift the lj energy jumps at its cutoff and the drift is 1e-2 at any dt."""
    (coarse, ke), (fine, _) = energy_drift(0.025), energy_drift(0.0125)
    assert ke > 0.1 and coarse < 1e-3
    assert 3.5 < np.log2(coarse / fine) < 5.0


def final_dump(tmp_path, script, nprocs=1):
    run_lmp(script + "write_dump all custom final.dump id x y vx vy modify sort id format float %.17g\n",
            tmp_path, nprocs=nprocs)
    return np.loadtxt(tmp_path / "final.dump", skiprows=9)


@pytest.mark.parametrize("nprocs,newton", [(4, "on"), (1, "off"), (4, "off")])
def test_mixed_system_is_rank_and_newton_independent(tmp_path, nprocs, newton):
    (tmp_path / "ref").mkdir()
    want = final_dump(tmp_path / "ref", mixed() + "run 60\n")
    got = final_dump(tmp_path, mixed(newton=newton) + "run 60\n", nprocs)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_restart_in_the_middle_equals_one_run(tmp_path):
    """hybrid restores its sub-styles' settings (h, H and the fluid's parameters); the
    pair_coeff commands are given again, as for every hybrid pair style"""
    (tmp_path / "ref").mkdir()
    want = final_dump(tmp_path / "ref", mixed() + "run 60\n")
    run_lmp(mixed() + "run 30\nwrite_restart half.restart\n", tmp_path)
    coeffs = "\n".join(line for line in mixed().splitlines() if line.startswith("pair_coeff"))
    resumed = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.8 bin\n" + coeffs +
               "\ngroup fluid type 1\nfix int fluid spam/rk4 temp 0.54\nrun 30\n")
    got = final_dump(tmp_path, resumed)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_wall_stays_frozen_and_pe_holds_the_lj_energy():
    lmp = new_lammps()
    commands(lmp, mixed() + "thermo_modify norm no\nrun 0")
    wall = np.array(lmp.gather("type", 0, 1)) == 2
    x0 = gather(lmp, "x", 3)[wall]
    lmp.command("run 40")
    np.testing.assert_array_equal(gather(lmp, "x", 3)[wall], x0)
    internal = lmp.extract_fix("int", 0, 1, 1)
    assert lmp.get_thermo("pe") - internal < -1.0       # the lj attraction of the wall
    lmp.close()
