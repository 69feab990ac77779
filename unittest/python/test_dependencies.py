"""The LAMMPS packages the examples need are declared: every style an example uses (also inside an
`if`, such as -var kTnoise's pair_style dpd/tstat) is looked up in the LAMMPS source tree that
build/ was made from (src/<PACKAGE>/*.h declare the styles), and each package other than the
core is named in the example's header comment ("Needs the LAMMPS packages ..."), and in the
install routes' scripts: tools/install-upstream.sh, plugin/CMakeLists.txt, cmake/CMakeLists.txt.
What a LAMMPS without one of them says is test_plugin.py's (no LAMMPS run here)."""
import functools
import re
from pathlib import Path

import pytest

from conftest import BUILD, REPO

NEEDS_LAMMPS = False
EXAMPLES = sorted((REPO / "examples").glob("*/in.*"))
KINDS = {"pair_style": "PairStyle", "fix": "FixStyle", "compute": "ComputeStyle", "atom_style": "AtomStyle"}


def lammps_src():
    cache = BUILD / "CMakeCache.txt"
    found = re.search(r"^LAMMPS_SOURCE_DIR:PATH=(.*)$", cache.read_text(), re.M) if cache.exists() else None
    for path in ([Path(found.group(1))] if found else []) + [BUILD / "lammps-src"]:
        if (path / "src" / "version.h").exists():
            return path / "src"
    pytest.skip("no LAMMPS source tree (tools/setup.sh fetches it)")


@functools.lru_cache(maxsize=None)
def style_packages():
    """{(macro, style): package} of every style of the LAMMPS tree (core: "") and of SPAM."""
    src, table = lammps_src(), {}
    for header in list(src.glob("*.h")) + list(src.glob("*/*.h")) + list((REPO / "src" / "SPAM").glob("*.h")):
        package = "SPAM" if "SPAM" in header.parts else ("" if header.parent == src else header.parent.name)
        for macro, style in re.findall(r"^(\w+Style)\(([^,]+),", header.read_text(errors="replace"), re.M):
            table.setdefault((macro, style), package)
    return table


def commands(text):
    """The commands of an input, continuation lines joined, with the commands inside an `if`'s
    quoted strings taken as commands of their own."""
    joined = re.sub(r"&\s*\n", " ", re.sub(r"#.*", "", text))
    out = []
    for line in joined.splitlines():
        words = line.split()
        if words[:1] == ["if"]:
            out += [q.split() for q in re.findall(r'"([^"]*)"', line)[1:]]
        elif words:
            out.append(words)
    return out


def styles_used(text, table):
    used = set()
    for words in commands(text):
        if not words or words[0] not in KINDS:
            continue
        macro = KINDS[words[0]]
        if words[0] in ("fix", "compute"):
            names = words[3:4]
        elif words[0] == "pair_style" and words[1].startswith("hybrid"):
            names = [w for w in words[2:] if (macro, w) in table]
        else:
            names = words[1:2]
        used |= {(macro, n) for n in names if "$" not in n}
    return used


def header(text):
    lines = text.splitlines()
    return " ".join(ln for ln in lines[:next(i for i, ln in enumerate(lines) if not ln.startswith("#"))])


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_example_declares_the_packages_of_its_styles(path):
    table = style_packages()
    text = path.read_text()
    used = styles_used(text, table)
    assert ("AtomStyle", "sph") in used and any(table.get(s) == "SPAM" for s in used), used
    unknown = [s for s in used if s not in table]
    assert not unknown, unknown
    needs = {table[s] for s in used} - {""}
    said = header(text)
    assert "Needs the LAMMPS packages" in said, path
    for package in needs:
        assert re.search(rf"\b{re.escape(package)}\b", said), (path.name, package, said)


def test_the_packages_found_are_the_known_ones():
    """The look-up finds what the examples are known to need (so that the test above is not
    vacuous): EXTRA-FIX for the rotations, DPD-BASIC for the thermal motion, SPH for all."""
    table = style_packages()
    need = {p.parent.name + "/" + p.name: {table[s] for s in styles_used(p.read_text(), table)} - {""}
            for p in EXAMPLES}
    assert need["rotation/in.rotation"] == need["rotation3d/in.rotation3d"] == {"SPAM", "SPH", "EXTRA-FIX"}
    assert need["oscillation3d/in.oscillation3d"] == need["slab/in.slab"] == {"SPAM", "SPH", "DPD-BASIC"}
    assert need["diagnostics/in.shear_wave"] == {"SPAM", "SPH", "DPD-BASIC"}
    assert need["drops/in.drops"] == need["squeeze/in.squeeze"] == need["wall/in.wall"] == {"SPAM", "SPH"}


def test_the_install_routes_name_the_packages():
    table = style_packages()
    needed = set().union(*({table[s] for s in styles_used(p.read_text(), table)} for p in EXAMPLES)) - {"", "SPAM"}
    assert needed == {"SPH", "EXTRA-FIX", "DPD-BASIC"}
    for path in ("tools/install-upstream.sh", "plugin/CMakeLists.txt", "cmake/CMakeLists.txt"):
        text = (REPO / path).read_text()
        comments = " ".join(ln for ln in text.splitlines() if ln.lstrip().startswith("#"))
        for package in needed:
            assert package in comments, (path, package)


def test_the_python_example_declares_its_packages():
    text = (REPO / "examples" / "python" / "drop.py").read_text()
    doc = text.split('"""')[1]
    assert "atom_style      sph" in text and "SPH" in doc and "lammps" in doc
