"""One source for the fixes that the checkpointing runner may treat as stateless: the force
fixes that fix spam/rk4 applies in every RK4 stage are listed by the package (STAGE_FIX_STYLES,
published by `fix_modify ID stage_fixes NAME`), and spam_analysis.reproduce.lmprun asks for them
instead of keeping a second list."""
import ast
import re

import pytest

from conftest import REPO, commands, new_lammps
from spam_analysis.reproduce import lmprun

LMPRUN = REPO / "python" / "spam_analysis" / "reproduce" / "lmprun.py"


def documented():
    """The stage fixes that doc/fix_spam_rk4.rst names."""
    text = (REPO / "doc" / "fix_spam_rk4.rst").read_text()
    para = text[text.index("applied in every RK4 stage:"):text.index("Fixes that act once per step")]
    names = re.findall(r":doc:`([\w/]+) <fix_\w+>`", para)
    walls = re.search(r":doc:`(wall/[^<]+)<fix_wall>`", para).group(1)
    return {n for n in names if not n.startswith("wall/")} | {w.strip() for w in walls.split(",")}


def test_the_package_lists_its_stage_fixes():
    listed = lmprun.package_stage_fixes()
    assert {"addforce", "setforce", "viscous", "enforce2d", "wall/lj93"} <= listed
    assert listed == documented()


def test_the_runner_keeps_no_second_list():
    strings = {n.value for n in ast.walk(ast.parse(LMPRUN.read_text()))
               if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    assert not strings & documented()
    assert not lmprun.RESTART_COMPLETE & lmprun.package_stage_fixes()


def test_a_stage_fix_the_runner_never_named_is_stateless():
    stateless = lmprun.RESTART_COMPLETE | lmprun.package_stage_fixes()
    assert lmprun.fix_blocks_from("fix line all lineforce 1 0 0".split(), 50, stateless) is None
    assert lmprun.fix_blocks_from("fix line all lineforce 1 0 0".split(), 50, lmprun.RESTART_COMPLETE) == 50


def test_stage_fixes_without_a_variable_name_is_an_error():
    lmp = new_lammps()
    commands(lmp, "units lj\natom_style sph\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\nfix q all spam/rk4\n")
    with pytest.raises(Exception, match=r"fix_modify stage_fixes"):
        lmp.command("fix_modify q stage_fixes")
    lmp.command("fix_modify q stage_fixes names")
    assert "setforce" in lmp.extract_variable("names").split()
    lmp.close()
