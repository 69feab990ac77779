"""Shared helpers for SPAM's pytest suite: where LAMMPS is, and how to run it.

Tests drive LAMMPS two ways: in-process through the `lammps` Python module (fast, gives numpy
arrays) and as the `lmp` binary under mpirun (for rank-count tests and error messages).
"""
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))    # spam_analysis, for the tests that use it
from spam_analysis.reproduce import lammpsrun  # noqa: E402  (runs lmp: binary, mpirun, environment)
from spam_analysis.lammpsio import read_log  # noqa: E402

BUILD = Path(os.environ.get("SPAM_BUILD", REPO / "build"))
LMP = Path(os.environ.get("SPAM_LMP", BUILD / "lmp"))

# the standard small test system: a 20 x 20 square lattice (spacing 1) in a 40 x 40 box;
# IDs sorted by position, so that they do not depend on the number of ranks
SYSTEM = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        {boundary}
comm_modify     vel yes
newton          {newton}
lattice         sq 1.0
region          box block 0 40 0 40 -0.5 0.5 units box
create_box      1 box
region          square block 10 29.9 10 29.9 -0.5 0.5 units box
create_atoms    1 region square
mass            * 1.0
reset_atoms     id sort yes
pair_style      spam/vdw h {h} H {H}{kernel}
pair_coeff      * * {coeff}
neighbor        1.0 bin
timestep        {dt}
"""

VDW = "eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0"

# the standard 3d test system: an 8 x 8 x 8 simple cubic lattice (spacing 1) in a box of 24;
# h = 2.5 gives 65 neighbours within h (and 523 within H = 2h)
SYSTEM3D = """
units           lj
dimension       3
atom_style      sph
atom_modify     map array
boundary        {boundary}
comm_modify     vel yes
newton          {newton}
lattice         sc 1.0
region          box block 0 24 0 24 0 24 units box
create_box      1 box
region          cube block 8 {top} 8 {top} 8 {top} units box
create_atoms    1 region cube
mass            * 1.0
reset_atoms     id sort yes
pair_style      spam/vdw h {h} H {H}{kernel}
pair_coeff      * * {coeff}
neighbor        0.8 bin
timestep        {dt}
"""


def kernel_keyword(kernel):
    """The pair_style words that choose `kernel` (none for the default, Lucy's)."""
    return f" kernel {kernel}" if kernel else ""


def system(boundary="p p p", newton="on", h=3.0, H=6.0, coeff=VDW, dt=0.05, kernel=None):
    return SYSTEM.format(boundary=boundary, newton=newton, h=h, H=H, coeff=coeff, dt=dt,
                         kernel=kernel_keyword(kernel))


def system3d(boundary="p p p", newton="on", h=2.5, H=5.0, coeff=VDW, dt=0.05, side=8,
             kernel=None):
    return SYSTEM3D.format(boundary=boundary, newton=newton, h=h, H=H, coeff=coeff, dt=dt,
                           top=8 + side - 0.1, kernel=kernel_keyword(kernel))


def new_lammps():
    from lammps import lammps
    return lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])


def commands(lmp, text):
    for line in text.strip().splitlines():
        lmp.command(line)


def gather(lmp, name, ncols):
    """Per-atom data of all atoms, ordered by atom ID."""
    return np.array(lmp.gather(name, 1, ncols)).reshape(-1, ncols)


def clean_env():
    """The environment without the variables Open MPI sets in this process once the lammps
    module has called MPI_Init; a child mpirun that sees them fails without a word."""
    return lammpsrun.clean_env()


def run_lmp(script, tmp_path, nprocs=1, args=(), check=True):
    """Run build/lmp on `script` (text) with nprocs MPI ranks; returns the CompletedProcess."""
    infile = tmp_path / "in.test"
    infile.write_text(script)
    proc = lammpsrun.run_lmp(infile, tmp_path, nprocs, ["-log", tmp_path / "log.lammps", *args],
                             capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"lmp failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def setup_lines(dim=2, m=1.0, h=5.0, H=10.0, dt=0.05, computes=("spam all spam/atom",
                "rad all spam/radial rmax 35 nbins 70", "shape all spam/shape rhomin 0.5"),
                fixes=("int all spam/rk4 temp 0.6",)):
    """The commands of a log that declare a run's set-up as the example scripts do (what
    spam_analysis.lammpsio.read_setup reads), for synthetic run folders."""
    lines = [f"dimension       {dim}", f"mass            * {m}", f"pair_style      spam/vdw h {h} H {H}",
             f"timestep        {dt}"]
    lines += [f"compute         {c}" for c in computes] + [f"fix             {x}" for x in fixes]
    return "\n".join(lines) + "\n"


def thermo_table(logtext):
    """All thermo blocks of a LAMMPS log as a list of (columns, 2d array)."""
    return [(block.columns, block.data) for block in read_log(logtext)]


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: minutes-long tests (part of the suite; "
                                       "deselect with -m 'not slow')")


@pytest.fixture(scope="module", autouse=True)
def _lammps_available(request):
    """Stops the session at the first module that runs LAMMPS when there is none; modules that
    set NEEDS_LAMMPS = False (the pure-Python analysis and theory tests) run without a build."""
    if not getattr(request.module, "NEEDS_LAMMPS", True):
        return
    if not LMP.exists():
        pytest.exit(f"{LMP} not found: run tools/setup.sh first", returncode=2)
    if shutil.which("mpirun") is None:
        pytest.exit("mpirun not found (Debian package openmpi-bin)", returncode=2)
