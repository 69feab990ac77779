"""spam_analysis.outputs: the outputs of SPAM's styles by name (no LAMMPS run).

- the tables are the order in which the C++ writes each output and the doc pages list them;
- the analyses read every value of a log, dump or fix ave/time file by name: no c_ID[n], f_ID[n]
  or bare array column is left in them (read as code: comments and docstrings do not count);
- a run whose files do not hold a named output, or whose log does not say which compute is
  which, is refused with a message that names the output and what is there; one whose columns
  come in another order is read right.
"""
import ast
import io
import re
import tokenize

import numpy as np
import pytest

from conftest import REPO, setup_lines
from spam_analysis import lammpsio, outputs
from spam_analysis.reproduce import analysis2d
from spam_analysis.reproduce.jobs import Job
from spam_analysis.reproduce.running import Result

NEEDS_LAMMPS = False
SRC = REPO / "src" / "SPAM"
PKG = REPO / "python" / "spam_analysis"
ANALYSES = sorted(PKG.glob("reproduce/analysis*.py")) + [PKG / "reproduce" / "report.py",
                                                         PKG / "reproduce" / "droppressure.py", PKG / "slab.py"]


# --- the tables against the C++ and the docs --------------------------------------------------

def assignments(source, array):
    """{k: right-hand side} of the lines `array[k] = ...;` of a C++ source."""
    return {int(k): rhs.strip() for k, rhs in re.findall(rf"^\s*{array}\[(\d+)\] = ([^;]+);", source, re.M)}


def test_compute_spam_radial_vector_and_array_are_the_codes():
    code = (SRC / "compute_spam_radial.cpp").read_text()
    values = assignments(code, "values")
    rhs = {"rho_l": "rho_l", "rho_g": "rho_g", "R": "radius", "p_l": "p_l", "p_g": "p_g", "gamma": "(p_l - p_g)"}
    assert len(values) == len(outputs.VECTOR["spam/radial"])
    for k, name in enumerate(outputs.VECTOR["spam/radial"]):
        assert values[k].startswith(rhs[name]), (k, name, values[k])
    cols = re.search(r"constexpr int NCOLS = (\d+);\s*//\s*(.*)", code)
    assert int(cols.group(1)) == len(outputs.ARRAY["spam/radial"])
    assert tuple(cols.group(2).split()) == outputs.ARRAY["spam/radial"]


def test_compute_spam_shape_vector_is_the_codes():
    code = (SRC / "compute_spam_shape.cpp").read_text()
    values = assignments(code, "values")
    rhs = {"x_centre": "center[0]", "y_centre": "center[1]", "x_extent": "extent[0]", "y_extent": "extent[1]",
           "aspect": "(shorter > FLAT * longer) ? longer / shorter", "Lz": "sums[2]", "I": "sums[3]",
           "omega": "sums[3] > 0.0 ? sums[2] / sums[3]", "count": "count", "z_centre": "center[2]",
           "z_extent": "extent[2]", "Lx": "sums[0]", "Ly": "sums[1]"}
    assert len(values) == len(outputs.VECTOR["spam/shape"])
    for k, name in enumerate(outputs.VECTOR["spam/shape"]):
        assert values[k].startswith(rhs[name]), (k, name, values[k])
    n2, n3 = re.search(r"NVALUES2D = (\d+), NVALUES3D = (\d+)", (SRC / "compute_spam_shape.h").read_text()).groups()
    assert (int(n2), int(n3)) == (outputs.VECTOR_2D["spam/shape"], len(outputs.VECTOR["spam/shape"]))


def test_fix_spam_rk4_vector_is_the_codes():
    enum = re.search(r"enum\s*\{\s*(VEC_\w+(?:,\s*VEC_\w+)*),\s*NVECTOR\s*\}",
                     (SRC / "fix_spam_rk4.cpp").read_text()).group(1)
    names = {"kinetic": "VEC_KINETIC", "internal": "VEC_INTERNAL", "total": "VEC_TOTAL", "Lz": "VEC_LZ",
             "T": "VEC_TEMP", "Lx": "VEC_LX", "Ly": "VEC_LY", "friction_iterations": "VEC_FRICTION_ITERATIONS",
             "wall_impulse_x": "VEC_WALL_IMPULSE_X", "wall_impulse_y": "VEC_WALL_IMPULSE_Y",
             "wall_impulse_z": "VEC_WALL_IMPULSE_Z", "wall_work": "VEC_WALL_WORK"}
    assert [names[n] for n in outputs.VECTOR["spam/rk4"]] == re.split(r",\s*", enum)


