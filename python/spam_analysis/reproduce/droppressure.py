"""The mechanical pressures of a drop of examples/drops/in.drops, beside the EOS pressures its
Laplace analysis uses (issue 11, item 4; doc/notes/reproduce.md, "Fig. 6 redone").

compute spam/radial takes p_l and p_g from the particles' equation-of-state pressures p_i,
interpolated with the kernel.  Mechanical equilibrium holds for the pressure of the forces
(the virial and the momentum flux), which is what the slab measures.  analyse() rebuilds the
snapshots of a run's averaging window (drops.dump) in LAMMPS (positions, velocities, each
particle's temperature to 1e-3 by spam_temp), evaluates the forces once (run 0) and sums
compute stress/atom (s, pressure x area, LAMMPS's sign) over

- the core, r < 1.2 h about the drop's centre: p_core = -sum (s_xx + s_yy)/2 / (pi r_core^2);
- the vapour, r > R + 2H: the same sum over the area of the box beyond R + 2H;
- the bulk interior between the core and r_in = r_90 - H (r_90: where the radial profile is
  90 % liquid, so that no pair of an interior atom reaches into the interface): the anisotropy
  term A = int (P_rr - P_tt)/r dr = sum_i (P_rr - P_tt)_i A_i / (2 pi r_i^2).  Force balance
  in polar components, dP_rr/dr = -(P_rr - P_tt)/r, makes P_rr(r_core) - p_vapour the integral
  of (P_rr - P_tt)/r over r > r_core: the interface gives gamma/R, a frozen, anisotropic
  liquid (doc/notes/slab.md) adds A.

gamma_mech = (p_core - p_vapour) R with the run's equimolar R (drops.laplace), and
gamma_mech_interface = (p_core - p_vapour - A) R.  gamma_jump = R int (P_rr - P_tt)/r dr from
max(r_in, r_core) to R + 2H: the same Laplace jump through the interface by force balance, read
from the interface's stresses instead of the small core's pressure, which a large drop's flow
moves.  gamma_stress = int (P_rr - P_tt) dr from max(r_in, 0) to R + 2H, the tension of the
interface and of whatever anisotropic stress lies in that annulus (nothing of the bulk phases'
anisotropy is subtracted, unlike the slab's gamma_excess): it needs no bulk pressure either, but
it is not gamma at R ~ 5w, where the per-atom stresses' tension and compression lobes lie R/7
apart and the integrals with weights 1 and R/r differ by 25 % (doc/notes/reproduce.md, "Fig. 6
drops with the Wendland C2 kernel").
In a homogeneous region the per-atom stresses sum to its pressure times its area however each
pair's virial is split, so the results are flagged (core_clear) unless the core lies H inside
r_90.

    PYTHONPATH=python:build/python /usr/bin/python3 -m spam_analysis.reproduce.droppressure RUN_DIR...

RUN_DIR: a run folder of the reproduction (runs/<tag>, with command, drops.dump, drops.profile
and drops.laplace).  The table is printed and also written to ./drop_pressure.json.  Needs the
lammps module (build/python); analysis_fig6 calls analyse() for the circular fig6 drops when it
can import it.
"""
import json
import re
import sys
from pathlib import Path

import numpy as np

from .. import outputs
from ..lammpsio import read_ave_time, read_ave_time_scalar, read_dump
from .scripts import script_defaults, script_path

T_STEP = 1e-3          # resolution of the particles' temperatures in the rebuilt state
RHO_TOLERANCE = 1e-5   # the rebuilt rho_i against the dump's (written with 8 digits)
SPAM_FIELDS = ("rho", "temp", "press")     # the rebuilt state's compute spam/atom, in this order
STRESS = outputs.PERATOM["stress/atom"]   # its compute stress/atom: xx, yy, zz, xy, xz, yz


def command_vars(run):
    """The -var settings of a run folder's command."""
    return dict(re.findall(r"--var (\w+) (\S+)", (Path(run) / "command").read_text()))


def script_vars(overrides):
    """in.drops' variables: its defaults updated by a run's -var settings."""
    return dict(script_defaults("drops"), **{k: str(x) for k, x in overrides.items()})


def pair_coeff(v):
    """in.drops' own pair_coeff arguments with the run's variables substituted."""
    line = re.search(r"^pair_coeff\s+\*\s+\*\s+(.*)$", script_path("drops").read_text(), re.M)
    return re.sub(r"\$\{(\w+)\}", lambda m: v[m.group(1)], line.group(1).split("#")[0]).strip()


