"""The reproduction's group analyses on synthetic runs (no LAMMPS): Fig. 6 redone
(spam_analysis.reproduce.analysis_fig6) and the 3d group (analysis3d); the 2d runs read by name:
test_outputs.py."""
import math

import numpy as np
import pytest

from conftest import setup_lines
from spam_analysis import vdw

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)


def _drop(T, gamma, state="circular drop", R=21.0, h=5.0, series="fig6_drop", kernel="lucy"):
    c = vdw.coexistence(T)
    return {"series": series, "T_set": T, "T": T, "h": h, "H": 2 * h, "dim": 2, "kernel": kernel, "m": 1.0,
            "state": state, "gamma": gamma, "R": R, "rho_l": c.rho_liquid, "rho_g": c.rho_gas,
            "p_l": c.p_sat + gamma / R, "p_g": c.p_sat}


def _mechanical(d, gamma_mech, gamma_stress, core_clear=True, gamma_jump=None):
    """d with droppressure's readings: its mechanical Laplace gamma (from the core, and through
    the interface: gamma_jump, by default the same) and its interfacial stress."""
    return dict(d, gamma_mech=gamma_mech, gamma_jump=gamma_mech if gamma_jump is None else gamma_jump,
                gamma_stress=gamma_stress, gamma_mech_interface=gamma_mech,
                interior_anisotropy=0.0, p_core_mech=d["p_l"], p_core_eos=d["p_l"], p_vap_mech=d["p_g"],
                p_vap_eos=d["p_g"], core_clear=core_clear)


def test_fig6_drops_mean_and_standard_error_over_histories():
    """Non-circular drops are left out; the error is std/sqrt(n) of the histories; the theory
    is the planar gamma, which (p_l - p_g) R_e estimates to first order (doc/theory.md)."""
    from spam_analysis.reproduce import analysis_fig6
    S = analysis_fig6.summarise_drops([_drop(0.8, 2.0), _drop(0.8, 2.2), _drop(0.8, 2.4),
                                       _drop(0.8, 9.0, state="not circular")])["0.8"]
    assert (S["histories"], S["circular"]) == (4, 3)
    assert S["gamma"] == pytest.approx(2.2)
    assert S["gamma_err"] == pytest.approx(0.2 / math.sqrt(3))
    assert S["maxwell_rho_g"] == pytest.approx(vdw.coexistence(0.8).rho_gas)
    assert S["gamma_theory"] == pytest.approx(2.146, abs=0.002)      # doc/theory.md
    assert S["delta"] == pytest.approx(-0.284, abs=0.002)
    # a lone particle of mass 1 (w_h(0) = 5/(25 pi) = 0.064) is lighter than rho_g = 0.072 at
    # T = 0.8, not than rho_g = 0.037 at T = 0.7, and the report says which
    assert (S["self_density"], S["vapour_represented"]) == (pytest.approx(0.2 / math.pi), True)
    S7 = analysis_fig6.summarise_drops([_drop(0.7, 2.5), _drop(0.7, 2.6)])
    assert not S7["0.7"]["vapour_represented"]
    rho_g_rows = [r[0] for r in analysis_fig6.rows({"drops": S7, "oscillation": {}}) if "ρ_g" in r[0]]
    assert rho_g_rows and "not represented" in rho_g_rows[0]


def test_fig6_drops_of_half_the_h_in_units_of_h_5():
    """A drop with h, H halved is the drop twice as large in units of h (similarity): its gamma,
    like the theory's (gamma ~ H at fixed h/H), doubles in the units of h = 5."""
    from spam_analysis.reproduce import analysis_fig6
    S = analysis_fig6.summarise_drops([_drop(0.8, 1.05, R=10.5, h=2.5), _drop(0.8, 1.15, R=10.5, h=2.5)])
    S = S["0.8, h = 2.5"]
    assert (S["gamma_h5"], S["gamma_err_h5"], S["R_h5"]) == (pytest.approx(2.2), pytest.approx(0.1),
                                                             pytest.approx(21.0))
    assert 2 * S["gamma_theory"] == pytest.approx(analysis_fig6.theory_gamma(0.8)[0], rel=1e-3)


