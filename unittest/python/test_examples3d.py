"""The physics the reference logs of examples/{drop3d,rotation3d} record: the drop is spherical at
the density of the vdW liquid compressed by its Laplace pressure; L_z decays.  (Fresh runs
against the logs, their rank counts and energy conservation: test_paper_examples.py.)
"""
import re

import numpy as np
import pytest

from helpers import column, example_reference as reference
import spam_analysis as sa


def _vars(**kw):
    """-var arguments for run_lmp"""
    return [a for k, v in kw.items() for a in ("-var", k, str(v))]


def test_reference_drop_is_a_spherical_liquid_drop():
    """The quick 3d drop (T = 0.6, free of its periodic images) ends spherical.  Its core
    particles' own densities rho_i are those of the vdW liquid at the Laplace pressure
    p_sat + 2 gamma / R (measured: 0.3 % off, mean of the last 1000 steps; without the Laplace
    compression the comparison is 1.8 % off, with a factor 2 in the cohesion tens of per cent).
    The interpolated rho(0) lies 2.9 % higher: the particles' correlation hole, larger at the 72
    neighbours within h of this resolution than at the 120 of the 2d drops (doc/notes/reproduce.md)."""
    last = reference("drop3d", 1)[-1]
    assert column(last, "aspect")[-1] < 1.1
    tail = slice(-10, None)    # t = 110 ... 200
    T = column(last, "T_spam")[tail].mean()
    rho_core, R, gamma = (column(last, c)[tail].mean() for c in ("c_rhocore", "R_e", "gamma_Laplace"))
    assert gamma > 0 and 17.0 < R < 21.0
    p_in = sa.coexistence(T).p_sat + 2.0 * gamma / R
    assert rho_core == pytest.approx(sa.liquid_density(p_in, T), rel=0.01)
    assert column(last, "rho_l")[tail].mean() > rho_core


def test_reference_rotation_decays():
    L = column(reference("rotation3d", 1)[-1], "L_z_shape")
    assert L[0] > 0 and np.all(np.diff(L) < 0)
    assert L[-1] / L[0] < 0.5


def test_drop3d_vapour_seeded_at_a_given_density(tmp_path):
    """-var rhog seeds the box around the cube with round(rhog (L^3 - side^3)/m) vapour atoms,
    none inside the cube and none closer than half a lattice spacing to another atom; the seed
    picks the gas (the T = 0.8 drop in its vapour at coexistence, doc/notes/reproduce.md)."""
    from conftest import REPO, run_lmp
    from spam_analysis.lammpsio import read_dump
    anchor = "mass            * ${m}\n"    # the atoms as created, before they move
    script = (REPO / "examples" / "drop3d" / "in.drop3d").read_text().replace(
        anchor, anchor + "write_dump all custom start.dump id x y z modify format float %.17g\n")
    n, m, spacing, L, rhog = 4, 12.0, 2.0, 24.0, 0.1
    side = n * spacing
    first = []
    for seed in (4928, 777):
        run = tmp_path / str(seed)
        run.mkdir()
        run_lmp(script, run, args=_vars(n=n, m=m, spacing=spacing, L=L, rhog=rhog, seed=seed, nprep=0,
                                        nrun=10, nave=10, image="no"))
        snap = read_dump(run / "start.dump")[0]
        xyz, vap = np.column_stack([snap[c] for c in "xyz"]), snap["id"] > n ** 3
        assert len(xyz) == n ** 3 + round(rhog * (L ** 3 - side ** 3) / m)
        assert np.all(np.abs(xyz[vap]).max(axis=1) >= 0.5 * side - 1e-9)
        d = np.linalg.norm(xyz[vap, None, :] - xyz[None, :, :], axis=2)
        d[d == 0] = np.inf
        assert d.min() >= 0.5 * spacing - 1e-9
        first.append(np.sort(xyz[vap, 0]))
    assert not np.allclose(first[0], first[1])


def test_drop3d_refuses_a_negative_vapour_density(tmp_path):
    from conftest import REPO, run_lmp
    proc = run_lmp((REPO / "examples" / "drop3d" / "in.drop3d").read_text(), tmp_path,
                   args=["-var", "n", "4", "-var", "rhog", "-0.1"], check=False)
    assert "in.drop3d: rhog = -0.1 is negative" in proc.stdout
    assert "Step" not in proc.stdout


def _oscillation3d(tmp_path, **kw):
    from conftest import REPO, run_lmp, thermo_table
    proc = run_lmp((REPO / "examples" / "oscillation3d" / "in.oscillation3d").read_text(), tmp_path,
                   args=_vars(**{**dict(n=6, nprep=300, nrelax=100, nave=50, nosc=20), **kw}))
    return thermo_table(proc.stdout)


