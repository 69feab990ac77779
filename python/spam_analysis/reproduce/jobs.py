"""The job list of the reproduction: which example script runs with which -var settings in
each mode, and its description in OUT/jobs.json, from which the local runner
(spam_analysis.reproduce.running) and the Snakemake workflow (workflow/Snakefile) both run the jobs.

Modes: quick (the paper's set-ups with a quarter of the particles, short runs), full (the
paper's parameters), tiny (a few hundred steps of 100 particles per job, for the tests of
resuming and of the workflow; its numbers mean nothing).

The 3d, slab, fig6 and wetting groups add their own jobs (analysis3d, analysis_slab,
analysis_fig6, analysis_wetting);
the scripts and a Job: spam_analysis.reproduce.scripts.
"""
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path

from . import analysis3d, analysis_fig6, analysis_slab, analysis_wetting, scripts
from .scripts import FULL_DT, Job, full_vars, script_defaults, total_steps  # noqa: F401 (API)

MODES = ("quick", "full", "tiny")
GROUPS = ("drops", "oscillation", "squeeze", "rotation", "3d", "slab", "fig6", "wetting")
# quick mode runs the 3d, fig6 and wetting groups only when asked (--only 3d,wetting)
QUICK_GROUPS = GROUPS[:4] + ("slab",)
JOBS_FILE = "jobs.json"

# the drops group's temperatures (the slab's and fig6's: analysis_slab.SLAB_T_*)
DROPS_T_QUICK = (0.6, 0.75, 0.87, 0.91, 1.05)
DROPS_T_FULL = (0.6, 0.7, 0.75, 0.8, 0.87, 0.91, 0.95, 1.0, 1.05)


def rotation_dt(h):
    """0.5 at h = 15, where whole runs give the tau of dt = 0.1 within 0.6 % for every N and eta
    (most to 4 digits); at smaller h, where the drop's preparation is chaotic and any change of
    dt gives another history (tau within a few %), the 0.1 of the other groups."""
    return 0.5 if h >= 15 else FULL_DT["rotation"]


# Tiny mode: 100 particles (the squeeze 196: fewer do not survive the pistons), a few hundred
# steps per job
TINY = {"drops": dict(N=100, nprep=300, nrun=700, nave=300, ndump=100),
        "oscillation": dict(N=100, nprep=200, nrelax=200, nave=100, nosc=400),
        "squeeze": dict(N=196, nprep=200, nrelax=100, vwall=0.25, nhold=40, nfree=300, nsnap=100),
        "rotation": dict(N=100, nprep=200, nsettle=100, nspin=100, ndecay=500, nevery=10)}


def tiny_jobs(add):
    add("drops_T0.6", "drops", "tiny drop at T = 0.6", T=0.6, **TINY["drops"])
    add("drops_T0.87", "drops", "tiny drop at T = 0.87", T=0.87, **TINY["drops"])
    add("oscillation", "oscillation", "tiny oscillation", **TINY["oscillation"])
    add("squeeze", "squeeze", "tiny squeeze", **TINY["squeeze"])
    add("rotation_N100_h15", "rotation", "tiny rotation", h=15, **TINY["rotation"])


