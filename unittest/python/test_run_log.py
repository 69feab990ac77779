"""What pair_style spam/vdw prints at the start of each run: the kernel and every coefficient of
the fluid, defaults included, naming each transport coefficient that is 0 (a keyword left out of
pair_coeff), once per run and on rank 0 only."""
from conftest import VDW, run_lmp, system

KERNEL_LINE = "Pair spam/vdw: kernel lucy, h = 3, H = 6, self-density w(0) h^2 = 1.592\n"
FLUID_LINE = "Pair spam/vdw: fluid of type 1: eos vdw a = 2, b = 0.5, s = 0, kB = 1, caloric pair, work symmetric\n"


def log_of(tmp_path, coeff, extra="", nprocs=1):
    script = system(coeff=coeff) + "spam_temp all 0.54\nfix int all spam/rk4\n" + extra + "run 0\nrun 3\n"
    run_lmp(script, tmp_path, nprocs=nprocs)
    return (tmp_path / "log.lammps").read_text()


def test_every_coefficient_once_per_run(tmp_path):
    log = log_of(tmp_path, VDW)
    transport = "Pair spam/vdw: eta = 1, eta_v = 0.1, kappa = 5\n"
    # two runs, two blocks; spam_temp, which sets the state up as a run would, prints none
    assert log.count(KERNEL_LINE + FLUID_LINE + transport + "Pair spam/vdw: vector instructions ") == 2, log[:3000]
    assert log.count("Pair spam/vdw: ") == 8
    assert "(no " not in log


def test_a_transport_coefficient_left_out_is_named_zero(tmp_path):
    log = log_of(tmp_path, "eos vdw a 2.0 b 0.5 eta_v 0.1", nprocs=2)
    assert log.count(FLUID_LINE + "Pair spam/vdw: eta = 0 (no shear viscosity), eta_v = 0.1, kappa = 0 "
                     "(no heat conduction); a keyword left out of pair_coeff is 0\n") == 2, log[:3000]
    assert log.count(KERNEL_LINE) == 2    # rank 0 only


def test_quadratic_fluid_of_all_types(tmp_path):
    coeff = "eos quadratic A 1.0 s 0.25 kB 2.0 caloric local work own"
    log = log_of(tmp_path, coeff)
    assert ("Pair spam/vdw: fluid of type 1: eos quadratic A = 1, s = 0.25, kB = 2, caloric local, work own\n"
            "Pair spam/vdw: eta = 0 (no shear viscosity), eta_v = 0 (no bulk viscosity), kappa = 0 (no heat "
            "conduction); a keyword left out of pair_coeff is 0\n") in log
    two = system(coeff=VDW).replace("create_box      1 box", "create_box      2 box")
    run_lmp(two + "set group all type/fraction 2 0.5 4817\nspam_temp all 0.54\nfix int all spam/rk4\nrun 0\n",
            tmp_path)
    assert "Pair spam/vdw: fluid of all types: eos vdw a = 2" in (tmp_path / "log.lammps").read_text()
