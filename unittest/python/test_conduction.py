"""pair_coeff keyword conduction: the gradient form of the paper (the heat flux Q_i = -kappa
(grad T)_i, Eqs. 5, 9, 10) or the pairwise form (each pair exchanges 2 kappa m_i m_j F(r_ij)
(T_j - T_i)/(rho_i rho_j), F = -w'/r, Brookshaw's Laplacian).

The case that needs the pairwise form: a drop of 400 particles of mass 1/4 in its T = 0.7
vapour (examples/drops/in.drops with the Wendland C2 kernel).  With the gradient form, a vapour
particle 2.6 from the drop's edge is cooled by conduction and the viscous work it shares below
T = 0 at step 159 (t = 1.6, at any time step: doc/notes/slab.md); with the pairwise form its
temperature dips to 0.47 and recovers.  The exact decay rate of the pairwise form:
test_transport.py; its restart record: test_restart.py; the bad value: test_errors.py.
"""
import numpy as np
import pytest

from conftest import VDW, run_lmp, system
from helpers import DUMP, DYNAMICS, EXAMPLES, TOL, final_state

# at dt = 0.01, below both forms' time step estimates (0.0264 gradient, 0.0127 pairwise)
LIGHT_VAPOUR = {"T": 0.7, "N": 400, "M": 100, "L": 128, "rho0": 1.5508, "start": "disc", "rhog": 0.0367,
                "kernel": "wendland/c2", "dt": 0.01, "nprep": 320, "nrun": 20, "nave": 20, "ndump": 20}


def light_vapour_run(tmp_path, form):
    """in.drops with the light vapour for 340 steps; the stdout and the per-atom T of the dumps."""
    script = (EXAMPLES / "drops" / "in.drops").read_text()
    old = "caloric ${caloric} work ${work}\n"
    assert script.count(old) == 1
    script = script.replace(old, f"caloric ${{caloric}} work ${{work}} conduction {form}\n")
    args = [a for k, v in LIGHT_VAPOUR.items() for a in ("-var", k, str(v))]
    proc = run_lmp(script, tmp_path, args=args, check=False)
    temps = []
    dump = tmp_path / "drops.dump"
    if dump.exists():
        lines = dump.read_text().splitlines()
        starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
        for k in starts:
            n = int(lines[k - 5])
            temps.append(np.loadtxt(lines[k + 1:k + 1 + n])[:, 6])
    return proc, temps


def test_gradient_form_cools_a_light_vapour_particle_below_zero(tmp_path):
    """The failure the pairwise form cures, kept as a witness: if this stops failing, the
    notes on it are out of date."""
    proc, _ = light_vapour_run(tmp_path, "gradient")
    assert proc.returncode != 0
    assert "is unphysical at step 159: T = -" in proc.stdout, proc.stdout[-2000:]
    error = next(line for line in proc.stdout.splitlines() if line.startswith("ERROR"))
    assert ("if a smaller timestep fails at the same time, the equations drained the atom, and "
            "pair_coeff spam/vdw conduction pairwise (a light vapour particle beside a liquid) or "
            "work own (a cold dense interface) may keep T >= 0") in error, error


def test_pairwise_form_keeps_the_light_vapour_warm(tmp_path):
    proc, temps = light_vapour_run(tmp_path, "pairwise")
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert "WARNING: Fix spam/rk4: timestep" not in proc.stdout    # within the estimate throughout
    assert len(temps) == 18                       # steps 0, 20, ..., 340
    coldest = np.array([t.min() for t in temps])
    assert coldest[0] == pytest.approx(0.7, abs=1e-6)
    assert coldest.min() > 0.4                    # measured 0.471 at step 260
    assert coldest[-1] > coldest.min()            # and recovering


@pytest.fixture(scope="module")
def pairwise_reference(tmp_path_factory):
    path = tmp_path_factory.mktemp("pairwise")
    run_lmp(system(coeff=VDW + " conduction pairwise") + DYNAMICS + "run 40\n" + DUMP.format(name="final.dump"),
            path)
    return final_state(path / "final.dump")


def test_pairwise_form_changes_the_run(pairwise_reference, tmp_path):
    run_lmp(system() + DYNAMICS + "run 40\n" + DUMP.format(name="final.dump"), tmp_path)
    gradient = final_state(tmp_path / "final.dump")
    assert np.abs(pairwise_reference[:, -1] - gradient[:, -1]).max() > 1e3 * TOL["atol"]


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "on"), (2, "off")])
def test_pairwise_form_independent_of_ranks_and_newton(pairwise_reference, tmp_path, nprocs, newton):
    run_lmp(system(newton=newton, coeff=VDW + " conduction pairwise") + DYNAMICS + "run 40\n"
            + DUMP.format(name="final.dump"), tmp_path, nprocs=nprocs)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), pairwise_reference, **TOL)


def test_pairwise_form_conserves_energy(tmp_path):
    """The total energy of the square with random velocities over 200 steps at dt = 0.02:
    the heat of each pair is antisymmetric, so only the RK4 error is left."""
    script = (system(coeff=VDW + " conduction pairwise", dt=0.02) + DYNAMICS
              + "thermo_style custom step f_int[3]\nthermo_modify format float %.15g\nthermo 50\nrun 200\n")
    proc = run_lmp(script, tmp_path)
    rows = [line.split() for line in proc.stdout.splitlines() if line.split()[:1] and line.split()[0].isdigit()]
    energy = np.array([float(r[1]) for r in rows if len(r) == 2])
    assert len(energy) == 5
    assert np.abs(energy - energy[0]).max() < 1e-6 * abs(energy[0])