def test_fig6_rows_compare_drops_with_the_slab_of_their_kernel_in_the_units_of_h_5():
    """Each drop series is compared with the slab of its own kernel at its T: the Lucy drops
    with the slab group's, the C2 drops (Laplace and jump) with the fig6 group's wide C2 slab,
    which has rows of its own against its mean field; the jump at the surface of tension is
    compared with the theory's gamma(R)."""
    from spam_analysis.reproduce import analysis_fig6
    c2 = "wendland/c2"
    S = analysis_fig6.summarise_drops([_drop(0.8, 2.0), _drop(0.8, 2.2), _drop(0.8, 1.1, R=10.5, h=2.5)] +
                                      [dict(_mechanical(_drop(0.8, g, R=38.0, kernel=c2), 1.8, 1.6, gamma_jump=j),
                                            m=0.998)      # a disc start's M/N
                                       for g, j in ((1.5, 1.85), (1.7, 1.87))])
    assert set(S) == {"0.8", "0.8, h = 2.5", "0.8, wendland/c2"}
    # the slab group's Lucy slabs at m = 1 and (listed first) 1/2, the fig6 group's C2 slab
    lucy_slab = {"slab_T0.8_m0.5": {"T_set": 0.8, "m": 0.5, "gamma_excess": 2.0, "rho_g": 0.07,
                                    "model": {"kernel": "lucy"}},
                 "slab_T0.8": {"T_set": 0.8, "m": 1.0, "gamma_excess": 2.1, "rho_g": 0.07, "model": {"kernel": "lucy"}}}
    # a C2 slab of half the mass among the others, first: not the C2 drops' (m = 1)
    lucy_slab = {"slab_T0.8_c2_m0.5": {"T_set": 0.8, "m": 0.5, "gamma_excess": 1.5, "rho_g": 0.075,
                                       "model": {"kernel": c2}}, **lucy_slab}
    c2_slab = {"fig6_slab_T0.8": {"T_set": 0.8, "m": 1.0, "gamma_excess": 1.9, "gamma_theory": 1.887, "p_sat": 0.049,
                                  "p_normal": 0.05, "rho_g": 0.075, "model": {"kernel": c2}}}
    rows = analysis_fig6.rows({"drops": S, "oscillation": {}, "slabs": c2_slab}, lucy_slab)
    vs_slab = [r[1:3] for r in rows if "vs the slab" in r[0]]
    assert sorted(vs_slab) == [(1.9, pytest.approx(1.6)), (1.9, pytest.approx(1.86)),
                               (2.1, pytest.approx(2.1)), (2.1, pytest.approx(2.2))]
    vs_theory = [r[1] for r in rows if r[0].startswith("Fig. 6: drops' Laplace γ") and "planar mean field" in r[0]]
    assert vs_theory == [pytest.approx(analysis_fig6.theory_gamma(0.8)[0])] * 2 + \
        [pytest.approx(analysis_fig6.theory_gamma(0.8, kernel=c2)[0])]
    own = {r[0]: r[1:3] for r in rows if "slab's" in r[0] and "drops'" not in r[0]}
    assert own == {"Fig. 6: wendland/c2 slab's γ_excess at T = 0.8 (L_x = 80) vs its mean field": (1.887, 1.9),
                   "Fig. 6: wendland/c2 slab's P_N at T = 0.8 (L_x = 80) vs p_sat": (0.049, 0.05)}
    # the vapour against Kelvin's, a drop of R = 38 in C2's mean field, and against the slab's
    # vapour raised as much
    s = S["0.8, wendland/c2"]
    kelvin = vdw.drop_coexistence(0.8, analysis_fig6.theory_gamma(0.8, kernel=c2)[0] / 38.0).rho_gas
    assert kelvin > 1.01 * vdw.coexistence(0.8).rho_gas
    vapour = [r[1] for r in rows if r[0].startswith("Fig. 6: drops' ρ_g at T = 0.8, wendland/c2")]
    assert vapour == [vdw.coexistence(0.8).rho_gas, pytest.approx(kelvin),
                      pytest.approx(0.075 * kelvin / vdw.coexistence(0.8).rho_gas)]
    at_R = [r[1:3] for r in rows if "jump at the surface of tension" in r[0]]
    assert at_R == [(pytest.approx(s["gamma_theory_R"]), pytest.approx(1.86 * (1 - s["delta"] / 38.0)))]


