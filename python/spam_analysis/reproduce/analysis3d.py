"""The 3d group of the reproduction driver: jobs, analyses and report rows for
examples/{drop3d,oscillation3d,rotation3d} (pair_style spam/vdw with dimension 3).

What each run is compared with:
- drops: the centre density rho_l against the vdW liquid at the Laplace pressure,
  p_sat + 2 gamma / R (the Maxwell density compressed by the drop's curvature); the Laplace
  gamma = (p_l - p_g) R / 2 against the planar gamma of the mean-field theory (3d kernels)
- oscillation: the l = 2 period against Rayleigh's omega^2 = 8 gamma / (rho R^3) with the
  run's Laplace gamma, and gamma_tau (the period inverted) against it
- rotation: L_z(t) fitted by L0 exp(-t/tau); c = tau h^2 for three h; tau eta for two eta
- the thermal slabs (examples/slab in 3d, with a thermal drop's particles): their mechanical
  gamma (the global tensor's and gamma_excess) against the mean field at their T, with and
  without the particles' kinetic pressure; their bulk densities and P_N against that coexistence
"""
import numpy as np

from .. import outputs, vdw
from ..fits import fit_exponential, fit_inverse_square, fit_period_xy
from ..lammpsio import read_log
from ..slab import block_average, bulk_densities, gamma_excess
from ..slab import read_run as read_slab
from .analysis2d import laplace_averages, run_outputs

QUICK = {"T": (0.6,), "h": (7.5,), "eta": ()}
FULL = {"T": (0.6, 0.8), "h": (6.0, 7.5, 10.0), "eta": (2.5, 10.0)}
ETA_SCAN_H = 7.5    # the h of the rotations' eta scan (tau eta against the eta = 5 run at this h)
# full-mode stage lengths in steps of the scripts' dt = 0.1
FULL_DROP = dict(nprep=1000, nrun=3000, nave=2000)
# the resolution check: twice the particles per volume (m = 6, 144 neighbours within h)
FINE = dict(n=20, m=6.0, spacing=round(6.0 ** (1.0 / 3.0) * 12.0 ** (-1.0 / 3.0) * 2.0, 6))
VAPOUR_DROP = dict(n=25, m=3.0, spacing=round((3.0 / 12.0) ** (1.0 / 3.0) * 2.0, 6), dt=0.075,
                   nprep=1000, nrun=2000, nave=1000)
FULL_OSC = dict(nprep=1000, nrelax=2000, nave=1000, nosc=3000)
# the oscillation's resolution check at T = 0.6: m = 6 and m = 3 (144 and 288 neighbours within
# h), drops of radius 19 as at m = 12; shorter preparation, as a step costs 4 and 16 times as much
FINE_OSC = {m: dict(n=n, m=m, spacing=round((m / 12.0) ** (1.0 / 3.0) * 2.0, 6), nprep=1000,
                    nrelax=1000, nave=500, nosc=3000) for m, n in ((6.0, 20), (3.0, 25))}
T_SKIP = 0.2    # the first fifth of a decay record is left out of the fit (as in 2d)
# the thermal motion of the particles (in.oscillation3d -var kTnoise, pair dpd/tstat): inside RK4 a
# target of 3 gives the inviscid oscillating drop a kinetic temperature of about 0.6 = T
# (doc/notes/reproduce.md, "The 3d drop's l = 2 mode with thermal motion")
THERMAL_KT = 3.0
# T = 0.8 needs the m = 3 drop in its vapour (periodic L = 64, as the drop job); the particles'
# speed, not T_kin = T, is what lets the packing flow, so the target gives the rms speed of the
# m = 12 runs (T_kin/m as there): a kinetic pressure rho <v_x^2> ~ 0.06 at either m.  The
# friction too is that of the m = 12 runs in viscosity (~ gdpd n^2, n = rho/m): gdpd = 0.5/16
# (with 0.5 the l = 2 mode of the m = 3 drop decayed within t = 61, a third of its period)
VAPOUR_OSC = dict(n=25, m=3.0, spacing=VAPOUR_DROP["spacing"], dt=0.075, L=64, kTnoise=THERMAL_KT / 4.0,
                  gdpd=0.5 / 16.0, nprep=1000, nrelax=2000, nave=1000, nosc=4000)
