"""Every result of Nugent & Posch, Phys. Rev. E 62, 4968 (2000), from one command.

    python3 -m spam_analysis.reproduce quick|full [--out DIR] [--np N] [--jobs J] [--only GROUP,...]
    python3 -m spam_analysis.reproduce full --estimate      # time a few hundred steps per job
    python3 -m spam_analysis.reproduce full --plan          # write DIR/jobs.json (Snakemake), print
                                                            # how long each group takes
    python3 -m spam_analysis.reproduce run-one TAG --out DIR   # one job of DIR/jobs.json
    python3 -m spam_analysis.reproduce report --out DIR        # analyse the jobs of DIR/jobs.json

runs the input scripts examples/{drops,oscillation,squeeze,rotation}/in.*, the planar slab
examples/slab/in.slab (module analysis_slab: its gamma_excess against the mean-field theory) and,
in full mode or with --only 3d, examples/{drop3d,oscillation3d,rotation3d} (module analysis3d), and
in full mode or with --only wetting, the 2d and 3d sessile drops of examples/wetting and
examples/wetting3d against the theory's contact angles (module analysis_wetting, Fig. 12: not in
the paper), with the LAMMPS of build/ (N ranks per job, J jobs at a time; default J = cores / N),
each in DIR/runs/<tag>/; reads their logs, dumps and fix ave/time files with spam_analysis.lammpsio; fits; draws
DIR/fig1.png ... DIR/fig12.png; and writes DIR/report.md (the table "paper vs this run", the
runs and their timings) and DIR/results.json (every number of the table, for tests).

Interrupted (Ctrl-C, a killed job, a power cut), the same command goes on: finished runs whose
script, variables, rank count and binary are unchanged are reused (a FAILED one is retried),
unfinished ones resume from their last checkpoint (spam_analysis.reproduce.lmprun: at the end of each
run command of a script and every --checkpoint-steps steps of a longer run).  The job list is written to DIR/jobs.json,
which the local runner and workflow/Snakefile (clusters) both read.

quick: the paper's set-ups with a quarter of the particles (mass rescaled so that the drops
are the same continuum) and short runs: a few minutes on one core.  full: the paper's
parameters (N = 2500 etc.) with Delta t = 0.1 (the squeeze 0.2, the rotation at h = 15 0.5):
its 2d groups take 47 min with --np 2 on 2 cores, the 3d group about 20 CPU hours
(doc/reproduce.md).  tiny: 100 particles, a few hundred steps
(tests).

Modules of spam_analysis.reproduce: scripts (where the example scripts are, a Job), jobs (the
job list, jobs.json), running (reuse, resume, parallel jobs, progress), lmprun (one LAMMPS run
with checkpoints), analysis2d, analysis3d, analysis_slab, analysis_fig6, analysis_wetting and analysis (the
numbers), report (figures, report.md, results.json).
Environment: SPAM_LMP, SPAM_BUILD, SPAM_MPIRUN (spam_analysis.reproduce.lammpsrun), SPAM_EXAMPLES
(the examples folder, as --examples; default: the package's copy).
"""

import argparse
import os
import signal
import sys
import time
from pathlib import Path

from . import lammpsrun, scripts, timings
from .jobs import GROUPS, MODES, Job, Plan, jobs, script_defaults, selected  # noqa: F401 (API)
from .running import (Result, default_jobs, fingerprint, fingerprint_id, result_of, run_job,  # noqa: F401
                      run_jobs, with_vars)
from .report import write_report

CHECKPOINT_STEPS = {"quick": 10000, "full": 10000, "tiny": 100}


# --- CPU-time estimate -------------------------------------------------------------------------

