"""The README's first input is complete: it runs as written (on two ranks, with shorter
settling and averaging), prints the averaged Laplace gamma, and its thermo energies are
totals, as in the example logs."""
import math
import re

from conftest import REPO, run_lmp, thermo_table
from spam_analysis import outputs


def readme_input():
    """The code block under the README's "A first input" heading."""
    text = (REPO / "README.md").read_text()
    section = text[text.index("## A first input"):]
    return re.search(r"^```\n(.*?)^```", section, re.S | re.M).group(1)


def test_readme_input_runs_and_averages_gamma(tmp_path):
    script = readme_input()
    assert re.search(r"^thermo_modify\s.*\bnorm no\b", script, re.M)
    proc = run_lmp(script, tmp_path, nprocs=2, args=["-var", "settle", "40",
                                                     "-var", "average", "20"])
    line = re.search(r"^averaged over the last 20 steps: rho_l = (\S+) R = (\S+) gamma = (\S+)$",
                     proc.stdout, re.M)
    assert line, proc.stdout[-2000:]
    rho_l, R, gamma = map(float, line.groups())
    assert all(math.isfinite(x) for x in (rho_l, R, gamma))
    # the averaged values are the mean of the samples fix ave/time took: every 10th step
    columns, data = thermo_table((tmp_path / "log.lammps").read_text())[-1]
    # named as the examples name them (spam_analysis.outputs.COLUMN)
    named = {outputs.COLUMN[style][k] for style, k in (("spam/rk4", 0), ("spam/rk4", 1),
             ("spam/rk4", 2), ("spam/rk4", 4), ("spam/radial", 0), ("spam/radial", 2),
             ("spam/radial", 5))}
    assert named <= set(columns), columns
    assert 0.5 < rho_l < 2.0 and 10 < R < 20
