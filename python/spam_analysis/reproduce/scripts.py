"""The example input scripts the reproduction runs: where they are, their defaults, and a Job
(one script with its -var settings) with its steps.

The scripts are package data (spam_analysis/reproduce/examples/<name>/in.<name>; in a checkout
a link to its examples/ folder).  SPAM_EXAMPLES (or `spam-reproduce --examples DIR`, which sets
it) names another folder of the same layout.  This module imports no other module of the
driver: the group modules (analysis3d, analysis_slab, analysis_fig6) and jobs build on it.
"""
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from .. import vdw

ENV = "SPAM_EXAMPLES"
PACKAGED = Path(__file__).resolve().parent / "examples"


def examples_dir():
    """The folder of the example scripts: $SPAM_EXAMPLES, or the package's own copy."""
    path = Path(os.environ[ENV]) if os.environ.get(ENV) else PACKAGED
    if not path.is_dir():
        raise FileNotFoundError(f"no examples folder {path} (set {ENV} to the examples/ folder of SPAM)")
    return path


def script_path(example):
    """examples/<example>/in.<example>."""
    return examples_dir() / example / f"in.{example}"


def script_defaults(example):
    """The `variable NAME index VALUE` defaults of examples/<example>/in.<example>."""
    text = script_path(example).read_text()
    return dict(re.findall(r"^variable\s+(\w+)\s+index\s+(\S+)", text, re.M))


# the stages of each example, whose steps add up to a run
STAGES = {"drops": ("nprep", "nrun"), "oscillation": ("nprep", "nrelax", "nosc"),
          "squeeze": ("nprep", "nrelax", "nfree", "nhold"),
          "rotation": ("nprep", "nsettle", "nspin", "ndecay"), "drop3d": ("nprep", "nrun"),
          "oscillation3d": ("nprep", "nrelax", "nosc"),
          "rotation3d": ("nprep", "nsettle", "nspin", "ndecay"), "slab": ("nprep", "nrun"),
          "wetting": ("nprep", "nspread", "nrun"), "wetting3d": ("nprep", "nspread", "nrun")}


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
        return script_path(self.example)

    @property
    def group(self):
        if self.tag.startswith("fig6_"):    # analysis_fig6: drops and oscillations of Fig. 6
            return "fig6"
        if self.tag.startswith("wetting"):  # analysis_wetting: the 2d and 3d sessile drops
            return "wetting"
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


# Full mode: the stage lengths as physical times, and the RK4 time step of each group: 0.1,
# twice the paper's; 0.2 for the squeeze; 0.5 for the rotation at h = 15 (what that does to the
# results: doc/notes/reproduce.md, "The time step of full mode").
FULL_DT = {"drops": 0.1, "oscillation": 0.1, "squeeze": 0.2, "rotation": 0.1}
FULL_TIMES = {"drops": dict(nprep=500, nrun=1000, nave=500, ndump=250),
              "oscillation": dict(nprep=500, nrelax=500, nave=250, nosc=1000),
              "squeeze": dict(nprep=500, nrelax=500, nfree=800, nhold=20, nsnap=20, nthermo=2),
              "rotation": dict(nprep=100, nsettle=100, nspin=50, nevery=2.5)}


def full_vars(example, dt=None, **times):
    """-var settings of a full-mode job of a 2d example: N, dt and the stage lengths of
    FULL_TIMES (updated by times) converted to steps of dt."""
    dt = FULL_DT[example] if dt is None else dt
    t = dict(FULL_TIMES[example], **times)
    v = {k: int(round(x / dt)) for k, x in t.items()}
    v["dt"] = dt
    if example != "rotation":
        v["N"] = 2500
    return v