def rebuild(snap, v, out):
    """A LAMMPS instance holding the snapshot of the 2d run with the Outputs out (its log: the
    mass, h, H and the dump's columns) and the -var settings v, its forces evaluated once."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    (xlo, xhi), (ylo, yhi) = snap.box[0][:2], snap.box[1][:2]
    for line in (f"units lj\ndimension 2\natom_style sph\natom_modify map array\nboundary p p p\n"
                 f"comm_modify vel yes\nregion box block {xlo} {xhi} {ylo} {yhi} -0.5 0.5 units box\n"
                 f"create_box 1 box").splitlines():
        lmp.command(line)
    n = len(snap["id"])
    x = np.column_stack([snap["x"], snap["y"], np.zeros(n)]).ravel()
    vel = np.column_stack([snap["vx"], snap["vy"], np.zeros(n)]).ravel()
    lmp.create_atoms(n, [int(i) for i in snap["id"]], [1] * n, x.tolist(), vel.tolist())
    for line in (f"mass * {out.setup.mass!r}\npair_style spam/vdw h {out.setup.h!r} H {out.setup.H!r} "
                 f"kernel {out.setup.kernel}\n"
                 f"pair_coeff * * {pair_coeff(v)}\nneighbor 1.0 bin\nneigh_modify one 4000").splitlines():
        lmp.command(line)
    levels = np.round(outputs.value(snap, out.peratom("spam/atom", "temp"), "the dump") / T_STEP).astype(int)
    lmp.command("group level empty")
    for lev in np.unique(levels):                # one group reused: LAMMPS allows 32
        ids = snap["id"][levels == lev]
        lmp.command("group level clear")
        lmp.command("group level id " + " ".join(str(int(i)) for i in ids))
        lmp.command(f"spam_temp level {lev * T_STEP}")
    for line in (f"compute spam all spam/atom {' '.join(SPAM_FIELDS)}\ncompute stress all stress/atom NULL\n"
                 "fix int all spam/rk4\nrun 0").splitlines():
        lmp.command(line)
    return lmp


def gather(lmp, name, ncols):
    return np.array(lmp.gather(name, 1, ncols)).reshape(-1, ncols)


def radial_minus_tangential(stress, d):
    """(P_rr - P_tt)_i x area_i from LAMMPS per-atom stresses (columns xx, yy, zz, xy, ...; the
    stress is minus the pressure) at offsets d = (dx, dy) from the centre:
    P_rr - P_tt = (P_xx - P_yy) cos 2theta + 2 P_xy sin 2theta."""
    theta = np.arctan2(d[:, 1], d[:, 0])
    xx, yy, xy = (stress[:, STRESS.index(k)] for k in ("xx", "yy", "xy"))
    return -((xx - yy) * np.cos(2 * theta) + 2.0 * xy * np.sin(2 * theta))


def annulus_integral(stress, d, lo, hi, power):
    """The integral of (P_rr - P_tt)/r^power dr over lo < r < hi from per-atom stresses
    (pressure x area, LAMMPS's sign) at offsets d: sum_i (P_rr - P_tt)_i A_i / (2 pi r_i^(1 + power)).
    power 1: the interior's anisotropy term A; power 0: the interfacial stress, whose integral
    across an interface between isotropic bulk phases is its mechanical tension."""
    r = np.hypot(d[:, 0], d[:, 1])
    inside = (r > lo) & (r < hi)
    return float(np.sum(radial_minus_tangential(stress, d)[inside] / (2.0 * np.pi * r[inside] ** (1 + power))))


def area_beyond(box, radius, n=800):
    """Area of the periodic cell (centred on the drop) farther than radius from its centre."""
    g = (np.arange(n) + 0.5) / n - 0.5                       # cell centres
    X, Y = np.meshgrid(g * box[0], g * box[1])
    return box[0] * box[1] * float(np.mean(np.hypot(X, Y) > radius))


def pressures(snap, v, R, out, r90=None):
    """Mechanical and EOS pressures of the core and the vapour of one snapshot of the run with
    the Outputs out, the interior's anisotropy term (NaN without a bulk interior,
    r_90 - H <= r_core, or without r90), the interfacial stress gamma_stress and the Laplace
    jump through the interface interface_jump (both NaN without r90)."""
    h, H = out.setup.h, out.setup.H
    lmp = rebuild(snap, v, out)
    x = gather(lmp, "x", 3)
    stress = gather(lmp, "c_stress", len(STRESS))
    spam = gather(lmp, "c_spam", len(SPAM_FIELDS))
    lmp.close()
    rho, p = (spam[:, SPAM_FIELDS.index(k)] for k in ("rho", "press"))
    rho_dump = outputs.value(snap, out.peratom("spam/atom", "rho"), "the dump")
    rho_error = float(np.max(np.abs(rho - rho_dump) / rho_dump))   # dump sorted by id
    if rho_error > RHO_TOLERANCE:
        raise RuntimeError(f"droppressure: the rebuilt state is not the run's (rho_i off by {rho_error:.1e})")
    box = np.array([snap.box[0][1] - snap.box[0][0], snap.box[1][1] - snap.box[1][0]])
    c = x[rho > 0.5, :2].mean(axis=0)         # the drop lies inside the box (no wrap) in these runs
    d = x[:, :2] - c
    d -= box * np.round(d / box)
    r = np.hypot(d[:, 0], d[:, 1])
    r_core, r_vap = 1.2 * h, R + 2.0 * H
    core, vap = r < r_core, r > r_vap
    trace = -(stress[:, STRESS.index("xx")] + stress[:, STRESS.index("yy")]) / 2.0
    r_in = np.nan if r90 is None else r90 - H
    aniso = annulus_integral(stress, d, r_core, r_in, 1) if r_in > r_core else np.nan
    # from the bulk liquid (or the centre) to the vapour: no bulk pressure in it
    tension = annulus_integral(stress, d, max(r_in, 0.0), r_vap, 0) if r90 is not None else np.nan
    jump = annulus_integral(stress, d, max(r_in, r_core), r_vap, 1) if r90 is not None else np.nan
    area_vap = area_beyond(box, r_vap)
    return dict(p_core_mech=trace[core].sum() / (np.pi * r_core ** 2), p_core_eos=p[core].mean(),
                interior_anisotropy=aniso, gamma_stress=tension, interface_jump=jump,
                p_vap_mech=trace[vap].sum() / area_vap if vap.any() else np.nan,
                p_vap_eos=p[vap].mean() if vap.any() else np.nan,
                T_core=outputs.value(snap, out.peratom("spam/atom", "temp"), "the dump")[core].mean(),
                rho_error=rho_error)


def inner_edge(r, rho, level=0.9):
    """r_90: the largest r inside which the profile stays above rho_g + level (rho(0) - rho_g)."""
    rho_g = rho[-max(3, len(rho) // 10):].mean()
    above = rho >= rho_g + level * (rho[0] - rho_g)
    return float(r[np.argmin(above)]) if not above.all() else float(r[-1])


def analyse(run, variables=None):
    """Per run: the pressures averaged over the snapshots of the averaging window (the last nave
    steps), the Laplace values of drops.laplace, gamma_mech, gamma_mech_interface, gamma_jump
    and gamma_stress, and the gammas of each snapshot.
    variables: the run's -var settings (default: read from its command)."""
    run = Path(run)
    v = script_vars(command_vars(run) if variables is None else variables)
    out = outputs.of_run(run / "log.lammps")
    lap = out.vector_values(read_ave_time_scalar(run / "drops.laplace"), "spam/radial", "drops.laplace")
    R = float(lap["R"][-1])
    prof = out.array_values(read_ave_time(run / "drops.profile"), "spam/radial", "drops.profile")
    r90 = inner_edge(prof["r"], prof["rho"])
    first = int(v["nprep"]) + int(v["nrun"]) - int(v["nave"])
    snaps = [s for s in read_dump(run / "drops.dump") if s.timestep >= first]
    each = [pressures(s, v, R, out, r90) for s in snaps]
    m = {k: float(np.mean([e[k] for e in each])) for k in each[0]}
    m["rho_error"] = max(e["rho_error"] for e in each)
    h, H = out.setup.h, out.setup.H
    m.update(R=R, r90=r90, h=h, snapshots=len(snaps), gamma_eos=float(lap["gamma"][-1]),
             p_l_laplace=float(lap["p_l"][-1]), p_g_laplace=float(lap["p_g"][-1]),
             core_clear=bool(1.2 * h + H <= r90))
    m["gamma_mech"] = (m["p_core_mech"] - m["p_vap_mech"]) * R
    m["gamma_mech_interface"] = (m["p_core_mech"] - m["p_vap_mech"] - m["interior_anisotropy"]) * R
    m["gamma_mech_snapshots"] = [float((e["p_core_mech"] - e["p_vap_mech"]) * R) for e in each]
    m["gamma_jump"] = m["interface_jump"] * R
    m["gamma_jump_snapshots"] = [float(e["interface_jump"] * R) for e in each]
    m["gamma_stress_snapshots"] = [e["gamma_stress"] for e in each]
    return m


