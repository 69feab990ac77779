"""spam_analysis.reproduce.lmprun without LAMMPS: how a script is read into commands, what a resumed run
replays of the journal (the squeeze's stages as the example), when a fix ave/time blocks a
checkpoint, where a long run is split, and how read_log joins the parts of a split run."""
import numpy as np
import pytest

from spam_analysis.reproduce import lmprun
from spam_analysis.lammpsio import CONTINUED, read_log

NEEDS_LAMMPS = False    # pure Python (conftest.py)


def test_commands_join_continuations_and_drop_comments():
    text = ('variable a index 1   # the # after a command\n'
            '\n# a comment line\n'
            'thermo_style custom step &\n'
            '             time   # continued\n'
            'print "a # in quotes" # but not here\n'
            'print """two\nlines # kept"""\n')
    assert lmprun.commands(text) == ["variable a index 1", "thermo_style custom step" + " " * 15 + "time",
                                     'print "a # in quotes"', 'print """two\nlines # kept"""']


def test_every_command_of_the_examples_is_known():
    from spam_analysis.reproduce.scripts import examples_dir
    scripts = sorted(p for p in examples_dir().glob("*/in.*") if p.parent.name != "diagnostics")
    assert len(scripts) >= 10
    for script in scripts:
        assert not lmprun.unsupported(lmprun.commands(script.read_text())), script


def test_the_branches_of_an_if_and_the_commands_inside():
    words = lmprun.split_words('''if "${a} == 1" then "print x" 'print "y"' elif "${a} == 2" '''
                               '''"""print 'z'""" else "jump SELF loop"''')
    assert words == ["if", "${a} == 1", "then", "print x", 'print "y"', "elif", "${a} == 2", "print 'z'",
                     "else", "jump SELF loop"]
    assert lmprun.if_branches(words) == [("${a} == 1", ["print x", 'print "y"']), ("${a} == 2", ["print 'z'"]),
                                         (None, ["jump SELF loop"])]
    assert lmprun.well_formed_if(words)
    for bad in (["if", "1", "print x"], ["if", "1", "then"], ["if", "1", "then", "print x", "elif"],
                ["if", "1", "then", "print x", "else", ""]):
        assert not lmprun.well_formed_if(bad), bad        # LAMMPS runs these and names the error
    assert lmprun.unsupported(['if "${a} == 1" then "print x" else "jump SELF loop"']) == {"jump"}


# the journal of examples/squeeze/in.squeeze at a checkpoint in its release stage (shortened)
JOURNAL = """units lj
atom_style sph
create_box 1 box
create_atoms 1 region square
pair_style spam/vdw h 5.0 H 10.0
pair_coeff * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0
compute shape all spam/shape rhomin 0.5
fix int all spam/rk4 temp 0.54 thermostat 0.54 5.0
thermo_style custom step time f_int[1] c_shape[3]
thermo_modify norm no format float %14.8g
thermo 200
unfix int
fix int all spam/rk4
variable yc equal -1.42857142857143
variable Y equal ternary(v_Y0-v_vwall*(time-v_t0)>v_Y1,v_Y0-v_vwall*(time-v_t0),v_Y1)
print "squeeze: half gap from 19.6 to 8.6 about y = -1.43 in 921 steps"
fix pistons all wall/reflect ylo v_ylo yhi v_yhi units box
thermo 100
unfix pistons
reset_timestep 0
dump snap all custom 100 squeeze.dump id x y c_spam[1] c_spam[2]
dump_modify snap format float %.6g
thermo 20
group drop region square
group core dynamic all var incore every 10""".splitlines()


