"""Bad input stops with a LAMMPS error that names the command and the keyword; an unphysical
state stops with a message naming the atom and the step."""
import re

import pytest

from conftest import VDW, run_lmp, system, system3d

BASE = system()
FIX = "fix int all spam/rk4 temp 0.54\n"
# two types, half the square each, for the pair_coeff I J cases
TWO_TYPES = system().replace("create_box      1 box", "create_box      2 box").replace(
    "pair_coeff      * * " + VDW + "\n", "") + "set group all type/fraction 2 0.5 4817\n"


def slab3d(lz):
    """The 3d system with h = 2.5, its cube cut to a slab filling a box lz thick along z."""
    return system3d().replace("region          box block 0 24 0 24 0 24", f"region          box block 0 24 0 24 0 {lz}").replace(
        "region          cube block 8 15.9 8 15.9 8 15.9", f"region          cube block 8 15.9 8 15.9 0 {lz - 0.1}")
DENSE = VDW.replace("b 0.5", "b 1.5")    # rho b > 1 on the unit lattice
SET_UP = r"no step has been taken yet, so the cause is the starting "


def base_with(old, new):
    assert old in BASE
    return BASE.replace(old, new)


CASES = {
    "atom style without SPH fields": (base_with("atom_style      sph", "atom_style      atomic") + "run 0",
                                      r"requires atom attributes rho and esph \(atom_style sph\)"),
    "comm_modify vel no": (base_with("comm_modify     vel yes", "comm_modify     vel no") + "run 0",
                           r"requires ghost velocities: use comm_modify vel yes"),
    "units real": (base_with("units           lj", "units           real") + "run 0", r"requires units lj"),
    "h <= 0": (base_with("pair_style      spam/vdw h 3.0", "pair_style      spam/vdw h 0.0"),
               r"Pair style spam/vdw h must be > 0, got 0"),
    "H < h": (base_with("H 6.0", "H 2.0"), r"Pair style spam/vdw needs H >= h, got H = 2 < h = 3"),
    "h missing": (base_with("spam/vdw h 3.0 H 6.0", "spam/vdw H 6.0"), r"needs the keyword h"),
    "h value missing": (base_with("spam/vdw h 3.0 H 6.0", "spam/vdw H 6.0 h"),
                        r"Illegal pair_style spam/vdw h command: missing argument"),
    "pair_style keyword": (base_with("H 6.0", "H 6.0 cut 3"), r"Unknown pair_style spam/vdw keyword: cut"),
    "unknown kernel": (base_with("H 6.0", "H 6.0 kernel gauss"),
                       r"Unknown pair_style spam/vdw kernel gauss: use one of lucy, wendland/c2, wendland/c4"),
    "kernel twice": (base_with("H 6.0", "H 6.0 kernel lucy kernel wendland/c2"),
                     r"Pair style spam/vdw keyword kernel is given twice"),
    "kernel value missing": (base_with("H 6.0", "H 6.0 kernel"),
                             r"Illegal pair_style spam/vdw kernel command: missing argument"),
    "missing pair_coeff": (base_with("pair_coeff      * * eos vdw", "#") + "run 0",
                           r"All pair coeffs are not set"),
    "pair_coeff keyword": (base_with("kappa 5.0", "kappa 5.0 gamma 1"),
                           r"Unknown pair_coeff spam/vdw keyword: gamma"),
    "pair_coeff value missing": (base_with("kappa 5.0", "kappa"),
                                 r"Illegal pair_coeff spam/vdw kappa command: missing argument"),
    "unknown eos": (base_with("eos vdw", "eos ideal"), r"Unknown pair_coeff spam/vdw eos ideal"),
    "unknown caloric": (base_with("kappa 5.0", "kappa 5.0 caloric lokal"),
                        r"Unknown pair_coeff spam/vdw caloric lokal: use pair or local"),
    "unknown work": (base_with("kappa 5.0", "kappa 5.0 work half"),
                     r"Unknown pair_coeff spam/vdw work half: use symmetric or own"),
    "unknown conduction": (base_with("kappa 5.0", "kappa 5.0 conduction implicit"),
                           r"Unknown pair_coeff spam/vdw conduction implicit: use gradient or pairwise"),
    "eos missing": (base_with("eos vdw ", ""), r"needs the keyword eos"),
    "vdw without b": (base_with(" b 0.5", ""), r"eos vdw needs a and b"),
    "quadratic without A": (base_with("eos vdw a 2.0 b 0.5", "eos quadratic"), r"eos quadratic needs A"),
    "quadratic with a": (base_with("eos vdw a 2.0 b 0.5", "eos quadratic A 1.0 a 2.0"),
                         r"keywords a and b belong to eos vdw"),
    "negative viscosity": (base_with("eta 1.0", "eta -1.0"), r"Pair_coeff spam/vdw eta must be >= 0, got -1"),
    "pair_coeff types beyond ntypes": (base_with("pair_coeff      * *", "pair_coeff      1 2"),
                                       r"Numeric index 2 is out of bounds \(1-1\)"),
    "fluid types not all spam/vdw": (TWO_TYPES + "pair_coeff 1 1 " + VDW + "\npair_coeff 2 2 " + VDW + "\nrun 0",
                                     r"acts on types 1 and 2, which make one fluid: pair_coeff 1 2 spam/vdw is missing"),
    "fluid types with other parameters": (TWO_TYPES + "pair_coeff 1 1 " + VDW + "\npair_coeff 2 2 "
                                          + VDW.replace("eta 1.0", "eta 2.0"),
                                          r"Pair_coeff spam/vdw 2 2: the parameters differ from those of an earlier"),
    "other type without pair_coeff": (TWO_TYPES + "pair_coeff 1 1 " + VDW + "\nrun 0", r"All pair coeffs are not set"),
    "fix keyword": (BASE + "fix int all spam/rk4 tmp 0.5\n", r"Unknown fix spam/rk4 keyword: tmp"),
    "fix temp value missing": (BASE + "fix int all spam/rk4 temp\n",
                               r"Illegal fix spam/rk4 temp command: missing argument"),
    "fix thermostat value missing": (BASE + "fix int all spam/rk4 thermostat 0.5\n",
                                     r"Fix spam/rk4 thermostat needs Tstart \[Tstop\] Tdamp \(2 or 3 values\), got 1"),
    "fix thermostat too many values": (BASE + "fix int all spam/rk4 thermostat 0.5 0.6 0.7 5.0\n",
                                       r"thermostat needs Tstart \[Tstop\] Tdamp \(2 or 3 values\), got 4"),
    "fix thermostat Tdamp": (BASE + "fix int all spam/rk4 thermostat 0.5 0\n",
                             r"thermostat Tdamp must be > 0, got 0"),
    "fix thermostat negative T": (BASE + "fix int all spam/rk4 thermostat 0.5 -0.1 5.0\n",
                                  r"Fix spam/rk4 thermostat temperature must be >= 0, got -0.1"),
    "fix thermostat unknown variable": (BASE + FIX.replace("\n", " thermostat v_Tt 5.0\n") + "run 0",
                                        r"Fix spam/rk4 thermostat: variable Tt does not exist"),
    "fix thermostat atom variable": (BASE + "variable Tt atom 0.5\n" + FIX.replace("\n", " thermostat v_Tt 5.0\n") + "run 0",
                                     r"Fix spam/rk4 thermostat: variable Tt is not equal-style"),
    "fix thermostat negative variable": (BASE + "variable Tt equal -0.5\n" + FIX.replace("\n", " thermostat v_Tt 5.0\n")
                                         + "run 0", r"variable target temperature -0.5 at step 0 must be >= 0"),
    "fix_modify thermostat": (BASE + FIX + "fix_modify int thermostat 0.5\n",
                              r"Fix_modify spam/rk4 thermostat needs Tstart \[Tstop\] Tdamp \(2 or 3 values\), got 1"),
    "fix_modify keyword": (BASE + FIX + "fix_modify int thermo 0.5\n",
                           r"Fix int spam/rk4 does not support fix_modify thermo command"),
    "second integrator": (BASE + FIX + "fix nve all nve\nrun 1",
                          r"cannot be combined with time integrator fix nve \(style nve\)"),
    "fix nve on fluid atoms": (BASE + "spam_temp all 0.54\nfix move all nve\nrun 1",
                               r"fix move \(style nve\) integrates fluid atoms without their internal energy"),
    "fluid atoms without energy": (BASE + "run 0", r"atom 1 has no internal energy \(esph = 0\)"),
    "fluid atoms partly without energy": (BASE + "group rest id > 17\nspam_temp rest 0.5\nrun 0",
                                          r"atom 1 has no internal energy"),
    "spam_temp arguments": (BASE + "spam_temp all\n", r"Illegal spam_temp command: use spam_temp group-ID T"),
    "spam_temp group": (BASE + "spam_temp drop 0.5\n", r"Spam_temp: could not find group ID drop"),
    "spam_temp T": (BASE + "spam_temp all -1\n", r"Spam_temp: T must be >= 0, got -1"),
    "spam_temp without spam pair": ("units lj\natom_style sph\nregion b block 0 5 0 5 0 5\ncreate_box 1 b\n"
                                    "pair_style zero 1.0\npair_coeff * *\nspam_temp all 0.5\n",
                                    r"Spam_temp requires pair_style spam/vdw"),
    "compute spam/temp arguments": (BASE + "compute t all spam/temp 0.5\n",
                                    r"Illegal compute spam/temp command: no arguments after the group"),
    "fix not possible in stages": (BASE + FIX + "fix lang all langevin 0.5 0.5 1.0 48279\nrun 1",
                                   r"cannot apply fix lang \(style langevin\) in its RK4 stages"),
    "neighbor every": (BASE + FIX + "neigh_modify every 2\nrun 1",
                       r"requires neigh_modify every 1 delay 0 check yes"),
    "rk4 without spam pair": (base_with("pair_style      spam/vdw h 3.0 H 6.0", "pair_style zero 6.0")
                              .replace("pair_coeff      * * " + "eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0", "pair_coeff * *")
                              + FIX + "run 1", r"Fix spam/rk4 requires pair_style spam/vdw"),
    "compute field": (BASE + "compute s all spam/atom rho density\n",
                      r"Unknown compute spam/atom field: density \(use rho, temp, press, u, gradv or gradT\)"),
    "negative temperature": (BASE + "spam_temp all 0.54\nset atom 17 sph/e -100.0\nrun 0",
                             r"atom 17 is unphysical at step 0: T = -\d.*" + SET_UP + r"state, not the timestep: "
                             r"the atom's internal energy .* is below that of T = 0 at its density"),
    "rho b >= 1": (base_with("b 0.5", "b 1.5") + FIX + "run 0",
                   r"unphysical at step 0: .*rho\*b = 1\.\d+ \(needs T >= 0 and rho\*b < 1\); " + SET_UP
                   + r"density, not the timestep: the particles start too close for b = 1.5 \(pair_coeff\); "
                   r"start from a lower density, e.g. a larger lattice spacing"),
    "rho b >= 1 at the start of a later run": (BASE + FIX + "run 5\npair_coeff * * " + DENSE + "\nrun 0",
                                               r"unphysical at step 5: .*rho\*b = 1\.\d+ .*" + SET_UP + "density"),
    "3d box thinner than h": (slab3d(2) + FIX + "run 0",
                              r"Pair style spam/vdw needs periodic box lengths >= h = 2.5, got 2 along z: in a "
                              r"shorter period each particle lies inside its own kernel through its periodic "
                              r"images; for a 2d fluid use dimension 2"),
    "2d box shorter than h": (system(h=41.0, H=41.0) + FIX + "run 0",
                              r"Pair style spam/vdw needs periodic box lengths >= h = 41, got 40 along x: .*"
                              r"through its periodic images \("),
    "minimize": (BASE + FIX + "minimize 1e-6 1e-8 100 1000",
                 r"Pair style spam/vdw does not support minimize"),
}