# the same drop with half that noise target (T_kin 0.08 against 0.17): does less noise bring both
# gammas to the mean field?  (doc/notes/reproduce.md, "T = 0.8 with half the noise": the mechanical
# Laplace gamma, yes; the period, no)
HALF_NOISE_OSC = dict(VAPOUR_OSC, kTnoise=VAPOUR_OSC["kTnoise"] / 2.0)
HALF_NOISE_THETA = 0.028    # its drop's T_kin/m (doc/notes/reproduce.md, "T = 0.8 with half the noise")
# thermal motion from fix spam/rk4 fluctuations itself: KB = 1 at m = 12 makes the packing a
# fluid (doc/notes/fluctuations.md); the random heat sets dt (the fix's estimate at each T); the
# smaller stretch, which at T = 0.6 first brought gamma_tau to the Laplace gamma where s = 1.1 gave
# it 12 % low; a second history and T = 0.8 did not confirm it (ibid., "A 3d drop's l = 2
# oscillation with fluctuations")
FLUCTUATION_S = 1.05
FLUCTUATION_OSC = {0.6: dict(KB=1.0, dt=0.025, nprep=2400, nrelax=2400, nave=1200, nosc=8000),
                   0.8: dict(KB=1.0, dt=0.009, nprep=6600, nrelax=6600, nave=3300, nosc=44400)}
LATE_START = 0.4    # the oscillation's late swings: the last 60 % of the record
# planar slabs of the thermal drops' particles (the same mass, noise, friction and inviscid
# stage 2): is the noisy model's planar gamma the mean field's, with its kinetic pressure?  Liquid
# and vapour are seeded at the coexistence with the drops' measured theta = T_kin/m; the box
# is 2-2.5 H along the interface, and the bulk liquid 20 wide.  {tag: (T, theta, variables)}
_SLAB_T08 = dict(m=3.0, dt=0.075, Lx=25, kTnoise=VAPOUR_OSC["kTnoise"], gdpd=VAPOUR_OSC["gdpd"])
THERMAL_SLABS = {"3d_slab_T0.6_m12_thermal": (0.6, 0.052, dict(m=12.0, Lx=20, kTnoise=THERMAL_KT, gdpd=0.5)),
                 "3d_slab_T0.8_m3_thermal": (0.8, 0.056, _SLAB_T08),
                 "3d_slab_T0.8_m3_thermal_half": (0.8, HALF_NOISE_THETA, dict(_SLAB_T08, kTnoise=HALF_NOISE_OSC["kTnoise"]))}
SLAB_STAGES = dict(dim=3, Lnormal=110, width=50, nprep=1000, nrun=3000, nblock=500, nprofile=1000)
SLAB_MARGIN = 15.0    # the bulk bins' distance from the dividing surfaces (as the 2d slab's)


# the rotation of a drop twice as large: N = 8000, R = 24.8 (R/h = 4.1, 3.3, 2.5 at h = 6, 7.5, 10),
# spun to the same omega R; at dt = 0.25, which gives the N = 1000 drop's tau of dt = 0.1 within
# its fit error (114.78 +- 1.31 against 114.8)
BIG_ROT = dict(n=20, omega=0.005, dt=0.25, nprep=400, nsettle=120, nspin=120, nevery=20)


def rotation_steps(h, eta, c=6.0e3, decays=2.0, dt=0.1):
    """steps of the decay record: decays times tau = c/h^2 (5/eta), c measured at eta = 5
    (N = 1000: c ~ 6e3; N = 8000 at h = 7.5: c ~ 5.4e4)"""
    return int(round(decays * c / h ** 2 * 5.0 / eta / dt, -1))


