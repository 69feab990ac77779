"""Running the jobs of a reproduction, several at a time, each in its own folder.

A job runs through spam_analysis.reproduce.lmprun (checkpoints, resume) under mpirun with the plan's
ranks.  A job's folder holds job.json, the fingerprint of what its result depends on (the
script, its variables, the rank count, the checkpoint interval, the LAMMPS binary and
library, lmprun itself), written when the job starts.  When a job is asked for again:
- finished (LAMMPS printed its total wall time or an ERROR) with the same fingerprint: reused,
  unless it FAILED (an ERROR the job does not expect): then it is retried like an unfinished
  run, and a failed run without a checkpoint is kept as <tag>.stale-<time>;
- finished with another fingerprint: kept, renamed <tag>.stale-<time>, and run anew;
- unfinished with the same fingerprint and a checkpoint: resumed from the checkpoint (its
  screen.txt gains an ATTEMPT line; the run is judged by the output after the last one);
- otherwise (unfinished): deleted and run anew.
While jobs run, a progress line shows each one's percentage and ETA from the steps in its log.
"""
import dataclasses
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from . import lammpsrun
from .lmprun import CHECKPOINT, remove_checkpoints

LMPRUN = Path(__file__).with_name("lmprun.py")
ATTEMPT = "--- spam_analysis.running: new attempt, from the checkpoint at step"
# the error of a result read from a folder without LAMMPS's closing line: missing, still going
# or killed; reported as such, not as a failure of the run
NOT_FINISHED = "not run, or not finished"


@dataclass
class Result:
    job: object
    dir: Path
    rc: int
    wall: float
    error: str = ""          # the first "ERROR..." line, if any
    loop_time: float = 0.0   # sum of LAMMPS loop times
    reused: bool = False     # a finished run of the same script, variables and binary
    resumed_from: int = None  # the step of the checkpoint this run resumed from

    @property
    def ok(self):
        return self.rc == 0 and not self.error

    @property
    def status(self):
        if self.ok:
            return "error expected, none" if self.job.expect_error else "ok"
        if self.error == NOT_FINISHED:
            return NOT_FINISHED
        return "stopped as expected" if self.job.expect_error else "FAILED"

    @property
    def as_expected(self):
        return self.status in ("ok", "stopped as expected")


def file_digest(path, cache={}):
    """sha256 of a file, computed once per file version (path, size, mtime)"""
    path = Path(path).resolve()
    st = path.stat()
    key = (path, st.st_size, st.st_mtime_ns)
    if key not in cache:
        cache[key] = hashlib.sha256(path.read_bytes()).hexdigest()
    return cache[key]


def fingerprint(job, nprocs, checkpoint_steps):
    """What a run's result depends on: the script, its -var settings, the rank count (the runs
    are deterministic at a fixed one), the checkpoint interval (a run longer than it is split,
    which changes its round-off), the LAMMPS binary with its library, and lmprun."""
    return {"script": file_digest(job.script), "vars": {k: str(x) for k, x in sorted(job.vars.items())},
            "nprocs": nprocs, "checkpoint_steps": checkpoint_steps,
            "binary": [file_digest(b) for b in [lammpsrun.lmp_path()] + lammpsrun.libraries()],
            "runner": file_digest(LMPRUN)}