def test_compute_spam_atom_fields_are_the_codes():
    code = (SRC / "compute_spam_atom.cpp").read_text()
    fields = re.findall(r'"(\w+)"', re.search(r"FIELD_NAMES\[NFIELDS\] = \{([^}]*)\}", code).group(1))
    assert [f for f, _ in outputs.PERATOM_FIELDS["spam/atom"]] == fields


@pytest.mark.parametrize("page,style,kind", [("compute_spam_radial", "spam/radial", "vector"),
                                             ("compute_spam_shape", "spam/shape", "vector"),
                                             ("fix_spam_rk4", "spam/rk4", "vector")])
def test_the_doc_pages_list_as_many_entries(page, style, kind):
    text = (REPO / "doc" / f"{page}.rst").read_text()
    info = text[text.index("global vector"):text.index("Restrictions")]
    numbers = [int(n) for n in re.findall(r"^\s*(\d+)\. ", info, re.M)]
    assert numbers and numbers == list(range(1, len(numbers) + 1))
    assert len(numbers) == len(outputs.VECTOR[style]), numbers


# --- what a run's log says ------------------------------------------------------------------------

def test_the_outputs_of_a_run_come_from_its_log():
    out = outputs.Outputs(lammpsio.read_setup(setup_lines(2) + "compute stress all stress/atom NULL\n"))
    assert out.vector("spam/radial", "R") == "c_rad[3]"
    assert out.vector("spam/shape", "Lz") == "c_shape[6]" and out.vector("spam/rk4", "T") == "f_int[5]"
    assert out.array("spam/radial", "rho") == "c_rad[2]"
    assert out.peratom("spam/atom", "temp") == "c_spam[2]" and out.peratom("stress/atom", "xy") == "c_stress[4]"
    with pytest.raises(outputs.MissingOutput, match="spam/shape in 2d has no output 'Lx'"):
        out.vector("spam/shape", "Lx")
    three = outputs.Outputs(lammpsio.read_setup(setup_lines(3)))
    assert three.vector("spam/shape", "Lx") == "c_shape[12]" and out.vector("spam/rk4", "Ly") == "f_int[7]"
    picked = outputs.Outputs(lammpsio.read_setup(setup_lines(2, computes=("s all spam/atom temp rho",))))
    assert picked.peratom("spam/atom", "rho") == "c_s[2]"
    assert outputs.Outputs(lammpsio.read_setup(setup_lines(2, computes=("t all spam/atom temp",)))) \
        .peratom("spam/atom", "temp") == "c_t"                    # one field: a per-atom vector


def test_a_log_without_the_style_or_with_two_is_refused():
    none = outputs.Outputs(lammpsio.read_setup(setup_lines(2, computes=("spam all spam/atom",))))
    with pytest.raises(outputs.MissingOutput, match="declares 0 computes of style spam/radial"):
        none.vector("spam/radial", "R")
    two = outputs.Outputs(lammpsio.read_setup(setup_lines(2, computes=("a all spam/radial rmax 9 nbins 9",
                                                                       "b all spam/radial rmax 9 nbins 9"))))
    with pytest.raises(outputs.MissingOutput, match=r"declares 2 computes of style spam/radial \(a, b\)"):
        two.vector("spam/radial", "R")


def test_the_setup_is_the_last_echo_of_each_command():
    log = ("variable h index 5.0\npair_style spam/vdw h ${h} H ${H}\npair_style spam/vdw h 7.5 H ${H}\n"
           "pair_style spam/vdw h 7.5 H 15.0 kernel wendland/c2\nmass * ${m}\nmass * 3\ndimension 3\n"
           "timestep 0.075\npair_style hybrid/overlay spam/vdw h 4 lj/cut 4\n")
    s = lammpsio.read_setup(log)
    assert (s.h, s.H, s.kernel, s.mass, s.dimension, s.timestep) == (4.0, 8.0, "lucy", 3.0, 3, 0.075)
    assert lammpsio.read_setup(log.rsplit("pair_style hybrid", 1)[0]).kernel == "wendland/c2"


