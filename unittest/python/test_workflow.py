"""The cluster path: workflow/Snakefile runs the jobs of OUT/jobs.json, the job description
that the local runner reads too.  Here, as far as this machine allows: Snakemake's dry runs
(local and with its Slurm executor) list every job, a local Snakemake run of two tiny jobs gives
the results.json of the local runner, the local runner then reuses Snakemake's runs (the same
fingerprints), and a changed job description makes Snakemake run the jobs again.  Skipped
without snakemake (Debian package snakemake)."""
import json
import shutil
import subprocess
import sys

import pytest

from conftest import REPO
from spam_analysis.reproduce import lammpsrun

pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake is not installed")
SNAKEFILE = REPO / "workflow" / "Snakefile"
ONLY = ("--only", "oscillation,rotation")


def reproduce(out, *args):
    proc = subprocess.run([sys.executable, "-m", "spam_analysis.reproduce", *args, "--out", str(out)],
                          env=lammpsrun.lmprun_env(), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


def snakemake(out, *args):
    proc = subprocess.run(["snakemake", "-s", str(SNAKEFILE), "-d", str(out), *args], env=lammpsrun.lmprun_env(),
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def test_snakemake_runs_the_jobs_of_the_local_runner(tmp_path):
    flow, local = tmp_path / "snakemake", tmp_path / "local"
    reproduce(flow, "tiny", *ONLY, "--plan")
    plan = json.loads((flow / "jobs.json").read_text())
    tags = [j["tag"] for j in plan["jobs"]]
    assert tags == ["oscillation", "rotation_N100_h15"]
    for args in ([], ["--slurm", "--jobs", "10", "--default-resources", "slurm_account=a", "slurm_partition=p"]):
        dry = snakemake(flow, "-n", *args)
        assert all(f"tag={tag}" in dry for tag in tags) and "rule report" in dry, dry[-3000:]

    snakemake(flow, "--cores", "2")
    assert all(list((flow / "runs" / tag).glob("done-*")) for tag in tags)
    assert "Nothing to be done" in snakemake(flow, "-n")
    reproduce(local, "tiny", *ONLY)
    assert json.loads((flow / "results.json").read_text()) == json.loads((local / "results.json").read_text())

    again = reproduce(flow, "tiny", *ONLY)              # the local runner on Snakemake's runs
    assert "reused: oscillation, rotation_N100_h15" in again, again[-2000:]

    reproduce(flow, "tiny", *ONLY, "--checkpoint-steps", "200", "--plan")   # another description
    dry = snakemake(flow, "-n")
    assert all(f"tag={tag}" in dry for tag in tags), dry[-3000:]
