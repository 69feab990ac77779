"""examples/diagnostics: each diagnostic runs (a few steps, small systems) and prints its result."""
import math
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, run_lmp
from spam_analysis.reproduce import lammpsrun

DIAG = REPO / "examples" / "diagnostics"


def test_packing_shear_prints_its_moduli(tmp_path):
    proc = run_lmp((DIAG / "in.packing_shear").read_text(), tmp_path,
                   args=["-var", "dim", "2", "-var", "m", "1", "-var", "rho", "1.52", "-var", "T", "0.8",
                         "-var", "n", "12", "-var", "nrelax", "20", "-var", "nfree", "40"])
    out = proc.stdout
    assert re.search(r"^residual: N1 = \S+ N2 = \S+ pressure = \S+", out, re.M), out[-2000:]
    assert re.search(r"^affine: G = [-\d.e+]+$", out, re.M) and re.search(r"^after t = \S+: G = ", out, re.M)


def test_shear_wave_runs(tmp_path):
    proc = run_lmp((DIAG / "in.shear_wave").read_text(), tmp_path,
                   args=["-var", "nx", "8", "-var", "nprep", "20", "-var", "nrelax", "20", "-var", "nwave", "20"])
    assert re.search(r"^wave: L_z = \S+ k = \S+ U = 0.2", proc.stdout, re.M), proc.stdout[-2000:]
    assert "Total wall time" in proc.stdout


def test_packing_shear_with_fluctuations_prints_its_averaged_modulus(tmp_path):
    proc = run_lmp((DIAG / "in.packing_shear").read_text(), tmp_path,
                   args=["-var", "dim", "2", "-var", "m", "1", "-var", "rho", "1.52", "-var", "T", "0.8",
                         "-var", "n", "12", "-var", "nrelax", "20", "-var", "nfree", "40",
                         "-var", "navg", "40", "-var", "KB", "0.02"])
    out = proc.stdout
    assert "Fix spam/rk4 fluctuations: KB = 0.02" in out
    assert re.search(r"^residual \(mean over t = \S+\): N1 = \S+ N2 = \S+", out, re.M), out[-2000:]
    assert re.search(r"^after t = \S+, mean of its second half: G = [-\d.e+]+$", out, re.M)


def test_shear_wave_with_fluctuations_runs(tmp_path):
    proc = run_lmp((DIAG / "in.shear_wave").read_text(), tmp_path,
                   args=["-var", "nx", "8", "-var", "nprep", "20", "-var", "nrelax", "20", "-var", "nwave", "20",
                         "-var", "K", "0", "-var", "KB", "0.1", "-var", "eta", "1.0"])
    assert "Fix spam/rk4 fluctuations: KB = 0.1" in proc.stdout
    assert re.search(r"^wave: L_z = \S+ k = \S+ U = 0.2", proc.stdout, re.M), proc.stdout[-2000:]