def test_the_setup_knows_the_fluctuations_of_the_last_spam_rk4():
    """theta = KB T/m of the kinetic pressure comes from the run's fix spam/rk4 fluctuations."""
    log = ("mass * 12\nfix int all spam/rk4 temp 0.6 thermostat 0.6 5.0 fluctuations 0.25 4928\n"
           "fix lap all ave/time 10 30 300 c_rad[1]\n")
    s = lammpsio.read_setup(log)
    assert s.kb == 0.25 and s.theta(0.6) == pytest.approx(0.25 * 0.6 / 12.0, rel=1e-15)
    assert lammpsio.read_setup(log + "unfix int\nfix int all spam/rk4\n").kb == 0.0
    assert lammpsio.read_setup(log + "fix int all spam/rk4 fluctuations 0.5 7 friction 0.25\n").kb == 0.5
    assert lammpsio.read_setup("mass * 1\nfix int all spam/rk4 temp 0.6\n").theta(0.6) == 0.0


def test_the_oscillation_theory_takes_the_runs_kb():
    from spam_analysis.reproduce import analysis3d
    fluct = lammpsio.read_setup("mass * 12\nfix int all spam/rk4 fluctuations 0.25 4928\n")
    plain = lammpsio.read_setup("mass * 12\nfix int all spam/rk4\n")
    d = {"T": 0.6, "kTnoise": 0.0, "T_kin": 0.3}
    assert analysis3d.kinetic_temperature(d, fluct) == pytest.approx(0.15, rel=1e-15)
    assert analysis3d.kinetic_temperature(d, plain) == 0.0
    assert analysis3d.kinetic_temperature(dict(d, kTnoise=3.0), plain) == 0.3


# --- a drops run by name: reordered columns read right, a renamed one refused --------------------

LAPLACE = {"c_rad[1]": 1.61, "c_rad[2]": 0.02, "c_rad[3]": 21.0, "c_rad[4]": 0.25, "c_rad[5]": 0.01,
           "c_rad[6]": 5.04, "f_int[5]": 0.64, "v_Tc": 0.62}


def drops_run(folder, order=None, rename=None):
    """A finished drops run folder: its log (set-up and a thermo block), drops.laplace with the
    columns in order (default: the script's), one renamed (old, new), and drops.profile."""
    folder.mkdir()
    names = order or list(LAPLACE)
    header = [rename[1] if rename and n == rename[0] else n for n in names]
    (folder / "drops.laplace").write_text("# Time-averaged data for fix lap\n# TimeStep " + " ".join(header)
                                          + "\n4000 " + " ".join(str(LAPLACE[n]) for n in names) + "\n")
    rows = "\n".join(f"{k + 1} {0.5 * (k + 0.5)} {0.5 + k} {1.6} {0.3}" for k in range(4))
    (folder / "drops.profile").write_text("# Time-averaged data for fix prof\n# TimeStep Number-of-rows\n"
                                          "# Row c_rad[1] c_rad[2] c_rad[3] c_rad[4]\n4000 4\n" + rows + "\n")
    thermo = "Step Time c_shape[3] c_shape[4]\n0 0 40 42\n4000 200 44 44.5\nLoop time of 1 on 1 procs\n"
    (folder / "log.lammps").write_text(setup_lines(2, m=4.0) + thermo)
    job = Job("drops_T0.6", "drops", {"T": "0.6"})
    return Result(job, folder, 0, 0.0)


def test_a_drops_run_is_read_by_name(tmp_path):
    d = analysis2d.analyse_drop(drops_run(tmp_path / "a"))
    assert (d["rho_l"], d["R"], d["gamma"], d["T_mean"], d["T"]) == (1.61, 21.0, 5.04, 0.64, 0.62)
    assert (d["h"], d["H"], d["dim"]) == (5.0, 10.0, 2) and d["extent"] == 44.5
    np.testing.assert_array_equal(d["profile"]["r"], [0.25, 0.75, 1.25, 1.75])
    np.testing.assert_array_equal(d["profile"]["rho"], [0.5, 1.5, 2.5, 3.5])


def test_reordered_columns_are_read_right(tmp_path):
    names = list(LAPLACE)
    shuffled = [names[i] for i in (5, 2, 7, 0, 3, 6, 1, 4)]
    d = analysis2d.analyse_drop(drops_run(tmp_path / "b", order=shuffled))
    assert (d["rho_l"], d["rho_g"], d["R"], d["p_l"], d["p_g"], d["gamma"], d["T_mean"]) == \
        (1.61, 0.02, 21.0, 0.25, 0.01, 5.04, 0.64)


