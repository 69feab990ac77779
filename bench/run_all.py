#!/usr/bin/env python3
"""SPAM's benchmarks, one command, one Markdown report.  Not a test: nothing asserts on time.

    PYTHONPATH=build/python python3 bench/run_all.py [--quick] [--only peer,rate,scaling,ranks,threads]
    PYTHONPATH=build/python python3 bench/run_all.py --only fluctuations

Every figure is a ratio or a rate measured side by side in the same run, the median of several
interleaved repetitions:

  peer     one spam/vdw force evaluation and one spam/rk4 step / one step of LAMMPS's SPH package
           (sph/rhosum + sph/taitwater + fix sph, cutoff 10 = H) on the same particles: N = 2500
           in L = 50 at rho = 1, and a liquid variant at rho = 1.69
  rate     neighbour pairs per second and core in each pass, from the pass shares of a perf
           profile (callgrind's instruction shares if perf is missing) and the evaluation time
  scaling  CPU time per particle and RK4 step and peak memory per particle, N = 2500 ... 10^6
  ranks    1 and 2 MPI ranks at N = 40000 (strong scaling), results compared to round-off
  threads  spam/vdw/omp on 1 and 2 OpenMP threads at N = 2500 and 40000, likewise compared
  timestep the paper's Fig. 7 oscillation on 2 cores: time to solution, and the oscillation
           period and energy drift for dt = 0.05 ... 0.3 from the same deformed drop
  peer3d   as peer, in 3d: N = 8000 on a periodic simple cubic lattice (spacing 2, m = 12,
           rho = 1.5: 65 neighbours within h = 5, 524 within H = 10 = the peer's cutoff)
  ranks3d  1 and 2 MPI ranks on the 3d lattice at N = 103823 (47^3)
  scaling3d CPU time and peak memory per particle in 3d, N = 8000 ... 10^6
  kernels  one spam/vdw force evaluation with each kernel (lucy, wendland/c2, wendland/c4) on the
           same particles and neighbour list (2d liquid at rho = 1.69, the 3d lattice), against
           Lucy's and the SPH peer's step, and its instructions (callgrind) against Lucy's
  simd     the vector paths of the long-range pass (SPAM_SIMD = none, avx2, avx512, as far as the
           CPU goes) on the same particles in one process: one force evaluation and the
           long-range pass's pairs per second (pass shares from perf), 2d liquid and 3d lattice
  fluctuations  an RK4 step with fix spam/rk4 fluctuations (KB = 0.05 T-units per particle of
           mass 1) against one without and the SPH peer's step, on the same particles (2d liquid
           at rho = 1.69, the 3d lattice), with the friction's iterations per step
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
from spam_analysis.reproduce import lammpsrun  # noqa: E402  (the binary, mpirun, the environment, log parsing)
from spam_analysis.lammpsio import read_log  # noqa: E402

LMP = lammpsrun.lmp_path()

# a periodic square lattice at density rho in an L x L box, RK4-ready SPAM fluid; positions
# perturbed and velocities random (both independent of the rank count) so that no sum is special
SYSTEM = """
units           lj
dimension       2
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sq {rho}
region          box block 0 {L} 0 {L} -0.5 0.5 units box
create_box      1 box
create_atoms    1 box
mass            * 1.0
variable        dx atom 0.1*sin(12.9898*x+78.233*y)
variable        dy atom 0.1*cos(39.346*x+11.135*y)
displace_atoms  all move v_dx v_dy 0 units box
velocity        all create 0.5 4712 dist gaussian loop geom
neighbor        1.0 bin
timestep        0.05
"""
H_SHORT, H_LONG = 5.0, 10.0     # h and H of the benchmark fluid
SPAM = f"""
pair_style      spam/vdw h {H_SHORT} H {H_LONG}
pair_coeff      * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
"""
SPAM_FORCE = SPAM + "set group all sph/e 1.5\n"    # no integrator (fix nve is refused): one evaluation per step
SPAM_RK4 = SPAM + "fix int all spam/rk4 temp 1.5\n"                          # four per step
PEER = """
pair_style      hybrid/overlay sph/rhosum 1 sph/taitwater
pair_coeff      * * sph/rhosum 10.0
pair_coeff      * * sph/taitwater {rho} 10.0 1.0 10.0
set             group all sph/rho {rho}
fix             int all sph
"""
THERMO = "thermo_style custom step pe ke press\nthermo_modify format float %.15g norm no\n"


LOGS = Path(tempfile.mkdtemp(prefix="spam-bench-"))


def lammps_instance(script, args=()):
    """A LAMMPS instance set up with script, logging to its own file (for the timer breakdown)."""
    from lammps import lammps
    log = LOGS / f"log.{len(list(LOGS.iterdir()))}"
    lmp = lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite", *args])
    lmp.logfile = log
    for line in script.strip().splitlines():
        lmp.command(line)
    lmp.command("run 0 post no")
    return lmp


def pair_seconds(log):
    """Pair time (average over ranks) of the last run in a LAMMPS log's timing breakdown."""
    return lammpsrun.timer_seconds(log.read_text(), "Pair")[-1]


