"""The job list of the reproduction: which example script runs with which -var settings in
each mode, and its description in OUT/jobs.json, from which the local runner
(spam_analysis.running) and the Snakemake workflow (workflow/Snakefile) both run the jobs.

Modes: quick (the paper's set-ups with a quarter of the particles, short runs), full (the
paper's parameters), tiny (a few hundred steps of 100 particles per job, for the tests of
resuming and of the workflow; its numbers mean nothing).
"""
import json
import math
import re
from dataclasses import asdict, dataclass, field
from pathlib import Path

from . import analysis3d, analysis_fig6, analysis_slab, vdw

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
MODES = ("quick", "full", "tiny")
GROUPS = ("drops", "oscillation", "squeeze", "rotation", "3d", "slab", "fig6")
QUICK_GROUPS = GROUPS[:4] + ("slab",)    # quick mode runs the 3d group only when asked (--only 3d)
JOBS_FILE = "jobs.json"


def script_defaults(example):
    """The `variable NAME index VALUE` defaults of examples/<example>/in.<example>."""
    text = (EXAMPLES / example / f"in.{example}").read_text()
    return dict(re.findall(r"^variable\s+(\w+)\s+index\s+(\S+)", text, re.M))


# the stages of each example, whose steps add up to a run
STAGES = {"drops": ("nprep", "nrun"), "oscillation": ("nprep", "nrelax", "nosc"),
          "squeeze": ("nprep", "nrelax", "nfree", "nhold"),
          "rotation": ("nprep", "nsettle", "nspin", "ndecay"), "drop3d": ("nprep", "nrun"),
          "oscillation3d": ("nprep", "nrelax", "nosc"),
          "rotation3d": ("nprep", "nsettle", "nspin", "ndecay"), "slab": ("nprep", "nrun")}


@dataclass
class Job:
    tag: str                 # run directory name
    example: str             # examples/<example>/in.<example>
    vars: dict = field(default_factory=dict)   # -var name value
    expect_error: bool = False                  # the run is meant to stop with an ERROR
    steps: int = 0           # total steps (for the CPU estimate and the progress)
    what: str = ""

    @property
    def script(self):
        return EXAMPLES / self.example / f"in.{self.example}"

    @property
    def group(self):
        if self.tag.startswith("fig6_"):    # analysis_fig6: drops and oscillations of Fig. 6
            return "fig6"
        # analysis3d's jobs: the 3d examples, and its thermal slabs (examples/slab, tags 3d_slab_*)
        return "3d" if self.tag.startswith("3d_") or self.example.endswith("3d") else self.example

    def var(self, name):
        """The value of a script variable in this job: its -var setting or the script's default."""
        return self.vars.get(name, script_defaults(self.example)[name])


def squeeze_steps(job):
    """Steps of the squeeze stage, estimated: the pistons start 1.3 outside the drop of radius
    R at the liquid density and stop at the half gap (R + 2)/ratio0 (in.squeeze computes it
    from the drop)."""
    R = math.sqrt(2500 / (math.pi * vdw.coexistence(float(job.var("T"))).rho_liquid))
    travel = R + 1.3 - (R + 2) / float(job.var("ratio0"))
    return int(travel / (float(job.var("vwall")) * float(job.var("dt"))))


def total_steps(job):
    """Total steps of a job from its -var settings and the script defaults."""
    steps = sum(int(job.var(k)) for k in STAGES[job.example])
    return steps + (squeeze_steps(job) if job.example == "squeeze" else 0)


QUICK_T = (0.6, 0.75, 0.87, 0.91, 1.05)
FULL_T = (0.6, 0.7, 0.75, 0.8, 0.87, 0.91, 0.95, 1.0, 1.05)

# Full mode: the stage lengths as physical times, and the RK4 time step of each group: 0.1,
# twice the paper's; 0.2 for the squeeze; 0.5 for the rotation at h = 15 (what that does to the
# results: doc/reproduce.md, "The time step of full mode").
FULL_DT = {"drops": 0.1, "oscillation": 0.1, "squeeze": 0.2, "rotation": 0.1}


def rotation_dt(h):
    """0.5 at h = 15, where whole runs give the tau of dt = 0.1 within 0.6 % for every N and eta
    (most to 4 digits); at smaller h, where the drop's preparation is chaotic and any change of
    dt gives another history (tau within a few %), the 0.1 of the other groups."""
    return 0.5 if h >= 15 else FULL_DT["rotation"]


FULL_TIMES = {"drops": dict(nprep=500, nrun=1000, nave=500, ndump=250),
              "oscillation": dict(nprep=500, nrelax=500, nave=250, nosc=1000),
              "squeeze": dict(nprep=500, nrelax=500, nfree=800, nhold=20, nsnap=20, nthermo=2),
              "rotation": dict(nprep=100, nsettle=100, nspin=50, nevery=2.5)}

# Tiny mode: 100 particles (the squeeze 196: fewer do not survive the pistons), a few hundred
# steps per job
TINY = {"drops": dict(N=100, nprep=300, nrun=700, nave=300, ndump=100),
        "oscillation": dict(N=100, nprep=200, nrelax=200, nave=100, nosc=400),
        "squeeze": dict(N=196, nprep=200, nrelax=100, vwall=0.25, nhold=40, nfree=300, nsnap=100),
        "rotation": dict(N=100, nprep=200, nsettle=100, nspin=100, ndecay=500, nevery=10)}


def full_vars(example, dt=None, **times):
    """-var settings of a full-mode job: N, dt and the stage lengths of FULL_TIMES (updated by
    times) converted to steps of dt."""
    dt = FULL_DT[example] if dt is None else dt
    t = dict(FULL_TIMES[example], **times)
    v = {k: int(round(x / dt)) for k, x in t.items()}
    v["dt"] = dt
    if example != "rotation":
        v["N"] = 2500
    return v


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
    for T in (FULL_T if full else QUICK_T):
        add(f"drops_T{T:g}", "drops", f"drop at T = {T:g}, L = 80", T=T, **dv)
    # the paper's T = 0.2: with the work of Eq. (5) shared half and half it stops with a negative
    # particle temperature; with each particle's own share of it (work own) it runs
    # (doc/reproduce.md, "The drop at T = 0.2")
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
    return J


def selected(mode, only=None):
    """The jobs of a mode in the groups of only (a set; default: all in full mode, all but 3d
    otherwise)."""
    keep = set(only) if only else set(GROUPS if mode == "full" else QUICK_GROUPS)
    return [j for j in jobs(mode) if j.group in keep]


# --- OUT/jobs.json -------------------------------------------------------------------------------

@dataclass
class Plan:
    """What a reproduction runs: its mode, the jobs, the ranks per job and the checkpoint
    interval (steps; 0: between run commands only)."""
    mode: str
    jobs: list
    nprocs: int = 1
    checkpoint_steps: int = 0

    def job(self, tag):
        return next(j for j in self.jobs if j.tag == tag)

    def write(self, out):
        data = dict(asdict(self), jobs=[asdict(j) for j in self.jobs])
        (Path(out) / JOBS_FILE).write_text(json.dumps(data, indent=1) + "\n")

    @classmethod
    def read(cls, out):
        data = json.loads((Path(out) / JOBS_FILE).read_text())
        return cls(**dict(data, jobs=[Job(**j) for j in data["jobs"]]))
