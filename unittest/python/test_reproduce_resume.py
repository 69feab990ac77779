"""The reproduction driver reuses finished runs: a run is redone only when its input script, its
variables, its rank count, its checkpoint interval or the lmp binary changed, or when it did not
finish; a finished run that is out of date is kept (renamed .stale-<time>), never deleted; an
unfinished one with a checkpoint is resumed in its folder.  Jobs run several at a time, from
the job description in OUT/jobs.json, with their progress from their logs.  A stand-in for
spam_analysis.reproduce.lmprun (a shell script that logs its calls) keeps this test free of LAMMPS."""
import json
import stat

import pytest

NEEDS_LAMMPS = False    # pure Python (conftest.py)

FAKE = """#!/bin/sh
echo "start $(basename $PWD)" >> ../calls
sleep "${FAKE_SLEEP:-0}"
echo "end $(basename $PWD)" >> ../calls
echo 'Total wall time: 0:00:00'
"""


@pytest.fixture
def driver(tmp_path, monkeypatch):
    from spam_analysis.reproduce import cli as reproduce, running
    fake = tmp_path / "bin" / "lmp"
    fake.parent.mkdir()
    fake.write_text(FAKE)
    fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("SPAM_LMP", str(fake))                   # the binary of the fingerprint
    monkeypatch.setattr(running, "job_command", lambda job, nprocs, steps: [str(fake)])
    job = reproduce.Job("drops_test", "drops", {"T": "0.6"}, steps=1000)
    runs = tmp_path / "runs"
    runs.mkdir()

    def run(checkpoint_steps=0, **v):
        return reproduce.run_job(reproduce.with_vars(job, **v), runs / job.tag,
                                 checkpoint_steps=checkpoint_steps, log=lambda *_: None)

    def calls():
        path = runs / "calls"
        return path.read_text().split("\n")[:-1] if path.exists() else []
    return run, lambda: len([c for c in calls() if c.startswith("start")]), runs, fake, calls


def test_a_finished_run_is_reused(driver):
    run, calls, runs, _, _ = driver
    first = run()
    assert first.ok and not first.reused and calls() == 1
    second = run()
    assert second.reused and calls() == 1
    assert (runs / "drops_test" / "job.json").exists()


def test_changed_variables_rerun_and_keep_the_old_run(driver):
    run, calls, runs, _, _ = driver
    run()
    again = run(T="0.7")
    assert not again.reused and calls() == 2
    stale = [p.name for p in runs.iterdir() if p.name.startswith("drops_test.stale-")]
    assert len(stale) == 1 and (runs / stale[0] / "screen.txt").exists()


def test_a_changed_binary_or_checkpoint_interval_reruns(driver):
    run, calls, _, fake, _ = driver
    run()
    fake.write_text(fake.read_text() + "# rebuilt\n")
    assert not run().reused and calls() == 2
    assert not run(checkpoint_steps=500).reused and calls() == 3


def test_an_unfinished_run_is_redone(driver):
    run, calls, runs, _, _ = driver
    run()
    screen = runs / "drops_test" / "screen.txt"
    screen.write_text("Step Temp\n 100 0.6\n")          # killed mid-run: no total wall time
    assert not run().reused and calls() == 2
    assert not [p for p in runs.iterdir() if ".stale-" in p.name]


def killed_after_a_checkpoint(driver):
    """The folder of a run killed after its checkpoint at step 400 (with a partial dump)."""
    run, _, runs, _, _ = driver
    run()
    folder = runs / "drops_test"
    (folder / "screen.txt").write_text("Step Temp\n 100 0.6\n")
    (folder / "checkpoint.json").write_text(json.dumps({"step": 400}))
    (folder / "drops.dump").write_text("partial\n")
    return folder


def test_an_unfinished_run_with_a_checkpoint_is_resumed_in_its_folder(driver):
    run, calls = driver[:2]
    folder = killed_after_a_checkpoint(driver)
    res = run()
    assert res.resumed_from == 400 and not res.reused and calls() == 2
    assert (folder / "drops.dump").read_text() == "partial\n"       # the folder was kept
    assert (folder / "screen.txt").read_text().startswith("Step Temp\n 100 0.6\n")   # appended to


def test_a_checkpoint_of_another_fingerprint_is_not_resumed(driver):
    run, calls = driver[:2]
    folder = killed_after_a_checkpoint(driver)
    res = run(T="0.7")
    assert res.resumed_from is None and calls() == 2 and not (folder / "checkpoint.json").exists()