@pytest.mark.parametrize("name", CASES)
def test_bad_input_gives_clear_error(tmp_path, name):
    script, message = CASES[name]
    proc = run_lmp(script + "\n", tmp_path, check=False)
    assert proc.returncode != 0
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    assert errors, proc.stdout[-2000:]
    assert re.search(message, errors[0]), errors[0]


def test_unphysical_state_during_a_run_names_atom_and_step(tmp_path):
    # a cold square (T = 0.02) released with an outward velocity field: cohesion turns the
    # particles back and the rebound compresses the corners beyond rho b = 1 at step ~45
    script = BASE + """
fix int all spam/rk4 temp 0.02
variable vx atom 0.04*(x-20)
variable vy atom 0.04*(y-20)
velocity all set v_vx v_vy 0
run 400
"""
    proc = run_lmp(script, tmp_path, check=False)
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    assert proc.returncode != 0 and errors, proc.stdout[-2000:]
    assert re.search(r"Pair spam/vdw: atom \d+ is unphysical at step [1-9]\d*: .*rho\*b = 1.*; a likely cause is a "
                     r"timestep \(now 0.05\) above the stability limit", errors[0]), errors[0]
    assert "conduction pairwise" not in errors[0]    # a density, not a temperature, went wrong


REMEDIES = {"conduction pairwise": "conduction pairwise (a light vapour particle beside a liquid)",
            "work own": "work own (a cold dense interface)"}


