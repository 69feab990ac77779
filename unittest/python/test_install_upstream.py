"""tools/install-upstream.sh makes SPAM a package of a LAMMPS source tree (a copy of the tree
build/ was made from): LAMMPS's CMake configures it with -D PKG_SPAM=on (and enables SPH for
it), and legacy make installs and removes it with SPH, the /omp file following.  The full builds
of both routes were run by hand (issue 13's note); here only what needs no compile."""
import shutil
import subprocess
from pathlib import Path

from conftest import BUILD, REPO


def lammps_tree():
    """the LAMMPS tree build/ was configured with (tools/setup.sh: build/lammps-src, or
    LAMMPS_SOURCE_DIR, its top folder or its src/)"""
    line = next(ln for ln in (BUILD / "CMakeCache.txt").read_text().splitlines()
                if ln.startswith("LAMMPS_SOURCE_DIR:"))
    tree = Path(line.split("=", 1)[1])
    return tree if (tree / "src/version.h").exists() else tree.parent


SOURCE = lammps_tree()


def tree_copy(tmp_path):
    tree = tmp_path / "lammps"
    for part in ("cmake", "src", "unittest/force-styles"):
        shutil.copytree(SOURCE / part, tree / part, symlinks=True)
    for _ in range(2):    # twice: nothing is registered twice
        subprocess.run(["bash", str(REPO / "tools/install-upstream.sh"), str(tree)], check=True,
                       capture_output=True)
    return tree


def test_registered_once_where_lammps_lists_its_packages(tmp_path):
    tree = tree_copy(tmp_path)
    cmakelists = (tree / "cmake/CMakeLists.txt").read_text().splitlines()
    assert cmakelists.count("  SPAM") == 1 and cmakelists.count("pkg_depends(SPAM SPH)") == 1
    assert (tree / "src/Makefile").read_text().count("\tspam \\\n") == 1
    assert (tree / "src/Depend.sh").read_text().count('test $1 = "SPAM"') == 1
    assert (tree / "src/SPAM/pair_spam_vdw.cpp").exists() and (tree / "src/OPENMP/pair_spam_vdw_omp.cpp").exists()


def test_cmake_configures_spam_and_enables_sph(tmp_path):
    tree = tree_copy(tmp_path)
    proc = subprocess.run(["cmake", "-S", tree / "cmake", "-B", tmp_path / "build", "-D", "PKG_SPAM=on",
                           "-D", "PKG_OPENMP=on"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "The SPAM package depends on the SPH package" in proc.stderr
    assert "Enabled packages: OPENMP;SPAM;SPH" in proc.stdout
    styles = (tmp_path / "build/styles/style_pair.h").read_text()
    assert "pair_spam_vdw.h" in styles and "pair_spam_vdw_omp.h" in styles


def make(tree, *targets):
    return subprocess.run(["make", *targets], cwd=tree / "src", capture_output=True, text=True).stdout


def test_legacy_make_installs_spam_with_sph_only(tmp_path):
    src = tree_copy(tmp_path) / "src"
    assert "Must install the SPH package with SPAM" in make(src.parent, "yes-spam")
    assert not (src / "pair_spam_vdw.cpp").exists()
    make(src.parent, "yes-openmp", "yes-sph", "yes-spam")
    assert (src / "pair_spam_vdw.cpp").exists() and (src / "pair_spam_vdw_omp.cpp").exists()
    make(src.parent, "no-sph")
    assert not (src / "pair_spam_vdw.cpp").exists() and not (src / "pair_spam_vdw_omp.cpp").exists()


def test_force_style_tests_join_lammps_harness(tmp_path):
    """the YAML tests and their inputs land beside LAMMPS's own (whose CMake globs
    atomic-pair-*.yaml), and test_pair_style.cpp gets the hunk once"""
    harness = tree_copy(tmp_path) / "unittest/force-styles"
    for name in ("atomic-pair-spam_vdw.yaml", "in.spam", "data.spam2d", "data.spam3d"):
        assert (harness / "tests" / name).exists(), name
    patched = (harness / "test_pair_style.cpp").read_text()
    assert patched.count('command("fix 1 all spam/rk4");') == 1
    assert patched.count('command("fix 1 all nve");') == 1