def test_a_failed_run_is_retried_from_its_checkpoint(driver):
    """An ERROR the job does not expect (here after a checkpoint) is not a result to reuse: the
    next call resumes from the checkpoint, and the run is judged by that attempt's output alone;
    the failed attempt's stays above it in screen.txt."""
    from spam_analysis.reproduce.running import ATTEMPT
    run, calls = driver[:2]
    folder = killed_after_a_checkpoint(driver)
    (folder / "screen.txt").write_text("Step Temp\n 100 0.6\nERROR: Lost atoms (src/verlet.cpp:1)\n")
    res = run()
    assert res.resumed_from == 400 and not res.reused and res.ok and calls() == 2
    screen = (folder / "screen.txt").read_text()
    assert screen.index("ERROR: Lost atoms") < screen.index(ATTEMPT) < screen.index("Total wall time")
    assert run().reused and calls() == 2


def test_a_failed_run_without_a_checkpoint_is_rerun_and_kept(driver):
    run, calls, runs, _, _ = driver
    run()
    (runs / "drops_test" / "screen.txt").write_text("ERROR: Lost atoms (src/verlet.cpp:1)\n")
    res = run()
    assert not res.reused and res.resumed_from is None and res.ok and calls() == 2
    stale = [p for p in runs.iterdir() if p.name.startswith("drops_test.stale-")]
    assert len(stale) == 1 and "Lost atoms" in (stale[0] / "screen.txt").read_text()


def test_a_run_that_missed_its_expected_error_is_reused(driver):
    """A job that should stop with an ERROR but ran to its end is a result ("error expected,
    none"), not a failure to retry."""
    import dataclasses
    from spam_analysis.reproduce import cli as reproduce
    _, calls, runs, _, _ = driver
    job = dataclasses.replace(reproduce.Job("bad_input", "drops", {"T": "0.6"}), expect_error=True)
    first = reproduce.run_job(job, runs / job.tag, log=lambda *_: None)
    assert first.status == "error expected, none" and calls() == 1
    assert reproduce.run_job(job, runs / job.tag, log=lambda *_: None).reused and calls() == 1


def test_jobs_run_at_the_same_time(driver, monkeypatch):
    from spam_analysis.reproduce import cli as reproduce
    _, _, runs, _, calls = driver
    monkeypatch.setenv("FAKE_SLEEP", "0.5")
    jobs = [reproduce.Job(f"job{i}", "drops", {"T": "0.6"}) for i in range(3)]
    results = reproduce.run_jobs([(j, runs / j.tag) for j in jobs], njobs=2, log=lambda *_: None)
    assert [r.job.tag for r in results] == ["job0", "job1", "job2"] and all(r.ok for r in results)
    order = [c.split()[0] for c in calls()]
    assert order[:2] == ["start", "start"] and order.count("start") == 3


def test_the_job_description_round_trips(tmp_path):
    from spam_analysis.reproduce import cli as reproduce
    plan = reproduce.Plan("quick", reproduce.selected("quick"), nprocs=2, checkpoint_steps=500)
    plan.write(tmp_path)
    again = reproduce.Plan.read(tmp_path)
    assert again == plan and again.jobs[0].script == plan.jobs[0].script
    assert {j.group for j in plan.jobs} == {"drops", "oscillation", "squeeze", "rotation", "slab"}
    assert {j.group for j in reproduce.selected("full")} >= {"3d", "fig6"}


