"""spam_analysis.slab and examples/slab/in.slab: the surface tension of a planar slab by the
mechanical route, gamma = (1/2) int (P_N - P_T) dn = (L_n/2)(P_N - P_T).

- exact synthetic cases of the analysis: a stress profile with a known int (P_N - P_T) (also
  with bulk anisotropies, for gamma_excess), the
  sign and volume of pressure = -sum(stress)/bin volume in 2d and 3d, both routes on the same
  profile, block averages and their regrouping, the drift slope and its error, flatness, bulk
  densities of a tanh slab (also one through the periodic boundary)
- one short run of in.slab (build/lmp): the per-atom stress (compute stress/atom NULL, flow
  and pair virial) sums over all atoms to the global pressure tensor x volume, and the two
  routes computed from the same samples (slab.gamma block means, slab.stress block profiles)
  agree to round-off
"""
import numpy as np
import pytest

from conftest import REPO, run_lmp, thermo_table
from spam_analysis import slab

IN_SLAB = REPO / "examples" / "slab" / "in.slab"


# ------------------------------------------------------------------ synthetic, exact

def two_interfaces(nbins=70, dbin=2.0, gamma=1.7, p=0.05, w=4):
    """P_N = p everywhere; P_T = p except in w bins at each of two interfaces, where it is
    lower by gamma / (w dbin): int (P_N - P_T) dn = 2 gamma exactly."""
    n = (np.arange(nbins) - nbins / 2 + 0.5) * dbin
    pn = np.full(nbins, p)
    pt = pn.copy()
    for centre in (nbins // 4, 3 * nbins // 4):
        pt[centre - w // 2:centre + w // 2] -= gamma / (w * dbin)
    return n, pn, pt


def test_gamma_from_profile_of_two_known_interfaces():
    n, pn, pt = two_interfaces(gamma=1.7)
    assert slab.gamma_from_profile(pn, pt, 2.0) == pytest.approx(1.7, rel=1e-14)
    # block profiles (nblocks, nbins) give one gamma per block
    g = slab.gamma_from_profile(np.array([pn, pn]), np.array([pt, pt + 0.01]), 2.0)
    assert g == pytest.approx([1.7, 1.7 - 0.5 * 2.0 * 70 * 0.01], rel=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_pressure_profiles_sign_volume_and_components(dim):
    cross, dbin = (12.5 if dim == 2 else 12.5 * 7.0), 2.0
    n, pn, pt = two_interfaces()
    # diagonal tensor per bin: P_xx, P_yy, P_zz; in 3d P_T = (P_xx + P_yy)/2 with P_xx != P_yy
    p = np.zeros((len(n), 3))
    if dim == 2:
        p[:, 0], p[:, 1] = pt, pn
    else:
        p[:, 0], p[:, 1], p[:, 2] = pt + 0.02, pt - 0.02, pn
    stress_sums = -p * cross * dbin          # LAMMPS: stress = -pressure x volume
    got_n, got_t = slab.pressure_profiles(stress_sums, cross, dbin, dim)
    assert got_n == pytest.approx(pn, rel=1e-14)
    assert got_t == pytest.approx(pt, rel=1e-14, abs=1e-16)


def test_both_routes_agree_on_one_profile():
    """The box averages of the profiles (bins tile the box) in the tensor formula give the
    profile integral: the identity that the LAMMPS run below checks on real output."""
    n, pn, pt = two_interfaces(nbins=60, dbin=2.5, gamma=2.1)
    length = 60 * 2.5
    g_tensor = slab.gamma_from_tensor(pn.mean(), pt.mean(), length)
    assert g_tensor == pytest.approx(slab.gamma_from_profile(pn, pt, 2.5), rel=1e-13)
    assert g_tensor == pytest.approx(2.1, rel=1e-13)
    assert slab.tangential([[0.1, 0.3, 9.0]], 3) == pytest.approx([0.2])
    assert slab.tangential([[0.1, 0.3, 9.0]], 2) == pytest.approx([0.1])


def test_block_average_and_regrouping():
    x = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0])
    b = slab.block_average(x)
    assert b.mean == pytest.approx(4.0) and b.n == 7
    assert b.stderr == pytest.approx(np.std(x, ddof=1) / np.sqrt(7), rel=1e-14)
    # 3 blocks of 2, the first (earliest) value dropped: means 2.5, 4.5, 6.5
    b3 = slab.block_average(x, nblocks=3)
    assert (b3.mean, b3.n) == (pytest.approx(4.5), 3)
    assert b3.stderr == pytest.approx(2.0 / np.sqrt(3), rel=1e-14)


def test_drift_slope_and_its_error():
    t = np.arange(10.0) * 50.0
    line = 2.0 - 1e-3 * t
    d = slab.drift(t, line)
    assert d.slope == pytest.approx(-1e-3, rel=1e-12) and d.stderr < 1e-15
    # an alternating residual of amplitude e about the line: the textbook standard error
    e = 0.1 * (-1.0) ** np.arange(10)
    d = slab.drift(t, line + e)
    resid = e - e.mean() - np.polyfit(t, e, 1)[0] * (t - t.mean())
    expected = np.sqrt(np.sum(resid ** 2) / 8 / np.sum((t - t.mean()) ** 2))
    assert d.slope == pytest.approx(-1e-3 + np.polyfit(t, e, 1)[0], rel=1e-12)
    assert d.stderr == pytest.approx(expected, rel=1e-12)


def test_flatness():
    assert slab.flatness([0.05, 0.05, 0.05], 0.05) == pytest.approx(0.0, abs=1e-14)
    assert slab.flatness([0.04, 0.05, 0.06], 0.05) == pytest.approx(0.2)
    assert slab.flatness([0.05, 0.05, 0.05, 0.09], 0.05) == pytest.approx(0.6)


@pytest.mark.parametrize("shift", [0.0, 70.0])
def test_bulk_densities_of_a_tanh_slab(shift):
    """A slab of half-width 25 and vapour elsewhere in a box of 140; shifted by half the box
    the liquid runs through the periodic boundary."""
    n = (np.arange(140) - 70 + 0.5) * 1.0
    d = np.abs(((n - shift) + 70) % 140 - 70)
    rho = 0.07 + 0.5 * (1.45 - 0.07) * (1 - np.tanh((d - 25.0) / 2.0))
    b = slab.bulk_densities(n, rho, margin=12)
    assert b.rho_liquid == pytest.approx(1.45, rel=1e-4)
    assert b.rho_vapour == pytest.approx(0.07, rel=1e-3)
    assert sorted(np.abs(((b.edges - shift) + 70) % 140 - 70)) == pytest.approx([25, 25], abs=1e-3)
    assert b.liquid_mask.sum() == 2 * 13 and b.vapour_mask.sum() == 140 - 2 * 37
    with pytest.raises(ValueError):
        slab.bulk_densities(n, rho, margin=40)


# ------------------------------------------------------------------ one run of in.slab

CHECK = f"""
include         {IN_SLAB}
compute         ssum all reduce sum c_stress[1] c_stress[2] c_stress[3]
thermo_style    custom step c_ssum[1] c_ssum[2] c_ssum[3] c_ptensor[1] c_ptensor[2] c_ptensor[3] vol ke
thermo_modify   norm no format float %.17g
run             0
"""

VARS = dict(Lx=20, nprep=100, nrun=200, nblock=100, nprofile=100, nevery=10)


@pytest.fixture(scope="module")
def slab_run(tmp_path_factory):
    path = tmp_path_factory.mktemp("slab")
    args = [a for k, v in VARS.items() for a in ("-var", k, str(v))]
    run_lmp(CHECK, path, args=args)
    return path


def test_per_atom_stress_sums_to_global_pressure_tensor(slab_run):
    cols, data = thermo_table((slab_run / "log.lammps").read_text())[-1]
    row = dict(zip(cols, data[-1]))
    assert row["KinEng"] > 0.1          # the flow term m v v is in both, and far above the tolerance
    total = -np.array([row[f"c_ssum[{k}]"] for k in (1, 2, 3)])
    virial = np.array([row[f"c_ptensor[{k}]"] for k in (1, 2, 3)]) * row["Volume"]
    scale = np.abs(virial).max()
    assert scale > 1.0
    assert total == pytest.approx(virial, rel=1e-10, abs=1e-10 * scale)


def test_two_routes_agree_on_the_same_samples(slab_run):
    run = slab.read_run(slab_run, dim=2)
    assert len(run.gamma_blocks) == 2 and run.P_N.shape == (2, 70)
    assert list(run.profile_steps) == [100, 200]
    assert run.gamma_tensor == pytest.approx(run.gamma_blocks, rel=1e-12)
    assert run.gamma_profile == pytest.approx(run.gamma_blocks, rel=1e-10)
    # the box-averaged P_N of the profile is the block mean of the global P_N
    assert run.P_N.mean(axis=1) == pytest.approx(run.pn_blocks, rel=1e-10)
    # the profile holds all atoms: mass density integrates to the total mass
    lo, hi = slab.read_box(slab_run / "log.lammps")
    mass = run.rho.sum(axis=1) * 2.0 * (hi - lo)[0]
    assert mass == pytest.approx(run.count.sum(axis=1), rel=1e-10)


@pytest.mark.parametrize("shift", [0.0, 70.0])
def test_gamma_excess_removes_bulk_anisotropies(shift):
    """Two interfaces of known gamma plus a uniform P_N - P_T of 0.005 in the liquid and -0.002
    in the vapour, which meet at the dividing surfaces |n| = 24 (a bin edge)."""
    n = (np.arange(70) - 35 + 0.5) * 2.0                # bin centres -69, -67, ..., 69
    signed = ((n - shift) + 70) % 140 - 70
    d = np.abs(signed)
    rho = 0.07 + 0.5 * (1.45 - 0.07) * (1 - np.tanh((d - 24.0) / 2.0))
    b = slab.bulk_densities(n, rho, margin=10)
    assert sorted(np.abs(((b.edges - shift) + 70) % 140 - 70)) == pytest.approx([24, 24], abs=1e-8)
    pn = np.full(70, 0.05)
    pt = pn - np.where(d < 24.0, 0.005, -0.002)
    for centre in (24.0, -24.0):                         # 1.3 per interface, in 2 bins each
        pt[np.abs(signed - centre) < 2.0] -= 1.3 / 4.0
    assert slab.gamma_excess(n, pn, pt, 2.0, b) == pytest.approx(1.3, rel=1e-8)
    assert slab.gamma_from_profile(pn, pt, 2.0) == \
        pytest.approx(1.3 + 0.5 * (48 * 0.005 - 92 * 0.002), rel=1e-12)


# ------------------------------------------------------------------ the 3d slab with thermal motion

THERMAL = dict(dim=3, m=12, Lx=20, Lnormal=110, width=50, kTnoise=3.0, gdpd=0.5, T=0.8,
               nprep=40, nrun=80, nblock=20, nprofile=40, nevery=10)


def test_3d_thermal_slab_is_inviscid_and_compared_with_the_kinetic_mean_field(tmp_path):
    """in.slab -var dim 3 -var kTnoise (as the T = 0.8 thermal drop, doc/notes/reproduce.md): stage 2
    runs without viscosity and keeps the strong thermostat, slab.gamma carries the particles'
    kinetic temperature, and analysis3d compares the slab's gamma (its second half) with the
    mean field at the slab's T with theta = T_kin / m.  (A run this short says nothing of the
    value of gamma: the slab has not formed its interfaces.)"""
    from spam_analysis import theory
    from spam_analysis.reproduce import analysis3d
    from spam_analysis.reproduce.jobs import Job
    from spam_analysis.reproduce.running import Result
    args = [a for k, v in THERMAL.items() for a in ("-var", k, str(v))]
    run_lmp(f"include {IN_SLAB}\n", tmp_path, args=args)
    log = (tmp_path / "log.lammps").read_text()
    assert "spam/vdw eos vdw a 2.0 b 0.5 kB 1.0 eta 0.0 eta_v 0.0" in log
    assert f"spam/rk4 thermostat {THERMAL['T']} 5.0" in log
    g = slab.read_gamma(tmp_path / "slab.gamma")
    T_kin = g["c_thermo_temp"][g["TimeStep"] > 40].mean()
    assert T_kin > 0.1        # the noise moves the particles (without it the flow of the start gives 0.03-0.04)
    job = Job("3d_slab_T0.8_m12_thermal", "slab", {k: str(v) for k, v in THERMAL.items()})
    summary, rows = analysis3d.analyse({job.tag: Result(job, tmp_path, 0, 0.0)})
    d = summary[job.tag]
    assert d["T_kin"] == pytest.approx(T_kin, rel=1e-12) and d["theta"] == pytest.approx(T_kin / 12, rel=1e-12)
    assert d["gamma_raw"] == pytest.approx(g["v_gamma"][g["TimeStep"] > 40].mean(), rel=1e-12)
    kinetic = {r[0]: r for r in rows if "kinetic pressure ρ T_kin/m" in r[0]}
    assert len(kinetic) == 2
    for r in kinetic.values():
        assert r[1] == pytest.approx(theory.surface_tension(d["T"], dim=3, theta=d["theta"]), rel=1e-12)
    assert d["gamma_theory"] > d["gamma_theory_kinetic"]


def test_slab_with_fluctuations(tmp_path):
    """in.slab -var KB: the thermal motion of fix spam/rk4 fluctuations in both stages, no
    dpd/tstat; slab.gamma carries the particles' kinetic temperature."""
    args = ["-var", "KB", "0.05", "-var", "nprep", "40", "-var", "nrun", "80", "-var", "nblock", "20",
            "-var", "nprofile", "40", "-var", "nevery", "10"]
    run_lmp(f"include {IN_SLAB}\n", tmp_path, args=args)
    log = (tmp_path / "log.lammps").read_text()
    assert log.count("Fix spam/rk4 fluctuations: KB = 0.05, seed 4928") == 1
    assert log.count("Fix spam/rk4 fluctuations: KB = 0.05, seed 4929") == 1    # after reset_timestep
    assert "dpd/tstat" not in "".join(line for line in log.splitlines() if line.startswith("pair_style"))
    g = slab.read_gamma(tmp_path / "slab.gamma")
    assert g["c_thermo_temp"][-1] > 0.1 * 0.05 * 0.8     # KB T: the particles move


def test_slab_refuses_a_negative_noise_target(tmp_path):
    # (short stages: were the check gone, the test would fail fast)
    args = ["-var", "kTnoise", "-0.5", "-var", "nprep", "20", "-var", "nrun", "20"]
    proc = run_lmp(f"include {IN_SLAB}\n", tmp_path, args=args, check=False)
    assert "in.slab: kTnoise = -0.5 is negative" in proc.stdout
    assert "Step" not in proc.stdout