def estimate(job_list, out, nprocs, nsteps=200, log=print):
    """Time nsteps RK4 steps of every job (its system at its parameters, prepared for nsteps
    only) and extrapolate to the job's total steps.  Returns a Markdown table."""
    short = {"drops": dict(nprep=nsteps, nrun=100, nave=100, ndump=nsteps),
             "oscillation": dict(nprep=nsteps, nrelax=100, nave=100, nosc=0),
             "squeeze": dict(nprep=nsteps, nrelax=0, ratio0=1.2, nhold=0, nfree=0),
             "rotation": dict(nprep=nsteps, nsettle=0, nspin=10, ndecay=10),
             "drop3d": dict(nprep=nsteps, nrun=100, nave=100),
             "oscillation3d": dict(nprep=nsteps, nrelax=100, nave=100, nosc=0),
             "rotation3d": dict(nprep=nsteps, nsettle=0, nspin=10, ndecay=10),
             "slab": dict(nprep=nsteps, nrun=100, nblock=100, nprofile=100)}
    rows, total = [], 0.0
    for job in job_list:
        v = dict(short[job.example])
        if job.example == "drops" and job.vars.get("nprep") == "0":
            v = dict(nprep=0, nrun=nsteps, nave=nsteps, ndump=nsteps)
        res = run_job(with_vars(job, **v), out / "estimate" / job.tag, nprocs, log=log)
        log_text = (res.dir / "log.lammps").read_text(errors="replace") if (res.dir / "log.lammps").exists() else ""
        rate = max(lammpsrun.performance(log_text), default=float("nan"))
        cpu = job.steps / rate * nprocs if rate == rate else float("nan")
        total += cpu if cpu == cpu else 0.0
        rows.append(f"| {job.tag} | {job.steps} | {rate:.1f} | {cpu / 3600:.2f} |")
    head = ["| job | steps | steps/s measured | CPU hours |", "|---|---|---|---|"]
    return "\n".join(head + rows + [f"| **total** | | | **{total / 3600:.1f}** |"]) + "\n"


# --- main --------------------------------------------------------------------------------------

def tasks(plan, out):
    return [(job, out / "runs" / job.tag) for job in plan.jobs]


def earlier_results(plan, out):
    """The Results of the runs already in out/runs (no LAMMPS run)."""
    return [result_of(job, rundir, float("nan")) for job, rundir in tasks(plan, out)]


def report(plan, out, results, wall):
    """Write and print the report; returns the exit status (1 if a run ended unexpectedly)."""
    text, figs = write_report(out, plan.mode, plan.nprocs, results, wall)
    print(text)
    print(f"written: {out / 'report.md'}, {out / 'results.json'}, {len(figs)} figures")
    if wall is not None:
        for what, runs in (("reused", [r for r in results if r.reused]),
                           ("resumed", [r for r in results if r.resumed_from is not None]),
                           ("computed", [r for r in results if not r.reused and r.resumed_from is None])):
            print(f"{what}: {', '.join(r.job.tag for r in runs) or '-'}")
    unexpected = [r.job.tag for r in results if not r.as_expected]
    if unexpected:
        print(f"unexpected outcome: {', '.join(unexpected)}", file=sys.stderr)
        return 1
    return 0


def run_one(argv):
    """One job of OUT/jobs.json (a rule of workflow/Snakefile): run, resume or reuse it, and
    mark it done (runs/TAG/done-<fingerprint>) if it ended as expected."""
    ap = argparse.ArgumentParser(prog="python3 -m spam_analysis.reproduce run-one")
    ap.add_argument("tag")
    ap.add_argument("--out", default=".")
    args = ap.parse_args(argv)
    out = Path(args.out).resolve()
    plan = Plan.read(out).use_examples()
    job = plan.job(args.tag)
    res = run_job(job, out / "runs" / job.tag, plan.nprocs, plan.checkpoint_steps)
    if not res.as_expected:
        return 1
    (res.dir / f"done-{fingerprint_id(job, plan.nprocs, plan.checkpoint_steps)}").write_text(res.status + "\n")
    return 0


def report_only(argv):
    """The report of the jobs of OUT/jobs.json from their runs (the last rule of the workflow)."""
    ap = argparse.ArgumentParser(prog="python3 -m spam_analysis.reproduce report")
    ap.add_argument("--out", default=".")
    out = Path(ap.parse_args(argv).out).resolve()
    plan = Plan.read(out).use_examples()
    return report(plan, out, earlier_results(plan, out), None)


