"""The analyses and their theory comparisons take h, H, the kernel, the dimension, the mass and
theta from the run (its log, read by spam_analysis.lammpsio.read_setup, or what the run measured),
never from literals: read as code (ast), no keyword h=, H=, dim=, kernel=, m= or theta= with a
literal value, no literal default of such a parameter, and no comparison of h, H or
m with a literal in an analysis, except the documented ones of ALLOWED.  The job definitions
(the functions `jobs`, which set the runs' parameters) are not analyses."""
import ast

import pytest

from conftest import REPO

NEEDS_LAMMPS = False
PKG = REPO / "python" / "spam_analysis"
ANALYSES = sorted(PKG.glob("reproduce/analysis*.py")) + [PKG / "reproduce" / "report.py",
                                                         PKG / "reproduce" / "droppressure.py", PKG / "slab.py"]
PARAMETERS = {"h", "H", "dim", "kernel", "m", "theta", "dimension"}
COMPARED = {"h", "H", "m", "theta"}     # a run picked by a literal h or H
JOB_DEFINITIONS = {"jobs", "rotation_steps", "drop_size", "stage_steps"}
# (file, function, what): why that literal is right
ALLOWED = {
    ("analysis_fig6.py", "theory_gamma", "dim=2"): "default: Fig. 6 is the paper's 2d figure",
    ("analysis_fig6.py", "theory_gamma", "kernel='lucy'"): "default: the paper's kernel",
    ("report.py", "surface_tension_figures", "dim=2"): "Fig. 6's theory line: the paper's 2d model "
                                                      "(its h and H from paper.SETUP)",
}


def literal(node):
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float, str)) \
        and not isinstance(node.value, bool)


def is_parameter(node, names=PARAMETERS):
    """One of names: a name h, an attribute .h or a subscript ["h"]."""
    if isinstance(node, ast.Name):
        return node.id in names
    if isinstance(node, ast.Attribute):
        return node.attr in names
    if isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant):
        return node.slice.value in names
    return False


def literals(path):
    """(function, what) of each literal parameter in the analysis functions of path."""
    found = []
    tree = ast.parse(path.read_text())
    for fn in (n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)):
        if fn.name in JOB_DEFINITIONS:
            continue
        args = fn.args.args[len(fn.args.args) - len(fn.args.defaults):] + fn.args.kwonlyargs
        defaults = fn.args.defaults + [d for d in fn.args.kw_defaults if d is not None]
        found += [(fn.name, f"{a.arg}={d.value!r}") for a, d in zip(args, defaults)
                  if a.arg in PARAMETERS and literal(d)]
        for node in ast.walk(fn):
            if isinstance(node, ast.Call):
                found += [(fn.name, f"{k.arg}={k.value.value!r}") for k in node.keywords
                          if k.arg in PARAMETERS and literal(k.value)]
            elif isinstance(node, ast.Compare):     # (branching on the dimension is no literal parameter)
                sides = [node.left] + node.comparators
                if any(is_parameter(s, COMPARED) for s in sides) and any(literal(s) and not isinstance(s.value, str)
                                                                        for s in sides):
                    found.append((fn.name, ast.unparse(node)))
    return [(path.name, f, w) for f, w in found]


def test_no_literal_h_H_or_dim_in_the_analyses():
    assert len(ANALYSES) >= 8
    found = [x for p in ANALYSES for x in literals(p)]
    assert not [x for x in found if x[:2] + (x[2].replace('"', "'"),) not in ALLOWED], \
        "literal parameters (add a documented one to ALLOWED)"
    assert {x[:2] + (x[2].replace('"', "'"),) for x in found} == set(ALLOWED)     # no stale entry


@pytest.mark.parametrize("code,hits", [
    ("def f(T):\n    return theory.surface_tension(T, h=5.0, H=10.0, dim=2)\n", 3),
    ("def f(d, T, h=5.0):\n    return d['H'] == 10 or d.h > 4 or d['dim'] == 2\n", 3),
    ("def f(d, T):\n    return theory.surface_tension(T, h=d['h'], dim=setup.dimension)\n", 0),
    ("def jobs(mode, add):\n    add('x', 'slab', 'x', h=5.0, dim=3)\n", 0),
])
def test_the_check_sees_literal_parameters(tmp_path, code, hits):
    f = tmp_path / "analysis_x.py"
    f.write_text(code)
    assert len(literals(f)) == hits
