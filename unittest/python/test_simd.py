"""The long-range pass of pair_style spam/vdw is compiled for the build's own target and for AVX2
and AVX-512, and picks the best the CPU has when a run starts (no -march at build time).  Every
path must give the same bits as the fallback: the vector loops are element-wise, fused
multiply-adds are off and the square root is correctly rounded (src/SPAM/spam_simd.h).  The
environment variable SPAM_SIMD caps the choice, which is how the fallback is tested here on a
CPU that has more."""
import re

import pytest

from conftest import run_lmp, system, system3d

LEVELS = ("none", "avx2", "avx512")

# a moving, heated fluid, so that pairs cross h and H; thermo (energy and virial) every step
MOTION = """
velocity        all create 0.4 8813 dist gaussian loop geom
spam_temp       all 0.6
fix             int all spam/rk4
thermo_style    custom step pe ke press
thermo_modify   format float %.17g
thermo          1
compute         sph all property/atom rho esph
dump            state all custom 12 dump.state id x y z vx vy vz fx fy fz c_sph[1] c_sph[2]
dump_modify     state format float %.17g sort id
run             12
"""


def chosen_level(log):
    return re.search(r"Pair spam/vdw: vector instructions (\w+) \((.*)\)", log).groups()


def run_at(level, script, tmp_path, monkeypatch):
    """(the last dump, the log, the level the pair style chose) of script with SPAM_SIMD=level"""
    work = tmp_path / (level or "default")
    work.mkdir()
    if level:
        monkeypatch.setenv("SPAM_SIMD", level)
    else:
        monkeypatch.delenv("SPAM_SIMD", raising=False)
    run_lmp(script, work)
    log = (work / "log.lammps").read_text()
    dump = (work / "dump.state").read_text()
    return dump[dump.rindex("ITEM: TIMESTEP"):], log, chosen_level(log)[0]


def best_level(tmp_path, monkeypatch):
    _, _, best = run_at(None, system() + "spam_temp all 0.6\nfix int all spam/rk4\ndump state all custom 1 "
                        "dump.state id\nrun 0\n", tmp_path, monkeypatch)
    return best


CASES = {
    "2d lucy newton on": system(newton="on"),
    "2d wendland/c2 newton off": system(newton="off", kernel="wendland/c2"),
    "3d lucy newton on": system3d(newton="on"),
    "3d wendland/c4 newton off": system3d(newton="off", kernel="wendland/c4"),
}


@pytest.mark.parametrize("case", CASES)
def test_every_vector_path_gives_the_fallbacks_bits(case, tmp_path, monkeypatch):
    best = best_level(tmp_path, monkeypatch)
    if best == "none":
        pytest.skip("this CPU has neither AVX2 nor AVX-512: only the fallback exists")
    script = CASES[case] + MOTION
    fallback, fallback_log, level = run_at("none", script, tmp_path, monkeypatch)
    assert level == "none"
    for vector in LEVELS[1:LEVELS.index(best) + 1]:
        state, log, level = run_at(vector, script, tmp_path, monkeypatch)
        assert level == vector
        assert state == fallback, f"{vector} differs from the fallback"
        thermo = lambda text: text[text.index("Step"):text.index("Loop time")]
        assert thermo(log) == thermo(fallback_log)


def test_spam_simd_caps_the_choice_and_says_so(tmp_path, monkeypatch):
    best = best_level(tmp_path, monkeypatch)
    script = system() + "spam_temp all 0.6\nfix int all spam/rk4\ndump state all custom 1 dump.state id\nrun 0\n"
    _, log, level = run_at("none", script, tmp_path, monkeypatch)
    assert level == "none"
    note = chosen_level(log)[1]
    assert note == ("the best this CPU has" if best == "none" else f"SPAM_SIMD=none; this CPU has {best}")
    # asking for more than the CPU has gives what it has
    _, log, level = run_at("avx512", script, tmp_path, monkeypatch)
    assert level == best


def test_unknown_spam_simd_is_an_error_naming_the_variable(tmp_path, monkeypatch):
    monkeypatch.setenv("SPAM_SIMD", "sse9")
    proc = run_lmp(system() + "spam_temp all 0.6\nfix int all spam/rk4\nrun 0\n", tmp_path, check=False)
    assert proc.returncode != 0
    assert ("ERROR: Pair style spam/vdw: environment variable SPAM_SIMD is sse9, not one of none, avx2, avx512"
            in proc.stdout + proc.stderr)
