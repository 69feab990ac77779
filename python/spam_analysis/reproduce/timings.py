"""How long each group of a reproduction takes: what `--plan` prints.

MEASURED holds the CPU time (wall time x ranks) that each group's jobs took in a measured
reproduction, and where it was measured.  A group whose job list has changed since is scaled by
its time steps (seconds per step of the measured runs x the steps of today's jobs, the steps
counted as spam_analysis.reproduce.scripts.total_steps counts them).  A job that has already
run in OUT/runs counts with the LAMMPS loop time that its own log records instead (times its
rank count): on a rerun of --plan the estimate becomes the measurement of this machine.

The wall time of a group is its CPU time over the cores the jobs share (--np x --jobs, at most
the machine's); the groups run one after another in the estimate, as the local runner takes
them in order.  All of it is an estimate: a shared machine, another rank count (4 ranks on 2
cores run 2-3 times slower than 1) or a colder drop changes it by a factor of 2.
"""
from dataclasses import dataclass

from . import lammpsrun

# group -> (CPU seconds, time steps of the measured jobs, where measured).  quick: the LAMMPS
# loop times of `reproduce.sh quick` and `--only 3d` on one rank (24 Dec 2026, the shared 2-core
# machine, as their report.md lists them); full: the wall times of the groups' table of
# doc/reproduce.md (measured 12-24 Dec 2026) x the ranks they ran on
QUICK = "reproduce.sh quick on 1 rank, a shared 2-core machine: the runs' LAMMPS loop times"
FULL2D = "reproduce.sh full --np 2 on 2 idle cores: drops 31 min, oscillation 4, squeeze 3, rotation 9 " \
         "(doc/reproduce.md, the groups' table)"
MEASURED = {
    "quick": {
        "drops": (93, 38000, QUICK),
        "oscillation": (31, 8000, QUICK),
        "squeeze": (29, 9816, QUICK),
        "rotation": (58, 18000, QUICK),
        "slab": (77, 5000, QUICK),
        "3d": (686, 7700, "reproduce.sh quick --only 3d on 1 rank: the runs' LAMMPS loop times"),
        "wetting": (1694, 45000, "examples/wetting and wetting3d at a_fw = 0.5, 1.0 and 1.5 on 1 rank "
                                 "(the runs of doc/notes/walls.md): their LAMMPS loop times, 626 s in 2d "
                                 "and 1068 s in 3d"),
    },
    "full": {
        "drops": (3720, 205000, FULL2D),
        "oscillation": (480, 20000, FULL2D),
        "squeeze": (360, 12745, FULL2D),
        "rotation": (1080, 142760, FULL2D),
        "slab": (945, 63000, "the slabs on 1 rank each: 1.5-3 min each (doc/reproduce.md, the groups' table)"),
        "3d": (72000 + 723 + 4204, 153760 + 12800 + 57600,
               "about 20 CPU hours (doc/reproduce.md, the groups' table), and the two oscillations "
               "with fix spam/rk4 fluctuations run by hand: 723 s on 1 rank (T = 0.6), 2 x 2102 s "
               "on 2 ranks (T = 0.8)"),
        "fig6": (37800 + 4100 + 900, 589000,
                 "not measured as a whole: the C2 drops and slabs scaled by their atoms x neighbours x "
                 "steps from a C2 drop at T = 0.8, m = 1/2 (0.18 s per step, 15446 atoms), about 10.5 CPU "
                 "hours, half of it at T = 0.8; the 21 drops of N = 2500 at the drops group's 0.018 CPU s "
                 "per step x 1.2 for their vapour; the two oscillations 15 min"),
        "wetting": (4217, 105600, "not measured: the quick group's CPU time per step (the same drops), "
                                  "in 2d and in 3d, x the steps of the four full-mode jobs of each"),
    },
}
# the tiny mode (tests): its runs take seconds
MEASURED["tiny"] = {g: (max(1, round(cpu * 100 / steps)), 100, "a guess: a few seconds per job")
                    for g, (cpu, steps, _) in MEASURED["quick"].items()}


@dataclass
class GroupTime:
    group: str
    jobs: int
    cpu: float           # seconds
    measured_here: int   # jobs timed from their own finished run in OUT/runs
    source: str


def finished_cpu(rundir, nprocs):
    """CPU seconds of a finished run in rundir (its loop times x the ranks), or None."""
    log = rundir / "log.lammps"
    if not log.exists():
        return None
    text = log.read_text(errors="replace")
    if "Total wall time" not in text:
        return None
    loops = lammpsrun.loop_seconds(text)
    return sum(loops) * nprocs if loops else None


def group_times(plan, out=None):
    """GroupTime of each group of plan (a jobs.Plan), in the order of its jobs."""
    table = MEASURED.get(plan.mode, {})
    groups = {}
    for job in plan.jobs:
        groups.setdefault(job.group, []).append(job)
    times = []
    for group, jobs in groups.items():
        cpu_meas, steps_meas, source = table.get(group, (None, None, "not measured"))
        rate = cpu_meas / steps_meas if cpu_meas else float("nan")
        cpu, here = 0.0, 0
        for job in jobs:
            done = finished_cpu(out / "runs" / job.tag, plan.nprocs) if out is not None else None
            if done is not None:
                cpu, here = cpu + done, here + 1
            else:
                cpu += rate * job.steps
        times.append(GroupTime(group, len(jobs), cpu, here, source))
    return times


def clock(seconds):
    """1 h 05 min, 12 min, 45 s"""
    if seconds != seconds:
        return "?"
    if seconds < 90:
        return f"{seconds:.0f} s"
    minutes = round(seconds / 60)
    return f"{minutes // 60} h {minutes % 60:02d} min" if minutes >= 60 else f"{minutes} min"


def plan_table(plan, cores, out=None):
    """The lines --plan prints: per group its jobs, CPU time and wall time on cores, and the
    total; then where each group's time comes from."""
    times = group_times(plan, out)
    cores = max(1, cores)
    lines = [f"estimated time ({plan.mode} mode, {cores} core(s) in use):",
             f"  {'group':12s} {'jobs':>4s} {'CPU time':>12s} {'wall time':>12s}"]
    for t in times:
        lines.append(f"  {t.group:12s} {t.jobs:4d} {clock(t.cpu):>12s} {clock(t.cpu / cores):>12s}"
                     + (f"   ({t.measured_here} timed from their runs here)" if t.measured_here else ""))
    cpu = sum(t.cpu for t in times)
    lines.append(f"  {'total':12s} {sum(t.jobs for t in times):4d} {clock(cpu):>12s} {clock(cpu / cores):>12s}")
    lines.append("measured in:")
    sources = {}
    for t in times:
        sources.setdefault(t.source, []).append(t.group)
    lines += [f"  {', '.join(groups)}: {source}" for source, groups in sources.items()]
    return "\n".join(lines)