def jobs(mode, add):
    """Adds the 3d jobs with add(tag, example, what, **vars)."""
    full = mode == "full"
    sets = FULL if full else QUICK
    for T in sets["T"]:
        add(f"3d_drop_T{T:g}", "drop3d", f"3d drop at T = {T:g}, L = 64", T=T, image="no",
            **(FULL_DROP if full else {}))
        add(f"3d_oscillation_T{T:g}", "oscillation3d", f"3d l = 2 oscillation at T = {T:g}", T=T,
            **(FULL_OSC if full else {}))
    if full:
        add("3d_drop_T0.6_m6", "drop3d", "3d drop at T = 0.6, m = 6 (144 neighbours)", T=0.6, image="no",
            **FINE)    # the quick stage lengths: 8000 particles with twice the neighbours
        # T = 0.8 in its vapour at coexistence: at m = 3 a lone particle's m w(0) = 0.050 is
        # below rho_g = 0.072, as in the 2d slab at m = 1 (dt 0.075: the heat-conduction limit)
        add("3d_drop_T0.8_m3_vapour", "drop3d", "3d drop at T = 0.8, m = 3 (288 neighbours), vapour at coexistence",
            T=0.8, image="no", rhog=vdw.coexistence(0.8).rho_gas, **VAPOUR_DROP)
        # the amplitude scan: a third and twice the stretch (doc/notes/reproduce.md, "Three dimensions")
        for s in (1.03, 1.2):
            add(f"3d_oscillation_T0.6_s{s:g}", "oscillation3d", f"3d l = 2 oscillation at T = 0.6, s = {s:g}",
                T=0.6, s=s, **FULL_OSC)
        for s in (1.03, 1.1):
            add(f"3d_oscillation_T0.6_thermal_s{s:g}", "oscillation3d",
                f"3d l = 2 oscillation at T = 0.6, s = {s:g}, with thermal motion", T=0.6, s=s,
                kTnoise=THERMAL_KT, **FULL_OSC)
        for s in (1.03, 1.1):
            add(f"3d_oscillation_T0.8_m3_vapour_thermal_s{s:g}", "oscillation3d",
                f"3d l = 2 oscillation at T = 0.8, m = 3 in its vapour, s = {s:g}, with thermal motion",
                T=0.8, s=s, rhog=vdw.coexistence(0.8).rho_gas, **VAPOUR_OSC)
        add("3d_oscillation_T0.8_m3_vapour_thermal_half_s1.1", "oscillation3d",
            "3d l = 2 oscillation at T = 0.8, m = 3 in its vapour, s = 1.1, with half the thermal motion",
            T=0.8, s=1.1, rhog=vdw.coexistence(0.8).rho_gas, **HALF_NOISE_OSC)
        # the same in the vapour of the noisy model's coexistence (theta = 0.028), which the
        # drop should not evaporate into: its R should stay that of the Laplace averages
        add("3d_oscillation_T0.8_m3_saturated_thermal_half_s1.1", "oscillation3d",
            "3d l = 2 oscillation at T = 0.8, m = 3, s = 1.1, half the thermal motion, in the vapour of "
            f"the coexistence with theta = {HALF_NOISE_THETA:g}",
            T=0.8, s=1.1, rhog=vdw.coexistence(0.8, theta=HALF_NOISE_THETA).rho_gas, **HALF_NOISE_OSC)
        for T, v in FLUCTUATION_OSC.items():
            add(f"3d_oscillation_T{T:g}_fluctuations_s{FLUCTUATION_S:g}", "oscillation3d",
                f"3d l = 2 oscillation at T = {T:g}, s = {FLUCTUATION_S:g}, with fix spam/rk4 "
                f"fluctuations KB = {v['KB']:g}", T=T, s=FLUCTUATION_S, **v)
        for tag, (T, theta, v) in THERMAL_SLABS.items():
            coex = vdw.coexistence(T, theta=theta)
            add(tag, "slab", f"3d planar slab at T = {T:g}, m = {v['m']:g}, with thermal motion "
                f"(noise target {v['kTnoise']:g})", T=T, rhol=repr(coex.rho_liquid),
                rhog=repr(coex.rho_gas), **SLAB_STAGES, **v)
        for m, v in FINE_OSC.items():
            add(f"3d_oscillation_T0.6_m{m:g}", "oscillation3d",
                f"3d l = 2 oscillation at T = 0.6, m = {m:g}", T=0.6, **v)
    for h in sets["h"]:
        add(f"3d_rotation_h{h:g}", "rotation3d", f"3d rotation, h = {h:g}", h=h,
            **(dict(ndecay=rotation_steps(h, 5.0)) if full else {}))
    for eta in sets["eta"]:
        add(f"3d_rotation_h{ETA_SCAN_H:g}_eta{eta:g}", "rotation3d", f"3d rotation, h = {ETA_SCAN_H:g}, eta = {eta:g}",
            h=ETA_SCAN_H, eta=eta, **(dict(ndecay=rotation_steps(ETA_SCAN_H, eta)) if full else {}))
    if full:
        for h in sets["h"]:
            add(f"3d_rotation_n20_h{h:g}", "rotation3d", f"3d rotation, N = 8000, h = {h:g}", h=h,
                ndecay=rotation_steps(h, 5.0, c=5.4e4, decays=1.6, dt=BIG_ROT["dt"]), **BIG_ROT)
        for eta in sets["eta"]:
            add(f"3d_rotation_n20_h{ETA_SCAN_H:g}_eta{eta:g}", "rotation3d",
                f"3d rotation, N = 8000, h = {ETA_SCAN_H:g}, eta = {eta:g}", h=ETA_SCAN_H, eta=eta,
                ndecay=rotation_steps(ETA_SCAN_H, eta, c=5.4e4, decays=1.6, dt=BIG_ROT["dt"]), **BIG_ROT)


