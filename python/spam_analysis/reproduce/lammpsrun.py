"""Running LAMMPS in a child process: where the build is, the mpirun command, the environment a
child mpirun needs, and what a run's output says.  The one place for these, used by the
reproduction driver, bench/run_all.py and the test helpers (unittest/python/conftest.py).

Environment: SPAM_BUILD (the build folder; default: build/ of the SPAM checkout this package is
in, if it is in one, else the folder of the lmp on PATH), SPAM_LMP (the
lmp binary, default SPAM_BUILD/lmp; its folder's python/ holds the `lammps` module that
spam_analysis.reproduce.lmprun uses), SPAM_MPIRUN (the launcher for more than one rank, {np} for the
rank count; default "mpirun --allow-run-as-root --oversubscribe -np {np}", e.g. "srun -n {np}"
inside a Slurm allocation).
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from ..lammpsio import read_log

# the folder that holds the spam_analysis package (python/ of a checkout, or site-packages), and
# the SPAM checkout that holds it as python/spam_analysis, if one does
PACKAGE_ROOT = Path(__file__).resolve().parents[2]
CHECKOUT = PACKAGE_ROOT.parent
MPIRUN = "mpirun --allow-run-as-root --oversubscribe -np {np}"


def build_dir():
    if os.environ.get("SPAM_BUILD"):
        return Path(os.environ["SPAM_BUILD"])
    if (CHECKOUT / "src" / "SPAM").is_dir() and (CHECKOUT / "python" / "spam_analysis").is_dir():
        return CHECKOUT / "build"
    lmp = shutil.which("lmp")
    return Path(lmp).resolve().parent if lmp else Path("build").resolve()


def lmp_path():
    return Path(os.environ.get("SPAM_LMP", build_dir() / "lmp"))


def python_dir():
    """The folder of the `lammps` Python module that belongs to lmp_path()."""
    return lmp_path().parent / "python"


def libraries():
    """The LAMMPS shared libraries next to lmp_path() (the files, not their symbolic links)."""
    return sorted(p for p in lmp_path().resolve().parent.glob("liblammps.so*") if not p.is_symlink())


def clean_env(**extra):
    """The environment without the variables Open MPI sets in a process that has called
    MPI_Init (e.g. pytest after importing lammps): a child mpirun that sees them fails without
    a word.  extra: variables to set."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))}
    env.update(extra)
    return env


def mpirun(nprocs):
    """The launcher prefix for nprocs ranks (none for one rank)."""
    if nprocs <= 1:
        return []
    return shlex.split(os.environ.get("SPAM_MPIRUN", MPIRUN).format(np=nprocs))


def lmp_command(infile, nprocs=1, args=()):
    """lmp -in infile args, under mpirun for more than one rank."""
    return mpirun(nprocs) + [str(lmp_path()), "-in", str(infile), *map(str, args)]


def run_lmp(infile, cwd, nprocs=1, args=(), **kwargs):
    """Run lmp on infile in cwd; kwargs go to subprocess.run.  Returns the CompletedProcess."""
    return subprocess.run(lmp_command(infile, nprocs, args), cwd=cwd, env=clean_env(), **kwargs)


def lmprun_command(script, variables, nprocs=1, checkpoint_steps=0, log="log.lammps"):
    """spam_analysis.reproduce.lmprun on script with -var settings: a run that resumes from its last
    checkpoint (see lmprun.py)."""
    cmd = [sys.executable, "-m", "spam_analysis.reproduce.lmprun", str(script), "--log", log,
           "--checkpoint-steps", str(checkpoint_steps)]
    for name, value in variables.items():
        cmd += ["--var", name, str(value)]
    return mpirun(nprocs) + cmd


def lmprun_env(**extra):
    """clean_env(**extra) with this package and the `lammps` module of lmp_path() importable."""
    path = [str(PACKAGE_ROOT), str(python_dir())] + [p for p in [os.environ.get("PYTHONPATH")] if p]
    return clean_env(PYTHONPATH=os.pathsep.join(path), **extra)


# --- what the output says --------------------------------------------------------------------

def errors(text):
    """The ERROR lines of a run's screen output or log."""
    return [ln.strip() for ln in text.splitlines() if ln.startswith("ERROR")]


def finished(text):
    """LAMMPS ran to its end (printed its total wall time) or stopped with an ERROR."""
    return "Total wall time" in text or bool(errors(text))


def performance(text):
    """The timesteps/s of each run from its "Performance:" line."""
    return [float(x) for x in re.findall(r"Performance: .*?([\d.]+) timesteps/s", text)]


def timer_seconds(text, section="Pair"):
    """The average time of a section of each run's timing breakdown (e.g. "Pair")."""
    return [float(x) for x in re.findall(rf"^{section}\s*\|\s*[\d.eE+-]+\s*\|\s*([\d.eE+-]+)", text, re.M)]


def loop_seconds(text):
    """The loop time of each run (a run split by lmprun counts as one)."""
    return [b.loop_time for b in read_log(text) if b.loop_time is not None]


def steps_done(text):
    """Time steps run so far according to a log: the steps spanned by its thermo blocks."""
    return int(sum(b["Step"][-1] - b["Step"][0] for b in read_log(text) if "Step" in b and len(b["Step"])))
