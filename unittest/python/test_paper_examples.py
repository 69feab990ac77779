"""examples/{drops,oscillation,squeeze,rotation} and their 3d counterparts {drop3d,oscillation3d,
rotation3d}, examples/wall, the sessile drops {wetting,wetting3d} and the sheared_drop: the quick
variants against their reference logs log.DDMonYY.<name>.g++.1 and .g++.4, and the physics the
reference logs record (the 3d physics in test_examples3d.py).

A fresh serial run with the first stage shortened (-var nprep 400 ..., the later stages cut to a
few steps) must reproduce the first 400 steps of the serial reference log to its 8 printed
digits (rtol 1e-6); a 4-rank run of the drops example likewise the 4-rank log.  L_z is
round-off noise around zero before a spin-up, so it is compared with an absolute tolerance
scaled by the largest |L_z| a log holds.  Over the full quick runs the two rank counts agree
until chaos amplifies the round-off (the inviscid oscillation: a few per cent after 4000 steps),
so only the first stage is compared between them.
"""
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, run_lmp, thermo_table
from spam_analysis import outputs
from spam_analysis.reproduce import lammpsrun
from helpers import EXAMPLES, SHORT, column, column_index, example_reference as reference

NAMES = ("drops", "oscillation", "squeeze", "rotation", "drop3d", "oscillation3d", "rotation3d", "wall",
         "wetting", "wetting3d", "sheared_drop")

# L_z (fix spam/rk4 and compute spam/shape), L_z/I: zero up to round-off at first; by their
# names and, in a log written before the examples named them, their positions
NOISE = {n for c in ("L_z", "L_z_shape", "omega_shape") for n in outputs.example_column(c)}


def fresh(name, tmp_path, nprocs, **v):
    shutil.copy(EXAMPLES / name / f"in.{name}", tmp_path)
    args = [a for k, x in v.items() for a in ("-var", k, str(x))]
    run_lmp((EXAMPLES / name / f"in.{name}").read_text(), tmp_path, nprocs=nprocs, args=args)
    return thermo_table((tmp_path / "log.lammps").read_text())


def compare(cols, got, want, noise_scale):
    want = want[: len(got)]
    np.testing.assert_array_equal(got[:, 0], want[:, 0])
    exact = [i for i, c in enumerate(cols) if i > 0 and c not in NOISE]
    np.testing.assert_allclose(got[:, exact], want[:, exact], rtol=1e-6, atol=1e-12)
    for i, c in enumerate(cols):
        if c in NOISE:
            np.testing.assert_allclose(got[:, i], want[:, i], rtol=0, atol=max(1e-6 * noise_scale, 1e-8))


def lz_scale(blocks, cols):
    return max([np.abs(b[:, cols.index(c)]).max() for _, b in blocks for c in NOISE if c in cols] + [0.0]) + 1e-30


@pytest.mark.parametrize("name", NAMES)
def test_first_stage_serial(name, tmp_path):
    ref = reference(name, 1)
    cols, want = ref[0]
    got_cols, got = fresh(name, tmp_path, 1, **SHORT[name])[0]
    assert got_cols == cols
    assert len(got) == 3                                   # steps 0, 200, 400 (3d: 0, 100, 200)
    compare(cols, got, want, lz_scale(ref, cols))


def test_drops_first_stage_four_ranks(tmp_path):
    ref = reference("drops", 4)
    cols, want = ref[0]
    _, got = fresh("drops", tmp_path, 4, **SHORT["drops"])[0]
    compare(cols, got, want, lz_scale(ref, cols))


@pytest.mark.parametrize("name", NAMES)
def test_reference_logs_agree_in_first_stage(name):
    one, four = reference(name, 1), reference(name, 4)
    assert len(one) == len(four)
    cols, a = one[0]
    assert four[0][0] == cols and four[0][1].shape == a.shape
    compare(cols, four[0][1], a, lz_scale(one, cols))


@pytest.mark.parametrize("name,blocks", [("drops", [1]), ("oscillation", [1, 2]), ("squeeze", [1, 3]),
                                         ("rotation", [1, 3]), ("drop3d", [1]), ("oscillation3d", [1, 2]),
                                         ("rotation3d", [1, 3])])
def test_microcanonical_stages_conserve_energy(name, blocks):
    """Stages without thermostat, walls or torque conserve the total energy (RK4 error only).
    The runs without viscosity (oscillation, stage 3) still conserve it."""
    log = reference(name, 1)
    for b in blocks:
        e = column(log[b], "E_tot")
        assert np.abs(e - e[0]).max() < 1e-6 * np.abs(e[0]), (name, b)