def _laplace(out, path):
    """laplace_averages of a 3d run, with the script's optional columns (by their names) and the
    mechanical Laplace gamma."""
    d, a = laplace_averages(out, path)
    if "c_rhocore" in a:
        d["rho_core"] = float(a["c_rhocore"][-1])
    if "c_tkin" in a:     # the kinetic temperature of the drop (in.oscillation3d)
        d["T_kin"] = float(a["c_tkin"][-1])
    if "v_pvap" in a:     # the vapour's mechanical pressure (in.oscillation3d; 0 without vapour)
        d["p_vap"] = float(a["v_pvap"][-1])
    if "v_pcore" in a:    # Laplace with the mechanical pressures of the drop's core and the vapour
        d["p_core"] = float(a["v_pcore"][-1])
        d["gamma_mech"] = vdw.gamma_laplace(d["p_core"], d.get("p_vap", d["p_g"]), d["R"], dim=out.setup.dimension)
    return d


def compressed_liquid(T, gamma, R):
    """vdW liquid density at the pressure inside a drop of radius R: p_sat + 2 gamma / R"""
    return vdw.liquid_density(vdw.coexistence(T).p_sat + 2.0 * gamma / R, T)


def _mass(res):
    """The particles' mass: the run's own (its log), the job's for a run without a log."""
    out = run_outputs(res)
    return out.setup.mass if out else float(res.job.var("m"))


def analyse_drop(res):
    d = {"tag": res.job.tag, "T_set": float(res.job.vars["T"]), "m": _mass(res), "status": res.status}
    if not res.ok:
        return d
    out = run_outputs(res)
    d.update(_laplace(out, res.dir / "drop3d.laplace"))
    coex = vdw.coexistence(d["T_set"])
    d["maxwell_rho_l"], d["maxwell_rho_g"], d["p_sat"] = coex.rho_liquid, coex.rho_gas, coex.p_sat
    d["rho_l_expected"] = compressed_liquid(d["T_set"], d["gamma"], d["R"])
    if "rhog" in res.job.vars:
        d["rhog_seeded"] = float(res.job.vars["rhog"])
    try:
        from ..theory import planar_interface
        d["gamma_theory"] = float(planar_interface(d["T_set"], **theory_setup(out.setup)).gamma)
    except ImportError:
        pass
    return d


