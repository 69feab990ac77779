"""The mechanical pressures of a drop of examples/drops/in.drops, beside the EOS pressures its
Laplace analysis uses (issue 11, item 4: doc/reproduce.md, "Fig. 6 redone").

compute spam/radial takes p_l and p_g from the particles' equation-of-state pressures p_i,
interpolated with the kernel.  Mechanical equilibrium, p_l - p_g = gamma/R, holds for the
pressure of the forces (the virial and the momentum flux), which is what the slab measures.
This script rebuilds the last snapshot of a run's drops.dump in LAMMPS (positions, velocities,
each particle's temperature to 1e-3 by spam_temp), evaluates the forces once (run 0) and sums
compute stress/atom over

- the core, r < 1.2 h about the drop's centre: p_core = -sum (s_xx + s_yy) / (2 pi r_core^2);
- the vapour, r > R + 2H: the same sum over the area of the box beyond R + 2H;

and prints, per run, the EOS values of the same regions (the mean p_i) and the Laplace gamma
of both: gamma_mech = (p_core - p_vapour) R with the run's equimolar R (drops.laplace).  In
a homogeneous region the per-atom stresses sum to the region's pressure times its area however
each pair's virial is split (doc/slab.md), so the core must lie H inside the interface.

    PYTHONPATH=python:build/python /usr/bin/python3 -m spam_analysis.droppressure RUN_DIR...

RUN_DIR: a run folder of the reproduction (runs/<tag>, with command, drops.dump and
drops.laplace).  Needs the lammps module (build/python); analysis_fig6 calls analyse() for the
fig6 drops when it can import it.
"""
import json
import re
import sys
from pathlib import Path

import numpy as np

from .jobs import script_defaults
from .lammpsio import read_ave_time_scalar, read_dump

COEFF = "eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0"   # in.drops' pair_coeff
T_STEP = 1e-3                                                       # resolution of the particles' T


def run_vars_defaults():
    """in.drops' variable defaults."""
    return script_defaults("drops")


def run_vars(run):
    """The script variables of a run: in.drops' defaults updated by the run's -var settings."""
    v = run_vars_defaults()
    text = (run / "command").read_text()
    v.update(re.findall(r"--var (\w+) (\S+)", text))
    return v


def rebuild(snap, v):
    """A LAMMPS instance holding the snapshot, its forces evaluated once."""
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
    for line in (f"mass * {2500.0 / float(v['N'])}\npair_style spam/vdw h {v['h']} H {v['H']}\n"
                 f"pair_coeff * * {COEFF} caloric {v['caloric']} work {v['work']}\n"
                 f"neighbor 1.0 bin\nneigh_modify one 4000").splitlines():
        lmp.command(line)
    levels = np.round(snap["c_spam[2]"] / T_STEP).astype(int)
    lmp.command("group level empty")
    for lev in np.unique(levels):                # one group reused: LAMMPS allows 32
        ids = snap["id"][levels == lev]
        lmp.command("group level clear")
        lmp.command("group level id " + " ".join(str(int(i)) for i in ids))
        lmp.command(f"spam_temp level {lev * T_STEP}")
    for line in ("compute spam all spam/atom rho temp press\ncompute stress all stress/atom NULL\n"
                 "fix int all spam/rk4\nrun 0").splitlines():
        lmp.command(line)
    return lmp


def gather(lmp, name, ncols):
    return np.array(lmp.gather(name, 1, ncols)).reshape(-1, ncols)