def finished(run):
    """The run wrote its Laplace averages (drops.laplace has a data line)."""
    lap = Path(run) / "drops.laplace"
    lines = lap.read_text().strip().splitlines() if lap.exists() else []
    return bool(lines) and not lines[-1].startswith("#")


def main(dirs):
    print("| run | T | R/h | core clear | p_l (Laplace, EOS) | p_core EOS | p_core mech | p_g (Laplace, EOS) | "
          "p_vap EOS | p_vap mech | A | γ EOS (Laplace) | γ mech | γ mech − A R | γ jump | "
          "∫(P_rr − P_θθ) dr |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for run in map(Path, dirs):
        if not finished(run):
            print(f"| {run.name} | not finished |", flush=True)
            continue
        o = rows[run.name] = analyse(run)
        print(f"| {run.name} | {o['T_core']:.3f} | {o['R'] / o['h']:.2f} | {'yes' if o['core_clear'] else 'no'} | "
              f"{o['p_l_laplace']:.4f} | {o['p_core_eos']:.4f} | {o['p_core_mech']:.4f} | "
              f"{o['p_g_laplace']:.4f} | {o['p_vap_eos']:.4f} | {o['p_vap_mech']:.4f} | "
              f"{o['interior_anisotropy']:.4f} | {o['gamma_eos']:.3f} | {o['gamma_mech']:.3f} | "
              f"{o['gamma_mech_interface']:.3f} | {o['gamma_jump']:.3f} | {o['gamma_stress']:.3f} |", flush=True)
    return rows


if __name__ == "__main__":
    Path("drop_pressure.json").write_text(json.dumps(main(sys.argv[1:]), indent=1) + "\n")