def seconds_per_step(lmp, steps):
    """(wall seconds per step, seconds per step in the pair style's compute)"""
    start = time.perf_counter()
    lmp.command(f"run {steps} pre no post yes")
    wall = (time.perf_counter() - start) / steps
    return wall, pair_seconds(lmp.logfile) / steps


def interleaved_medians(cases, reps, pair=False):
    """cases: name -> (lammps instance, steps per repetition); wall seconds per step (or the
    pair style's seconds per step where pair, True or a predicate of the name, holds), median
    over interleaved repetitions."""
    use_pair = pair if callable(pair) else (lambda name: pair)
    times = {name: [] for name in cases}
    for _ in range(reps):
        for name, (lmp, steps) in cases.items():
            times[name].append(seconds_per_step(lmp, steps)[1 if use_pair(name) else 0])
    return {name: statistics.median(t) for name, t in times.items()}


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


PEER_HEADER = ["system", "spam/vdw force (ms)", "/ peer", "spam/rk4 step (ms)", "/ peer", "SPH peer step (ms)"]


def peer_row(label, base, rho, reps, steps, rk4_steps):
    """One row of the peer table: spam force evaluation, spam RK4 step and SPH peer step on the
    particles of the script base, median of reps interleaved repetitions."""
    cases = {"force": (lammps_instance(base + SPAM_FORCE), steps),
             "rk4": (lammps_instance(base + SPAM_RK4), rk4_steps),
             "peer": (lammps_instance(base + PEER.format(rho=rho)), steps)}
    natoms = cases["peer"][0].get_natoms()
    med = interleaved_medians(cases, reps, pair=lambda name: name == "force")
    for lmp, _ in cases.values():
        lmp.close()
    peer = med["peer"]
    return [f"{label} (N = {natoms})", f"{1e3 * med['force']:.2f}", f"**{med['force'] / peer:.2f}**",
            f"{1e3 * med['rk4']:.2f}", f"**{med['rk4'] / peer:.2f}**", f"{1e3 * peer:.2f}"]


def bench_peer(quick):
    reps, steps = (3, 10) if quick else (9, 20)
    rows = [peer_row(label, SYSTEM.format(rho=rho, L=50), rho, reps, steps, max(1, steps // 4))
            for label, rho in (("rho = 1", 1.0), ("liquid, rho = 1.69", 1.69))]
    return table(PEER_HEADER, rows) + (
        f"\n\nserial, median of {reps} interleaved repetitions.  force: the time in pair spam/vdw "
        "(LAMMPS's Pair timer) of a step without integrator, i.e. one force evaluation without neighbour-list "
        "builds; rk4 and peer: wall time of a whole step, neighbour-list builds included (the peer "
        "builds a full and a half list, spam one half list)")


PASSES = ("long_range_pass", "gradient_pass", "short_range_force_pass")
PASS_OF_FUNCTION = {"long_range_pass_avx2": "long_range_pass", "long_range_pass_avx512": "long_range_pass",
                    "split_blocks_avx512": "long_range_pass"}


def pass_shares(script_path, workdir):
    """Share of the pair style's time in each pass: perf sampling (time), else callgrind (Ir)."""
    if shutil.which("perf"):
        data = workdir / "perf.data"
        subprocess.run(["perf", "record", "-q", "-o", str(data), str(LMP), "-in", str(script_path), "-log", "none",
                        "-screen", "none"], check=True, capture_output=True)
        report = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--stdio", "-g", "none"],
                                capture_output=True, text=True).stdout
        tool = "perf samples"
    else:
        out = workdir / "cg.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(LMP), "-in",
                        str(script_path), "-log", "none", "-screen", "none"], check=True, capture_output=True)
        report = subprocess.run(["callgrind_annotate", str(out)], capture_output=True, text=True).stdout
        tool = "callgrind instructions"
    shares = dict.fromkeys(PASSES, 0.0)
    for line in report.splitlines():
        m = re.match(r"\s*([\d.,]+)\s*(?:\(\s*([\d.]+)%\))?.*PairSPAMVdw::(\w+)", line)
        # pass 1 runs as long_range_pass_avx2/avx512 and splits with split_blocks_avx512
        name = m and PASS_OF_FUNCTION.get(m.group(3), m.group(3))
        if not m or name not in shares:
            continue
        value = float(m.group(2) if m.group(2) else m.group(1).rstrip("%").replace(",", ""))
        shares[name] += value
    total = sum(shares.values())
    return {k: v / total for k, v in shares.items()}, tool


