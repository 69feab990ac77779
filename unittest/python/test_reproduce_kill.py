"""Killed and started again, a reproduction gives the same results as one run without a break.

- Each job of the tiny mode (the five example scripts with 100 particles and a few hundred
  steps, checkpoints every 100 steps) is killed at a checkpoint (what it wrote since the one
  before is lost), resumed, killed again in another stage (the squeeze also in the middle of
  its squeeze, after the piston positions were computed, and before its release), and
  finished: its thermo output, dumps and fix ave/time files equal those of an uninterrupted
  run, bit for bit.
- The driver, `reproduce tiny --jobs 2`, is killed twice with its whole process group (as a
  Ctrl-C or a power cut would), once at a checkpoint of one of its jobs and once at a random
  moment, and started a third
  time: its results.json equals that of an uninterrupted `--jobs 1` run; it says which runs it
  reused and which it resumed.
"""
import json
import os
import random
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from spam_analysis.reproduce import jobs, lammpsrun
from spam_analysis.lammpsio import read_log

KILLS = (2, 2, 11)    # each attempt is killed at its n-th checkpoint (11: the squeeze's release)


def lmprun(job, folder, kill_after=None):
    env = lammpsrun.lmprun_env()
    if kill_after:
        env["SPAM_KILL_AT_CHECKPOINT"] = str(kill_after)
    folder.mkdir(exist_ok=True)
    with open(folder / "screen.txt", "a") as screen:
        return subprocess.run(lammpsrun.lmprun_command(job.script, job.vars, 1, 100), cwd=folder, env=env,
                              stdout=screen, stderr=subprocess.STDOUT, start_new_session=True,
                              timeout=300).returncode


def assert_same_outputs(a, b):
    """The same files with the same contents; the logs with the same thermo output."""
    names = {p.name for p in a.iterdir()} - {"screen.txt", ".lmprun.lock"}
    assert names == {p.name for p in b.iterdir()} - {"screen.txt", ".lmprun.lock"}
    for name in names - {"log.lammps"}:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    blocks = [read_log(folder / "log.lammps") for folder in (a, b)]
    assert [x.columns for x in blocks[0]] == [x.columns for x in blocks[1]]
    for x, y in zip(*blocks):
        np.testing.assert_array_equal(x.data, y.data)


# in.oscillation3d, whose `if`s set the boundary and the box; in a periodic box with vapour they
# also seed the vapour (create_atoms) and stretch the drop alone (set).  Replayed as `if`s they
# stopped the resumed run (a boundary after the box), or would have seeded the vapour again.
OSC3D = dict(n=6, m=3.0, spacing=1.259921, dt=0.075, nprep=200, nrelax=100, nave=100, nosc=200)
OSC3D_JOBS = [jobs.Job("oscillation3d_free", "oscillation3d", OSC3D),
              jobs.Job("oscillation3d_vapour", "oscillation3d", dict(OSC3D, L=20, rhog=0.07))]


@pytest.mark.parametrize("job", jobs.jobs("tiny") + OSC3D_JOBS, ids=lambda j: j.tag)
def test_a_job_resumed_twice_equals_one_run_through(job, tmp_path):
    assert lmprun(job, tmp_path / "whole") == 0
    codes = []
    for n in KILLS:
        codes.append(lmprun(job, tmp_path / "killed", n))
        if codes[-1] == 0:
            break
    else:
        codes.append(lmprun(job, tmp_path / "killed"))
    assert codes[:2] == [-signal.SIGKILL] * 2 and codes[-1] == 0, codes
    screen = (tmp_path / "killed" / "screen.txt").read_text()
    assert screen.count("lmprun: resumed from the checkpoint at step") == len(codes) - 1
    assert_same_outputs(tmp_path / "whole", tmp_path / "killed")


def test_no_checkpoint_while_fix_ave_time_averages(tmp_path):
    """The tiny drop averages over its last 300 steps (fix ave/time from step 710 to 1000):
    checkpoints every 200 steps (100 rounded up to the thermo interval) and before its second
    run, none in that window."""
    job = jobs.jobs("tiny")[0]
    assert lmprun(job, tmp_path) == 0
    screen = (tmp_path / "screen.txt").read_text()
    steps = [int(line.split()[-1]) for line in screen.splitlines() if line.startswith("lmprun: checkpoint at step")]
    assert steps == [200, 300, 400, 600]


def reproduce(out, *args, env=None):
    """`reproduce tiny` in its own process group, with its output in out.txt."""
    stdout = open(f"{out}.txt", "a")
    return subprocess.Popen([sys.executable, "-m", "spam_analysis.reproduce", "tiny", "--out", str(out), *args],
                            env=env or lammpsrun.lmprun_env(), stdout=stdout, stderr=subprocess.STDOUT,
                            start_new_session=True)


def kill_after_a_new_checkpoint(proc, runs, delay):
    """SIGKILL to proc's process group delay seconds after a job of it wrote a checkpoint."""
    start = time.time()
    while not any(p.stat().st_mtime > start for p in runs.glob("*/checkpoint.json")):
        assert proc.poll() is None, "the reproduction ended before it could be killed"
        time.sleep(0.05)
    time.sleep(delay)
    os.killpg(proc.pid, signal.SIGKILL)
    return proc.wait()


def test_a_reproduction_killed_twice_gives_the_same_results(tmp_path):
    seed = random.randrange(10 ** 6)
    rng = random.Random(seed)
    whole = reproduce(tmp_path / "whole", "--jobs", "1")
    assert whole.wait(timeout=600) == 0, (tmp_path / "whole.txt").read_text()[-3000:]

    out = tmp_path / "killed"
    first = reproduce(out, "--jobs", "2", env=lammpsrun.lmprun_env(SPAM_KILL_AT_CHECKPOINT=str(rng.randint(2, 5))))
    assert first.wait(timeout=600) == -signal.SIGKILL, f"seed {seed}"
    second = reproduce(out, "--jobs", "2")
    (out / "runs").mkdir(exist_ok=True)
    assert kill_after_a_new_checkpoint(second, out / "runs", rng.uniform(0.0, 0.5)) == -signal.SIGKILL
    third = reproduce(out, "--jobs", "2")
    assert third.wait(timeout=600) == 0, (tmp_path / "killed.txt").read_text()[-3000:]

    resumed = [p.parent.name for p in (out / "runs").glob("*/screen.txt") if "lmprun: resumed" in p.read_text()]
    assert resumed, f"seed {seed}: no run was resumed"
    log = (tmp_path / "killed.txt").read_text()      # the three attempts
    summary = dict(line.split(": ", 1) for line in log.splitlines()[-3:])
    # which runs had finished before the third attempt depends on where the kills fell: the
    # summary names all three kinds, but any of them may be empty ("-")
    assert set(summary) == {"reused", "resumed", "computed"}
    assert json.loads((out / "results.json").read_text()) == \
        json.loads((tmp_path / "whole" / "results.json").read_text()), f"seed {seed}"
    assert not list((out / "runs").glob("*/checkpoint*")), "checkpoints are removed when a run ends"