def test_reference_drop_is_a_liquid_drop():
    """The quick drop (T = 0.87) ends circular, at the liquid density of the vdW coexistence
    curve within 3 % (the Laplace pressure compresses it by about 1 %)."""
    import spam_analysis as sa
    log = reference("drops", 1)
    last = log[-1]
    x, y = column(last, "x_extent")[-1], column(last, "y_extent")[-1]
    assert abs(x / y - 1) < 0.05 and x < 80 - 5
    T = column(last, "T_spam")[-1]
    rho_l = column(last, "rho_l")[-5:].mean()
    assert rho_l == pytest.approx(sa.coexistence(T).rho_liquid, rel=0.03)
    assert column(last, "gamma_Laplace")[-5:].mean() > 0          # gamma > 0


def test_reference_rotation_decays():
    """After the spin-up, L_z about the centre of mass decays slowly and monotonically."""
    L = column(reference("rotation", 1)[-1], "L_z_shape")
    assert L[0] > 0 and np.all(np.diff(L) < 0)
    assert 0.7 < L[-1] / L[0] < 0.99


def test_reference_rotation_momentary_decay_time():
    """The momentary decay time -L/(dL/dt) that in.rotation prints (torque of the forces about
    the centre of mass) equals the one from the printed L_z(t) by central differences, to the
    differencing error (L is printed every 2.5 time units, tau_now varies on times of ~20)."""
    block = reference("rotation", 1)[-1]
    t, L, tau_now = (column(block, c) for c in ("Time", "L_z_shape", "v_tau_now"))
    dLdt = (L[2:] - L[:-2]) / (t[2:] - t[:-2])
    np.testing.assert_allclose(-L[1:-1] / dLdt, tau_now[1:-1], rtol=0.01)


def test_rotation_with_fluctuations_keeps_its_angular_momentum(tmp_path):
    """-var KB: the fluctuations' central friction carries eta and SPAM's non-central viscous
    stress is gone, so the spun-up drop keeps L_z (the paper's decay is that stress's), while
    the particles move thermally."""
    blocks = fresh("rotation", tmp_path, 1, KB=0.25, nprep=100, nsettle=50, nspin=50, ndecay=200,
                   nevery=20)
    cols, data = blocks[-1]
    L = data[:, column_index(cols, "L_z_shape")]
    assert L[0] > 0 and np.abs(L - L[0]).max() < 1e-6 * L[0]
    assert "Fix spam/rk4 fluctuations: KB = 0.25, seed 4929" in (tmp_path / "log.lammps").read_text()


def test_drops_vapour_seeded_at_a_given_density(tmp_path):
    """-var rhog seeds the box around the square with round(rhog (L^2 - side^2)/m) vapour atoms,
    none inside the square and none closer than half a lattice spacing to another atom; the
    seed picks the gas (issue 11: Fig. 6 with the vapour at coexistence)."""
    from spam_analysis.lammpsio import read_dump
    N, L, rhog, side = 400, 60.0, 0.1, 40.0            # side = sqrt(2500 / rho0)
    positions = []
    for seed in (4928, 777):
        run = tmp_path / str(seed)
        run.mkdir()
        fresh("drops", run, 1, N=N, L=L, rhog=rhog, seed=seed, nprep=0, nrun=10, nave=10, ndump=10)
        snap = read_dump(run / "drops.dump")[0]
        x, y, ids = snap["x"], snap["y"], snap["id"]
        vap = ids > N
        assert len(ids) == N + round(rhog * (L * L - side * side) / (2500.0 / N))
        assert np.all(np.maximum(np.abs(x[vap]), np.abs(y[vap])) >= 0.5 * side - 1e-9)
        d = np.hypot(x[vap, None] - x[None, :], y[vap, None] - y[None, :])
        d[d == 0] = np.inf
        assert d.min() >= 0.5 * side / np.sqrt(N) - 1e-9
        positions.append(np.sort(x[vap]))
    assert not np.allclose(positions[0], positions[1])


def test_drops_without_vapour_by_default(tmp_path):
    fresh("drops", tmp_path, 1, N=100, nprep=0, nrun=10, nave=10, ndump=10)
    from spam_analysis.lammpsio import read_dump
    assert len(read_dump(tmp_path / "drops.dump")[0]["id"]) == 100