def pair_counts(lmp):
    """Pairs i < j closer than H and closer than h in the current state."""
    import numpy as np
    x = lmp.numpy.extract_atom("x")[: lmp.extract_setting("nlocal"), :2].copy()
    box = lmp.extract_box()
    length = np.array(box[1][:2]) - np.array(box[0][:2])
    counts = {"H": 0, "h": 0}
    for i in range(len(x)):
        d = x[i + 1:] - x[i]
        d -= length * np.round(d / length)
        rsq = (d ** 2).sum(axis=1)
        counts["H"] += int((rsq < H_LONG ** 2).sum())
        counts["h"] += int((rsq < H_SHORT ** 2).sum())
    return counts


def bench_rate(quick):
    from lammps import lammps  # noqa: F401  (the module must be importable)
    base = SYSTEM.format(rho=1.0, L=50)
    lmp = lammps_instance(base + SPAM_FORCE)
    counts = pair_counts(lmp)
    t_eval = interleaved_medians({"force": (lmp, 20)}, 3 if quick else 7, pair=True)["force"]
    lmp.close()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        script = tmp / "in.profile"
        script.write_text(base + SPAM_FORCE + f"run {20 if quick else 200}\n")
        shares, tool = pass_shares(script, tmp)
    pairs = {"long_range_pass": counts["H"], "gradient_pass": counts["h"], "short_range_force_pass": counts["h"]}
    # flops per pair counted from the source (a sqrt counted as one); bytes: operands per pair
    # (j's index, x, v, type, the scattered sums read and written; mostly L1/L2 hits)
    flops = {"long_range_pass": 55, "gradient_pass": 40, "short_range_force_pass": 35}
    bytes_ = {"long_range_pass": 100, "gradient_pass": 112, "short_range_force_pass": 124}
    rows = []
    for name in PASSES:
        seconds = shares[name] * t_eval
        rate = pairs[name] / seconds
        rows.append([name, f"{pairs[name]}", f"{1e3 * seconds:.2f}", f"{rate / 1e6:.0f}",
                     f"{flops[name] * rate / 1e9:.1f}", f"{bytes_[name] * rate / 1e9:.1f}"])
    return table(["pass", "pairs", "ms", "Mpairs/s/core", "GFlop/s", "GB/s"], rows) + (
        f"\n\nN = 2500, rho = 1, serial; pass shares from {tool}, evaluation {1e3 * t_eval:.2f} ms")


def run_lmp(script, nprocs=1, args=(), workdir=None):
    """Run build/lmp in a child process; returns (log text, peak RSS in kB of the child)."""
    workdir = Path(workdir or tempfile.mkdtemp())
    (workdir / "in.bench").write_text(script)
    cmd = lammpsrun.lmp_command("in.bench", nprocs, ["-log", "log.lammps", "-screen", "none", *args])
    proc = subprocess.Popen(cmd, cwd=workdir, env=lammpsrun.clean_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"lmp failed: {proc.stderr.read().decode()[-2000:]}")
    return (workdir / "log.lammps").read_text(), usage.ru_maxrss


loop_seconds = lammpsrun.loop_seconds


def last_thermo(log):
    return list(read_log(log)[-1].data[-1])


def rk4_script(n, steps):
    """n x n particles at rho = 1, then steps RK4 steps after a run 0 (setup timed apart)"""
    return SYSTEM.format(rho=1.0, L=n) + SPAM_RK4 + THERMO + f"thermo {max(1, steps)}\nrun 0\nrun {steps}\n"


