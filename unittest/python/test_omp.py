"""pair_style spam/vdw/omp (-sf omp) gives the serial style's results to round-off, on 1 and 2
threads, with newton on and off, alone and on 2 MPI ranks; global and per-atom energy and virial
included.

Threads sum into their own copies of the per-atom arrays, which are added up after each pass,
so 2 threads agree with the serial style to round-off (on 1 thread the sums are the same but
nothing is reduced)."""
import numpy as np
import pytest

from conftest import VDW, run_lmp, system, thermo_table
from helpers import DUMP, DYNAMICS, TOL, final_state

THERMO = """
compute         pea all pe/atom
compute         sa all stress/atom NULL virial
compute         sums all reduce sum c_pea c_sa[1] c_sa[2] c_sa[4]
thermo_style    custom step pe press pxy c_sums[1] c_sums[2] c_sums[3] c_sums[4]
thermo_modify   format float %.17g
thermo          10
"""


def evolve(tmp_path, nprocs=1, newton="on", threads=None, coeff=VDW):
    script = system(newton=newton, coeff=coeff) + DYNAMICS + THERMO + "run 40\n" + DUMP.format(name="final.dump")
    args = ["-sf", "omp", "-pk", "omp", str(threads)] if threads else []
    proc = run_lmp(script, tmp_path, nprocs=nprocs, args=args)
    assert ("spam/vdw/omp" in proc.stdout) == bool(threads)
    cols, rows = thermo_table((tmp_path / "log.lammps").read_text())[-1]
    return final_state(tmp_path / "final.dump"), rows


@pytest.fixture(scope="module", params=["on", "off"])
def serial(request, tmp_path_factory):
    return request.param, evolve(tmp_path_factory.mktemp("serial"), newton=request.param)


@pytest.mark.parametrize("nprocs,threads", [(1, 1), (1, 2), (2, 2)])
def test_omp_equals_serial(serial, tmp_path, nprocs, threads):
    newton, (state_ref, thermo_ref) = serial
    state, thermo = evolve(tmp_path, nprocs, newton, threads)
    np.testing.assert_allclose(state, state_ref, **TOL)
    assert np.abs(thermo_ref[:, 2]).min() > 1e-3    # the pressure is not trivially zero
    assert np.abs(thermo_ref[:, 5]).min() > 1e-3    # nor the per-atom virial
    np.testing.assert_allclose(thermo, thermo_ref, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("choices", ["work own caloric local", "conduction pairwise"])
def test_omp_equals_serial_with_the_other_pair_coeff_choices(tmp_path, choices):
    coeff = VDW + " " + choices
    (tmp_path / "serial").mkdir()
    (tmp_path / "omp").mkdir()
    state_ref, thermo_ref = evolve(tmp_path / "serial", coeff=coeff)
    state, thermo = evolve(tmp_path / "omp", threads=2, coeff=coeff)
    np.testing.assert_allclose(state, state_ref, **TOL)
    np.testing.assert_allclose(thermo, thermo_ref, rtol=1e-10, atol=1e-12)