def analyse_oscillation(res):
    d = {"tag": res.job.tag, "T_set": float(res.job.vars["T"]), "m": _mass(res),
         "s": float(res.job.var("s")), "kTnoise": float(res.job.var("kTnoise")),
         "status": res.status}
    if not res.ok:
        return d
    out = run_outputs(res)
    dim = out.setup.dimension
    d.update(_laplace(out, res.dir / "osc3d.laplace"))
    blk = read_log(res.dir / "log.lammps")[-1]
    # the mean squared x and z distances from the centre: the oblate-prolate l = 2 mode
    fit = fit_period_xy(blk["Time"], blk["v_gxx"], blk["v_gzz"])
    d.update(tau=fit.tau, tau_err=fit.tau_err, cycles=float(fit.fit_x.cycles),
             t_d=0.5 * (fit.fit_x.t_d + fit.fit_y.t_d), antiphase=bool(fit.antiphase))
    d["tau_rayleigh"] = float(vdw.rayleigh_period(d["R"], d["rho_l"], d["gamma"], dim=dim))
    d["gamma_tau"] = float(vdw.gamma_tau(fit.tau, d["R"], d["rho_l"], dim=dim))
    rho_outer = d["rho_g"] if float(res.job.var("rhog")) > 0.0 else 0.0
    if rho_outer > 0.0:    # the drop moves its vapour, too (Lamb)
        d["gamma_tau_vapour"] = float(vdw.gamma_tau(fit.tau, d["R"], d["rho_l"], dim=dim, rho_outer=rho_outer))
    if 0.0 < d["t_d"] < np.inf:    # the undamped frequency; the mode of a viscous drop (gamma, nu)
        d["gamma_tau_damped"] = float(vdw.gamma_tau(fit.tau, d["R"], d["rho_l"], dim=dim, rho_outer=rho_outer,
                                                    t_d=d["t_d"]))
        try:
            d["gamma_tau_viscous"], d["nu_tau"] = (float(x) for x in vdw.gamma_tau_viscous(
                fit.tau, d["t_d"], d["R"], d["rho_l"], dim=dim, rho_outer=rho_outer))
        except ValueError:
            pass
    if "gamma_mech" in d:
        d["tau_rayleigh_mech"] = float(vdw.rayleigh_period(d["R"], d["rho_l"], d["gamma_mech"], dim=dim))
    d.update(late_period(blk["Time"], blk["v_gxx"], blk["v_gzz"]))
    d["KB"] = out.setup.kb
    d.update(mean_field(d["T"], out.setup, kinetic_temperature(d, out.setup)))
    return d


def kinetic_temperature(d, setup):
    """The particles' kinetic temperature m <v_a^2> that the theory's kinetic pressure takes:
    with fix spam/rk4 fluctuations KB T (the run's own KB, from its log), with the dpd/tstat
    overlay the drop's measured one, else 0."""
    if setup.kb > 0.0:
        return setup.kb * d["T"]
    return d.get("T_kin", 0.0) if d["kTnoise"] > 0.0 else 0.0


def theory_setup(setup):
    """The keywords of theory.planar_interface for the model a run ran (lammpsio.RunSetup):
    its h, H, dimension and kernel."""
    return dict(h=setup.h, H=setup.H, dim=setup.dimension, kernel=setup.kernel)


def mean_field(T, setup, T_kin):
    """The mean-field planar gamma of the run's model (setup: its h, H, dimension, kernel and
    mass m) at the drop's T, and, for particles with thermal motion, with their kinetic
    pressure rho T_kin/m (theory's theta); {} without scipy's theory module or for T outside
    (0, T_c)."""
    try:
        from ..theory import planar_interface
    except ImportError:
        return {}
    try:
        d = {"gamma_theory": float(planar_interface(T, **theory_setup(setup)).gamma)}
        if T_kin > 0.0:
            d["theta"] = T_kin / setup.mass
            d["gamma_theory_kinetic"] = float(planar_interface(T, **theory_setup(setup),
                                                               theta=d["theta"]).gamma)
    except ValueError:
        return {}
    return d


def late_period(t, x, z, start=LATE_START):
    """The period of the late, small swings (t >= start t_end), where the packing's shear
    stiffness shows (doc/notes/reproduce.md, "The 3d drop's l = 2 mode at small amplitude is
    elastic"); {} if they are too few, not in antiphase, or not 3 times above the fits' rms
    residual."""
    t = np.asarray(t, float)
    keep = t >= start * t[-1]
    try:
        fit = fit_period_xy(t[keep], np.asarray(x, float)[keep], np.asarray(z, float)[keep])
    except (RuntimeError, ValueError):
        return {}
    signal = min(abs(f.A) / f.rms for f in (fit.fit_x, fit.fit_y))
    if not (fit.antiphase and signal > 3.0 and fit.fit_x.cycles >= 1.5 and fit.tau_err < 0.1 * fit.tau):
        return {}
    return {"tau_late": float(fit.tau), "tau_late_err": float(fit.tau_err)}