def scaling_table(sizes, natoms_of, steps_of, script_of, what):
    """CPU time per RK4 step and per particle-step, and peak memory, for each system size"""
    rows = []
    for n in sizes:
        natoms, steps = natoms_of(n), steps_of(n)
        log, rss = run_lmp(script_of(n, steps))
        seconds = loop_seconds(log)[-1] / steps
        rows.append([f"{natoms:,}", steps, f"{1e3 * seconds:.1f}", f"{1e6 * seconds / natoms:.2f}",
                     f"{rss / 1024:.0f}", f"{rss * 1024 / natoms:.0f}"])
    return table(["N", "RK4 steps", "ms / step", "us / (particle step)", "peak RSS (MB)", "bytes / particle"],
                 rows) + f"\n\nserial, {what}; peak RSS of the whole lmp process"


def bench_scaling(quick):
    return scaling_table((50, 100, 200) if quick else (50, 100, 200, 400, 800, 1000), lambda n: n * n,
                         lambda n: max(3, min(20, 2_000_000 // (n * n))), rk4_script,
                         "rho = 1 periodic square lattice")


def ranks_table(script, steps, reps, natoms):
    """1 and 2 MPI ranks on the same RK4 script: time per step, speed-up, and how far apart the
    final thermo values are"""
    times, states = {}, {}
    for nprocs in (1, 2):
        runs = [run_lmp(script, nprocs) for _ in range(reps)]
        times[nprocs] = statistics.median(loop_seconds(log)[-1] / steps for log, _ in runs)
        states[nprocs] = last_thermo(runs[0][0])
    diff = max(abs(a - b) / max(abs(a), 1e-300) for a, b in zip(states[1][1:], states[2][1:]))
    return table(["MPI ranks", "ms / RK4 step", "speed-up"],
                 [[p, f"{1e3 * t:.1f}", f"**{times[1] / t:.2f}**"] for p, t in times.items()]) + (
        f"\n\nN = {natoms:,}; largest relative difference of pe, ke, press after {steps} steps: {diff:.1e}")


def bench_ranks(quick):
    n = 100 if quick else 200
    steps = 4 if quick else 10
    return ranks_table(rk4_script(n, steps), steps, 1 if quick else 3, n * n)


def bench_threads(quick):
    rows = []
    note = []
    for n in ((50, 100) if quick else (50, 200)):
        steps = 20 if n == 50 else 5
        script = rk4_script(n, steps)
        times, states = {}, {}
        for threads in (0, 1, 2):
            args = ["-sf", "omp", "-pk", "omp", str(threads)] if threads else []
            runs = [run_lmp(script, 1, args) for _ in range(1 if quick else 3)]
            times[threads] = statistics.median(loop_seconds(log)[-1] / steps for log, _ in runs)
            states[threads] = last_thermo(runs[0][0])
        diff = max(abs(a - b) / max(abs(a), 1e-300) for a, b in zip(states[0][1:], states[2][1:]))
        for threads, t in times.items():
            label = "spam/vdw (serial)" if threads == 0 else f"spam/vdw/omp, {threads} thread{'s' * (threads > 1)}"
            rows.append([f"{n * n:,}", label, f"{1e3 * t:.1f}", f"**{times[1] / t:.2f}**"])
        note.append(f"N = {n * n:,}: 2 threads vs serial, largest relative difference {diff:.1e}")
    return table(["N", "style", "ms / RK4 step", "speed-up over 1 thread"], rows) + "\n\n" + "; ".join(note)


FREE_OSCILLATION = """
read_restart    deformed.restart
comm_modify     vel yes
neighbor        1.0 bin
timestep        {dt}
fix             int all spam/rk4
compute         shape all spam/shape rhomin 0.5
thermo_style    custom step time f_int[3] c_shape[3] c_shape[4]
thermo_modify   norm no format float %.12g
thermo          {every}
run             {steps}
"""


def bench_timestep(quick):
    """Fig. 7 on 2 cores: prepare, deform (examples/oscillation), then the free oscillation for
    t_free at several dt from the same deformed state; tau and the energy drift against dt."""
    from spam_analysis.fits import fit_period_xy

    source = (REPO / "examples/oscillation/in.oscillation").read_text()
    marker = "run             ${nosc}"
    assert source.count(marker) == 1, "examples/oscillation/in.oscillation changed: update bench_timestep"
    prepare = source.replace(marker, "write_restart   deformed.restart")
    n, nprep, nrelax, nave, t_free = (625, 2000, 1000, 500, 300.0) if quick else (2500, 6000, 4000, 2000, 600.0)
    threads = ["-sf", "omp", "-pk", "omp", "2"]
    work = Path(tempfile.mkdtemp(prefix="spam-dt-"))
    start = time.perf_counter()
    run_lmp(prepare, 1, [*threads, "-var", "N", str(n), "-var", "nprep", str(nprep), "-var", "nrelax",
                         str(nrelax), "-var", "nave", str(nave)], work)
    t_prepare = time.perf_counter() - start
    rows, results = [], {}
    for dt in (0.05, 0.1, 0.15, 0.2, 0.3):
        steps = int(round(t_free / dt))
        every = max(1, int(round(1.0 / dt)))
        start = time.perf_counter()
        try:
            log, _ = run_lmp(FREE_OSCILLATION.format(dt=dt, every=every, steps=steps), 1, threads, work)
        except RuntimeError as err:
            rows.append([dt, steps, "—", "—", "—", f"stopped: {str(err).strip().splitlines()[-1][:60]}"])
            continue
        wall = time.perf_counter() - start
        block = read_log(log)[-1]
        fit = fit_period_xy(block["Time"], block["c_shape[3]"], block["c_shape[4]"])
        energy = block["f_int[3]"]
        results[dt] = (fit.tau, (energy[-1] - energy[0]) / abs(energy[0]))
        rows.append([dt, steps, f"{wall:.0f}", f"{fit.tau:.2f}", f"{results[dt][1]:.2e}", ""])
    ref_tau, ref_drift = results.get(0.05, (float("nan"), float("nan")))
    for row in rows:
        if row[0] in results:
            row[5] = f"tau {100 * (results[row[0]][0] / ref_tau - 1):+.2f} %"
    return table(["dt", "RK4 steps", "wall (s)", "period tau", "energy drift", "vs dt = 0.05"], rows) + (
        f"\n\nN = {n}, free oscillation for t = {t_free:g} after the Eq. (18) deformation; preparation "
        f"({nprep} + {nrelax} steps at dt = 0.05) {t_prepare:.0f} s; 2 OpenMP threads (spam/vdw/omp)")


# the 3d benchmark fluid: n^3 particles of mass 12 on a simple cubic lattice of spacing 2
SYSTEM3D = """
units           lj
dimension       3
atom_style      sph
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sc 0.125
region          box block 0 {L} 0 {L} 0 {L} units box
create_box      1 box
create_atoms    1 box
mass            * 12.0
variable        dx atom 0.2*sin(12.9898*x+78.233*y+37.719*z)
variable        dy atom 0.2*cos(39.346*x+11.135*y+83.155*z)
variable        dz atom 0.2*sin(73.156*x+52.235*y+9.151*z)
displace_atoms  all move v_dx v_dy v_dz units box
velocity        all create 0.5 4712 dist gaussian loop geom
neighbor        1.0 bin
neigh_modify    one 4000 page 400000
timestep        0.05
"""


def system3d(n):
    return SYSTEM3D.format(L=2 * n)


def bench_peer3d(quick):
    reps, steps = (3, 2) if quick else (7, 4)
    row = peer_row("3d, rho = 1.5", system3d(20), 1.5, reps, steps, 1)
    return table(PEER_HEADER, [row]) + (
        f"\n\nserial, median of {reps} interleaved repetitions, as in the 2d peer section")


def rk4_script3d(n, steps):
    return system3d(n) + SPAM_RK4 + THERMO + f"thermo {max(1, steps)}\nrun 0\nrun {steps}\n"


def bench_ranks3d(quick):
    n = 30 if quick else 47
    steps = 2 if quick else 3
    return ranks_table(rk4_script3d(n, steps), steps, 1 if quick else 2, n ** 3) + " (the 3d lattice)"


def bench_scaling3d(quick):
    return scaling_table((20, 30) if quick else (20, 47, 100), lambda n: n ** 3,
                         lambda n: 2 if n < 100 else 1, rk4_script3d, "the 3d lattice above")


KERNELS = ("lucy", "wendland/c2", "wendland/c4")


def kernel_force(kernel):
    return SPAM_FORCE.replace(f"H {H_LONG}\n", f"H {H_LONG} kernel {kernel}\n", 1)


def instructions_per_evaluation(script, evaluations):
    """callgrind's count of the instructions in PairSPAMVdw::compute per force evaluation:
    repeatable whatever else the machine runs"""
    work = Path(tempfile.mkdtemp(dir=LOGS))
    (work / "in.bench").write_text(script)
    out = work / "callgrind.out"
    proc = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                           "--toggle-collect=LAMMPS_NS::PairSPAMVdw::compute(int, int)",
                           str(LMP), "-in", "in.bench", "-log", "none", "-screen", "none"],
                          cwd=work, capture_output=True, text=True, env=lammpsrun.clean_env())
    found = re.search(r"Collected : (\d+)", proc.stderr)
    return int(found.group(1)) / evaluations if proc.returncode == 0 and found else float("nan")