@pytest.mark.parametrize("old,new", [("c_rad[3]", "v_R"), ("f_int[5]", "f_rk4[5]"), ("v_Tc", "v_Tcentre")])
def test_a_renamed_output_is_refused_with_its_name(tmp_path, old, new):
    with pytest.raises(outputs.MissingOutput, match=rf"drops.laplace has no column {re.escape(old)}; "
                                                    rf"its columns: TimeStep, .*{re.escape(new)}"):
        analysis2d.analyse_drop(drops_run(tmp_path / "c", rename=(old, new)))


def test_a_thermo_column_missing_from_the_log_is_refused(tmp_path):
    res = drops_run(tmp_path / "d")
    log = res.dir / "log.lammps"
    log.write_text(log.read_text().replace("c_shape[4]", "v_yext"))
    with pytest.raises(outputs.MissingOutput, match=r"log.lammps has no column y_extent or c_shape\[4\]"):
        analysis2d.analyse_drop(res)


def test_named_thermo_columns_are_read_as_the_positional_ones(tmp_path):
    """The examples name their thermo columns (thermo_modify colname); a log written before
    (c_shape[3]) and one written after (x_extent) give the same analysis."""
    res = drops_run(tmp_path / "e")
    log = res.dir / "log.lammps"
    log.write_text(log.read_text().replace("c_shape[3] c_shape[4]", "x_extent y_extent"))
    assert "c_shape" not in log.read_text().split("Step")[1]
    d = analysis2d.analyse_drop(res)
    assert d["extent"] == 44.5 and d["aspect"] == 44.5 / 44


# --- the thermo column names of the examples -----------------------------------------------------

def test_the_column_names_match_the_tables():
    assert set(outputs.COLUMN) == set(outputs.VECTOR) == set(outputs.EXAMPLE_ID)
    names = [n for style in outputs.COLUMN for n in outputs.COLUMN[style]]
    assert len(names) == len(set(names))                   # one thermo line may hold them all
    for style, cols in outputs.COLUMN.items():
        assert len(cols) == len(outputs.VECTOR[style])
        assert all(re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,13}", c) for c in cols)   # fits %14.8g's column
    assert outputs.example_column("R_e") == ("R_e", "c_rad[3]")
    assert outputs.example_column("T_spam") == ("T_spam", "f_int[5]")
    assert outputs.example_column("L_y_shape") == ("L_y_shape", "c_shape[13]")
    assert outputs.example_column("v_tau_now") == ("v_tau_now",)
    out = outputs.Outputs(lammpsio.read_setup(setup_lines(3)))
    assert out.thermo("spam/radial", "gamma") == ("gamma_Laplace", "c_rad[6]")
    assert out.thermo("spam/rk4", "Lz") == ("L_z", "f_int[4]")
    assert out.thermo("spam/shape", "Lz") == ("L_z_shape", "c_shape[6]")


EXAMPLE_INPUTS = sorted((REPO / "examples").glob("*/in.*")) + [REPO / "examples" / "python" / "drop.py"]
SPAM_OUTPUT = re.compile(r"\b([cf])_(\w+)\[(\d+)\]")


def input_commands(path):
    """The commands of an input (continuation lines joined, comments dropped); for a Python
    example the lines of its LAMMPS command strings that start with a command word."""
    lines = path.read_text().splitlines()
    if path.suffix == ".py":
        lines = [ln.strip() for ln in lines if re.match(r"\s+(thermo\w*|run|fix|compute)\s", ln)]
    commands, cur = [], ""
    for ln in lines:
        ln = ln.split("#")[0].rstrip()
        cur += " " + ln.rstrip("&")
        if not ln.endswith("&"):
            if cur.strip():
                commands.append(cur.split())
            cur = ""
    return commands


def thermo_names(commands):
    """[(the thermo_style's SPAM outputs, {column: name} of the thermo_modify colname after it)]"""
    found = []
    for words in commands:
        if words[0] == "thermo_style":
            found.append(([w for w in words if SPAM_OUTPUT.fullmatch(w)], {}))
        elif words[0] == "thermo_modify" and found:
            for k in (i for i, w in enumerate(words) if w == "colname"):
                found[-1][1][words[k + 1]] = words[k + 2]
    return found


def declared(commands, kind):
    """{ID: style} of the computes or fixes of an input"""
    return {w[1]: w[3] for w in commands if w[0] == kind and len(w) > 3}


