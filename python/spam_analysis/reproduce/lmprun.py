"""Runs a LAMMPS input script so that, killed, it goes on from near where it stopped:

    [mpirun -np N] python3 -m spam_analysis.reproduce.lmprun SCRIPT [--var NAME VALUE]... [--log FILE]
                                                   [--checkpoint-steps K]

The script runs command by command through the `lammps` Python module, in the current folder,
as `lmp -in SCRIPT -var ...` would run it.  Before each `run` command but the first, and every
K steps of a run longer than K steps, it writes a checkpoint: a restart file (atoms, box, pair
coefficients, fix spam/rk4's state), the journal (every command so far with its variables
substituted: `$(...)` values computed between stages, such as the squeeze's piston positions,
are kept as they were) and the sizes of the log and dump files.  Started again in the same
folder, it resumes from the last checkpoint: the log and dumps truncated to their checkpoint
sizes, read_restart, the journal replayed without what the restart file holds (box, atoms,
runs, atom changes, static groups) and without fixes, computes and dumps removed since, the
box's shrink-wrap margin set as create_box set it, then the rest of the script.  (Not right
after a run: a `$(c_...)` between two runs needs computes that a run has made current, and
after read_restart none has run.)

Why a resumed run equals an uninterrupted one, bit for bit at a fixed rank count: a run longer
than K steps is split into `run ... start S0 stop S1` segments at the multiples of K (rounded up
to the thermo interval) whether or not it is ever interrupted, and checkpoints are written only
between run commands, where LAMMPS's set-up (neighbour lists, atom sorting) starts afresh
anyway; a resumed run goes through the same set-ups at the same steps.  Splitting changes the
round-off of a run against an unsplit one, so K also enters the reproduction driver's
fingerprint; runs of at most K steps are executed exactly as written.  `fix ave/time` (and
the other ave/* fixes) keep their sums outside the restart file, so no checkpoint is written
while one of them has begun to average (a run is then resumed from an earlier checkpoint), nor
while a fix exists that is not known to be stateless (RESTART_COMPLETE here, and the force
fixes that fix spam/rk4 applies in every stage, which the package lists: package_stage_fixes).  read_log joins the thermo
blocks of a split run (the CONTINUED line between them).

Not supported (the script then runs without checkpoints): include, jump, label, next, loop,
clear, change_box, and commands this module does not know (also inside an `if`); shrink-wrapped
boxes not made by create_box from a block region.  An `if` is journaled as the commands of the
branch it took, each as it was executed: replayed as an `if`, it would make again the atoms of a
`create_atoms` or the velocities of a `velocity` inside it, or a `boundary` after the box.

For tests, SPAM_KILL_AT_CHECKPOINT=n kills this process's group (SIGKILL: with the driver and
its other jobs, as a Ctrl-C or a power cut would) when it is about to write its n-th
checkpoint: what it wrote since the one before is to be undone by the resumed run.
"""
import argparse
import fcntl
import json
import os
import signal
import sys
import time
import traceback
from pathlib import Path

from ..lammpsio import CONTINUED

CHECKPOINT = "checkpoint.json"
LOCK = ".lmprun.lock"

# what the restart file holds: the box and the atoms (these commands fail or add atoms after
# read_restart) and the effect of commands that change atoms or the step
SYSTEM = {"units", "dimension", "atom_style", "atom_modify", "boundary", "create_box", "read_data",
          "newton", "processors"}
ATOM_CHANGES = {"create_atoms", "delete_atoms", "set", "velocity", "displace_atoms", "reset_timestep",
                "reset_atoms", "read_dump", "run", "minimize", "spam_temp"}
OUTPUT = {"print", "write_dump", "write_restart", "write_data", "write_coeff", "info", "shell", "echo",
          "quit"}