def kernel_rows(label, base, rho, reps, steps, count_steps):
    cases = {k: (lammps_instance(base + kernel_force(k)), steps) for k in KERNELS}
    cases["peer"] = (lammps_instance(base + PEER.format(rho=rho)), steps)
    natoms = cases["peer"][0].get_natoms()
    med = interleaved_medians(cases, reps, pair=lambda name: name != "peer")
    for lmp, _ in cases.values():
        lmp.close()
    have_valgrind = shutil.which("valgrind") is not None
    counts = {k: instructions_per_evaluation(base + kernel_force(k) + f"run {count_steps}\n",
                                             1 + count_steps) if have_valgrind else float("nan")
              for k in KERNELS}
    return [[f"{label} (N = {natoms})", k, f"{1e3 * med[k]:.2f}", f"**{med[k] / med['lucy']:.3f}**",
             f"{med[k] / med['peer']:.2f}", f"{counts[k] / 1e6:.1f}", f"**{counts[k] / counts['lucy']:.3f}**"]
            for k in KERNELS]


def bench_kernels(quick):
    reps, steps = (3, 10) if quick else (9, 20)
    rows = kernel_rows("2d liquid, rho = 1.69", SYSTEM.format(rho=1.69, L=50), 1.69, reps, steps, 2)
    rows += kernel_rows("3d, rho = 1.5", system3d(14 if quick else 20), 1.5, reps, max(1, steps // 5), 1)
    header = ["system", "kernel", "force (ms)", "/ lucy", "/ SPH peer step", "instructions (10^6)", "/ lucy"]
    return table(header, rows) + (
        f"\n\nserial, median of {reps} interleaved repetitions of the time in pair spam/vdw of a step "
        "without integrator (one force evaluation, no neighbour-list build), the same particles and "
        "neighbour list for each kernel; instructions: callgrind's count in PairSPAMVdw::compute per "
        "evaluation, independent of the machine's load")


SPAM_RK4_FLUCTUATING = SPAM + "fix int all spam/rk4 temp 1.5 fluctuations 0.05 4711\n"


def fluctuation_rows(label, base, rho, reps, steps):
    cases = {"rk4": (lammps_instance(base + SPAM_RK4), steps),
             "fluctuations": (lammps_instance(base + SPAM_RK4_FLUCTUATING), steps),
             "peer": (lammps_instance(base + PEER.format(rho=rho)), 4 * steps)}
    natoms = cases["peer"][0].get_natoms()
    med = interleaved_medians(cases, reps)
    iterations = cases["fluctuations"][0].extract_fix("int", 0, 1, 7)
    for lmp, _ in cases.values():
        lmp.close()
    return [f"{label} (N = {natoms})", f"{1e3 * med['rk4']:.2f}", f"{1e3 * med['fluctuations']:.2f}",
            f"**{med['fluctuations'] / med['rk4']:.2f}**", f"{med['fluctuations'] / med['peer']:.2f}",
            f"{iterations:.0f}"]


def bench_fluctuations(quick):
    reps, steps = (3, 4) if quick else (7, 10)
    rows = [fluctuation_rows("2d liquid, rho = 1.69", SYSTEM.format(rho=1.69, L=50), 1.69, reps, steps),
            fluctuation_rows("3d, rho = 1.5", system3d(14 if quick else 20), 1.5, reps, max(1, steps // 4))]
    header = ["system", "rk4 step (ms)", "with fluctuations (ms)", "/ rk4", "/ SPH peer step",
              "friction iterations"]
    return table(header, rows) + (
        f"\n\nserial, median of {reps} interleaved repetitions of the wall time of a whole step "
        "(neighbour-list builds included), the same particles for each case")


SIMD_LEVELS = ("none", "avx2", "avx512")


def simd_levels(lmp):
    """The vector paths this CPU runs, from what the pair style printed at the last run."""
    best = re.findall(r"Pair spam/vdw: vector instructions (\w+) \(the best", lmp.logfile.read_text())[-1]
    return SIMD_LEVELS[:SIMD_LEVELS.index(best) + 1]


def pairs_within(lmp, cut):
    """Pairs i < j closer than cut in the current state (any dimension, periodic box)."""
    import numpy as np
    dim = lmp.extract_setting("dimension")
    x = lmp.numpy.extract_atom("x")[: lmp.extract_setting("nlocal"), :dim].copy()
    box = lmp.extract_box()
    length = np.array(box[1][:dim]) - np.array(box[0][:dim])
    count = 0
    for i in range(len(x)):
        d = x[i + 1:] - x[i]
        d -= length * np.round(d / length)
        count += int(((d ** 2).sum(axis=1) < cut ** 2).sum())
    return count


def simd_rows(label, base, reps, steps):
    lmp = lammps_instance(base + SPAM_FORCE)
    levels = simd_levels(lmp)
    pairs = pairs_within(lmp, H_LONG)
    times = {level: [] for level in levels}
    try:
        for _ in range(reps):
            for level in levels:
                os.environ["SPAM_SIMD"] = level    # read when a run starts (pre yes)
                lmp.command(f"run {steps} pre yes post yes")
                times[level].append(pair_seconds(lmp.logfile) / steps)
        rows = []
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            script = tmp / "in.profile"
            script.write_text(base + SPAM_FORCE + f"run {10 * steps}\n")
            for level in levels:
                os.environ["SPAM_SIMD"] = level
                shares, _ = pass_shares(script, tmp)
                t_eval = statistics.median(times[level])
                t_long = shares["long_range_pass"] * t_eval
                rows.append([f"{label} (N = {lmp.get_natoms()})", level, f"{1e3 * t_eval:.2f}",
                             f"**{statistics.median(times['none']) / t_eval:.2f}**",
                             f"{pairs / t_long / 1e6:.0f}", f"{shares['long_range_pass']:.2f}"])
    finally:
        os.environ.pop("SPAM_SIMD", None)
        lmp.close()
    return rows


def bench_simd(quick):
    reps, steps = (3, 10) if quick else (9, 20)
    rows = simd_rows("2d liquid, rho = 1.69", SYSTEM.format(rho=1.69, L=50), reps, steps)
    rows += simd_rows("3d, rho = 1.5", system3d(14 if quick else 20), reps, max(1, steps // 5))
    header = ["system", "SPAM_SIMD", "force (ms)", "speed-up", "long-range Mpairs/s/core", "long-range share"]
    return table(header, rows) + (
        f"\n\nserial, median of {reps} interleaved repetitions of the time in pair spam/vdw of a step "
        "without integrator (one force evaluation), the same particles and neighbour list for each path, "
        "in one process; speed-up over none (the build's own SSE2 code); pairs: i < j closer than H; "
        "the long-range pass's share of the evaluation from a perf profile of each path")


SECTIONS = {"peer": bench_peer, "rate": bench_rate, "scaling": bench_scaling, "ranks": bench_ranks,
            "threads": bench_threads, "timestep": bench_timestep, "peer3d": bench_peer3d,
            "ranks3d": bench_ranks3d, "scaling3d": bench_scaling3d, "kernels": bench_kernels,
            "fluctuations": bench_fluctuations, "simd": bench_simd}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions and smaller systems")
    parser.add_argument("--only", default=",".join(SECTIONS), help="comma-separated sections")
    args = parser.parse_args()
    if not LMP.exists():
        sys.exit(f"{LMP} not found: run tools/setup.sh first")
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    print(f"# SPAM benchmarks — {time.strftime('%d %b %Y')}, {os.cpu_count()} cores ({cpu})\n")
    for name in args.only.split(","):
        start = time.perf_counter()
        print(f"## {name}\n\n{SECTIONS[name](args.quick)}\n\n({time.perf_counter() - start:.0f} s)\n", flush=True)


if __name__ == "__main__":
    main()