def fingerprint_id(job, nprocs, checkpoint_steps):
    """A short name for the fingerprint (the workflow's output file of the job)."""
    text = json.dumps(fingerprint(job, nprocs, checkpoint_steps), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def screen_text(rundir):
    """The screen output of the run's last attempt (a resumed run appends to screen.txt)."""
    screen = Path(rundir) / "screen.txt"
    text = screen.read_text(errors="replace") if screen.exists() else ""
    at = text.rfind(ATTEMPT)
    return text if at < 0 else text[text.find("\n", at) + 1:]


def finished(rundir):
    return lammpsrun.finished(screen_text(rundir))


def result_of(job, rundir, wall, rc=None, reused=False, resumed_from=None):
    """The Result of the run in rundir (rc None: from its output alone, where a run that is
    missing or still going is not a result)."""
    rundir = Path(rundir)
    err = next(iter(lammpsrun.errors(screen_text(rundir))), "")
    if rc is None and not err and not finished(rundir):
        err = NOT_FINISHED
    log = rundir / "log.lammps"
    loops = lammpsrun.loop_seconds(log.read_text(errors="replace")) if log.exists() else []
    return Result(job, rundir, (1 if err else 0) if rc is None else rc, wall, err, sum(loops), reused,
                  resumed_from)


def job_command(job, nprocs, checkpoint_steps):
    return lammpsrun.lmprun_command(job.script, job.vars, nprocs, checkpoint_steps)


class Running:
    """A job's process, with its progress from the steps in its log."""

    def __init__(self, job, rundir, cmd, resumed_from):
        self.job, self.dir, self.resumed_from = job, rundir, resumed_from
        (rundir / "command").write_text(" ".join(map(str, cmd)) + "\n")
        with open(rundir / "screen.txt", "a") as screen:
            if resumed_from is not None:
                screen.write(f"{ATTEMPT} {resumed_from}, {time.strftime('%Y-%m-%d %H:%M:%S')}\n")
                screen.flush()
            self.proc = subprocess.Popen(cmd, cwd=rundir, stdout=screen, stderr=subprocess.STDOUT,
                                         env=lammpsrun.lmprun_env())
        self.t0 = time.time()
        self.first = (self.t0, self.steps())     # where this process started (the ETA's rate)

    def steps(self):
        log = self.dir / "log.lammps"
        return lammpsrun.steps_done(log.read_text(errors="replace")) if log.exists() else 0

    def progress(self):
        """e.g. "drops_T0.6 45% ETA 0:32" (the ETA from the rate since this process started)"""
        now, steps = time.time(), self.steps()
        total = max(self.job.steps, 1)
        eta = "?"
        if steps > self.first[1]:
            rate = (steps - self.first[1]) / (now - self.first[0])
            eta = clock(max(total - steps, 0) / rate)
        return f"{self.job.tag} {min(99, int(100 * steps / total))}% ETA {eta}"

    def result(self):
        return result_of(self.job, self.dir, time.time() - self.t0, self.proc.returncode,
                         resumed_from=self.resumed_from)


def clock(seconds):
    m, s = divmod(int(seconds), 60)
    return f"{m // 60}:{m % 60:02d}:{s:02d}" if m >= 60 else f"{m}:{s:02d}"


def start(job, rundir, nprocs, checkpoint_steps):
    """The reused Result of a job, or its Running process (resumed, or started anew)."""
    rundir = Path(rundir)
    fp = fingerprint(job, nprocs, checkpoint_steps)
    stamp = rundir / "job.json"
    same = stamp.exists() and json.loads(stamp.read_text()) == fp
    if finished(rundir) and same:
        reused = result_of(job, rundir, 0.0, reused=True)
        if reused.status != "FAILED":
            remove_checkpoints(rundir)
            return reused
    checkpoint = rundir / CHECKPOINT
    if same and checkpoint.exists():
        return Running(job, rundir, job_command(job, nprocs, checkpoint_steps),
                       json.loads(checkpoint.read_text())["step"])
    if finished(rundir):
        rundir.rename(stale_name(rundir))
    elif rundir.exists():
        shutil.rmtree(rundir)
    rundir.mkdir(parents=True)
    stamp.write_text(json.dumps(fp, indent=1) + "\n")
    return Running(job, rundir, job_command(job, nprocs, checkpoint_steps), None)


def stale_name(rundir):
    """<rundir>.stale-<time>, made unique with -2, -3, ... within a second."""
    base = rundir.with_name(f"{rundir.name}.stale-{time.strftime('%Y%m%d-%H%M%S')}")
    name, k = base, 1
    while name.exists():
        k += 1
        name = base.with_name(f"{base.name}-{k}")
    return name


def summary_line(res):
    wall = "reused" if res.reused else f"{res.wall:7.1f} s"
    resumed = "" if res.resumed_from is None else f"  (resumed at step {res.resumed_from})"
    return f"  {res.job.tag:28s} {res.status:22s} {wall}{resumed}" + (f"   {res.error[:90]}" if res.error else "")


class Progress:
    """One line with the progress of the running jobs: rewritten in place every second on a
    terminal, printed every `every` seconds otherwise."""

    def __init__(self, stream=sys.stdout, every=30.0):
        self.stream, self.tty = stream, stream.isatty()
        self.every = 1.0 if self.tty else every
        self.last, self.width = time.time(), 0

    def show(self, running):
        if not running or time.time() - self.last < self.every:
            return
        self.last = time.time()
        line = "  running: " + ", ".join(r.progress() for r in running)
        if self.tty:
            self.stream.write("\r" + line[:shutil.get_terminal_size().columns - 1].ljust(self.width))
            self.width = len(line)
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def clear(self):
        if self.tty and self.width:
            self.stream.write("\r" + " " * self.width + "\r")
            self.width = 0


def default_jobs(nprocs):
    """As many jobs at a time as the cores hold at nprocs ranks each."""
    return max(1, len(os.sched_getaffinity(0)) // max(1, nprocs))


def run_jobs(tasks, nprocs=1, njobs=1, checkpoint_steps=0, log=print):
    """Run tasks, a list of (job, rundir), njobs at a time; returns their Results in order.
    One summary line per finished job; Ctrl-C stops the running jobs (they resume next time)."""
    pending, running, results = list(tasks), [], {}
    progress = Progress()

    def say(text):
        progress.clear()
        log(text)
    try:
        while pending or running:
            while pending and len(running) < njobs:
                job, rundir = pending.pop(0)
                started = start(job, rundir, nprocs, checkpoint_steps)
                if isinstance(started, Result):
                    results[job.tag] = started
                    say(summary_line(started))
                else:
                    running.append(started)
            for r in [r for r in running if r.proc.poll() is not None]:
                running.remove(r)
                results[r.job.tag] = r.result()
                say(summary_line(results[r.job.tag]))
            progress.show(running)
            time.sleep(0.2 if running else 0)
    except KeyboardInterrupt:
        for r in running:
            r.proc.terminate()
            r.proc.wait()
        progress.clear()
        raise
    return [results[job.tag] for job, _ in tasks]


def run_job(job, rundir, nprocs=1, checkpoint_steps=0, log=print):
    """One job (see run_jobs)."""
    return run_jobs([(job, rundir)], nprocs, 1, checkpoint_steps, log)[0]


def with_vars(job, **v):
    """job with some -var settings changed."""
    return dataclasses.replace(job, vars=dict(job.vars, **{k: str(x) for k, x in v.items()}))
