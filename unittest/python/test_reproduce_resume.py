"""The reproduction driver reuses finished runs: a run is redone only when its input script, its
variables, its rank count or the lmp binary changed, or when it did not finish; a finished run
that is out of date is kept (renamed .stale-<time>), never deleted.  A stand-in for lmp (a shell
script that counts its calls) keeps this test free of LAMMPS."""
import os
import stat

import pytest

NEEDS_LAMMPS = False    # pure Python (conftest.py)


@pytest.fixture
def driver(tmp_path, monkeypatch):
    from spam_analysis import reproduce
    fake = tmp_path / "bin" / "lmp"
    fake.parent.mkdir()
    fake.write_text("#!/bin/sh\necho run >> ../calls\necho 'Total wall time: 0:00:00'\n")
    fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("SPAM_LMP", str(fake))
    job = reproduce.Job("drops_test", "drops", {"T": "0.6"})
    runs = tmp_path / "runs"
    runs.mkdir()

    def run(**v):
        j = reproduce.Job(job.tag, job.example, dict(job.vars, **v))
        return reproduce.run_job(j, runs / job.tag, log=lambda *_: None)

    def calls():
        path = runs / "calls"
        return len(path.read_text().splitlines()) if path.exists() else 0
    return run, calls, runs, fake


def test_a_finished_run_is_reused(driver):
    run, calls, runs, _ = driver
    first = run()
    assert first.ok and not first.reused and calls() == 1
    second = run()
    assert second.reused and calls() == 1
    assert (runs / "drops_test" / "job.json").exists()


def test_changed_variables_rerun_and_keep_the_old_run(driver):
    run, calls, runs, _ = driver
    run()
    again = run(T="0.7")
    assert not again.reused and calls() == 2
    stale = [p.name for p in runs.iterdir() if p.name.startswith("drops_test.stale-")]
    assert len(stale) == 1 and (runs / stale[0] / "screen.txt").exists()


def test_a_changed_binary_reruns(driver):
    run, calls, _, fake = driver
    run()
    fake.write_text(fake.read_text() + "# rebuilt\n")
    assert not run().reused and calls() == 2


def test_an_unfinished_run_is_redone(driver):
    run, calls, runs, _ = driver
    run()
    screen = runs / "drops_test" / "screen.txt"
    screen.write_text("Step Temp\n 100 0.6\n")          # killed mid-run: no total wall time
    assert not run().reused and calls() == 2
    assert not [p for p in runs.iterdir() if ".stale-" in p.name]
