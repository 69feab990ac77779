"""examples/drop/in.drop against its reference logs log.*.drop.g++.1 and .g++.4.

Thermo is printed with 8 significant digits; a fresh run on the same rank count matches the log
to that precision (1 and 4 ranks also match each other to it, except L_z, which is round-off
noise of order 1e-12 around zero).  Tolerances: relative 1e-6 on the energies and temperature,
absolute 1e-8 on L_z.
"""
import shutil

import numpy as np
import pytest

from conftest import REPO, run_lmp, thermo_table
from helpers import column_index

EXAMPLE = REPO / "examples" / "drop"


def reference(nprocs):
    logs = sorted(EXAMPLE.glob(f"log.*.drop.g++.{nprocs}"))
    assert len(logs) == 1, logs
    return thermo_table(logs[0].read_text())[-1]


def fresh(tmp_path, nprocs, nsteps=None):
    shutil.copy(EXAMPLE / "in.drop", tmp_path)
    args = ("-var", "nsteps", str(nsteps)) if nsteps else ()
    proc = run_lmp((EXAMPLE / "in.drop").read_text(), tmp_path, nprocs=nprocs, args=args)
    return thermo_table((tmp_path / "log.lammps").read_text())[-1], proc


def compare(cols, got, want):
    assert cols[:3] == ["Step", "Time", "E_kin"]      # thermo_modify colname: the names say what
    want = want[: len(got)]
    np.testing.assert_array_equal(got[:, 0], want[:, 0])
    lz = column_index(cols, "L_z")
    others = [c for c in range(2, len(cols)) if c != lz]
    np.testing.assert_allclose(got[:, others], want[:, others], rtol=1e-6)
    np.testing.assert_allclose(got[:, lz], want[:, lz], atol=1e-8)


def test_reference_logs_conserve_energy_and_agree():
    (cols, one), (_, four) = reference(1), reference(4)
    e = one[:, column_index(cols, "E_tot")]
    assert np.abs(e - e[0]).max() < 1e-7 * abs(e[0])
    assert one.shape == four.shape
    compare(cols, four, one)


def test_drop_first_300_steps_serial(tmp_path):
    (cols, got), _ = fresh(tmp_path, 1, nsteps=300)
    assert len(got) == 4
    compare(cols, got, reference(1)[1])


def test_drop_full_run_four_ranks(tmp_path):
    (cols, got), _ = fresh(tmp_path, 4)
    compare(cols, got, reference(4)[1])
    assert (tmp_path / "drop.png").stat().st_size > 10000
    # the drop has condensed: little kinetic energy left, temperature near its start
    assert got[-1, column_index(cols, "E_kin")] < 0.2 * got[:, column_index(cols, "E_kin")].max()
    assert got[-1, column_index(cols, "T_spam")] == pytest.approx(0.6, abs=0.05)