# replayed: what a later command may use
SETTINGS = {"variable", "compute", "fix", "dump", "dump_modify", "fix_modify", "compute_modify", "unfix",
            "uncompute", "undump", "thermo", "thermo_style", "thermo_modify", "pair_style", "pair_coeff",
            "pair_modify", "mass", "neighbor", "neigh_modify", "comm_modify", "timestep", "region",
            "lattice", "if", "group", "run_style", "special_bonds"}
KNOWN = SYSTEM | ATOM_CHANGES | OUTPUT | SETTINGS
# fixes whose state is in the restart file or that have none, besides the force fixes that fix
# spam/rk4 applies in every stage (stateless functions of the current state), which the package
# itself lists (package_stage_fixes)
RESTART_COMPLETE = frozenset({"spam/rk4", "nve", "momentum", "recenter", "wall/reflect"})
# fixes that sum over windows of steps, not kept in the restart file
AVERAGING_FIXES = {"ave/time", "ave/chunk", "ave/histo", "ave/atom", "ave/correlate"}
DEFINE = {"fix": "fix", "compute": "compute", "dump": "dump"}
REMOVE = {"unfix": "fix", "uncompute": "compute", "undump": "dump"}
MODIFY = {"fix_modify": "fix", "compute_modify": "compute", "dump_modify": "dump"}


# --- the script ----------------------------------------------------------------------------------

def strip_comment(line):
    """line without its # comment (a # inside quotes is text)"""
    quote, i = None, 0
    while i < len(line):
        for q in ('"""', '"', "'"):
            if line.startswith(q, i) and quote in (None, q):
                quote = None if quote == q else q
                i += len(q) - 1
                break
        else:
            if line[i] == "#" and quote is None:
                return line[:i]
        i += 1
    return line


def commands(text):
    """The commands of an input script as LAMMPS reads them: lines ending in & joined to the
    next, triple-quoted text kept whole, comments and blank lines left out."""
    out, pending = [], ""
    for line in text.splitlines():
        pending += line
        if pending.count('"""') % 2:
            pending += "\n"
            continue
        if pending.rstrip().endswith("&"):
            pending = pending.rstrip()[:-1] + " "
            continue
        cmd = strip_comment(pending).strip()
        pending = ""
        if cmd:
            out.append(cmd)
    return out


def split_words(text):
    """The words of a command as LAMMPS's Input::parse splits them: a word that begins with
    \"\"\", " or ' runs to the matching quote, and loses its quotes."""
    words, i = [], 0
    while i < len(text):
        if text[i].isspace():
            i += 1
            continue
        quote = next((q for q in ('"""', '"', "'") if text.startswith(q, i)), None)
        if quote:
            end = text.find(quote, i + len(quote))
            end = len(text) if end < 0 else end
            words.append(text[i + len(quote):end])
            i = end + len(quote)
        else:
            end = i
            while end < len(text) and not text[end].isspace():
                end += 1
            words.append(text[i:end])
            i = end
    return words


def if_branches(words):
    """The branches of an `if` command (its words): (Boolean, commands) pairs, the Boolean of
    the else branch None; [] if an elif has no Boolean.  The rest of the syntax is checked by
    well_formed_if, and by LAMMPS when it runs the `if`."""
    branches, k = [], 1
    while k < len(words):
        if words[k] == "elif" and k + 1 == len(words):
            return []
        boolean = None if words[k] == "else" else words[k + 1] if words[k] == "elif" else words[k]
        k += 1 if words[k] == "else" else 2
        end = next((j for j in range(k, len(words)) if words[j] in ("elif", "else")), len(words))
        branches.append((boolean, words[k:end]))
        k = end
    return branches


def well_formed_if(words):
    """An `if` command (its words) with a `then` and no empty branch or command."""
    branches = if_branches(words)
    return words[2:3] == ["then"] and bool(branches) and all(
        branch and all(c.strip() for c in branch) for _, branch in branches)


def command_names(cmds):
    """The names of the commands, those inside the branches of an `if` included."""
    names = set()
    for cmd in cmds:
        words = split_words(cmd)
        names.add(words[0])
        if words[0] == "if":
            names |= command_names([c for _, branch in if_branches(words) for c in branch if c.strip()])
    return names