@pytest.mark.parametrize("path", EXAMPLE_INPUTS, ids=lambda p: p.name)
def test_every_example_names_its_spam_thermo_columns(path):
    """Each c_ID[n] / f_ID[n] of SPAM's styles that an example's thermo_style prints is renamed
    by a thermo_modify colname after it (a thermo_style resets them) to outputs.COLUMN's name."""
    commands = input_commands(path)
    styles = {**declared(commands, "compute"), **declared(commands, "fix")}
    lines = thermo_names(commands)
    assert lines, path
    # every column each thermo_style prints (SPAM's or not): a colname must name one of them
    columns = [set(words[2:]) for words in commands if words[0] == "thermo_style"]
    for (printed, names), every in zip(lines, columns):
        for word in printed:
            kind, ident, n = SPAM_OUTPUT.fullmatch(word).groups()
            style = styles.get(ident)
            if style not in outputs.COLUMN:
                continue
            assert outputs.EXAMPLE_ID[style] == ident, (path.name, word)
            assert names.get(word) == outputs.COLUMN[style][int(n) - 1], (path.name, word, names.get(word))
        assert set(names) <= every, (path.name, set(names) - every)


def test_the_check_sees_an_unnamed_column(tmp_path):
    bad = tmp_path / "in.bad"
    bad.write_text("fix int all spam/rk4\ncompute rad all spam/radial rmax 9 nbins 9\n"
                   "thermo_style custom step f_int[1] c_rad[3]\nthermo_modify colname f_int[1] E_kin\n"
                   "thermo_style custom step f_int[1] &\n  c_rad[3]  # again\n"
                   "thermo_modify norm no colname f_int[1] E_kin colname c_rad[3] R_e\n")
    lines = thermo_names(input_commands(bad))
    assert lines == [(["f_int[1]", "c_rad[3]"], {"f_int[1]": "E_kin"}),
                     (["f_int[1]", "c_rad[3]"], {"f_int[1]": "E_kin", "c_rad[3]": "R_e"})]
    with pytest.raises(AssertionError):
        test_every_example_names_its_spam_thermo_columns(bad)


# --- no positional column left in the analyses ------------------------------------------------------

POSITIONAL = re.compile(r"\b[cf]_\w+\[(\d|\{)|\[\s*:\s*,\s*-?\d|\[\s*\.\.\.\s*,\s*-?\d")
# code that indexes arrays by position, and why that is no output column
ALLOWED = {
    ("droppressure.py", "theta = np.arctan2(d[:, 1], d[:, 0])"): "offsets (x, y) from the drop's centre",
    ("droppressure.py", "r = np.hypot(d[:, 0], d[:, 1])"): "offsets (x, y) from the drop's centre",
}


def code_lines(path):
    """(line number, text) of path's code: comments, docstrings and blank lines left out."""
    text = path.read_text()
    docstrings = set()
    for node in ast.walk(ast.parse(text)):
        body = getattr(node, "body", None)
        if isinstance(body, list) and body and isinstance(body[0], ast.Expr) \
                and isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str):
            docstrings |= set(range(body[0].lineno, body[0].end_lineno + 1))
    lines = text.splitlines()
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type == tokenize.COMMENT:
            row, col = tok.start
            lines[row - 1] = lines[row - 1][:col]
    return [(i, ln.strip()) for i, ln in enumerate(lines, 1) if i not in docstrings and ln.strip()]


def positional(paths):
    return [(p.name, i, ln) for p in paths for i, ln in code_lines(p)
            if POSITIONAL.search(ln) and (p.name, ln) not in ALLOWED]


def test_no_positional_column_in_the_analyses():
    assert len(ANALYSES) >= 8
    assert not positional(ANALYSES)
    for (name, line), why in ALLOWED.items():      # each exception is still there, and said why
        assert why and any(ln == line for i, ln in code_lines(PKG / "reproduce" / name))


def test_the_check_sees_positional_columns(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text('"""c_rad[3] in a docstring is fine"""\nx = a["c_rad[3]"]  # c_shape[3]\n'
                   'y = {k: a[f"c_rad[{j}]"] for j, k in enumerate(K)}\nz = arr[:, 2]\nw = s[..., 1]\n'
                   'v = b["f_int[5]"]\nok = b["v_Tc"]\n')
    assert [i for _, i, _ in positional([bad])] == [2, 3, 4, 5, 6]