@pytest.mark.parametrize("given", ["", "conduction pairwise", "work own"])
def test_negative_temperature_during_a_run_names_the_remedies_not_given(tmp_path, given):
    """A square at T = 0.001 given random velocities: the expansion takes an atom below T = 0
    at step 1; the message names the keywords that keep T >= 0 where the equations drain a
    particle, those the pair_coeff does not give already."""
    script = BASE.replace("kappa 5.0\n", f"kappa 5.0 {given}\n") + """
fix int all spam/rk4 temp 0.001
velocity all create 0.5 4928 dist gaussian loop geom
run 50
"""
    proc = run_lmp(script, tmp_path, check=False)
    error = next((line for line in proc.stdout.splitlines() if line.startswith("ERROR")), "")
    assert re.search(r"is unphysical at step [1-9]\d*: T = -", error), proc.stdout[-2000:]
    named = [text for keyword, text in REMEDIES.items() if keyword != given]
    assert ("the equations drained the atom, and pair_coeff spam/vdw " + " or ".join(named)
            + " may keep T >= 0") in error, error


def test_error_on_four_ranks_names_the_same_atom(tmp_path):
    proc = run_lmp(BASE + "spam_temp all 0.54\nset atom 17 sph/e -100.0\nrun 0\n", tmp_path, nprocs=4, check=False)
    assert proc.returncode != 0
    assert re.search(r"atom 17 is unphysical at step 0", proc.stdout)


def test_compute_spam_atom_before_any_run_is_an_error_not_a_crash():
    # the library interface can invoke a compute before init(): it must look up the pair itself
    from conftest import commands, new_lammps
    lmp = new_lammps()
    commands(lmp, BASE + "compute spam all spam/atom\n")
    with pytest.raises(Exception, match=r"Compute spam/atom needs a force evaluation"):
        lmp.numpy.extract_compute("spam", 1, 2)


def test_periodic_length_between_h_and_2h_and_a_thin_free_axis_run(tmp_path):
    # between h and 2h a kernel sees some neighbours through two images: a narrow slab, valid;
    # a free axis has no images and may be as thin as the atoms need
    run_lmp(slab3d(4) + FIX + "run 0\n", tmp_path)
    run_lmp(slab3d(2).replace("boundary        p p p", "boundary        p p f") + FIX + "run 0\n", tmp_path)