def analyse_slab(res):
    """A 3d thermal slab (examples/slab/in.slab -var dim 3 -var kTnoise ...): the second half
    of stage 2 (block means of slab.gamma; the profile blocks in it for gamma_excess)."""
    d = {"tag": res.job.tag, "T_set": float(res.job.vars["T"]), "m": _mass(res), "status": res.status}
    if not res.ok:
        return d
    setup = run_outputs(res).setup
    run = read_slab(res.dir, dim=setup.dimension, dt=float(res.job.var("dt")))
    late = run.t > 0.5 * run.t[-1]
    d["T"] = float(run.T_blocks[late].mean())
    d["T_kin"] = float(run.T_kin_blocks[late].mean())
    raw = block_average(run.gamma_blocks[late])
    d["gamma_raw"], d["gamma_raw_err"] = float(raw.mean), float(raw.stderr)
    d["p_normal"] = float(run.pn_blocks[late].mean())
    blocks = np.flatnonzero(run.profile_steps > 0.5 * run.profile_steps[-1])
    dbin = run.n[1] - run.n[0]
    rho = run.rho[blocks].mean(axis=0)
    bulk = bulk_densities(run.n, rho, SLAB_MARGIN)
    d["rho_l"], d["rho_g"] = float(bulk.rho_liquid), float(bulk.rho_vapour)
    d["gamma_excess"] = float(np.mean([gamma_excess(run.n, run.P_N[b], run.P_T[b], dbin, bulk) for b in blocks]))
    d.update(mean_field(d["T"], setup, d["T_kin"]))
    if "theta" in d:
        coex = vdw.coexistence(d["T"], theta=d["theta"])
        d["rho_l_coex"], d["rho_g_coex"], d["p_sat"] = coex.rho_liquid, coex.rho_gas, coex.p_sat
    return d


def analyse_rotation(res):
    out = run_outputs(res)
    d = {"tag": res.job.tag, "n": int(res.job.var("n")), "h": out.setup.h if out else float(res.job.var("h")),
         "eta": float(res.job.var("eta")), "status": res.status}
    if not res.ok:
        return d
    blk = read_log(res.dir / "log.lammps")[-1]
    t, L = blk["Time"], outputs.value(blk, out.thermo("spam/shape", "Lz"), "log.lammps")
    keep = t >= T_SKIP * t[-1]
    fit = fit_exponential(t[keep], L[keep])
    d.update(tau=fit.tau, tau_err=fit.tau_err, exp_residual=fit.max_rel_residual,
             rate_drift=fit.rate_drift, c=fit.tau * d["h"] ** 2, tau_eta=fit.tau * d["eta"])
    return d


def thermal(d):
    """Whether an oscillation's particles have thermal motion: the dpd/tstat overlay (kTnoise) or
    fix spam/rk4 fluctuations (KB, from its log)."""
    return d["kTnoise"] > 0.0 or d.get("KB", 0.0) > 0.0


def _against_laplace_and_theory(d, key, label):
    """Report rows of the oscillation's d[key] against its Laplace gamma (the mechanical one with
    thermal motion) and against the mean field (with its kinetic pressure, if any)."""
    laplace = "gamma_mech" if thermal(d) else "gamma"
    of = " from the core's mechanical pressure" if laplace == "gamma_mech" else ""
    rows = [(f"{label} (Laplace γ{of})", d[laplace], d[key], "3d")]
    theory = "gamma_theory_kinetic" if "gamma_theory_kinetic" in d else "gamma_theory"
    if theory in d:
        rows.append((f"{label} (mean-field planar γ at the drop's T = {d['T']:.3f}"
                     f"{', with ρ T_kin/m' if theory == 'gamma_theory_kinetic' else ''})",
                     d[theory], d[key], "3d"))
    return rows