def unsupported(cmds):
    """The commands that keep a script from being checkpointed (a set of names)."""
    return command_names(cmds) - KNOWN


def dead_definitions(journal):
    """Indices of journal commands about fixes, computes and dumps that no longer exist (defined,
    then removed or redefined): their definitions, modifications and removals."""
    dead, current = set(), {}
    for k, cmd in enumerate(journal):
        words = cmd.split()
        kind = DEFINE.get(words[0]) or REMOVE.get(words[0]) or MODIFY.get(words[0])
        if not kind or len(words) < 2:
            continue
        key = (kind, words[1])
        if words[0] in MODIFY:
            current.setdefault(key, []).append(k)
            continue
        dead.update(current.pop(key, []))
        if words[0] in REMOVE:
            dead.add(k)
        else:
            current[key] = [k]
    return dead


def replay(journal, step, dumped=()):
    """The journal's commands that rebuild, after read_restart at step, what the restart file
    does not hold.  Live dumps append to their files; those in dumped, which wrote their
    snapshot of this step at the end of the run before, from the step after."""
    dead = dead_definitions(journal)
    out = []
    for k, cmd in enumerate(journal):
        words = cmd.split()
        if k in dead or words[0] in SYSTEM | ATOM_CHANGES | OUTPUT or words[0].startswith("thermo"):
            continue
        if words[0] == "group" and "dynamic" not in words[2:3]:
            continue                      # static membership is in the restart file
        out.append(cmd)
        if words[0] == "dump" and "*" not in words[5]:
            out.append(f"dump_modify {words[1]} append yes" + (f" delay {step + 1}" if words[1] in dumped else ""))
    return out + thermo_settings(journal)


def live_dumps(journal):
    """The words of the dump commands of the dumps that still exist."""
    dead = dead_definitions(journal)
    return [c.split() for k, c in enumerate(journal) if k not in dead and c.startswith("dump ")]


def thermo_settings(journal):
    """The journal's commands that make the thermo output as it is now: the last thermo, the
    last thermo_style and the thermo_modify after it.  Replayed last: an earlier thermo_style
    may name a fix that has been replaced since under the same ID."""
    names = [cmd.split()[0] for cmd in journal]
    style = max((k for k, name in enumerate(names) if name == "thermo_style"), default=-1)
    every = max((k for k, name in enumerate(names) if name == "thermo"), default=-1)
    return [cmd for k, (cmd, name) in enumerate(zip(journal, names))
            if k == every or (k >= style and name in ("thermo_style", "thermo_modify"))]


def box_margin(journal, periodic):
    """The change_box command that gives a box read from a restart file the shrink-wrap margin
    of the box that create_box made ("" if the box is periodic; None if unknown: a box not made
    by create_box from a block region).  LAMMPS sets the margin (1e-4 of the box) from the box
    at create_box, but from the file's box at read_restart; another margin puts the atoms into
    other neighbour bins, and the sums in another order.  The box is made periodic while its
    size is set (each size sets the margin from the box, which a shrink-wrapped boundary has
    just widened), then shrink-wrapped again."""
    dims = [d for d, p in zip("xyz", periodic) if not p]
    if not dims:
        return ""
    create = next((c.split() for c in journal if c.startswith("create_box ")), None)
    region = create and next((c.split() for c in journal if c.split()[:3] == ["region", create[2], "block"]), None)
    boundary = next((c for c in journal if c.startswith("boundary ")), None)
    if not region or not boundary:
        return None
    units = region[region.index("units") + 1] if "units" in region else "lattice"
    bounds = dict(zip("xyz", zip(region[3:9:2], region[4:9:2])))
    sizes = " ".join(f"{d} final {' '.join(bounds[d])}" for d in dims)
    return f"change_box all boundary p p p {sizes} {boundary} units {units}"


