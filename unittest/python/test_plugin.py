"""SPAM as a plugin: `plugin load spamplugin.so` in a LAMMPS binary without SPAM compiled in
(build/plain/lmp, LAMMPS 4Feb2025 with PLUGIN, SPH and OPENMP) makes every SPAM style
available, and examples/drop (shortened) then prints the built-in build's thermo output.  Both
binaries are built by tools/build-plugin.sh, which tools/setup.sh runs.  The plain binary lacks
EXTRA-FIX and DPD-BASIC: an example that needs one of them stops with an ERROR that names it."""
import subprocess

import numpy as np
import pytest

from conftest import BUILD, LMP, REPO, thermo_table
from spam_analysis.reproduce import lammpsrun

PLAIN = BUILD / "plain" / "lmp"
PLUGIN = BUILD / "plugin" / "spamplugin.so"
DROP = (REPO / "examples/drop/in.drop").read_text().split("# the final drop")[0]


def run(binary, script, cwd, nprocs=1, args=(), check=True):
    (cwd / "in.test").write_text(script)
    cmd = lammpsrun.mpirun(nprocs) + [str(binary), "-in", "in.test", "-log", "log.lammps", "-nocite", *args]
    proc = subprocess.run(cmd, cwd=cwd, env=lammpsrun.clean_env(), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 or not check, proc.stdout[-3000:] + proc.stderr[-2000:]
    return proc


def test_plain_binary_has_no_spam(tmp_path):
    help_text = run(PLAIN, "", tmp_path, args=["-h"]).stdout
    packages = help_text.split("Installed packages:")[1].split("List of individual style options")[0].split()
    assert "PLUGIN" in packages and "SPH" in packages and "SPAM" not in packages
    proc = run(PLAIN, DROP, tmp_path, check=False)
    assert "Unrecognized pair style 'spam/vdw'" in proc.stdout


def drop_thermo(binary, tmp_path, nprocs, prefix="", args=()):
    run(binary, prefix + DROP, tmp_path, nprocs, ["-var", "nsteps", "200", *args])
    return thermo_table((tmp_path / "log.lammps").read_text())[-1]


def test_drop_with_the_plugin_prints_the_builtin_thermo(tmp_path):
    for nprocs in (1, 2):
        (tmp_path / f"builtin{nprocs}").mkdir()
        (tmp_path / f"plugin{nprocs}").mkdir()
        cols, want = drop_thermo(LMP, tmp_path / f"builtin{nprocs}", nprocs)
        got_cols, got = drop_thermo(PLAIN, tmp_path / f"plugin{nprocs}", nprocs, f"plugin load {PLUGIN}\n")
        assert got_cols == cols and len(got) == 3
        np.testing.assert_allclose(got, want, rtol=1e-7, atol=1e-12)


def test_plugin_provides_every_style_and_the_omp_variant(tmp_path):
    out = run(PLAIN, f"plugin load {PLUGIN}\nplugin list\n", tmp_path).stdout
    for kind, name in [("pair", "spam/vdw"), ("pair", "spam/vdw/omp"), ("fix", "spam/rk4"),
                       ("compute", "spam/atom"), ("compute", "spam/radial"), ("compute", "spam/shape"),
                       ("compute", "spam/temp"), ("command", "spam_temp")]:
        assert f"{kind} style plugin {name}" in out, (kind, name, out[-2000:])
    (tmp_path / "omp").mkdir()
    cols, serial = drop_thermo(PLAIN, tmp_path, 1, f"plugin load {PLUGIN}\n")
    _, threads = drop_thermo(PLAIN, tmp_path / "omp", 1, f"plugin load {PLUGIN}\n", ["-sf", "omp", "-pk", "omp", "2"])
    np.testing.assert_allclose(threads, serial, rtol=1e-7, atol=1e-12)


def test_plugin_load_prints_one_line(tmp_path):
    """LAMMPS prints "Loading plugin" for each style it registers: the plugin lets the first
    style print it, naming all; a second load still shows LAMMPS's line for every style."""
    out = run(PLAIN, f"plugin load {PLUGIN}\nplugin list\n", tmp_path).stdout
    assert out.count("Loading plugin:") == 1, out[-2000:]
    assert ("Loading plugin: SPAM (smoothed-particle van der Waals fluid): pair spam/vdw, fix spam/rk4, "
            "compute spam/atom|radial|shape|temp, command spam_temp by the SPAM package developers") in out
    assert out.count(" style plugin ") == 8
    twice = run(PLAIN, f"plugin load {PLUGIN}\nplugin load {PLUGIN}\n", tmp_path).stdout
    assert twice.count("Loading plugin:") == 1
    assert twice.count("Ignoring load of ") == 8, twice[-2000:]


# --- an example whose LAMMPS package is missing: build/plain/lmp lacks EXTRA-FIX and DPD-BASIC ---

MISSING = [("rotation/in.rotation", ["-var", "nprep", "20", "-var", "nsettle", "0"], "fix style 'addtorque'", "EXTRA-FIX"),
           ("rotation3d/in.rotation3d", ["-var", "nprep", "10", "-var", "nsettle", "0"], "fix style 'addtorque'",
            "EXTRA-FIX"),
           ("oscillation3d/in.oscillation3d", ["-var", "kTnoise", "0.5"], "pair style 'dpd/tstat'", "DPD-BASIC"),
           ("slab/in.slab", ["-var", "kTnoise", "0.5", "-var", "dim", "3", "-var", "m", "12"], "pair style 'dpd/tstat'",
            "DPD-BASIC"),
           ("diagnostics/in.shear_wave", [], "pair style 'dpd/tstat'", "DPD-BASIC")]


def test_the_plain_binary_lacks_the_packages_of_the_missing_tests(tmp_path):
    help_text = run(PLAIN, "", tmp_path, args=["-h"]).stdout
    packages = help_text.split("Installed packages:")[1].split("List of individual style options")[0].split()
    assert "EXTRA-FIX" not in packages and "DPD-BASIC" not in packages, packages


@pytest.mark.parametrize("example,args,style,package", MISSING, ids=[m[0] for m in MISSING])
def test_an_example_without_its_package_stops_with_an_error_that_names_it(tmp_path, example, args, style, package):
    """What the example's header declares (test_dependencies.py) is what LAMMPS asks for: the
    run stops at the style with an ERROR naming the package, before any result is written."""
    script = f"plugin load {PLUGIN}\n" + (REPO / "examples" / example).read_text()
    proc = run(PLAIN, script, tmp_path, args=args, check=False)
    assert proc.returncode != 0
    assert f"ERROR: Unrecognized {style} is part of the {package} package which is not enabled" in proc.stdout, \
        proc.stdout[-2000:]
    lines = (REPO / "examples" / example).read_text().splitlines()
    header = lines[:next(i for i, ln in enumerate(lines) if not ln.startswith("#"))]
    assert any(package in ln for ln in header)
