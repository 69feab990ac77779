"""Results do not depend on the MPI rank count, on newton on/off, or on a restart mid-run.

Each run evolves the standard 400-particle square at T = 0.54 with random velocities for 40
RK4 steps (with neighbor list rebuilds) and dumps x, v, esph sorted by atom ID.  Different rank
counts sum neighbours in a different order, so they agree to round-off, not bit for bit.
"""
import numpy as np
import pytest

from conftest import VDW, run_lmp, system
from helpers import DUMP, DYNAMICS, TOL, final_state


def evolve(tmp_path, nprocs=1, newton="on", boundary="p p p", coeff=VDW):
    script = system(boundary=boundary, newton=newton, coeff=coeff) + DYNAMICS + "run 40\n" + DUMP.format(name="final.dump")
    run_lmp(script, tmp_path, nprocs=nprocs)
    return final_state(tmp_path / "final.dump")


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return evolve(tmp_path_factory.mktemp("serial"))


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "on"), (2, "off"), (4, "on"), (4, "off")])
def test_independent_of_ranks_and_newton(reference, tmp_path, nprocs, newton):
    state = evolve(tmp_path, nprocs, newton)
    assert np.array_equal(state[:, 0], reference[:, 0])
    np.testing.assert_allclose(state, reference, **TOL)


@pytest.fixture(scope="module")
def reference_own(tmp_path_factory):
    return evolve(tmp_path_factory.mktemp("serial_own"), coeff=VDW + " work own")


@pytest.mark.parametrize("nprocs,newton", [(1, "off"), (2, "on"), (2, "off")])
def test_work_own_independent_of_ranks_and_newton(reference, reference_own, tmp_path, nprocs, newton):
    state = evolve(tmp_path, nprocs, newton, coeff=VDW + " work own")
    np.testing.assert_allclose(state, reference_own, **TOL)
    assert np.abs(reference_own[:, 1:] - reference[:, 1:]).max() > 1e3 * TOL["atol"]   # own acts


def test_the_run_really_moves(reference, tmp_path):
    start = system() + DYNAMICS + "run 0\n" + DUMP.format(name="start.dump")
    run_lmp(start, tmp_path)
    moved = np.abs(final_state(tmp_path / "start.dump")[:, 1:5] - reference[:, 1:5]).max()
    assert moved > 1e3 * TOL["atol"]


def test_free_boundaries_on_four_ranks(tmp_path):
    (tmp_path / "1").mkdir()
    (tmp_path / "4").mkdir()
    serial = evolve(tmp_path / "1", 1, boundary="s s p")
    four = evolve(tmp_path / "4", 4, boundary="s s p")
    np.testing.assert_allclose(four, serial, **TOL)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_restart_mid_run_equals_uninterrupted_run(reference, tmp_path, nprocs):
    first = system() + DYNAMICS + "run 20\nwrite_restart half.restart\n"
    run_lmp(first, tmp_path, nprocs=nprocs)
    # pair style and the temp-applied state come from the restart file: temp must not act again
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 1.0 bin\n"
              "fix int all spam/rk4 temp 0.54\ncompute e all property/atom esph\nrun 20\n" + DUMP.format(name="final.dump"))
    run_lmp(second, tmp_path, nprocs=nprocs)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), reference, **TOL)


def test_restart_keeps_the_caloric_and_work_choices(reference, tmp_path):
    coeff = VDW + " caloric local work own"
    (tmp_path / "whole").mkdir()
    whole = evolve(tmp_path / "whole", coeff=coeff)
    assert np.abs(whole[:, 1:] - reference[:, 1:]).max() > 1e3 * TOL["atol"]   # they matter
    run_lmp(system(coeff=coeff) + DYNAMICS + "run 20\nwrite_restart half.restart\n", tmp_path)
    second = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 1.0 bin\n"
              "fix int all spam/rk4\ncompute e all property/atom esph\nrun 20\n" + DUMP.format(name="final.dump"))
    run_lmp(second, tmp_path)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), whole, **TOL)
