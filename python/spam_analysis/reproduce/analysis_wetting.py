"""The wetting group: sessile drops on a SPAM wall in 2d and 3d (examples/wetting/in.wetting,
examples/wetting3d/in.wetting3d) at several fluid-wall strengths a_fw, their contact angles
(spam_analysis.wetting, every snapshot of the rest) against the mean-field theory's
(spam_analysis.wall_theory, doc/theory.md §12): Young's angle, the macroscopic drop's, and the
angle of a drop of the measured radius at its Laplace pressure, which the theory gives exactly
in 2d and without the contact line's tension in 3d.  Everything the theory needs comes from the
run: T from fix spam/rk4, a, b, kB and a_fw from the pair coefficients, h, H, the kernel and
the dimension from the pair style, the wall's mass density from its atoms in the dump."""
import math

import numpy as np

from .. import wall_theory, wetting
from ..lammpsio import read_dump, read_setup

EXAMPLES = ("wetting", "wetting3d")           # 2d, 3d
QUICK_AW = (0.5, 1.0, 1.5)
FULL_AW = (0.5, 1.0, 1.5, 1.75)
# full mode: a longer spreading and twice the rest (the snapshots)
FULL_STEPS = {"wetting": dict(nspread=8000, nrun=8000), "wetting3d": dict(nspread=5800, nrun=4000)}
THEORY_AW = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75)   # the figure's Young curve
FLUID, WALL = "1", "2"                          # the example's atom types


def jobs(mode, add):
    """Adds the wetting jobs with add(tag, example, what, **vars)."""
    full = mode == "full"
    for example, dim in zip(EXAMPLES, ("2d", "3d")):
        for aw in (FULL_AW if full else QUICK_AW):
            add(f"{example}_aw{aw:g}", example, f"{dim} sessile drop at T = 0.6 on a wall, a_fw = {aw:g}",
                aw=aw, **(FULL_STEPS[example] if full else {}))


def _keyword(words, name, cast=float):
    return cast(words[words.index(name) + 1])


def model_of_run(setup):
    """The theory's parameters from a run's log: T (fix spam/rk4's temp), a, b, k of the
    fluid's pair coefficients, a_fw of the fluid-wall pair, h, H, dim, kernel."""
    rk4 = [fid for fid, style in setup.fixes.items() if style == "spam/rk4"]
    if len(rk4) != 1:
        raise ValueError(f"wetting: expected one fix spam/rk4 in the run, found {rk4}")
    fluid = setup.pair_coeffs[(FLUID, FLUID)]
    return dict(T=_keyword(setup.fix_args[rk4[0]], "temp"), a=_keyword(fluid, "a"),
                b=_keyword(fluid, "b"), k=_keyword(fluid, "kB"),
                a_fw=_keyword(setup.pair_coeffs[(FLUID, WALL)], "a"),
                h=setup.h, H=setup.H, dim=setup.dimension, kernel=setup.kernel or "lucy")


def analyse_drop(res):
    d = {"tag": res.job.tag, "status": res.status}
    if not res.ok:
        return d
    log, dump = res.dir / "log.lammps", res.dir / f"{res.job.example}.dump"
    setup = read_setup(log)
    model = model_of_run(setup)
    snaps = wetting.snapshot_angles(log, dump, int(FLUID), int(WALL))
    last = read_dump(dump)[-1]
    wall = last["type"] == int(WALL)
    coords = np.column_stack([last[c] for c in "xyz"[:model["dim"]]])
    lengths = [hi - lo for lo, hi in last.box[:model["dim"] - 1, :2]]
    rho_w = wetting.wall_mass_density(coords[wall], setup.masses[WALL], lengths)
    theta = np.array([s.angle.theta for s in snaps])
    R = float(np.mean([s.angle.R for s in snaps]))
    d.update(model=model, rho_w=rho_w, a_fw=model["a_fw"], T=model["T"], theta=float(theta.mean()),
             theta_err=float(theta.std(ddof=1) / math.sqrt(theta.size)) if theta.size > 1
             else float("nan"), theta_series=theta.tolist(), R=R)
    kw = {key: model[key] for key in ("h", "H", "dim", "a", "b", "k", "kernel")}
    young = wall_theory.young_angle(model["T"], rho_w, model["a_fw"], **kw)
    drop = wall_theory.young_angle(model["T"], rho_w, model["a_fw"], R=R, **kw)
    d.update(theta_young=young.theta, theta_of_R=drop.theta, gamma_sl=young.gamma_sl,
             gamma_sv=young.gamma_sv, gamma_lv=young.gamma_lv)
    return d


def young_curve(d):
    """Young's angle over THEORY_AW for the model and wall of the run d (its dimension)."""
    kw = {key: d["model"][key] for key in ("h", "H", "dim", "a", "b", "k", "kernel")}
    return [wall_theory.young_angle(d["T"], d["rho_w"], aw, **kw).theta for aw in THEORY_AW]


def analyse(by_tag):
    """All wetting results from {tag: Result}: (summary dict for results.json, report rows)."""
    drops = sorted((analyse_drop(r) for t, r in by_tag.items() if t.startswith("wetting")),
                   key=lambda d: d.get("a_fw", math.inf))
    done = [d for d in drops if "theta" in d]
    S = {"drops": {d["tag"]: {k: v for k, v in d.items() if k != "tag"} for d in drops}}
    first_of_dim = {}
    for d in done:
        first_of_dim.setdefault(d["model"]["dim"], d)
    # Young's curve of each dimension's model and wall (those of its first run)
    S["young"] = {f"{dim}d": {"a_fw": list(THEORY_AW), "theta": young_curve(d)}
                  for dim, d in sorted(first_of_dim.items())}
    rows = []
    for d in sorted(done, key=lambda d: d["model"]["dim"]):
        aw, dim = d["a_fw"], d["model"]["dim"]
        at_R = "mean-field theory at that R" if dim == 2 else \
            "mean-field theory at its Laplace pressure, no line tension"
        rows.append((f"wetting {dim}d: contact angle at a_fw = {aw:g}, drop of R = {d['R']:.1f} "
                     f"({at_R}, doc/theory.md §12)", d["theta_of_R"], d["theta"], "wetting"))
        rows.append((f"wetting {dim}d: contact angle at a_fw = {aw:g} (Young's, the macroscopic drop)",
                     d["theta_young"], d["theta"], "wetting"))
    return S, rows