def test_fig6_jobs_are_independent_histories_in_vapour_at_coexistence():
    """Full mode's fig6 group: three seeds per temperature, each in vapour at the Maxwell rho_g,
    each drop a Wendland C2 disc at the liquid's density whose radius is five of C2's mean-field
    interface widths, in a box whose cell leaves two widths and two ranges H of vapour around it;
    at T = 0.8 half the particle mass, so that a lone particle's density is below rho_g; beside
    them a wide C2 slab per T of the same particle mass and time step."""
    import math
    from spam_analysis import theory, vdw
    from spam_analysis.reproduce import cli as reproduce
    c2 = "wendland/c2"
    fig6 = reproduce.selected("full", {"fig6"})
    drops = [j for j in fig6 if j.tag.startswith("fig6_drop_")]
    by_T = {}
    for j in drops:
        by_T.setdefault(float(j.vars["T"]), []).append(j)
    assert sorted(by_T) == [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.05]
    slabs = {float(j.vars["T"]): j for j in fig6 if j.tag.startswith("fig6_slab_")}
    assert sorted(slabs) == sorted(by_T)
    w0 = theory.smoothing_kernel(0.0, 5.0, kernel=c2)
    for T, js in by_T.items():
        c, w = vdw.coexistence(T), theory.planar_interface(T, kernel=c2).width
        # particles of mass 1, or 1/2 where only that represents the vapour (m w_h(0) <= rho_g)
        m = 1.0 if w0 <= c.rho_gas or w0 / 2 > c.rho_gas else 0.5
        # the time step of that mass (the heat-conduction limit), the same in the slab
        dt = 0.08 if m == 1.0 else 0.04
        for j in js:
            assert j.var("kernel") == c2
            assert float(j.vars["rhog"]) == c.rho_gas
            assert (j.var("start"), float(j.var("rho0"))) == ("disc", c.rho_liquid)
            assert float(j.var("M")) / float(j.var("N")) == pytest.approx(m, rel=1e-3)
            # t = 300 + 600
            assert float(j.var("dt")) == dt
            assert (int(j.var("nprep")) * dt, int(j.var("nrun")) * dt) == (pytest.approx(300), pytest.approx(600))
            R = math.sqrt(float(j.var("M")) / (math.pi * c.rho_liquid))
            assert R == pytest.approx(5 * w, abs=0.05)
            assert 0 <= float(j.var("L")) / 2 - (R + 2 * w + 2 * float(j.var("H"))) < 1
        s = slabs[T]
        assert (s.var("kernel"), float(s.var("m")), float(s.var("dt"))) == (c2, m, dt)
        assert (float(s.var("rhol")), float(s.var("rhog"))) == (c.rho_liquid, c.rho_gas)
        assert (int(s.var("Lx")), int(s.var("Lnormal")), int(s.var("width"))) == (80, 240, 100)
        assert int(s.var("nrun")) * dt == pytest.approx(800)
    assert all(len({j.vars["seed"] for j in js}) == 3 for js in by_T.values())
    assert {float(j.var("T")) for j in drops if j.var("N") != j.var("M")} == {0.8}
    # beside them the paper's drops, the validation page's table: N = 2500 from in.drops's
    # square in its box, the same vapour, seeds and stages
    paper = [j for j in fig6 if j.tag.startswith("fig6_n2500_")]
    assert sorted((float(j.vars["T"]), j.vars["seed"]) for j in paper) == \
        sorted((float(j.vars["T"]), j.vars["seed"]) for j in drops)
    for j in paper:
        rhog = repr(float(vdw.coexistence(float(j.vars["T"])).rho_gas))
        assert j.vars == dict(T=j.vars["T"], N="2500", rhog=rhog, seed=j.vars["seed"], dt="0.1", nprep="3000",
                              nrun="6000", nave="3000", ndump="1500")
    assert not reproduce.selected("quick", {"fig6"})


def test_default_jobs_fill_the_cores(monkeypatch):
    from spam_analysis.reproduce import running
    monkeypatch.setattr(running.os, "sched_getaffinity", lambda pid: {0, 1})
    assert [running.default_jobs(n) for n in (1, 2, 4)] == [2, 1, 1]


def test_progress_from_the_log(tmp_path, monkeypatch):
    """The percentage counts the steps of every thermo block (a stage restarts at step 0 after
    reset_timestep); the ETA comes from the rate since the process started."""
    from spam_analysis.reproduce import cli as reproduce, running
    clock = iter([100.0, 100.0, 110.0])
    monkeypatch.setattr(running.time, "time", lambda: next(clock))
    r = running.Running.__new__(running.Running)
    r.job, r.dir = reproduce.Job("x", "drops", steps=1000), tmp_path
    log = tmp_path / "log.lammps"
    log.write_text("Step Temp\n0 1\n200 1\nLoop time of 1 on 1 procs for 200 steps\nStep Temp\n0 1\n100 1\n")
    r.first = (running.time.time(), r.steps())      # a resumed run: 300 steps done at its start
    assert r.progress() == "x 30% ETA ?"
    log.write_text(log.read_text() + "300 1\n")
    assert r.progress() == "x 50% ETA 0:25"          # 200 steps in 10 s, 500 to go


def test_analyse_only_counts_only_finished_runs(driver):
    """--analyse-only reads results from their folders: a run that is missing, or whose output
    has no closing line (still going, or killed), is not a result and must not be analysed."""
    from spam_analysis.reproduce import cli as reproduce
    from spam_analysis.reproduce.running import result_of
    run, _, runs, _, _ = driver
    run()
    job = reproduce.Job("drops_test", "drops", {"T": "0.6"}, steps=1000)
    folder = runs / job.tag
    assert result_of(job, folder, float("nan")).status == "ok"
    (folder / "screen.txt").write_text("Step Temp\n 100 0.6\n")          # still going
    going = result_of(job, folder, float("nan"))
    assert going.status == "not run, or not finished" and not going.ok and not going.as_expected
    missing = result_of(job, runs / "never_ran", float("nan"))
    assert missing.status == "not run, or not finished" and not missing.ok
    (folder / "screen.txt").write_text("ERROR: Lost atoms (src/verlet.cpp:1)\n")
    assert result_of(job, folder, float("nan")).error.startswith("ERROR: Lost atoms")
