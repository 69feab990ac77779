"""SPAM is a LAMMPS package: `lmp -h` lists it among the installed packages and lists each of its
styles, as for LAMMPS's own packages (and the Python module reports it)."""
import re
import subprocess

from conftest import LMP, clean_env, new_lammps, run_lmp, system

STYLES = ("spam/vdw", "spam/vdw/omp", "spam/rk4", "spam/atom", "spam/radial", "spam/shape", "spam/temp",
          "spam_temp")


def test_lmp_help_lists_the_package_and_its_styles():
    text = subprocess.run([str(LMP), "-h"], capture_output=True, text=True, env=clean_env()).stdout
    packages = text.split("Installed packages:")[1].split("List of individual style options")[0].split()
    assert "SPAM" in packages and "SPH" in packages
    for style in STYLES:
        assert re.search(rf"(^|\s){re.escape(style)}(\s|$)", text, re.M), style


def test_python_module_reports_the_package():
    lmp = new_lammps()
    assert "SPAM" in lmp.installed_packages
    lmp.close()


def test_the_paper_is_cited(tmp_path):
    """as LAMMPS's own styles do: a short line on screen, the BibTeX entry in the -cite file"""
    proc = run_lmp(system() + "spam_temp all 0.5\nrun 0\n", tmp_path, args=["-cite", tmp_path / "cite.bib"])
    assert "pair_style spam/vdw: doi:10.1103/PhysRevE.62.4968" in proc.stdout
    bib = (tmp_path / "cite.bib").read_text()
    assert "@Article{Nugent2000" in bib and "pages = {4968--4975}" in bib
