"""The layers of python/: the library spam_analysis never imports the driver on top of it,
spam_analysis.reproduce, and no module of python/ reaches itself through its imports (an import
cycle), counting the imports inside functions too.  Read with ast, nothing is imported."""
import ast
import os
from pathlib import Path

PYTHON = Path(__file__).resolve().parents[2] / "python"
LIBRARY = "spam_analysis"
DRIVER = "spam_analysis.reproduce"


def modules(root=PYTHON):
    """{dotted name: path} of the modules under root (symbolic links, such as the driver's
    examples folder, not followed)."""
    out = {}
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not (Path(folder) / d).is_symlink() and d != "__pycache__")
        for f in sorted(files):
            if f.endswith(".py"):
                parts = list((Path(folder) / f).relative_to(root).with_suffix("").parts)
                if parts[-1] == "__init__":
                    parts.pop()
                out[".".join(parts)] = Path(folder) / f
    return out


def imports(name, path, known):
    """The modules of known that module name (at path) imports, anywhere in its text."""
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            mod = ".".join(base + ([node.module] if node.module else []))
            subs = {f"{mod}.{a.name}" for a in node.names}
            # `from P import m`: the module P.m; `from P import f`: P itself
            found |= (subs & set(known)) or {mod}
            if subs - set(known):
                found.add(mod)
    return found & set(known)


def graph(root=PYTHON):
    known = modules(root)
    return {name: imports(name, path, known) for name, path in known.items()}


def cycle(g):
    """One import cycle of the graph g as a list of modules (first = last), or []."""
    state = {}

    def visit(m, path):
        state[m] = "open"
        for n in sorted(g[m]):
            if state.get(n) == "open":
                return path[path.index(n):] + [n]
            if n not in state:
                found = visit(n, path + [n])
                if found:
                    return found
        state[m] = "done"
        return []

    for m in sorted(g):
        if m not in state:
            found = visit(m, [m])
            if found:
                return found
    return []


def is_driver(name):
    return name == DRIVER or name.startswith(DRIVER + ".")


def test_no_import_cycle_in_python():
    g = graph()
    assert len(g) >= 20 and DRIVER + ".jobs" in g and LIBRARY + ".vdw" in g
    found = cycle(g)
    assert not found, "import cycle: " + " -> ".join(found)


def test_the_library_does_not_import_the_driver():
    g = graph()
    library = [m for m in g if m.startswith(LIBRARY) and not is_driver(m)]
    assert {"spam_analysis.vdw", "spam_analysis.theory", "spam_analysis.slab", "spam_analysis.paper",
            "spam_analysis.figures", "spam_analysis.lammpsio", "spam_analysis.fits"} <= set(library)
    bad = {m: sorted(n for n in g[m] if is_driver(n)) for m in library}
    assert not {m: n for m, n in bad.items() if n}, "library modules that import the driver"


def test_the_driver_uses_the_library():
    """The driver is built on the library, not on copies of it."""
    g = graph()
    assert "spam_analysis.lammpsio" in g[DRIVER + ".analysis2d"]
    assert "spam_analysis.paper" in g[DRIVER + ".report"]


def test_a_cycle_through_a_function_level_import_is_found(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("import os\n\ndef f():\n    from .c import g\n    return g\n")
    (pkg / "c.py").write_text("from .a import x  # noqa\n")
    assert cycle(graph(tmp_path)) == ["pkg.a", "pkg.b", "pkg.c", "pkg.a"]
    (pkg / "c.py").write_text("import pkg\n")
    assert cycle(graph(tmp_path)) == []


TESTS = Path(__file__).resolve().parent


def imported_tests(path):
    """The test modules (test_*) that the file at path imports."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
            [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else []
        found |= {n.split(".")[0] for n in names if n.split(".")[0].startswith("test_")}
    return found


def test_no_test_module_imports_another():
    """Tests share helpers through conftest.py and helpers.py, not by importing each other."""
    files = sorted(TESTS.glob("test_*.py"))
    assert len(files) > 30
    assert not {f.name: sorted(imported_tests(f)) for f in files if imported_tests(f)}


def test_an_import_of_a_test_module_is_found(tmp_path):
    f = tmp_path / "test_a.py"
    f.write_text("import helpers\nimport test_x\n\ndef test_b():\n    from test_y import z\n")
    assert imported_tests(f) == {"test_x", "test_y"}
