"""Sphinx glue that lets SPAM's style pages stay in LAMMPS's own manual format.

The style pages (doc/*.rst) are written to drop into LAMMPS's manual unchanged, so they use
``:doc:`` roles to LAMMPS's pages (``:doc:`fix ave/time <fix_ave_time>```) and LAMMPS's
``code-block:: LAMMPS`` lexer.  Rendered on their own, those roles would be broken references.
This extension

- resolves a ``:doc:`` role that names no page of this manual to LAMMPS's online manual, but
  only if LAMMPS's manual has that page (checked against ``doc/src`` of the LAMMPS source tree
  when it is available), so a misspelt target still fails the build;
- registers LAMMPS's own pygments lexer (``doc/utils/sphinx-config/LAMMPSLexer.py`` of that
  tree) under the name ``LAMMPS``, or a plain-text lexer when the tree is absent.

The LAMMPS source tree is taken from the ``LAMMPS_SOURCE_DIR`` environment variable, else
``build/lammps-src`` of the repository (where ``tools/setup.sh`` fetches it).
"""
import os
import sys
from pathlib import Path

from docutils import nodes

LAMMPS_MANUAL = "https://docs.lammps.org/"
REPO = Path(__file__).resolve().parents[2]


def lammps_source_dir():
    """The LAMMPS source tree, or None when neither place has one."""
    for candidate in (os.environ.get("LAMMPS_SOURCE_DIR"), REPO / "build" / "lammps-src"):
        if candidate and (Path(candidate) / "doc" / "src").is_dir():
            return Path(candidate)
    return None


def lammps_pages(source_dir):
    """Names of LAMMPS's manual pages (None: unknown, accept any)."""
    if source_dir is None:
        return None
    return {p.stem for p in (source_dir / "doc" / "src").glob("*.rst")}


def resolve_to_lammps(app, env, node, contnode):
    """missing-reference handler: a :doc: target that is one of LAMMPS's pages."""
    if node.get("reftype") != "doc":
        return None
    target = node["reftarget"].lstrip("/")
    pages = app.config.lammps_manual_pages
    if pages is not None and target not in pages:
        return None                      # stays unresolved: Sphinx warns, -W fails
    ref = nodes.reference("", "", internal=False, refuri=f"{LAMMPS_MANUAL}{target}.html")
    ref += contnode
    return ref


def register_lexer(source_dir):
    from sphinx.highlighting import lexers
    if source_dir is not None:
        sys.path.insert(0, str(source_dir / "doc" / "utils" / "sphinx-config"))
        try:
            import LAMMPSLexer
            lexers["LAMMPS"] = LAMMPSLexer.LAMMPSLexer(startinline=True)
            return
        except ImportError:
            pass
    from pygments.lexers.special import TextLexer
    lexers["LAMMPS"] = TextLexer()


def setup(app):
    source_dir = lammps_source_dir()
    app.add_config_value("lammps_manual_pages", lammps_pages(source_dir), "env")
    register_lexer(source_dir)
    app.connect("missing-reference", resolve_to_lammps)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