def test_shear_wave2d_runs_and_its_fit_reads_it(tmp_path):
    run_lmp((DIAG / "in.shear_wave2d").read_text(), tmp_path,
            args=["-var", "nx", "10", "-var", "ny", "20", "-var", "tprep", "1", "-var", "twave", "12"])
    text = (tmp_path / "log.lammps").read_text()
    assert re.search(r"^wave: L_y = 20 k = \S+ U = 0.2", text, re.M), text[-2000:]
    assert "Fix spam/rk4 fluctuations: KB = 0.05" in text
    proc = subprocess.run([sys.executable, str(DIAG / "shear_wave_fit.py"), "log.lammps", "1", "12"],
                          cwd=tmp_path, env=lammpsrun.lmprun_env(), capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert re.search(r"^shear wave: eta \S+ from the decay over t = 1-12; shares: friction 1 \(stated\), "
                     r"pair stress \S+ \(SPH eta 0 among it\), kinetic \S+; their sum \S+, the decay's eta "
                     r"\S+ % from it$", proc.stdout, re.M), proc.stdout


def synthetic_wave_log(path, rho, eta_decay, eta_pair, eta_kin, friction_line):
    """A log of in.shear_wave2d's form whose wave decays with eta_decay and whose stress shares
    carry eta_pair and eta_kin exactly."""
    k, U = 2 * math.pi / 60.0, 0.2
    t = np.arange(0.0, 201.0)
    v = U * np.exp(-eta_decay / rho * k * k * t)
    rows = "\n".join(f"{20 * i} {ti} 0.6 {rho} {eta_pair * k * vi:.15g} {eta_kin * k * vi:.15g} {vi:.15g}"
                      for i, (ti, vi) in enumerate(zip(t, v)))
    path.write_text(f"{friction_line}\nwave: L_y = 60 k = {k!r} U = {U}\n"
                    f"Step Time T_spam c_rho v_sigma_pair v_sigma_kin v_as\n{rows}\nLoop time of 1.0 on 1 procs\n")


@pytest.mark.parametrize("friction_line, friction, sph", [
    ("Fix spam/rk4 fluctuations: KB = 0.05, seed 1; pair friction of shear viscosity 0.7 and bulk viscosity "
     "1.4, pair conduction kappa 5; SPH eta now 0.3, eta_v 0, kappa 0; total shear viscosity 1, bulk 1.4", 0.7, 0.3),
    ("Pair spam/vdw: eta = 1.5, eta_v = 0.1, kappa = 5", 0.0, 1.5)])
def test_shear_wave_fit_recovers_the_decay_and_the_stress_shares(tmp_path, friction_line, friction, sph):
    sys.path.insert(0, str(DIAG))
    import shear_wave_fit
    synthetic_wave_log(tmp_path / "log.lammps", 1.5, 1.3, 0.4, 0.02, friction_line)
    first, total = shear_wave_fit.main(tmp_path / "log.lammps")
    assert first["decay"] == pytest.approx(1.3, rel=1e-9)
    assert first["pair"] == pytest.approx(0.4, rel=1e-4)      # trapezoids of one exponential
    assert first["kinetic"] == pytest.approx(0.02, rel=1e-4)
    assert total == pytest.approx(friction + 0.42, rel=1e-4)
    assert shear_wave_fit.stated_friction((tmp_path / "log.lammps").read_text()) == (friction, sph)


def test_wall_layer_prints_the_densities(tmp_path):
    proc = run_lmp((DIAG / "in.wall_layer").read_text(), tmp_path, args=["-var", "nrun", "20"])
    assert re.search(r"^wall layer: m_w = 1.68 a_fw = 2.0 T = 0.54: lowest fluid atom at y = \S+; "
                     r"rho within h of the wall \S+ \.\. \S+, mean \S+; bulk 1\.\d+$", proc.stdout, re.M), \
        proc.stdout[-2000:]


def test_couette_runs_and_its_profile_is_fitted(tmp_path):
    run_lmp((DIAG / "in.couette").read_text(), tmp_path, args=["-var", "nrelax", "20", "-var", "navg", "20"])
    proc = subprocess.run([sys.executable, str(DIAG / "couette_profile.py"), "log.lammps", "couette.profile"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert re.search(r"^couette: U = 0.1, eta = 5: shear rate \S+ \(no slip at the surfaces: 0.0129615\), "
                     r"wall stress \S+, viscosity \S+ \(\S+ %\); the profile reaches -U, \+U at \S+, \S+, "
                     r"the walls' surfaces at 7.329, 22.760$", proc.stdout, re.M), proc.stdout


def test_tau_omega_runs_and_tabulates(tmp_path):
    short = ["--var", "N", "400", "--var", "h", "15", "--var", "nprep", "200", "--var", "nsettle", "100",
             "--var", "nspin", "50", "--var", "ndecay", "300", "--var", "nevery", "10"]
    proc = subprocess.run([sys.executable, str(DIAG / "tau_omega.py"), str(tmp_path), "--omega", "0.01", *short],
                          env=lammpsrun.lmprun_env(), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert re.search(r"^\| 0.01 \| \S+ \| \d+ ± \d+ \|", proc.stdout, re.M), proc.stdout
    assert "control (no spin)" in proc.stdout


def test_fig6_kernel_plans_the_groups_drops_with_the_kernels_own_size(tmp_path):
    """fig6_kernel.py writes a plan of the fig6 group's drops (three seeds) and a wide slab with
    the kernel: the drops sized by that kernel's mean-field interface width, not Lucy's."""
    import json
    from spam_analysis import theory
    proc = subprocess.run([sys.executable, str(DIAG / "fig6_kernel.py"), str(tmp_path), "--kernel", "wendland/c4",
                           "--T", "1.0", "--dt", "0.05"], env=lammpsrun.lmprun_env(), capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    jobs = {j["tag"]: j["vars"] for j in json.loads((tmp_path / "jobs.json").read_text())["jobs"]}
    assert sorted(jobs) == ["fig6_drop_T1_s1234", "fig6_drop_T1_s4928", "fig6_drop_T1_s777", "slab_T1"]
    assert {v["kernel"] for v in jobs.values()} == {"wendland/c4"}
    drop = jobs["fig6_drop_T1_s4928"]
    w = theory.planar_interface(1.0, kernel="wendland/c4").width
    R = math.sqrt(float(drop["M"]) / (math.pi * float(drop["rho0"])))
    assert R == pytest.approx(5 * w, abs=0.05) and w < 0.8 * theory.planar_interface(1.0).width
    assert (drop["start"], drop["dt"], drop["nrun"], jobs["slab_T1"]["nrun"]) == ("disc", "0.05", "12000", "16000")


def test_fig6_kernel_takes_the_groups_time_steps_or_asks_for_one(tmp_path):
    """By default fig6_kernel.py plans Lucy's drops (the series that left the group) at the
    group's Lucy time step; for a kernel the group has no time step for it asks for --dt."""
    import json
    from spam_analysis.reproduce import analysis_fig6
    def run(*args):
        return subprocess.run([sys.executable, str(DIAG / "fig6_kernel.py"), str(tmp_path), "--T", "1.0", *args],
                              env=lammpsrun.lmprun_env(), capture_output=True, text=True, timeout=120)
    proc = run()
    assert proc.returncode == 0, proc.stderr[-2000:]
    jobs = {j["tag"]: j["vars"] for j in json.loads((tmp_path / "jobs.json").read_text())["jobs"]}
    assert {v["kernel"] for v in jobs.values()} == {"lucy"}
    assert {v["dt"] for v in jobs.values()} == {str(analysis_fig6.TIME_STEP[("lucy", 1.0)])}
    proc = run("--kernel", "wendland/c4")
    assert proc.returncode == 2 and "--dt is needed" in proc.stderr and "T = 1" in proc.stderr