def analyse(by_tag):
    """All 3d results from {tag: Result}: (summary dict for results.json, report rows)."""
    drops = [analyse_drop(r) for t, r in sorted(by_tag.items()) if t.startswith("3d_drop")]
    oscs = [analyse_oscillation(r) for t, r in sorted(by_tag.items()) if t.startswith("3d_oscillation")]
    rots = [analyse_rotation(r) for t, r in sorted(by_tag.items()) if t.startswith("3d_rotation")]
    slabs = [analyse_slab(r) for t, r in sorted(by_tag.items()) if t.startswith("3d_slab")]
    keys = ("T_set", "m", "s", "T", "rho_l", "rho_core", "p_core", "gamma_mech", "rho_g", "R", "p_l", "p_g", "gamma", "maxwell_rho_l", "maxwell_rho_g", "rhog_seeded", "rho_l_expected",
            "gamma_theory", "gamma_theory_kinetic", "theta", "KB", "tau", "tau_err", "tau_late", "tau_late_err", "tau_rayleigh", "tau_rayleigh_mech", "gamma_tau", "gamma_tau_vapour", "gamma_tau_damped", "gamma_tau_viscous", "nu_tau", "T_kin", "kTnoise", "cycles", "t_d", "n", "h", "eta",
            "exp_residual", "rate_drift", "c", "tau_eta", "gamma_raw", "gamma_raw_err", "gamma_excess",
            "p_normal", "rho_l_coex", "rho_g_coex", "p_sat", "status")
    S = {d["tag"]: {k: d[k] for k in keys if k in d} for d in drops + oscs + rots + slabs}
    rows = []
    for d in drops:
        if "rho_l" not in d:
            continue
        T, m = d["T_set"], f", m = {d['m']:g}"
        rows.append((f"3d: ρ_l at T = {T:g}{m} (vdW liquid at p_sat + 2γ/R)", d["rho_l_expected"], d["rho_l"], "3d"))
        if "rho_core" in d:
            rows.append((f"3d: core particles' ρ_i at T = {T:g}{m} (as above)", d["rho_l_expected"], d["rho_core"], "3d"))
        rows.append((f"3d: Laplace γ at T = {T:g}{m} (mean-field planar γ, 3d kernels)",
                     d.get("gamma_theory"), d["gamma"], "3d"))
        if "gamma_mech" in d:
            rows.append((f"3d: Laplace γ from the core's mechanical pressure at T = {T:g}{m} (as above)",
                         d.get("gamma_theory"), d["gamma_mech"], "3d"))
        if "rhog_seeded" in d:
            rows.append((f"3d: vapour ρ_g at T = {T:g}{m} (Maxwell, seeded at {d['rhog_seeded']:.4g})",
                         d["maxwell_rho_g"], d["rho_g"], "3d"))
    for d in oscs:
        if "tau" not in d:
            continue
        T, m = d["T_set"], f", m = {d['m']:g}, s = {d['s']:g}"
        if thermal(d):
            by = f" (fluctuations K_B = {d['KB']:g})" if d.get("KB", 0.0) > 0.0 else ""
            m += f", thermal motion T_kin = {d['T_kin']:.2f}{by}"
        rows.append((f"3d: l = 2 period at T = {T:g}{m} (Rayleigh, this run's Laplace γ)", d["tau_rayleigh"],
                     d["tau"], "3d"))
        rows.append((f"3d: γ_τ at T = {T:g}{m} (this run's Laplace γ)", d["gamma"], d["gamma_tau"], "3d"))
        if thermal(d):    # the EOS route leaves out the kinetic pressure of the thermal motion
            rows.append((f"3d: γ_τ at T = {T:g}{m} (Laplace γ from the core's mechanical pressure)",
                         d["gamma_mech"], d["gamma_tau"], "3d"))
            if "gamma_theory_kinetic" in d:
                rows.append((f"3d: Laplace γ from the core's mechanical pressure at T = {T:g}{m} (mean-field "
                             f"planar γ at the drop's T = {d['T']:.3f}, with ρ T_kin/m)",
                             d["gamma_theory_kinetic"], d["gamma_mech"], "3d"))
        if "gamma_theory" in d:
            rows.append((f"3d: γ_τ at T = {T:g}{m} (mean-field planar γ at the drop's T = {d['T']:.3f})",
                         d["gamma_theory"], d["gamma_tau"], "3d"))
        if "gamma_theory_kinetic" in d:
            rows.append((f"3d: γ_τ at T = {T:g}{m} (as above, with the particles' kinetic pressure "
                         f"ρ T_kin/m)", d["gamma_theory_kinetic"], d["gamma_tau"], "3d"))
        if "gamma_tau_vapour" in d:
            rows += _against_laplace_and_theory(
                d, "gamma_tau_vapour", f"3d: γ_τ with the inertia of the vapour (Lamb, ρ_g = {d['rho_g']:.3f}) at T = {T:g}{m}")
        vapour = f", in its vapour ρ_g = {d['rho_g']:.3f}" if "gamma_tau_vapour" in d else ""
        if "gamma_tau_damped" in d:
            rows += _against_laplace_and_theory(
                d, "gamma_tau_damped", f"3d: γ_τ of a damped oscillator (ω₀² = ω² + 1/t_d², t_d = "
                f"{d['t_d']:.3g}{vapour}) at T = {T:g}{m}")
        if "gamma_tau_viscous" in d:
            rows += _against_laplace_and_theory(
                d, "gamma_tau_viscous", f"3d: γ_τ of a viscous drop (period and decay time; "
                f"ν = {d['nu_tau']:.3g}{vapour}) at T = {T:g}{m}")
        if "tau_late" in d:
            rows.append((f"3d: l = 2 period of the late swings at T = {T:g}{m} (Rayleigh, as above)",
                         d["tau_rayleigh"], d["tau_late"], "3d"))
    for d in slabs:
        if "gamma_raw" not in d:
            continue
        T = f"T = {d['T_set']:g}, m = {d['m']:g}, thermal motion T_kin = {d['T_kin']:.2f}"
        at = f"at the slab's T = {d['T']:.3f}"
        for what, key in (("(L_z/2)(P_zz − P_T)", "gamma_raw"), ("γ_excess", "gamma_excess")):
            if "gamma_theory" in d:
                rows.append((f"3d slab: {what} at {T} (mean-field planar γ {at})", d["gamma_theory"], d[key], "3d"))
            if "gamma_theory_kinetic" in d:
                rows.append((f"3d slab: {what} at {T} (as above, with the kinetic pressure ρ T_kin/m)",
                             d["gamma_theory_kinetic"], d[key], "3d"))
        if "rho_l_coex" in d:
            rows.append((f"3d slab: ρ_l at {T} (coexistence with the kinetic pressure {at})",
                         d["rho_l_coex"], d["rho_l"], "3d"))
            rows.append((f"3d slab: ρ_g at {T} (as above)", d["rho_g_coex"], d["rho_g"], "3d"))
            rows.append((f"3d slab: P_N at {T} (p_sat with the kinetic pressure {at})", d["p_sat"],
                         d["p_normal"], "3d"))
    for n in sorted({d["n"] for d in rots if "tau" in d}):
        size = [d for d in rots if "tau" in d and d["n"] == n]
        base = sorted((d for d in size if d["eta"] == 5.0), key=lambda d: d["h"])
        for d in base:
            rows.append((f"3d rotation, N = {n ** 3}: c = τh² at h = {d['h']:g} (h = {base[0]['h']:g})",
                         base[0]["c"], d["c"], "3d"))
        if len(base) >= 3:
            pw = fit_inverse_square([d["h"] for d in base], [d["tau"] for d in base])
            rows.append((f"3d rotation, N = {n ** 3}: exponent n of τ ∝ h^−n (c = τh²: 2)", 2.0,
                         pw.exponent, "3d"))
        ref = next((d for d in base if d["h"] == ETA_SCAN_H), None)
        for d in size:
            if d["eta"] != 5.0 and ref:
                rows.append((f"3d rotation, N = {n ** 3}: τη at η = {d['eta']:g} (η = 5)", ref["tau_eta"],
                             d["tau_eta"], "3d"))
    return S, rows