def parser():
    ap = argparse.ArgumentParser(prog="python3 -m spam_analysis.reproduce", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=MODES)
    ap.add_argument("--out", default=None, help="output folder (default: reproduce-<mode>)")
    ap.add_argument("--np", type=int, default=1, dest="nprocs", help="MPI ranks per LAMMPS run")
    ap.add_argument("--jobs", type=int, default=None,
                    help="LAMMPS runs at a time (default: the cores divided by --np)")
    ap.add_argument("--only", default=None,
                    help=f"comma-separated subset of {','.join(GROUPS)} (analysis of the rest is skipped); "
                         f"default: all in full mode, all but 3d in quick mode")
    ap.add_argument("--checkpoint-steps", type=int, default=None,
                    help="split runs longer than this many steps, with a checkpoint after each part "
                         "(default 10000; 100 in tiny mode; 0: checkpoints only between a script's runs)")
    ap.add_argument("--analyse-only", action="store_true",
                    help="do not run LAMMPS; analyse the runs already in OUT/runs")
    ap.add_argument("--plan", action="store_true",
                    help="only write OUT/jobs.json (for workflow/Snakefile) and print the estimated "
                         "time of each group (spam_analysis.reproduce.timings)")
    ap.add_argument("--estimate", action="store_true",
                    help="time a few hundred steps of each job and write OUT/estimate.md")
    ap.add_argument("--estimate-steps", type=int, default=200)
    ap.add_argument("--examples", default=None,
                    help=f"the folder of the example scripts (default: ${scripts.ENV}, else the package's copy)")
    return ap


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["run-one"]:
        return run_one(argv[1:])
    if argv[:1] == ["report"]:
        return report_only(argv[1:])
    ap = parser()
    args = ap.parse_args(argv)
    if args.examples:
        os.environ[scripts.ENV] = str(Path(args.examples).resolve())    # for the runs, too
    try:
        scripts.examples_dir()
    except FileNotFoundError as e:
        ap.error(str(e))
    out = Path(args.out or f"reproduce-{args.mode}").resolve()
    out.mkdir(parents=True, exist_ok=True)
    only = set(args.only.split(",")) if args.only else None
    if only and only - set(GROUPS):
        ap.error(f"--only: unknown {sorted(only - set(GROUPS))}")
    steps = CHECKPOINT_STEPS[args.mode] if args.checkpoint_steps is None else args.checkpoint_steps
    Plan(args.mode, selected(args.mode, only), args.nprocs, steps).write(out)
    plan = Plan.read(out)        # the job description that workflow/Snakefile reads too

    if args.plan:
        cores = min(args.nprocs * (args.jobs or default_jobs(args.nprocs)), len(os.sched_getaffinity(0)))
        print(timings.plan_table(plan, cores, out))
        print(f"wrote {out / 'jobs.json'}: {len(plan.jobs)} jobs; run them with\n"
              f"  snakemake -s SPAM/workflow/Snakefile -d {out} --cores N")
        return 0
    if not lammpsrun.lmp_path().exists():
        sys.exit(f"{lammpsrun.lmp_path()} not found: run tools/setup.sh first (or set SPAM_LMP)")
    if args.estimate:
        print(f"estimate: {args.estimate_steps} steps of each of {len(plan.jobs)} {args.mode} jobs")
        md = estimate(plan.jobs, out, args.nprocs, args.estimate_steps)
        (out / "estimate.md").write_text(md)
        print(md)
        return 0
    if args.analyse_only:
        return report(plan, out, earlier_results(plan, out), None)

    njobs = args.jobs or default_jobs(args.nprocs)
    print(f"reproduce {args.mode}: {len(plan.jobs)} runs on {args.nprocs} rank(s), {njobs} at a time, in {out}/runs")
    signal.signal(signal.SIGTERM, signal.default_int_handler)    # as Ctrl-C: stop the jobs
    t0 = time.time()
    results = run_jobs(tasks(plan, out), plan.nprocs, njobs, plan.checkpoint_steps)
    return report(plan, out, results, time.time() - t0)


if __name__ == "__main__":
    sys.exit(main())
