"""A regression guard on speed that does not time anything: the instructions one force
evaluation executes (valgrind's callgrind counts them, repeatably on a busy machine) must stay
within a wide margin of the budget measured when the passes were last optimised.

The budget is for the standard 400-particle square (h = 3, H = 6) on the Debian 12 toolchain.
History: 3.16 million instructions per evaluation on 12 Dec 2026 (at N = 2500, h = 5, the first,
full-neighbour-list version needed 2.4 times as many); 3.40 million on 15 Dec 2026, after the
passes were written for 2d and 3d; 2.91 million on 24 Dec 2026, when the long-range pass got its
AVX2 and AVX-512 paths.  Valgrind's virtual CPU has AVX2 but not AVX-512, so the count is that of
the AVX2 path wherever the CPU has AVX2; the SSE2 fallback (SPAM_SIMD=none, or a CPU without AVX2)
counts 3.36 million, within the margin.  The last optimisations before (branch-free sorting of the neighbours
by range) raised the count by 10 % and cut the time by 20 %: the budget guards against large
regressions, it does not measure speed.  Margin 1.5: a change that makes an evaluation half as
slow again fails (tools/mutate.py checks it with a wasted extra pass); compiler or library noise
does not."""
import re
import shutil
import subprocess

import pytest

from conftest import LMP, clean_env, system

BUDGET = 2.91e6    # instructions per force evaluation (the AVX2 path under valgrind)
MARGIN = 1.5
STEPS = 4          # RK4 steps: 4 evaluations each, plus the one of the setup


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind not installed (tools/setup.sh installs it)")
def test_instructions_per_force_evaluation_within_budget(tmp_path):
    script = system() + f"""
velocity        all create 0.3 4928 dist gaussian loop geom
fix             int all spam/rk4 temp 0.54
run             {STEPS}
"""
    (tmp_path / "in.guard").write_text(script)
    out = tmp_path / "callgrind.out"
    proc = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                           "--toggle-collect=LAMMPS_NS::PairSPAMVdw::compute(int, int)",
                           str(LMP), "-in", "in.guard", "-log", "none", "-screen", "none"],
                          cwd=tmp_path, capture_output=True, text=True, env=clean_env(), timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    collected = int(re.search(r"Collected : (\d+)", proc.stderr).group(1))
    per_evaluation = collected / (1 + 4 * STEPS)
    print(f"{per_evaluation:.3g} instructions per force evaluation (budget {BUDGET:.3g})")
    assert per_evaluation > 0.3 * BUDGET, "far below the budget: is the evaluation still complete?"
    assert per_evaluation < MARGIN * BUDGET