def test_oscillation3d_thermal_motion_keeps_the_drop_isothermal(tmp_path):
    """-var kTnoise overlays pair dpd/tstat: the particles move thermally (a kinetic temperature
    of the drop in osc3d.laplace, a kinetic energy kept through the stretch), and the fix's
    thermostat on each particle's T is never removed (the heat the noise brings is small over
    a short run, so the commands executed are checked), and the Laplace averages are inviscid,
    as the oscillation is.  Without it, stage 2 is microcanonical and viscous, and the stretch
    starts from rest."""
    from spam_analysis.lammpsio import read_ave_time_scalar
    T = 0.6
    for noise in (0.0, 3.0):
        run = tmp_path / str(noise)
        run.mkdir()
        blocks = _oscillation3d(run, T=T, kTnoise=noise)
        lap = read_ave_time_scalar(run / "osc3d.laplace")
        ke0 = column(blocks[-1], "E_kin")[0]
        executed = (run / "log.lammps").read_text().splitlines()
        inviscid = next(k for k, line in enumerate(executed)
                        if line.startswith("pair_coeff") and "eta 0.0" in line)
        averaged = next(k for k, line in enumerate(executed) if line.startswith("unfix           lap"))
        assert (inviscid < averaged) == (noise > 0.0)
        assert lap["v_pvap"][-1] == 0.0                # no box, no vapour
        if noise == 0.0:
            assert ke0 == 0.0
            assert "unfix int" in executed
            e = column(blocks[1], "E_tot")
            assert np.abs(e - e[0]).max() < 1e-6 * np.abs(e[0])
        else:
            assert lap["c_tkin"][-1] > 0.1 * T       # thermal motion
            assert ke0 > 0.0                          # kept through the stretch
            assert "unfix int" not in executed
        assert np.isfinite(lap["v_pcore"][-1]) and lap["v_pcore"][-1] > 0.0


def test_oscillation3d_with_fluctuations(tmp_path):
    """-var KB gives the particles thermal motion from fix spam/rk4 fluctuations: a kinetic
    temperature of the drop, kept through the stretch; stage 2 is microcanonical and conserves
    energy with the noise on; the oscillation runs with the friction etaf, not inviscid."""
    from spam_analysis.lammpsio import read_ave_time_scalar
    T = 0.6
    blocks = _oscillation3d(tmp_path, T=T, KB=1.0, etaf=0.25)
    lap = read_ave_time_scalar(tmp_path / "osc3d.laplace")
    log = (tmp_path / "log.lammps").read_text()
    assert lap["c_tkin"][-1] > 0.1 * T
    assert column(blocks[-1], "E_kin")[0] > 0.0
    e = column(blocks[1], "E_tot")
    assert np.abs(e - e[0]).max() < 1e-6 * np.abs(e[0])
    assert "pair friction of shear viscosity 0.25" in log
    assert "dpd/tstat" not in "".join(line for line in log.splitlines() if line.startswith("pair_style"))


def test_oscillation3d_in_a_periodic_box_with_its_vapour(tmp_path):
    """-var L makes the box periodic and -var rhog seeds round(rhog (L^3 - side^3)/m) vapour
    atoms around the cube; the stretch then moves only the drop's particles (rho >= 0.5), so the
    vapour far from the drop stays where it was.  The vapour's mechanical pressure v_pvap, taken
    over the whole box, is LAMMPS's pressure (virial and kinetic)."""
    from conftest import REPO, run_lmp
    from spam_analysis.lammpsio import read_ave_time_scalar, read_dump
    n, m, L, rhog = 4, 12.0, 30.0, 0.05
    anchor = 'print           "deformation:'    # the atoms just before and just after the stretch
    script = (REPO / "examples" / "oscillation3d" / "in.oscillation3d").read_text()
    dump = "write_dump all custom {} id x y z c_spam[1] modify sort id format float %.17g\n"
    script = script.replace("if \"${nvap} > 0\" then \"set group drop", dump.format("before.dump")
                            + "if \"${nvap} > 0\" then \"set group drop", 1)
    script = script.replace(anchor, dump.format("after.dump") + anchor, 1)
    script = re.sub(r"variable +rvap equal .*", "variable rvap equal 0.0\n"
                    "compute pvir all pressure NULL virial\ncompute keall all ke\n"
                    "variable pbox equal c_pvir+c_keall/(1.5*vol)", script)
    script = script.replace("v_pvap file osc3d.laplace", "v_pvap v_pbox file osc3d.laplace")
    run_lmp(script, tmp_path, args=_vars(n=n, L=L, rhog=rhog, T=0.8, nprep=20, nrelax=20, nave=10, nosc=10))
    before, after = (read_dump(tmp_path / f)[0] for f in ("before.dump", "after.dump"))
    assert len(before["id"]) == n ** 3 + round(rhog * (L ** 3 - (2.0 * n) ** 3) / m)
    # the vapour's mechanical pressure: beyond rvap = 0 (all atoms, the whole box) LAMMPS's own
    lap = read_ave_time_scalar(tmp_path / "osc3d.laplace")
    assert lap["v_pvap"][-1] == pytest.approx(lap["v_pbox"][-1], rel=1e-9)
    moved = np.abs(after["x"] - before["x"]) > 1e-12
    drop = before["c_spam[1]"] >= 0.5
    assert moved[drop].mean() > 0.9 and not moved[before["c_spam[1]"] < 0.1].any()


@pytest.mark.parametrize("bad,message", [
    (dict(kTnoise=-0.5), "kTnoise = -0.5 is negative"),
    (dict(rhog=0.05), "rhog = 0.05 needs a periodic box (-var L)"),
    (dict(L=12, rhog=0.05), "L = 12 must exceed the cube side 8 by the cohesion range 10"),
    (dict(rhog=-0.1), "rhog = -0.1 is negative")])
def test_oscillation3d_refuses_bad_noise_or_vapour(tmp_path, bad, message):
    from conftest import REPO, run_lmp
    proc = run_lmp((REPO / "examples" / "oscillation3d" / "in.oscillation3d").read_text(), tmp_path,
                   args=_vars(n=4, **bad), check=False)
    assert f"in.oscillation3d: {message}" in proc.stdout
    assert "Step" not in proc.stdout
