"""The manual: tools/docs.sh builds doc/ with Sphinx, warnings as errors and every reference
checked, and the :doc: roles of the style pages that name LAMMPS's own pages resolve to
LAMMPS's online manual only when LAMMPS's manual has that page."""
import os
import re
import subprocess
import textwrap
from pathlib import Path

import pytest

from conftest import REPO

pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")


LAMMPS_SOURCE = Path(os.environ.get("LAMMPS_SOURCE_DIR", REPO / "build" / "lammps-src"))


def sphinx(srcdir, outdir):
    """sphinx-build as tools/docs.sh runs it, on a small manual outside the repository."""
    return subprocess.run(["/usr/bin/python3", "-m", "sphinx", "-W", "-n", "-q", "-b", "html",
                           str(srcdir), str(outdir)], capture_output=True, text=True, timeout=600,
                          env={**os.environ, "LAMMPS_SOURCE_DIR": str(LAMMPS_SOURCE)})


def test_manual_builds_without_warnings(tmp_path):
    proc = subprocess.run(["bash", str(REPO / "tools" / "docs.sh")], capture_output=True,
                          text=True, timeout=900, env={**os.environ, "SPAM_BUILD": str(tmp_path)})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    html = tmp_path / "html"
    for page in ("index", "pair_spam_vdw", "fix_spam_rk4", "guide/getting_started",
                 "guide/parameters", "guide/surface_tension", "guide/limitations",
                 "validation", "reproduce", "notes/index"):
        assert (html / f"{page}.html").is_file(), page
    # a LAMMPS page named by a style page links to LAMMPS's manual
    text = (html / "fix_spam_rk4.html").read_text()
    assert "https://docs.lammps.org/fix_nve.html" in text


def small_manual(tmp_path, body):
    src = tmp_path / "src"
    (src / "_ext").mkdir(parents=True)
    (src / "_ext" / "lammps_manual.py").write_text(
        (REPO / "doc" / "_ext" / "lammps_manual.py").read_text())
    (src / "conf.py").write_text(textwrap.dedent("""
        import sys; from pathlib import Path
        sys.path.insert(0, str(Path(__file__).parent / "_ext"))
        extensions = ["lammps_manual"]
        """))
    (src / "index.rst").write_text("Test\n====\n\n" + body + "\n")
    return src


@pytest.mark.skipif(not (LAMMPS_SOURCE / "doc" / "src").is_dir(),
                    reason="no LAMMPS source tree to check :doc: targets against")
def test_lammps_page_resolves_and_typo_fails(tmp_path):
    ok = small_manual(tmp_path / "ok", ":doc:`fix ave/time <fix_ave_time>`")
    proc = sphinx(ok, tmp_path / "ok" / "html")
    assert proc.returncode == 0, proc.stderr
    assert "https://docs.lammps.org/fix_ave_time.html" in (tmp_path / "ok" / "html" /
                                                           "index.html").read_text()
    bad = small_manual(tmp_path / "bad", ":doc:`fix ave/time <fix_ave_tiem>`")
    proc = sphinx(bad, tmp_path / "bad" / "html")
    assert proc.returncode != 0
    assert "fix_ave_tiem" in proc.stderr


@pytest.mark.skipif(not (LAMMPS_SOURCE / "doc" / "src").is_dir(),
                    reason="no LAMMPS source tree with its lexer")
def test_lammps_code_blocks_are_highlighted(tmp_path):
    src = small_manual(tmp_path, ".. code-block:: LAMMPS\n\n   pair_style spam/vdw h 5 H 10\n")
    proc = sphinx(src, tmp_path / "html")
    assert proc.returncode == 0, proc.stderr
    # LAMMPS's lexer marks pair_style as a command (a span), the text fallback would not
    html = (tmp_path / "html" / "index.html").read_text()
    assert re.search(r'<span class="\w+">pair_style</span>', html), html
