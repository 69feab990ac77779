# Sphinx configuration of the SPAM manual: bash tools/docs.sh writes it to build/html.
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

project = "SPAM"
author = "the SPAM developers"
copyright = "the SPAM developers; GPL-2.0"

extensions = ["myst_parser", "sphinx.ext.mathjax", "lammps_manual"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_ext"]
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
# MathJax from Debian's libjs-mathjax when installed (the manual then works offline); otherwise
# the formulas show as LaTeX source.
_mathjax = Path("/usr/share/javascript/mathjax/MathJax.js")
if _mathjax.exists():
    mathjax_path = "file://" + str(_mathjax) + "?config=TeX-AMS-MML_HTMLorMML"

try:
    import sphinx_rtd_theme  # noqa: F401  (Debian: python3-sphinx-rtd-theme)
    html_theme = "sphinx_rtd_theme"
except ImportError:
    html_theme = "alabaster"
html_title = "SPAM manual"
html_static_path = []