def jobs(mode):
    """The job list of a mode."""
    J = []

    def add(tag, example, what, expect_error=False, **v):
        job = Job(tag, example, {k: str(x) for k, x in v.items()}, expect_error, 0, what)
        job.steps = total_steps(job)
        J.append(job)

    if mode == "tiny":
        tiny_jobs(add)
        return J
    full = mode == "full"
    # drops: T scan in a box where the drop cannot reach its periodic images
    dv = full_vars("drops") if full else {}
    for T in (DROPS_T_FULL if full else DROPS_T_QUICK):
        add(f"drops_T{T:g}", "drops", f"drop at T = {T:g}, L = 80", T=T, **dv)
    # the paper's T = 0.2: with the work of Eq. (5) shared half and half it stops with a negative
    # particle temperature; with each particle's own share of it (work own) it runs
    # (doc/notes/reproduce.md, "The drop at T = 0.2")
    add("drops_T0.2", "drops", "drop at T = 0.2, L = 80", True, T=0.2,
        **(dict(dv, ndump=int(10 / float(dv["dt"]))) if full else dict(ndump=100)))
    add("drops_T0.2_own", "drops", "drop at T = 0.2, L = 80, work own", T=0.2, work="own", **dv)
    # the paper's periodic box L = 50: the drop bridges to its images
    add("drops_L50_T0.54", "drops", "drop at T = 0.54 in the paper's box L = 50", L=50, T=0.54, **dv)
    # H = h: microcanonical from the square at T = 0.3 (stops), and prepared at T = 0.54
    add("drops_Hh_T0.3", "drops", "H = h, microcanonical from T = 0.3", not full, H=5, T=0.3,
        **dict(dv, nprep=0))
    add("drops_Hh_T0.54", "drops", "H = h at T = 0.54", H=5, T=0.54, **dv)
    # Sec. IV
    add("oscillation", "oscillation", "Eq. (18) deformation at T = 0.54, free oscillation",
        **(full_vars("oscillation") if full else {}))
    add("squeeze", "squeeze", "squeeze to aspect ratio ~5, release",
        **(dict(full_vars("squeeze"), vwall=0.02) if full else {}))
    # appendix
    if full:
        Ns, hs, N_h, etas = (100, 400, 900, 1600, 2500), (5, 7.5, 10, 12.5, 15), 900, (2.5, 10)
    else:
        Ns, hs, N_h, etas = (100, 400), (10, 12.5, 15), 400, (2.5,)

    def decay(h, eta=5.0):  # about one decay time tau = 1.6e5/h^2 (this code) in full mode
        return full_vars("rotation", dt=rotation_dt(h),
                         ndecay=round(1.6e5 / h ** 2 * 5.0 / eta, -1)) if full else {}
    done = set()
    for N in Ns:
        add(f"rotation_N{N}_h15", "rotation", f"rotation N = {N}, h = 15", N=N, h=15, **decay(15))
        done.add((N, 15.0))
    for h in hs:
        if (N_h, float(h)) not in done:
            add(f"rotation_N{N_h}_h{h:g}", "rotation", f"rotation N = {N_h}, h = {h:g}",
                N=N_h, h=h, **decay(h))
    for eta in etas:
        add(f"rotation_N{N_h}_h15_eta{eta:g}", "rotation", f"rotation N = {N_h}, h = 15, eta = {eta:g}",
            N=N_h, h=15, eta=eta, **decay(15, eta))
    analysis3d.jobs(mode, add)
    analysis_slab.jobs(mode, add)
    analysis_fig6.jobs(mode, add)
    analysis_wetting.jobs(mode, add)
    return J


def selected(mode, only=None):
    """The jobs of a mode in the groups of only (a set; default: all in full mode, all but 3d
    otherwise)."""
    keep = set(only) if only else set(GROUPS if mode == "full" else QUICK_GROUPS)
    return [j for j in jobs(mode) if j.group in keep]


# --- OUT/jobs.json -------------------------------------------------------------------------------

@dataclass
class Plan:
    """What a reproduction runs: its mode, the jobs, the ranks per job, the checkpoint interval
    (steps; 0: between run commands only) and the folder of the example scripts (recorded
    when written: use_examples() makes it the one the scripts are read from)."""
    mode: str
    jobs: list
    nprocs: int = 1
    checkpoint_steps: int = 0
    examples: str = ""

    def __post_init__(self):
        self.examples = self.examples or str(scripts.examples_dir())

    def job(self, tag):
        return next(j for j in self.jobs if j.tag == tag)

    def write(self, out):
        data = dict(asdict(self), jobs=[asdict(j) for j in self.jobs])
        (Path(out) / JOBS_FILE).write_text(json.dumps(data, indent=1) + "\n")

    @classmethod
    def read(cls, out):
        data = json.loads((Path(out) / JOBS_FILE).read_text())
        return cls(**dict(data, jobs=[Job(**j) for j in data["jobs"]]))

    def use_examples(self):
        """Take the jobs' scripts from the plan's examples folder (unless SPAM_EXAMPLES is set):
        for a process that runs or analyses the jobs of a plan written by another one."""
        if self.examples and not os.environ.get(scripts.ENV):
            os.environ[scripts.ENV] = self.examples
        return self