def pressures(snap, v, R):
    """Mechanical and EOS pressures of the core and the vapour of one snapshot."""
    h, H = float(v["h"]), float(v["H"])
    lmp = rebuild(snap, v)
    x = gather(lmp, "x", 3)
    stress = gather(lmp, "c_stress", 6)
    spam = gather(lmp, "c_spam", 3)
    lmp.close()
    rho, p = spam[:, 0], spam[:, 2]
    box = np.array([snap.box[0][1] - snap.box[0][0], snap.box[1][1] - snap.box[1][0]])
    c = x[rho > 0.5, :2].mean(axis=0)         # the drop lies inside the box (no wrap) in these runs
    d = x[:, :2] - c
    d -= box * np.round(d / box)
    r = np.hypot(d[:, 0], d[:, 1])
    r_core, r_vap = 1.2 * h, R + 2.0 * H
    g = np.linspace(-0.5, 0.5, 801)
    X, Y = np.meshgrid(g * box[0], g * box[1])
    area_vap = box[0] * box[1] * float(np.mean(np.hypot(X, Y) > r_vap))
    core, vap = r < r_core, r > r_vap
    trace = -(stress[:, 0] + stress[:, 1]) / 2.0
    # the interior's anisotropy: with sigma = -P in polar components, force balance is
    # dP_rr/dr = -(P_rr - P_tt)/r, so P_rr(r_core) - p_vapour = int_{r_core} (P_rr - P_tt)/r dr,
    # whose interface part is gamma/R; the part between r_core and R - 1.5 H (bulk liquid,
    # beyond the reach of the interface's pair virials) is what a frozen, anisotropic liquid
    # adds to the Laplace jump.  Per atom: int (P_rr - P_tt)/r dr = sum (P_rr - P_tt)_i A_i/(2 pi r_i^2).
    cs, sn = d[:, 0] / np.maximum(r, 1e-12), d[:, 1] / np.maximum(r, 1e-12)
    p_rr_minus_tt = -((stress[:, 0] - stress[:, 1]) * (cs * cs - sn * sn) + 4.0 * stress[:, 3] * cs * sn)
    r_in = R - 1.5 * H
    interior = (r > r_core) & (r < r_in)
    aniso = float(np.sum(p_rr_minus_tt[interior] / (2.0 * np.pi * r[interior] ** 2))) if r_in > r_core else np.nan
    return dict(p_core_mech=trace[core].sum() / (np.pi * r_core ** 2), p_core_eos=p[core].mean(),
                interior_anisotropy=aniso,
                p_vap_mech=trace[vap].sum() / area_vap if area_vap > 0 else np.nan,
                p_vap_eos=p[vap].mean() if vap.any() else np.nan, T_core=snap["c_spam[2]"][core].mean(),
                rho_check=np.max(np.abs(rho - snap["c_spam[1]"]) / snap["c_spam[1]"]))  # dump sorted by id


def analyse(run):
    """Per run: the pressures averaged over the snapshots of the averaging window (the last nave
    steps), the Laplace values of drops.laplace, and gamma_mech."""
    v = run_vars(run)
    lap = read_ave_time_scalar(run / "drops.laplace")
    R = float(lap["c_rad[3]"][-1])
    first = int(v["nprep"]) + int(v["nrun"]) - int(v["nave"])
    snaps = [s for s in read_dump(run / "drops.dump") if s.timestep >= first]
    each = [pressures(s, v, R) for s in snaps]
    out = {k: float(np.mean([e[k] for e in each])) for k in each[0]}
    out["rho_check"] = float(max(e["rho_check"] for e in each))
    out.update(R=R, h=float(v["h"]), snapshots=len(snaps), gamma_eos=float(lap["c_rad[6]"][-1]),
               p_l_laplace=float(lap["c_rad[4]"][-1]), p_g_laplace=float(lap["c_rad[5]"][-1]))
    out["gamma_mech"] = (out["p_core_mech"] - out["p_vap_mech"]) * R
    out["gamma_mech_snapshots"] = [float((e["p_core_mech"] - e["p_vap_mech"]) * R) for e in each]
    # without the interior's anisotropic part (NaN if the drop has no bulk interior, R < 1.5 H + 1.2 h)
    out["gamma_mech_interface"] = (out["p_core_mech"] - out["p_vap_mech"] - out["interior_anisotropy"]) * R
    return out


def finished(run):
    """The run wrote its Laplace averages (drops.laplace has a data line)."""
    lap = Path(run) / "drops.laplace"
    lines = lap.read_text().strip().splitlines() if lap.exists() else []
    return bool(lines) and not lines[-1].startswith("#")


def main(dirs):
    print("| run | T | R/h | p_l (Laplace, EOS) | p_core EOS | p_core mech | p_g (Laplace, EOS) | "
          "p_vap EOS | p_vap mech | γ EOS (Laplace) | γ mech | max |Δρ_i|/ρ_i |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for run in map(Path, dirs):
        if not finished(run):
            print(f"| {run.name} | not finished |", flush=True)
            continue
        o = analyse(run)
        rows[run.name] = o
        print(f"| {run.name} | {o['T_core']:.3f} | {o['R'] / o['h']:.2f} | {o['p_l_laplace']:.4f} | "
              f"{o['p_core_eos']:.4f} | {o['p_core_mech']:.4f} | {o['p_g_laplace']:.4f} | "
              f"{o['p_vap_eos']:.4f} | {o['p_vap_mech']:.4f} | {o['gamma_eos']:.3f} | "
              f"{o['gamma_mech']:.3f} | {o['rho_check']:.1e} |", flush=True)
    return rows


if __name__ == "__main__":
    rows = main(sys.argv[1:])
    Path("drop_pressure.json").write_text(json.dumps(rows, indent=1) + "\n")
