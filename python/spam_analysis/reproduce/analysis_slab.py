"""The slab group of the reproduction driver: planar slabs (examples/slab/in.slab, 2d) and
their mechanical surface tension against the mean-field theory of the model (doc/notes/slab.md).

What each run is compared with:
- gamma_excess, the interfacial part of (1/2) int (P_N - P_T) dn with each bulk phase's own
  anisotropy removed (the frozen paired arrangement carries one), from the last profile block,
  against theory.surface_tension at T with the run's h, H, dimension and kernel (its log);
- the normal pressure P_N (the global P_yy, the same on every plane) against p_sat(T).
The raw (L_y/2)(P_yy - P_xx) is reported beside them, without a reference: it depends on the
box and the history (doc/notes/slab.md).  In the small box L_x = 10 (2 or 3 h along the interface).
"""
import numpy as np

from .. import vdw
from ..slab import block_average, bulk_densities, gamma_excess, read_run
from .analysis2d import run_outputs
from .scripts import script_defaults

SLAB_T_QUICK = (0.8,)
SLAB_T_FULL = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.05)
# stage 2 to t = 400 (quick; past the settling of the bulk anisotropy at t ~ 300 for gamma_excess)
# or t = 800 (full), profiles in blocks of t = 200; a single run command each, below lmprun's
# checkpoint interval (the ave/* fixes' sums are not in restart files)
QUICK_STEPS = dict(nprep=1000, nrun=4000, nprofile=2000)
FULL_STEPS = dict(nprep=1000, nrun=8000, nprofile=2000)
WIDE_T = 1.0    # from here the interfaces are 14-17 wide: a longer box, a wider slab
WIDE = dict(Lnormal=240, width=100)


def bulk_margin(T):
    """distance of the bulk bins from the dividing surfaces: past the interface's tails"""
    return 25.0 if T >= WIDE_T else 15.0


def jobs(mode, add):
    """Adds the slab jobs with add(tag, example, what, **vars)."""
    full = mode == "full"
    for T in (SLAB_T_FULL if full else SLAB_T_QUICK):
        coex = vdw.coexistence(T)
        add(f"slab_T{T:g}", "slab", f"2d slab at T = {T:g}, L_x = 10", T=T, Lx=10,
            rhol=repr(coex.rho_liquid), rhog=repr(coex.rho_gas),
            **(FULL_STEPS if full else QUICK_STEPS), **(WIDE if T >= WIDE_T else {}))


def mass_label(d):
    """What a slab's rows add to its T: its particle mass where it is not in.slab's default."""
    return "" if d["m"] == float(script_defaults("slab")["m"]) else f", m = {d['m']:g}"


def analyse_slab(res):
    T = float(res.job.vars["T"])
    d = {"tag": res.job.tag, "T_set": T, "m": float(res.job.var("m")), "status": res.status}
    if not res.ok:
        return d
    setup = run_outputs(res).setup
    run = read_run(res.dir, dim=setup.dimension, dt=float(res.job.var("dt")))
    bulk = bulk_densities(run.n, run.rho[-1], bulk_margin(T))
    excess = lambda b: float(gamma_excess(run.n, run.P_N[b], run.P_T[b], run.n[1] - run.n[0], bulk))  # noqa: E731
    d["gamma_excess"] = excess(-1)
    # its uncertainty: the spread (std) of the profile blocks of the second half of stage 2
    # (two in full mode, the last block one of them)
    late_blocks = np.flatnonzero(run.profile_steps > 0.5 * run.profile_steps[-1])
    d["gamma_excess_blocks"] = [excess(b) for b in late_blocks]
    d["gamma_excess_err"] = float(np.std(d["gamma_excess_blocks"], ddof=1)) \
        if late_blocks.size > 1 else float("nan")
    d["profile"] = {"n": run.n, "rho": run.rho[-1]}
    late = run.t > 0.5 * run.t[-1]    # the second half of stage 2
    d["gamma_raw"] = float(block_average(run.gamma_blocks[late]).mean)
    d["p_normal"] = float(block_average(run.pn_blocks[late]).mean)
    d["p_sat"] = float(vdw.coexistence(T).p_sat)
    d["rho_l"], d["rho_g"] = float(bulk.rho_liquid), float(bulk.rho_vapour)
    from ..theory import surface_tension
    d["model"] = dict(h=setup.h, H=setup.H, dim=setup.dimension, kernel=setup.kernel)    # the run's (its log)
    d["gamma_theory"] = float(surface_tension(T, **d["model"]))
    return d


def analyse(by_tag):
    """All slab results from {tag: Result}: (summary dict for results.json, report rows)."""
    slabs = sorted((analyse_slab(r) for t, r in by_tag.items() if t.startswith("slab")),
                   key=lambda d: d["T_set"])
    S = {d["tag"]: {k: v for k, v in d.items() if k != "tag"} for d in slabs}
    return S, slab_rows(slabs)


def slab_rows(slabs):
    """The report rows of the slabs that measured gamma_excess: it against the mean field, P_N
    against p_sat, the raw tensor gamma; each named by its T and, where not the default, m."""
    rows = []
    for d in slabs:
        if "gamma_excess" not in d:
            continue
        at = f"T = {d['T_set']:g}{mass_label(d)}"
        rows.append((f"slab: γ_excess at {at} (mean-field planar γ, doc/theory.md)",
                     d["gamma_theory"], d["gamma_excess"], "slab"))
        rows.append((f"slab: P_N at {at} (p_sat)", d["p_sat"], d["p_normal"], "slab"))
        rows.append((f"slab: raw (L_y/2)(P_yy − P_xx) at {at} (not a tension: doc/notes/slab.md)",
                     None, d["gamma_raw"], "slab"))
    return rows
