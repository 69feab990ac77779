"""examples/python/drop.py: LAMMPS driven from Python through the `lammps` module, per-atom
rho and T of compute spam/atom as numpy arrays, a PNG; serially and on 2 MPI ranks."""
import json
import os
import subprocess
import sys

import pytest

from conftest import BUILD, REPO, clean_env

SCRIPT = REPO / "examples" / "python" / "drop.py"
ARGS = ["--N", "400", "--T", "0.6", "--steps", "600"]


def run(tmp_path, nprocs=1):
    env = clean_env()
    env["PYTHONPATH"] = os.pathsep.join([str(BUILD / "python"), env.get("PYTHONPATH", "")])
    png = tmp_path / f"drop{nprocs}.png"
    cmd = [sys.executable, str(SCRIPT), *ARGS, "--out", str(png)]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs), *cmd]
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    assert len(lines) == 1, proc.stdout      # rank 0 prints, once
    return json.loads(lines[0]), png


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    return run(tmp_path_factory.mktemp("pyex"))


def test_png_and_fields(serial):
    s, png = serial
    assert png.stat().st_size > 20000
    assert s["N"] == 400 and s["steps"] == 600
    # every particle physical; the thermostat holds T near 0.6 (its relaxation time is 5)
    assert s["T_min"] > 0 and 0.5 < s["T_mean"] < 0.7
    assert s["rho_max"] * 0.5 < 1.0          # rho b < 1: the excluded-area limit
    # the core is liquid: within 5 % of the vdW coexistence density (1.633 at T = 0.6);
    # the surface particles are less dense than the core
    assert s["rho_core"] == pytest.approx(1.633, rel=0.05)
    assert s["rho_min"] < 0.8 * s["rho_core"]


def test_two_ranks_agree(serial, tmp_path):
    one, _ = serial
    two, png = run(tmp_path, 2)
    assert png.exists()
    for k in ("T_mean", "rho_core", "T_core", "rho_min", "rho_max", "total_energy"):
        assert two[k] == pytest.approx(one[k], rel=1e-6), k