def test_a_resume_replays_what_the_restart_file_does_not_hold():
    replayed = lmprun.replay(JOURNAL, 1500, dumped={"snap"})
    assert replayed == [
        "pair_style spam/vdw h 5.0 H 10.0",
        "pair_coeff * * eos vdw a 2.0 b 0.5 kB 1.0 eta 1.0 eta_v 0.1 kappa 5.0",
        "compute shape all spam/shape rhomin 0.5",
        "fix int all spam/rk4",                          # the live one gets the restart's state
        "variable yc equal -1.42857142857143",           # the value of the run, not recomputed
        "variable Y equal ternary(v_Y0-v_vwall*(time-v_t0)>v_Y1,v_Y0-v_vwall*(time-v_t0),v_Y1)",
        "dump snap all custom 100 squeeze.dump id x y c_spam[1] c_spam[2]",
        "dump_modify snap append yes delay 1501",        # no second snapshot of step 1500
        "dump_modify snap format float %.6g",
        "group core dynamic all var incore every 10",
        "thermo_style custom step time f_int[1] c_shape[3]",   # after the fix it names
        "thermo_modify norm no format float %14.8g",
        "thermo 20"]
    # a dump made since the last run has not written this step's snapshot yet
    assert "dump_modify snap append yes" in lmprun.replay(JOURNAL, 0)


def test_dead_definitions():
    journal = ["fix a all nve", "fix_modify a energy yes", "fix b all nve", "unfix a", "fix a all viscous 1",
               "dump d all atom 10 x", "undump d", "compute c all ke", "compute c all pe"]
    assert lmprun.dead_definitions(journal) == {0, 1, 3, 5, 6, 7}


@pytest.mark.parametrize("step, args, expected", [
    (2000, (10, 100, 4000), 3010),      # drops: one average over the last 1000 of 4000 steps
    (0, (10, 100, 4000), 3010),
    (3500, (10, 100, 4000), 7010),      # created inside the window: the next one
    (0, (1, 1, 100), 0),                # nrepeat 1 on an output step: now
    (100, (1, 1, 100), 100),
    (150, (1, 1, 100), 200),
    (0, (5, 4, 100), 85),
])
def test_first_window_is_lammps_nextvalid(step, args, expected):
    assert lmprun.first_window(step, *args) == expected


def test_ave_time_blocks_checkpoints_from_its_first_sample():
    words = "fix lap all ave/time 10 100 4000 c_rad[1] file drops.laplace".split()
    stateless = lmprun.RESTART_COMPLETE | {"setforce"}
    assert lmprun.fix_blocks_from(words, 2000, stateless) == 3010
    assert lmprun.fix_blocks_from("fix int all spam/rk4".split(), 0, stateless) is None
    assert lmprun.fix_blocks_from("fix w all setforce 0 NULL NULL".split(), 0, stateless) is None
    assert lmprun.fix_blocks_from("fix t all langevin 1 1 1 4".split(), 50, stateless) == 50   # unknown: now


def test_segments_end_at_multiples_of_the_interval():
    assert lmprun.segment_ends(2000, 4000, 500) == [2500, 3000, 3500, 4000]
    assert lmprun.segment_ends(2100, 3000, 500) == [2500, 3000]
    assert lmprun.segment_ends(0, 300, 0) == [300]


LOG = """Step Temp
       0   1
     200   2
Loop time of 1.5 on 1 procs for 200 steps with 100 atoms
write_restart checkpoint.0.restart
print "{marker}"
{marker}
run 200 start 0 stop 400
Step Temp
     200   2.0000001
     400   3
Loop time of 2.5 on 1 procs for 200 steps with 100 atoms
Step Temp
       0   9
""".format(marker=CONTINUED)


def test_read_log_joins_the_parts_of_a_split_run():
    blocks = read_log(LOG)
    assert len(blocks) == 2
    np.testing.assert_array_equal(blocks[0]["Step"], [0, 200, 400])
    np.testing.assert_array_equal(blocks[0]["Temp"], [1, 2, 3])      # the row before the restart
    assert blocks[0].loop_time == 4.0 and blocks[1]["Temp"][0] == 9
    assert len(read_log(LOG.replace(CONTINUED + "\n", ""))) == 3
