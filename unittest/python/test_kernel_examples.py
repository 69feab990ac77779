"""Every example runs with -var kernel wendland/c2 and wendland/c4 and otherwise the same
commands: the first stage shortened as in test_paper_examples.py (the 3d drops with fewer
particles), no ERROR, no time step warning, the kernel echoed in the log, and the run moved."""
import shutil

import numpy as np
import pytest

from conftest import REPO, run_lmp, thermo_table
from helpers import SHORT

EXAMPLES = REPO / "examples"
SMOKE = dict(SHORT,
             drop=dict(nsteps=100),
             rotation3d=dict(SHORT["rotation3d"], nprep=100),
             slab=dict(Lx=10, nprep=200, nrun=100, nblock=50, nprofile=100),
             drop3d=dict(SHORT["drop3d"], n=10, L=40, nprep=100),
             oscillation3d=dict(SHORT["oscillation3d"], n=10, nprep=100),
             wetting3d=dict(SHORT["wetting3d"], n=8, Lwall=40, nprep=100))


@pytest.mark.parametrize("kernel", ["wendland/c2", "wendland/c4"])
@pytest.mark.parametrize("name", sorted(SMOKE))
def test_example_runs_with_the_kernel(tmp_path, name, kernel):
    shutil.copy(EXAMPLES / name / f"in.{name}", tmp_path)
    variables = dict(SMOKE[name], kernel=kernel)
    args = [a for k, x in variables.items() for a in ("-var", k, str(x))]
    proc = run_lmp((EXAMPLES / name / f"in.{name}").read_text(), tmp_path, args=args, check=False)
    log = (tmp_path / "log.lammps").read_text()
    assert proc.returncode == 0 and "ERROR" not in log, log[-2000:]
    assert f"Pair spam/vdw: kernel {kernel}, h = " in log
    assert "exceeds the stable estimate" not in log
    blocks = [data for _, data in thermo_table(log)]
    assert all(np.all(np.isfinite(data)) for data in blocks)
    assert max(data[:, 0].max() for data in blocks) > 0