def test_fig6_series_are_summarised_apart_with_their_mechanical_gammas():
    """The drops of R = 5 w and the paper's N = 2500 drops at one T are two entries, each with
    its own mean and error of the Laplace gamma, the mechanical gamma and the interfacial
    stress; only the sized drops are compared with their target of five widths."""
    from spam_analysis.reproduce import analysis_fig6 as f6
    assert (f6.drop_series("fig6_drop_T1_s4928"), f6.drop_series("fig6_n2500_T1_s4928"),
            f6.drop_series("fig6_osc_T0.6")) == (f6.SIZED, f6.PAPER_SIZE, None)
    sized = [_mechanical(_drop(0.8, 2.0), 2.1, 1.9, gamma_jump=2.05),
             _mechanical(_drop(0.8, 2.2), 2.3, 2.1, core_clear=False, gamma_jump=2.15)]
    paper = [_mechanical(_drop(0.8, 3.0, series=f6.PAPER_SIZE), 2.6, 2.5)]
    S = f6.summarise_drops(sized + paper)
    assert set(S) == {"0.8", "0.8, N = 2500"}
    s, p = S["0.8"], S["0.8, N = 2500"]
    assert (s["circular"], s["gamma"], p["circular"], p["gamma"]) == (2, pytest.approx(2.1), 1, pytest.approx(3.0))
    assert (s["gamma_mech"], s["gamma_mech_err"]) == (pytest.approx(2.2), pytest.approx(0.1))
    assert (s["gamma_stress"], s["gamma_stress_err"]) == (pytest.approx(2.0), pytest.approx(0.1))
    assert (s["gamma_jump"], s["gamma_jump_err"]) == (pytest.approx(2.1), pytest.approx(0.05))
    assert (s["p_core_mech"], s["core_clear"], p["core_clear"]) == (pytest.approx(np.mean([d["p_l"] for d in sized])),
                                                                  False, True)
    rows = f6.rows({"drops": S, "oscillation": {}})
    stress = {r[0]: r[2] for r in rows if "interfacial stress" in r[0]}
    assert sorted(stress.values()) == [pytest.approx(2.0), pytest.approx(2.5)]
    assert any("T = 0.8, N = 2500" in k for k in stress)
    jump = sorted(r[2] for r in rows if "Laplace jump through the interface" in r[0])
    assert jump == [pytest.approx(2.1), pytest.approx(2.6)]
    widths = [r[0] for r in rows if "interface widths" in r[0]]
    assert len(widths) == 1 and "N = 2500" not in widths[0]