def test_drops_start_as_a_disc_of_mass_M(tmp_path):
    """-var start disc: the square's lattice sites within the radius of the same area, about N
    of them, of total mass M, jittered with the seed (another seed, another start); the vapour
    lies outside the disc."""
    from spam_analysis.lammpsio import read_dump
    N, M, rho0, L, rhog = 400, 800.0, 1.2, 60.0, 0.05
    radius = np.sqrt(M / rho0 / np.pi)
    starts = []
    for seed in (4928, 777):
        run = tmp_path / str(seed)
        run.mkdir()
        fresh("drops", run, 1, N=N, M=M, rho0=rho0, L=L, start="disc", rhog=rhog, seed=seed,
              nprep=0, nrun=10, nave=10, ndump=10)
        log = (run / "log.lammps").read_text()
        mass = float(re.findall(r"^mass\s+\*\s+([0-9.e+-]+)\s*$", log, re.M)[-1])
        n_drop = int(re.findall(r"^Created (\d+) atoms", log, re.M)[0])     # the disc, then the vapour
        snap = read_dump(run / "drops.dump")[0]
        r = np.hypot(snap["x"], snap["y"])
        drop = snap["id"] <= n_drop
        assert abs(n_drop - N) <= 0.05 * N and n_drop * mass == pytest.approx(M, rel=1e-9)
        assert np.all(r[~drop] >= radius - 1e-9)
        starts.append(np.sort(r[drop]))
    assert not np.allclose(starts[0], starts[1])


def test_drops_refuse_an_unknown_start(tmp_path):
    shutil.copy(EXAMPLES / "drops" / "in.drops", tmp_path)
    proc = run_lmp((EXAMPLES / "drops" / "in.drops").read_text(), tmp_path,
                   args=["-var", "N", "100", "-var", "start", "circle"], check=False)
    assert "in.drops: start = circle is not square or disc" in proc.stdout
    assert "Step" not in proc.stdout


def test_drops_refuse_a_negative_vapour_density(tmp_path):
    shutil.copy(EXAMPLES / "drops" / "in.drops", tmp_path)
    proc = run_lmp((EXAMPLES / "drops" / "in.drops").read_text(), tmp_path,
                   args=["-var", "N", "100", "-var", "rhog", "-0.1"], check=False)
    assert "in.drops: rhog = -0.1 is negative" in proc.stdout
    assert "Step" not in proc.stdout                        # stopped before any run


def test_wetting3d_dumps_a_drop_whose_angle_the_analysis_reads(tmp_path):
    fresh("wetting3d", tmp_path, 1, nprep=10, nspread=0, nrun=20, nevery=10, image="no")
    env = dict(lammpsrun.clean_env(), PYTHONPATH=str(REPO / "python"))
    out = subprocess.run([sys.executable, "-m", "spam_analysis.wetting", "log.lammps", "wetting3d.dump"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, check=True).stdout
    # the wall's surface half a spacing above its top layer (z = 8); three snapshots
    assert re.search(r"^step 30: theta = \S+ degrees, R = \S+, wall at 9\.000,", out, re.M), out
    assert re.search(r"^contact angle: \S+ \+- \S+ degrees \(3 snapshots\)$", out, re.M), out


def test_reference_sheared_bridge_is_dragged_by_its_walls():
    """examples/sheared_drop, while sheared: the walls' x forces balance (the bridge's momentum
    changes little), each opposes its wall's motion, the bridge leans the top wall's way, and the
    walls' work (fix spam/rk4, from the RK4 stages' forces) grows at U (F_bottom - F_top), the
    power of the forces the walls feel at their own speeds."""
    block = reference("sheared_drop", 1)[-1]
    t, F_top, F_bottom, tilt, W = (column(block, c) for c in ("Time", "F_top", "F_bottom", "tilt", "W_wall"))
    U = 0.1                                                   # in.sheared_drop's default
    late = t > t[0] + 0.5 * (t[-1] - t[0])                    # the second half of the shear
    assert F_top[late].mean() < 0.0 < F_bottom[late].mean()
    assert F_top[late].mean() + F_bottom[late].mean() == pytest.approx(0.0, abs=0.05 * F_bottom[late].mean())
    assert np.all(tilt[late] > 0.0)
    power = np.polyfit(t[late], W[late], 1)[0]
    assert power == pytest.approx(U * (F_bottom[late] - F_top[late]).mean(), rel=0.03)
