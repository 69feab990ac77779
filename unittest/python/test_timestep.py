"""The stable time step estimate of fix spam/rk4: printed at the start of each run from the
formulas in doc/fix_spam_rk4.rst, checked during the run, and a WARNING when the time step
exceeds it (the condensing drop of examples/drop at dt = 0.4 is the case that used to fail
without a word)."""
import re

import numpy as np
import pytest

from conftest import REPO, VDW, run_lmp, system
from helpers import lucy_dw_over_r

ESTIMATE = re.compile(r"Fix spam/rk4 stable timestep estimate (\S+) \(sound (\S+), viscosity (\S+), "
                      r"heat conduction (\S+), acceleration (\S+), thermostat (\S+)\); timestep (\S+)")
SETUP_TEXT = """
fix             int all spam/rk4 temp 0.54
velocity        all create 0.2 4928 dist gaussian loop geom
compute         spam all spam/atom rho temp
timestep        {dt}
run             0
write_dump      all custom state.dump id mass c_spam[1] c_spam[2] fx fy modify sort id format float %.17g
"""
SETUP = system() + SETUP_TEXT
# a kernel's rms width relative to Lucy's, in 2d: sigma^2/h^2 = 5/28 (lucy), 5/36 (wendland/c2),
# 7/66 (wendland/c4); the time step limits scale with h sigma/sigma_lucy
WIDTH_RATIO = {"lucy": 1.0, "wendland/c2": np.sqrt(28 / 36), "wendland/c4": np.sqrt(7 / 66 * 28 / 5)}


def estimate(stdout):
    match = ESTIMATE.search(stdout)
    assert match, stdout[-2000:]
    return [float(x) if x != "-" else np.inf for x in match.groups()]


@pytest.mark.parametrize("kernel", ["lucy", "wendland/c2", "wendland/c4"])
def test_estimate_follows_the_formulas(tmp_path, kernel):
    """h = 3, a = 2, b = 0.5, k = 1, eta = 1, eta_v = 0.1, kappa = 5, from the state of run 0;
    another kernel than Lucy's: h scaled by its rms width (measured limits: doc/fix_spam_rk4.rst)"""
    out = run_lmp(system(kernel=kernel) + SETUP_TEXT.format(dt=0.05), tmp_path).stdout
    dtmax, sound, viscous, thermal, accel, thermostat, dt = estimate(out)
    _, mass, rho, temp, fx, fy = np.loadtxt(tmp_path / "state.dump", skiprows=9).T
    h = 3.0 * WIDTH_RATIO[kernel]
    expected = {
        "sound": 0.5 * h / np.max(np.sqrt(2.0 * temp) / (1.0 - 0.5 * rho)),
        "viscosity": 0.35 * rho.min() * h * h / (1.0 + 0.1),
        "heat conduction": 0.3 * rho.min() * h * h / 5.0,
        "acceleration": 0.25 * np.sqrt(h / np.max(np.hypot(fx, fy) / mass)),
    }
    printed = dict(zip(expected, (sound, viscous, thermal, accel)))
    for name, value in expected.items():
        assert printed[name] == pytest.approx(value, rel=5e-3), name
    assert dtmax == min(printed.values()) and thermostat == np.inf and dt == 0.05


SQUARE = "region          square block 10 29.9 10 29.9 -0.5 0.5 units box\ncreate_atoms    1 region square\n"
# three atoms in a row across the periodic boundary at x = 0 (box 40): the middle one, of the
# largest rate, reaches its partner at x = 39.5 only through an image, a pair that newton on
# stores with the partner, so its share comes to the middle atom by the reverse communication
TRIMER = "".join(f"create_atoms    1 single {x} 20 0 units box\n" for x in (0.1, 0.7, 39.5))


def pairwise_rates(tmp_path, box=40.0, kappa=5.0):
    """sum_j 2 kappa m_j F(r_ij) / (kB rho_i rho_j) of each atom, over all pairs of the dumped
    state (minimum images), Lucy's kernel at h = 3, kB = 1"""
    _, mass, rho, *_ = np.loadtxt(tmp_path / "state.dump", skiprows=9, ndmin=2).T
    xy = np.loadtxt(tmp_path / "pos.dump", skiprows=9, ndmin=2)[:, 1:]
    d = xy[:, None, :] - xy[None, :, :]
    d -= box * np.round(d / box)
    F = -lucy_dw_over_r(np.linalg.norm(d, axis=-1), 3.0)
    np.fill_diagonal(F, 0.0)
    return 2.0 * kappa / rho * (F * (mass / rho)[None, :]).sum(axis=1)


@pytest.mark.parametrize("layout", ["square", "trimer"])
@pytest.mark.parametrize("nprocs,newton", [(1, "on"), (1, "off"), (2, "on"), (2, "off")])
def test_pairwise_conduction_estimate_is_the_largest_row_sum(tmp_path, nprocs, newton, layout):
    """conduction pairwise: 1 / max_i sum_j 2 kappa m_j F(r_ij) / (kB rho_i rho_j), summed here
    over all pairs from the dumped positions, as printed (3 digits); the pairs through ghosts
    (periodic images, other ranks) count with newton on and off"""
    script = system(newton=newton, coeff=VDW + " conduction pairwise")
    if layout == "trimer":
        assert SQUARE in script
        script = script.replace(SQUARE, TRIMER)
    script += (SETUP_TEXT.format(dt=0.05)
               + "write_dump all custom pos.dump id x y modify sort id format float %.17g\n")
    printed = ESTIMATE.search(run_lmp(script, tmp_path, nprocs=nprocs).stdout).group(4)
    rate = pairwise_rates(tmp_path)
    assert printed == f"{1.0 / rate.max():.3g}"
    if layout == "trimer":
        assert rate.argmax() == 0                 # the middle atom


def test_warning_only_when_the_timestep_exceeds_the_estimate(tmp_path):
    dtmax = estimate(run_lmp(SETUP.format(dt=0.05), tmp_path).stdout)[0]
    below = run_lmp(SETUP.format(dt=0.9 * dtmax), tmp_path).stdout
    above = run_lmp(SETUP.format(dt=1.1 * dtmax), tmp_path).stdout
    assert "WARNING: Fix spam/rk4: timestep" not in below
    assert re.search(r"WARNING: Fix spam/rk4: timestep \S+ exceeds the stable estimate \S+ "
                     r"\((sound|viscosity|heat conduction|acceleration)\) at step 0", above), above[-2000:]


def test_thermostat_time_limits_the_timestep(tmp_path):
    out = run_lmp(SETUP.format(dt=0.05).replace("spam/rk4 temp 0.54", "spam/rk4 temp 0.54 thermostat 0.54 0.04"),
                  tmp_path).stdout
    assert estimate(out)[5] == 0.04
    assert "exceeds the stable estimate 0.04 (thermostat)" in out


def test_condensing_drop_at_a_too_large_timestep_warns_during_the_run(tmp_path):
    """examples/drop at dt = 0.4: stable at the start (the square is at rho = 1.56), the
    condensed liquid's sound speed is not; the check every 10 steps catches it at step 10"""
    script = (REPO / "examples/drop/in.drop").read_text()
    script = script.replace("timestep        0.05", "timestep        0.4").split("# the final drop")[0]
    out = run_lmp(script, tmp_path, args=["-var", "nsteps", "20"]).stdout
    first = estimate(out)[0]
    assert first > 0.4
    assert re.search(r"WARNING: Fix spam/rk4: timestep 0.4 exceeds the stable estimate \S+ \(sound\) at step 10",
                     out), out[-2000:]