def test_fig6_blocks_cover_only_the_averaging_window(tmp_path):
    """The within-history blocks are those of the last nave steps: a gamma that is 9 before
    the window and 1, 2, 3 in its three thirds gives the blocks 1, 2, 3 and their error."""
    from spam_analysis.reproduce import analysis_fig6
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    steps = np.arange(0, 9001, 200)
    gamma = np.where(steps <= 6000, 9.0, 1.0 + ((steps - 6001) // 1000))
    rows = "\n".join(f"{s} {0.1 * s:g} {g:g}" for s, g in zip(steps, gamma))
    (tmp_path / "log.lammps").write_text(setup_lines() + f"Step Time gamma_Laplace\n{rows}\n"
                                         "Loop time of 1 on 1 procs\n")
    res = Result(Job("fig6_drop_T0.8_s1", "drops", {"T": "0.8", "nave": "3000"}), tmp_path, 0, 0.0)
    blocks = analysis_fig6.window_blocks(res)
    assert (blocks.mean, blocks.stderr, blocks.n) == (pytest.approx(2.0), pytest.approx(1.0 / math.sqrt(3)), 3)


def test_fig6_interface_width_of_a_tanh_profile():
    """A tanh profile of half-width xi has the 10-90 % width 2 xi artanh(0.8), between the
    drop's own rho_l and rho_g; a profile that never reaches the 10 % level has none."""
    from spam_analysis.reproduce import analysis_fig6
    r = np.arange(0.25, 150, 0.5)
    rho_l, rho_g, R, xi = 1.2, 0.2, 70.0, 6.0
    rho = rho_g + 0.5 * (rho_l - rho_g) * (1 - np.tanh((r - R) / xi))
    d = {"rho_l": rho_l, "rho_g": rho_g, "profile": {"r": r, "rho": rho}}
    assert analysis_fig6.interface_width(d) == pytest.approx(2 * xi * math.atanh(0.8), rel=2e-3)
    assert math.isnan(analysis_fig6.interface_width(dict(d, rho_g=-5.0)))


def test_fig6_gamma_at_the_surface_of_tension_against_the_theory_of_radius():
    """A drop whose Delta p R_s is the theory's gamma(R_s) = gamma (1 - delta/R_s) at R_s = R_e - delta
    (Tolman) agrees with it; its Laplace gamma Delta p R_e is then the planar gamma to first order."""
    from spam_analysis.reproduce import analysis_fig6
    g_inf, delta = analysis_fig6.theory_gamma(0.9)
    R_e = 50.0
    R_s = R_e - delta
    laplace = g_inf * (1 - delta / R_s) / R_s * R_e
    S = analysis_fig6.summarise_drops([_drop(0.9, laplace, R=R_e)])["0.9"]
    assert S["gamma_s"] == pytest.approx(S["gamma_theory_R"], rel=1e-4)
    assert S["gamma_theory_R"] == pytest.approx(g_inf * (1 - delta / R_s))


def test_late_period_of_a_3d_oscillation_sees_the_fast_late_swings():
    """A large, slow first swing (period 120, damped within t = 40) on top of small, fast
    swings (period 60): the fit over the last 60 % of the record finds the fast ones.  Noise
    alone, even in antiphase, and x and z swinging in phase give no period."""
    from spam_analysis.reproduce.analysis3d import late_period
    rng = np.random.default_rng(5)
    t = np.arange(0, 300, 1.0)
    mode = lambda s: (40 * np.exp(-t / 20) * np.cos(2 * np.pi * t / 120)
                      + 4 * np.exp(-t / 150) * np.cos(2 * np.pi * t / 60)) * s
    x = 71 + mode(1.0) + rng.normal(0, 0.05, t.size)
    z = 71 + mode(-2.0) + rng.normal(0, 0.05, t.size)
    late = late_period(t, x, z)
    assert late["tau_late"] == pytest.approx(60, rel=0.01)
    assert late["tau_late_err"] < 0.02 * late["tau_late"]
    noise = rng.normal(0, 0.05, t.size)     # antiphase noise, no oscillation: below the rms
    assert late_period(t, 71 + noise, 71 - 2 * noise + rng.normal(0, 0.01, t.size)) == {}
    assert late_period(t, x, 71 + mode(2.0)) == {}     # in phase: not the l = 2 mode


def test_3d_report_rows_name_the_resolution_and_the_stretch(tmp_path):
    """analysis3d.analyse on drop and oscillation folders: each row names its m (and the
    oscillation's stretch s); the late period of a clean synthetic record is reported; a drop
    in a seeded vapour has a row for its vapour density."""
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    header = "# TimeStep c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] f_int[5] v_Tc\n"
    row = "3000 1.66 0.0 19.0 0.38 0.0 3.6 0.6 0.6\n"
    drop, osc = tmp_path / "drop", tmp_path / "osc"
    for folder, name in ((drop, "drop3d.laplace"), (osc, "osc3d.laplace")):
        folder.mkdir()
        (folder / name).write_text(header + row)
        (folder / "log.lammps").write_text(setup_lines(3, m=6.0 if folder == drop else 12.0))
    t = np.arange(0, 300, 1.0)
    swing = 4 * np.exp(-t / 150) * np.cos(2 * np.pi * t / 60)
    rows = "\n".join(f"{10 * i} {ti:g} {71 + s:.6f} {71 - 2 * s:.6f}" for i, (ti, s) in enumerate(zip(t, swing)))
    (osc / "log.lammps").write_text(setup_lines(3, m=12.0) + f"Step Time v_gxx v_gzz\n{rows}\n"
                                    "Loop time of 1 on 1 procs\n")
    vapour = tmp_path / "vapour"
    vapour.mkdir()
    (vapour / "log.lammps").write_text(setup_lines(3, m=3.0))
    (vapour / "drop3d.laplace").write_text(header + "3000 1.52 0.08 19.0 0.30 0.06 2.2 0.8 0.8\n")
    results = {"3d_drop_T0.6_m6": Result(Job("3d_drop_T0.6_m6", "drop3d", {"T": "0.6", "m": "6.0"}), drop, 0, 0.0),
               "3d_drop_T0.8_m3_vapour": Result(Job("3d_drop_T0.8_m3_vapour", "drop3d",
                                                    {"T": "0.8", "m": "3.0", "rhog": "0.0717"}), vapour, 0, 0.0),
               "3d_oscillation_T0.6_s1.03": Result(Job("3d_oscillation_T0.6_s1.03", "oscillation3d",
                                                       {"T": "0.6", "s": "1.03"}), osc, 0, 0.0)}
    summary, report_rows = analysis3d.analyse(results)
    names = [r[0] for r in report_rows]
    assert any("ρ_l at T = 0.6, m = 6 (" in n for n in names)
    assert any("l = 2 period at T = 0.6, m = 12, s = 1.03 (" in n for n in names)
    # the vapour's row only where one was seeded, against Maxwell's rho_g at the drop's T
    gas = [r for r in report_rows if "vapour ρ_g" in r[0]]
    assert len(gas) == 1 and "T = 0.8, m = 3 " in gas[0][0]
    assert gas[0][1] == pytest.approx(0.07169633, rel=1e-6) and gas[0][2] == 0.08
    late = [r for r in report_rows if "late swings" in r[0]]
    assert len(late) == 1 and late[0][2] == pytest.approx(60, rel=0.01)
    assert summary["3d_oscillation_T0.6_s1.03"]["s"] == 1.03


def test_3d_thermal_oscillation_is_compared_with_the_mechanical_laplace_gamma(tmp_path):
    """An oscillation with thermal motion (-var kTnoise) gets a γ_τ row against the Laplace γ from
    the mechanical pressures of the core and of the vapour, which hold the kinetic pressure the
    EOS route leaves out, and its rows name the drop's kinetic temperature.  A synthetic record
    at Rayleigh's period for that γ gives γ_τ = γ_mech; a run without noise gets no such row."""
    from spam_analysis import vdw
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    rho, R, p_eos, p_core, pg_eos, p_vap = 1.64, 19.27, 0.33, 0.36, 0.05, 0.07
    gamma_mech = (p_core - p_vap) * R / 2.0
    tau = vdw.rayleigh_period(R, rho, gamma_mech, dim=3)
    header = ("# TimeStep c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] f_int[5] v_Tc v_pcore "
              "c_tkin v_pvap\n")
    t = np.arange(0, 300, 1.0)
    swing = 4 * np.exp(-t / 250) * np.cos(2 * np.pi * t / tau)
    rows = "\n".join(f"{10 * i} {ti:g} {71 + s:.6f} {71 - 2 * s:.6f}" for i, (ti, s) in enumerate(zip(t, swing)))
    results = {}
    for noise in ("3.0", "0.0"):
        folder = tmp_path / noise
        folder.mkdir()
        (folder / "osc3d.laplace").write_text(header + f"3000 {rho} 0.08 {R} {p_eos} {pg_eos} "
                                              f"{(p_eos - pg_eos) * R / 2} 0.61 0.62 {p_core} 0.6 {p_vap}\n")
        (folder / "log.lammps").write_text(setup_lines(3, m=12.0) + f"Step Time v_gxx v_gzz\n{rows}\n"
                                           "Loop time of 1 on 1 procs\n")
        tag = f"3d_oscillation_T0.6_noise{noise}"
        vapour = {"rhog": "0.08", "L": "64"} if noise != "0.0" else {}
        results[tag] = Result(Job(tag, "oscillation3d", {"T": "0.6", "s": "1.03", "kTnoise": noise, **vapour}),
                              folder, 0, 0.0)
    summary, report_rows = analysis3d.analyse(results)
    # the drop in its seeded vapour moves it: gamma_tau with rho_l + 2 rho_g / 3 (Lamb), against
    # the mechanical Laplace gamma and the mean field with the kinetic pressure
    lamb = [r for r in report_rows if "inertia of the vapour" in r[0]]
    viscous = [r for r in report_rows if "of a viscous drop" in r[0]]
    damped = [r for r in report_rows if "of a damped oscillator" in r[0]]
    report_rows = [r for r in report_rows if r not in lamb + viscous + damped]
    # the record's exact period and decay (t_d = 250; the fit finds both to 1e-7) as a viscous
    # drop's and a damped oscillator's: against the mechanical Laplace gamma in the vapour,
    # against the EOS one without (2 rows each, with the mean field)
    quiet = summary["3d_oscillation_T0.6_noise0.0"]
    assert len(viscous) == 4 and sum("ρ_g = 0.080" in r[0] for r in viscous) == 2
    for run, outer, laplace_gamma in ((summary["3d_oscillation_T0.6_noise3.0"], 0.08, gamma_mech),
                                      (quiet, 0.0, (p_eos - pg_eos) * R / 2)):
        expected = vdw.gamma_tau_viscous(tau, 250.0, R, rho, 3, rho_outer=outer)
        assert (run["gamma_tau_viscous"], run["nu_tau"]) == pytest.approx(expected, rel=1e-5)
        assert [r[1] for r in viscous if r[2] == run["gamma_tau_viscous"]][0] == pytest.approx(laplace_gamma, rel=1e-9)
        # the record swings at Rayleigh's period for gamma_mech, so as a damped oscillator's
        inertia = vdw.inertial_density(rho, outer, 3) / rho
        assert run["gamma_tau_damped"] == pytest.approx(gamma_mech * inertia * (1 + (tau / (2 * np.pi * 250)) ** 2),
                                                        rel=1e-5)
        assert [r[1] for r in damped if r[2] == run["gamma_tau_damped"]][0] == pytest.approx(laplace_gamma, rel=1e-9)
    assert len(damped) == 4 and sum("ρ_g = 0.080" in r[0] for r in damped) == 2
    noisy = summary["3d_oscillation_T0.6_noise3.0"]
    assert noisy["gamma_tau_vapour"] == pytest.approx(noisy["gamma_tau"] * (1 + 2 * 0.08 / (3 * rho)), rel=1e-12)
    assert len(lamb) == 2 and "ρ_g = 0.080" in lamb[0][0] and "gamma_tau_vapour" not in summary["3d_oscillation_T0.6_noise0.0"]
    assert lamb[0][1:3] == pytest.approx((gamma_mech, noisy["gamma_tau_vapour"]), rel=1e-12)
    assert lamb[1][1] == pytest.approx(noisy["gamma_theory_kinetic"], rel=1e-12)
    mech = [r for r in report_rows if r[0].startswith("3d: γ_τ") and "mechanical pressure" in r[0]]
    assert len(mech) == 1 and "thermal motion T_kin = 0.60" in mech[0][0]
    assert mech[0][1] == pytest.approx(gamma_mech, rel=1e-9)
    assert mech[0][2] == pytest.approx(gamma_mech, rel=0.01)
    assert summary["3d_oscillation_T0.6_noise3.0"]["tau_rayleigh_mech"] == pytest.approx(tau, rel=1e-9)
    # both against the mean field at the drop's T (v_Tc = 0.62); the thermal one also with the
    # particles' kinetic pressure rho T_kin/m (T_kin = 0.6, the script's m = 12)
    from spam_analysis import theory
    plain = [r for r in report_rows if r[0].startswith("3d: γ_τ") and "mean-field planar γ at the drop's T = 0.620" in r[0]]
    kinetic = [r for r in report_rows if "kinetic pressure ρ T_kin/m" in r[0]]
    assert len(plain) == 2 and len(kinetic) == 1 and "T_kin = 0.60" in kinetic[0][0]
    assert plain[0][1] == pytest.approx(theory.surface_tension(0.62, dim=3), rel=1e-12)
    assert kinetic[0][1] == pytest.approx(theory.surface_tension(0.62, dim=3, theta=0.05), rel=1e-12)
    assert kinetic[0][1] < plain[0][1]
    # the mechanical Laplace gamma, too, against the mean field with the kinetic pressure
    laplace = [r for r in report_rows if r[0].startswith("3d: Laplace γ from the core's mechanical pressure")]
    assert len(laplace) == 1 and "with ρ T_kin/m" in laplace[0][0]
    assert laplace[0][1:3] == pytest.approx((kinetic[0][1], gamma_mech), rel=1e-12)


def test_3d_oscillation_with_fix_fluctuations_is_compared_with_the_mechanical_laplace_gamma(tmp_path):
    """fix spam/rk4 fluctuations (KB in the log, no kTnoise) is thermal motion too: γ_τ against
    the mechanical Laplace γ, the rows name K_B, and the mean field takes theta = KB T/m."""
    from spam_analysis import theory, vdw
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    rho, R, p_eos, p_core, pg_eos, p_vap = 1.65, 19.2, 0.33, 0.36, 0.0, 0.0
    gamma_mech = (p_core - p_vap) * R / 2.0
    tau = vdw.rayleigh_period(R, rho, gamma_mech, dim=3)
    t = np.arange(0, 300, 1.0)
    swing = 4 * np.exp(-t / 250) * np.cos(2 * np.pi * t / tau)
    rows = "\n".join(f"{10 * i} {ti:g} {71 + x:.6f} {71 - 2 * x:.6f}" for i, (ti, x) in enumerate(zip(t, swing)))
    (tmp_path / "osc3d.laplace").write_text(
        "# TimeStep c_rad[1] c_rad[2] c_rad[3] c_rad[4] c_rad[5] c_rad[6] f_int[5] v_Tc v_pcore c_tkin v_pvap\n"
        f"3000 {rho} 0.01 {R} {p_eos} {pg_eos} {(p_eos - pg_eos) * R / 2} 0.58 0.60 {p_core} 0.55 {p_vap}\n")
    (tmp_path / "log.lammps").write_text(
        setup_lines(3, m=12.0, fixes=("int all spam/rk4 temp 0.6 thermostat 0.6 20.0 fluctuations 1.0 4928",))
        + f"Step Time v_gxx v_gzz\n{rows}\nLoop time of 1 on 1 procs\n")
    tag = "3d_oscillation_T0.6_fluctuations_s1.05"
    job = Job(tag, "oscillation3d", {"T": "0.6", "s": "1.05", "KB": "1.0", "kTnoise": "0.0"})
    summary, report_rows = analysis3d.analyse({tag: Result(job, tmp_path, 0, 0.0)})
    assert summary[tag]["KB"] == 1.0
    mech = [r for r in report_rows if r[0].startswith("3d: γ_τ at T") and "mechanical pressure" in r[0]]
    assert len(mech) == 1 and "thermal motion T_kin = 0.55 (fluctuations K_B = 1)" in mech[0][0]
    assert mech[0][1] == pytest.approx(gamma_mech, rel=1e-9) and mech[0][2] == pytest.approx(gamma_mech, rel=0.01)
    damped = [r for r in report_rows if "of a damped oscillator" in r[0] and "Laplace γ" in r[0]]
    assert len(damped) == 1 and damped[0][1] == pytest.approx(gamma_mech, rel=1e-9)
    kinetic = [r for r in report_rows if "kinetic pressure ρ T_kin/m" in r[0]]
    assert kinetic and kinetic[0][1] == pytest.approx(theory.surface_tension(0.6, dim=3, theta=1.0 * 0.6 / 12.0),
                                                      rel=1e-12)


def test_3d_rotation_rows_are_grouped_by_drop_size(tmp_path):
    """Two drop sizes, three h each, exact exponential decays with tau = c/h^2 (c = 6e3 and
    5.4e4) at eta = 5 and one eta = 10 run: the rows name N, give c = tau h^2 per size against
    its smallest h, the exponent 2 of tau(h), and tau eta against eta = 5 of the same size."""
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    results = {}
    for n, c in ((10, 6.0e3), (20, 5.4e4)):
        for h, eta in ((6.0, 5.0), (7.5, 5.0), (10.0, 5.0), (7.5, 10.0)):
            tag = f"3d_rotation_n{n}_h{h:g}_eta{eta:g}"
            tau = c / h ** 2 * 5.0 / eta
            t = np.linspace(0.0, 2 * tau, 200)
            rows = "\n".join(f"{i} {ti:.6g} {1e5 * np.exp(-ti / tau):.10g}" for i, ti in enumerate(t))
            folder = tmp_path / tag
            folder.mkdir()
            (folder / "log.lammps").write_text(setup_lines(3, m=8.0, h=h, H=2 * h) +
                                               f"Step Time c_shape[6]\n{rows}\nLoop time of 1 on 1 procs\n")
            job = Job(tag, "rotation3d", {"n": str(n), "h": str(h), "eta": str(eta)})
            results[tag] = Result(job, folder, 0, 0.0)
    summary, report_rows = analysis3d.analyse(results)
    by_name = {r[0]: r for r in report_rows}
    for N, c in ((1000, 6.0e3), (8000, 5.4e4)):
        assert by_name[f"3d rotation, N = {N}: c = τh² at h = 10 (h = 6)"][1:3] == pytest.approx((c, c), rel=1e-4)
        assert by_name[f"3d rotation, N = {N}: exponent n of τ ∝ h^−n (c = τh²: 2)"][2] == pytest.approx(2.0, abs=1e-3)
        assert by_name[f"3d rotation, N = {N}: τη at η = 10 (η = 5)"][2] == pytest.approx(5 * c / 7.5 ** 2, rel=1e-4)
    assert len(report_rows) == 2 * 5
    assert summary["3d_rotation_n20_h6_eta5"]["n"] == 20


def test_fig6_drop_size_follows_the_kernels_own_interface():
    """A Wendland C4 drop is sized by C4's mean-field interface (narrower than Lucy's), and a
    lone C4 particle of mass 1 (m w(0) = 0.115) is still lighter than rho_g = 0.206 at T = 1.0."""
    from spam_analysis import theory
    from spam_analysis.reproduce import analysis_fig6
    for kernel in ("lucy", "wendland/c4"):
        size = analysis_fig6.drop_size(1.0, kernel=kernel)
        assert size["R"] == pytest.approx(5 * theory.planar_interface(1.0, kernel=kernel).width)
        assert size["m"] == 1.0 and size["N"] == size["M"]
    assert analysis_fig6.drop_size(1.0, kernel="wendland/c4")["R"] < 0.8 * analysis_fig6.drop_size(1.0)["R"]


def test_fig6_analysis_of_runs_that_did_not_run_or_stopped_early(tmp_path):
    """A fig6 slab or drop that has not run is listed as such (drops by their kernel), and a drop
    that stopped before its pair_style (no h or kernel in its log) is summarised with its job's
    h and kernel beside its seeds: the report goes on."""
    from spam_analysis.reproduce import analysis_fig6 as f6
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import NOT_FINISHED, Result
    c2 = "wendland/c2"
    (tmp_path / "stopped").mkdir()
    (tmp_path / "stopped" / "screen.txt").write_text("ERROR: Unknown command: pair_stile (in.drops:1)\n")
    (tmp_path / "stopped" / "log.lammps").write_text("dimension 2\nERROR: Unknown command: pair_stile\n")
    by_tag = {
        "fig6_slab_T0.8": Result(Job("fig6_slab_T0.8", "slab", {"T": "0.8", "kernel": c2}), tmp_path / "none", 1,
                                 0.0, NOT_FINISHED),
        "fig6_drop_T0.8_s4928": Result(Job("fig6_drop_T0.8_s4928", "drops", {"T": "0.8", "kernel": c2}),
                                       tmp_path / "none", 1, 0.0, NOT_FINISHED),
        "fig6_drop_T0.8_s1234": Result(Job("fig6_drop_T0.8_s1234", "drops", {"T": "0.8", "kernel": c2}),
                                       tmp_path / "stopped", 1, 0.0, "ERROR: Unknown command: pair_stile"),
    }
    S, rows = f6.analyse(by_tag)
    assert S["slabs"]["fig6_slab_T0.8"]["status"] == NOT_FINISHED
    assert ("Fig. 6: slab fig6_slab_T0.8", "γ_excess", NOT_FINISHED, "fig6") in rows
    s = S["drops"]["0.8, wendland/c2"]
    assert (s["histories"], s["circular"], s["kernel"], s["h"]) == (2, 0, c2, 5.0)
    assert sorted(s["states"]) == ["not run", "stopped"]


def test_slab_rows_name_a_slab_of_another_particle_mass():
    """Two slabs at one T, of mass 1 (in.slab's default) and 1/4, give rows of their own: the
    second named by its mass."""
    from spam_analysis.reproduce import analysis_slab
    slab = lambda m, g: dict(T_set=0.6, m=m, gamma_excess=g, gamma_theory=3.72, p_sat=0.009,  # noqa: E731
                             p_normal=0.0, gamma_raw=3.5)
    rows = analysis_slab.slab_rows([slab(1.0, 3.8), slab(0.25, 3.7)])
    names = [r[0] for r in rows]
    assert len(set(names)) == len(names) == 6
    assert [r[2] for r in rows if r[0].startswith("slab: γ_excess")] == [3.8, 3.7]
    assert "m = 0.25" in names[3] and "m =" not in names[0]
