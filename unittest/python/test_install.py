"""python/ as a package: installed with Debian's pip and setuptools (offline) into a fresh virtual
environment, outside the checkout, it gives the library and the command spam-reproduce, which
finds the example scripts in its package data."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import REPO

PYTHON = "/usr/bin/python3"


def test_a_fresh_virtual_environment_installs_the_package_and_plans_quick_mode(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(REPO / "python", src, symlinks=False,      # the examples link as files
                    ignore=shutil.ignore_patterns("__pycache__", "build", "*.egg-info"))
    venv = tmp_path / "venv"
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "SPAM_EXAMPLES", "SPAM_BUILD", "SPAM_LMP", "PIP_INDEX_URL")}
    env["PIP_NO_INDEX"] = "1"      # offline
    run = lambda *cmd: subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True,  # noqa: E731
                                      text=True, timeout=600)
    made = run(PYTHON, "-m", "venv", "--system-site-packages", str(venv))
    assert made.returncode == 0, made.stderr
    pip = run(str(venv / "bin" / "pip"), "install", "--no-deps", "--no-build-isolation", str(src))
    assert pip.returncode == 0, pip.stdout + pip.stderr
    shutil.rmtree(src)          # nothing of the copy is used from here on
    where = run(str(venv / "bin" / "python"), "-c", "import spam_analysis as sa, spam_analysis.theory, "
                "spam_analysis.slab; from spam_analysis.reproduce import scripts; "
                "print(sa.__file__); print(scripts.examples_dir()); print(sa.coexistence(0.54).rho_liquid)")
    assert where.returncode == 0, where.stderr
    module, examples, rho = where.stdout.split()
    assert Path(module).is_relative_to(venv) and Path(examples).is_relative_to(venv)
    assert (Path(examples) / "drops" / "in.drops").is_file() and not (Path(examples) / "diagnostics").exists()
    assert abs(float(rho) - 1.679) < 1e-3
    out = tmp_path / "plan"
    plan = run(str(venv / "bin" / "spam-reproduce"), "quick", "--plan", "--out", str(out))
    assert plan.returncode == 0, plan.stdout + plan.stderr
    data = json.loads((out / "jobs.json").read_text())
    assert Path(data["examples"]).is_relative_to(venv)
    ours = subprocess.run([sys.executable, "-c", "from spam_analysis.reproduce import jobs; "
                           "print(' '.join(j.tag for j in jobs.selected('quick')))"],
                          env=dict(os.environ, PYTHONPATH=str(REPO / "python")), capture_output=True,
                          text=True, check=True).stdout.split()
    assert [j["tag"] for j in data["jobs"]] == ours and len(ours) >= 15
    # an explicit examples folder that is not there: refused with its name
    bad = run(str(venv / "bin" / "spam-reproduce"), "quick", "--plan", "--out", str(out),
              "--examples", str(tmp_path / "nowhere"))
    assert bad.returncode != 0 and "nowhere" in bad.stderr