def first_window(step, nevery, nrepeat, nfreq, start=0):
    """First step that a fix ave/* created at step samples (FixAveTime::nextvalid)."""
    nvalid = (step // nfreq) * nfreq + nfreq
    while nvalid < start:
        nvalid += nfreq
    if nvalid - nfreq == step and nrepeat == 1:
        return step
    nvalid -= (nrepeat - 1) * nevery
    return nvalid + nfreq if nvalid < step else nvalid


def package_stage_fixes():
    """The fix styles that fix spam/rk4 applies in every RK4 stage, as the package lists them
    (fix_modify ID stage_fixes NAME, in a LAMMPS instance of its own); none if this LAMMPS has no
    fix spam/rk4 (a plugin not loaded yet), which only means fewer checkpoints."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        for cmd in ("units lj", "atom_style sph", "region _box block 0 1 0 1 0 1", "create_box 1 _box",
                    "fix _rk4 all spam/rk4", "fix_modify _rk4 stage_fixes _stage_fixes"):
            lmp.command(cmd)
        return frozenset(lmp.extract_variable("_stage_fixes").split())
    except Exception:     # noqa: BLE001 (LAMMPS's errors: no such style)
        return frozenset()
    finally:
        lmp.close()


def fix_blocks_from(words, step, stateless):
    """The first step at which a new fix (its command's words) holds state that a restart
    file would lose: never (None) for a stateless one (a style of stateless), its first sample
    for ave/*, now for any other."""
    style = words[3]
    if style in stateless:
        return None
    if style in AVERAGING_FIXES:
        start = int(words[words.index("start") + 1]) if "start" in words else 0
        return first_window(step, int(words[4]), int(words[5]), int(words[6]), start)
    return step


def segment_ends(start, stop, every):
    """The steps at which a run from start to stop stops: the multiples of every in between
    and stop."""
    if every <= 0:
        return [stop]
    return list(range((start // every + 1) * every, stop, every)) + [stop]


# --- running ---------------------------------------------------------------------------------

class Runner:
    """One script in the current folder, resumed from its checkpoint if there is one."""

    def __init__(self, script, variables, logfile="log.lammps", every=0):
        self.cmds = commands(Path(script).read_text())
        self.vars, self.logfile, self.every = variables, logfile, every
        self.can_checkpoint = every >= 0 and not unsupported(self.cmds)
        self.journal, self.blocking, self.restarts, self.checkpoints = [], {}, 0, 0
        self.dumped, self.dumped_at = set(), None     # the dumps at the end of the last run, its step
        self.lmp = self.rank = None

    # the state a checkpoint records, and the checkpoint itself

    def files(self):
        """The files a resumed run appends to: the log and the live dumps' files."""
        return [self.logfile] + [w[5] for w in live_dumps(self.journal) if "*" not in w[5]]

    def checkpoint(self, command, run=None):
        """Write a checkpoint before script command number `command` (run: the start and stop
        of the run it continues), if no fix holds state that a restart file would lose."""
        step = self.step()
        if not self.can_checkpoint or any(s is not None and s <= step for s in self.blocking.values()) \
                or box_margin(self.journal, self.periodic()) is None:
            return
        self.checkpoints += 1
        if self.checkpoints == int(os.environ.get("SPAM_KILL_AT_CHECKPOINT", 0)):
            self.lmp.flush_buffers()                   # for tests: as if killed just now
            os.killpg(os.getpgrp(), signal.SIGKILL)
        restart = f"checkpoint.{self.restarts % 2}.restart"
        self.lmp.command(f"write_restart {restart}")
        self.lmp.flush_buffers()
        self.restarts += 1
        if self.rank == 0:
            state = {"command": command, "run": run, "step": step, "restart": restart,
                     "journal": self.journal, "blocking": self.blocking, "restarts": self.restarts,
                     "dumped": sorted(self.dumped) if self.dumped_at == step else [],
                     "sizes": {f: os.path.getsize(f) for f in self.files() if os.path.exists(f)}}
            Path(CHECKPOINT + ".tmp").write_text(json.dumps(state, indent=1) + "\n")
            os.replace(CHECKPOINT + ".tmp", CHECKPOINT)
            print(f"lmprun: checkpoint at step {step}", flush=True)

    def step(self):
        return int(self.lmp.extract_global("ntimestep"))

    def periodic(self):
        return self.lmp.extract_box()[5]

    # LAMMPS

    def open(self, log):
        from lammps import lammps
        args = ["-log", log, "-nocite"]
        for name, value in self.vars:
            args += ["-var", name, value]
        self.stateless = RESTART_COMPLETE | package_stage_fixes()
        self.lmp = lammps(cmdargs=args)
        self.rank = self.lmp.extract_setting("world_rank")

    def resume(self, state):
        """Back to the checkpoint: files truncated, restart read, journal replayed."""
        if self.rank == 0:
            for name, size in state["sizes"].items():
                if os.path.getsize(name) > size:
                    os.truncate(name, size)
        self.lmp.command(f"read_restart {state['restart']}")
        margin = box_margin(state["journal"], self.periodic())
        for cmd in replay(state["journal"], state["step"], state["dumped"]) + [margin]:
            self.lmp.command(cmd)
        self.lmp.command(f"log {self.logfile} append")
        self.journal, self.blocking = state["journal"], state["blocking"]
        self.restarts, self.dumped, self.dumped_at = state["restarts"], set(state["dumped"]), state["step"]
        if self.rank == 0:
            print(f"lmprun: resumed from the checkpoint at step {state['step']}", flush=True)

    def execute(self, first=0, run=None):
        """The script from command number first (run: the run in progress there).  A
        checkpoint before each run command but the first: after the commands between two
        runs, whose `$(...)` may need computes that only a run makes current."""
        first_run = next((k for k, c in enumerate(self.cmds) if c.split()[0] == "run"), None)
        for k in range(first, len(self.cmds)):
            text = self.lmp.expand(self.cmds[k])
            words = text.split()
            if words[0] != "run":
                self.one(self.cmds[k], text)
                continue
            if first_run < k and first < k:       # (not again where it resumed)
                self.checkpoint(k)
            self.run(k, words, run)
            run = None

    def one(self, cmd, text):
        """A command (text: as expanded) but a run of the script; an `if` as the commands of
        the branch it takes, each journaled as executed (a run in it as it is: no checkpoints)."""
        words = split_words(text)
        if words[0] == "run":
            self.lammps_run(text)
            self.note(text)
            return
        if words[0] != "if" or not well_formed_if(words):     # (LAMMPS reports a bad one)
            self.lmp.command(cmd)
            self.note(text)
            return
        for branch_cmd in self.branch(words):
            self.one(branch_cmd, self.lmp.expand(branch_cmd))

    def branch(self, words):
        """The commands of the branch that an `if` (its words) takes.  LAMMPS decides: it runs
        the `if` with each branch's commands replaced by one that names the branch."""
        branches = if_branches(words)
        probe = ["if"]
        for k, (boolean, _) in enumerate(branches):
            probe += [f'"""{boolean}"""', "then"] if k == 0 else ["else"] if boolean is None else \
                ["elif", f'"""{boolean}"""']
            probe.append(f'"variable _lmprun_branch string {k}"')
        self.lmp.command("variable _lmprun_branch string none")
        self.lmp.command(" ".join(probe))
        taken = self.lmp.extract_variable("_lmprun_branch")
        self.lmp.command("variable _lmprun_branch delete")
        return [] if taken == "none" else branches[int(taken)][1]

    def note(self, text):
        """Keep an executed command in the journal; follow the fixes that block checkpoints."""
        self.journal.append(text)
        words = text.split()
        if words[0] in ("dump", "undump"):
            self.dumped.discard(words[1])
        if words[0] in ("fix", "unfix"):
            self.blocking.pop(words[1], None)
        if words[0] == "fix":
            self.blocking[words[1]] = fix_blocks_from(words, self.step(), self.stateless)

    def thermo_every(self):
        every = next((w[1] for w in map(str.split, reversed(self.journal)) if w[0] == "thermo"), "0")
        return int(every) if every.isdigit() else 0

    def run(self, k, words, run=None):
        """Script command k, `run N`: in segments of self.every steps (rounded up to the thermo
        interval) if it is longer, with a checkpoint after each; run: the start and stop of
        this run when it is resumed."""
        if run is None and (len(words) != 2 or int(words[1]) <= self.every or self.every <= 0):
            self.lammps_run(" ".join(words))
            return
        start, stop = run or (self.step(), self.step() + int(words[1]))
        unit = self.thermo_every()
        every = -(-self.every // unit) * unit if unit else self.every
        for end in segment_ends(self.step(), stop, every):
            if self.step() > start:
                self.lmp.command(f'print "{CONTINUED}"')
            self.lammps_run(f"run {end - self.step()} start {start} stop {stop}")
            if end < stop:
                self.checkpoint(k, [start, stop])

    def lammps_run(self, command):
        """A run command, its thermo output flushed (the driver shows the progress)."""
        self.lmp.command("thermo_modify flush yes")
        self.lmp.command(command)
        self.dumped, self.dumped_at = {w[1] for w in live_dumps(self.journal)}, self.step()

    def main(self):
        """Run or resume; returns the exit status."""
        if env_rank() == 0 and not lock():
            print("ERROR: lmprun: another lmprun is running in this folder", flush=True)
            return 1
        state = usable_checkpoint()
        self.open("none" if state else self.logfile)
        try:
            if state:
                self.resume(state)
                self.execute(state["command"], state["run"])
            else:
                self.execute()
        except Exception as error:   # LAMMPS has printed its ERROR line
            self.lmp.flush_buffers()
            if type(error).__module__ != "lammps.core":
                traceback.print_exc()
            sys.stdout.flush()
            if type(error).__name__ == "MPIAbortException":
                os._exit(1)           # an error on one rank: mpirun stops the others
            self.lmp.finalize()
            return 1
        self.lmp.finalize()
        if self.rank == 0:
            remove_checkpoints(Path("."))
        return 0


def remove_checkpoints(folder):
    """The checkpoint files of a run that has ended (left behind if it was killed just then)."""
    for name in Path(folder).glob("checkpoint.*"):
        name.unlink()


def usable_checkpoint():
    """The last checkpoint, if its restart file and the files it appends to are there."""
    if not Path(CHECKPOINT).exists():
        return None
    state = json.loads(Path(CHECKPOINT).read_text())
    if Path(state["restart"]).exists() and all(
            os.path.exists(f) and os.path.getsize(f) >= size for f, size in state["sizes"].items()):
        return state
    print("lmprun: the checkpoint does not match the files here: starting again", flush=True)
    return None


def env_rank():
    """This process's MPI rank, from the launcher's environment (before MPI is initialised)."""
    for name in ("OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"):
        if name in os.environ:
            return int(os.environ[name])
    return 0


_lock = None


def lock(wait=30.0):
    """An exclusive lock on this folder for the life of the process (released when it dies),
    waited for a while: the ranks of an mpirun that was killed take a moment to die."""
    global _lock
    _lock = open(LOCK, "w")
    deadline = time.time() + wait
    while True:
        try:
            fcntl.flock(_lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return True
        except OSError:
            if time.time() > deadline:
                return False
            time.sleep(0.2)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m spam_analysis.reproduce.lmprun", description=__doc__.splitlines()[0])
    ap.add_argument("script")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    ap.add_argument("--log", default="log.lammps")
    ap.add_argument("--checkpoint-steps", type=int, default=0,
                    help="split runs longer than this into segments with a checkpoint after each "
                         "(0: checkpoints only between run commands; -1: none)")
    args = ap.parse_args(argv)
    return Runner(args.script, [tuple(v) for v in args.var], args.log, args.checkpoint_steps).main()


if __name__ == "__main__":
    sys.exit(main())
