"""`spam-reproduce MODE --plan` prints how long each group takes (spam_analysis.reproduce.timings):
a CPU and a wall time per group and in total, from the measured table, and for the jobs that
have already run in OUT/runs from their own logs (no LAMMPS run)."""
import re

import pytest

from spam_analysis.reproduce import cli, timings
from spam_analysis.reproduce.jobs import GROUPS, Plan, selected

NEEDS_LAMMPS = False
TIME = r"(\d+ h \d\d min|\d+ min|\d+ s)"


def plan_output(capsys, tmp_path, *args):
    assert cli.main([*args, "--plan", "--out", str(tmp_path)]) == 0
    return capsys.readouterr().out


def rows(text):
    """{group: (jobs, CPU time, wall time)} of the printed table"""
    found = re.findall(rf"^  (\w+)\s+(\d+)\s+{TIME}\s+{TIME}", text, re.M)
    return {g: (int(n), cpu, wall) for g, n, cpu, wall in found}


@pytest.mark.parametrize("mode", ["quick", "full"])
def test_the_plan_prints_a_time_per_group_and_in_total(capsys, tmp_path, mode):
    text = plan_output(capsys, tmp_path, mode, "--np", "1", "--jobs", "1")
    table = rows(text)
    groups = {j.group for j in selected(mode)}
    assert set(table) == groups | {"total"}, text
    assert table["total"][0] == len(selected(mode)) == sum(table[g][0] for g in groups)
    assert "?" not in text.split("measured in:")[0]                   # every group was measured
    for g in groups:                                                  # on 1 core: wall = CPU
        assert table[g][1] == table[g][2]
        assert g in text.split("measured in:")[1]                     # and says where
    assert "jobs.json" in text and (tmp_path / "jobs.json").exists()


def test_every_group_of_quick_and_full_has_a_measured_time():
    for mode in ("quick", "full"):
        groups = {j.group for j in selected(mode, set(GROUPS))}
        assert groups <= set(timings.MEASURED[mode]), (mode, groups - set(timings.MEASURED[mode]))


def test_the_estimate_is_the_measurement_for_the_measured_job_list():
    """Today's jobs have the steps of the measured runs: each group is its measured CPU time;
    the wall time divides it over the cores."""
    for mode in ("quick", "full"):
        plan = Plan(mode, selected(mode, set(GROUPS)), 2)
        for t in timings.group_times(plan):
            cpu, steps, _ = timings.MEASURED[mode][t.group]
            assert t.cpu == pytest.approx(cpu, rel=1e-12), (mode, t.group)
    assert timings.clock(3720) == "1 h 02 min" and timings.clock(480) == "8 min" and timings.clock(31) == "31 s"


def test_a_finished_run_counts_with_its_own_loop_time(tmp_path):
    plan = Plan("quick", selected("quick", {"squeeze", "oscillation"}), 2)
    run = tmp_path / "runs" / "squeeze"
    run.mkdir(parents=True)
    (run / "log.lammps").write_text("Step Time\n0 0\n100 5\nLoop time of 12.5 on 2 procs for 100 steps\n"
                                    "Step Time\n100 5\n200 10\nLoop time of 7.5 on 2 procs for 100 steps\n"
                                    "Total wall time: 0:00:21\n")
    unfinished = tmp_path / "runs" / "oscillation"
    unfinished.mkdir()
    (unfinished / "log.lammps").write_text("Step Time\n0 0\n100 5\nLoop time of 3.0 on 2 procs for 100 steps\n")
    times = {t.group: t for t in timings.group_times(plan, tmp_path)}
    assert times["squeeze"].cpu == pytest.approx(2 * (12.5 + 7.5)) and times["squeeze"].measured_here == 1
    assert times["oscillation"].cpu == pytest.approx(timings.MEASURED["quick"]["oscillation"][0])
    assert times["oscillation"].measured_here == 0
    text = timings.plan_table(plan, 2, tmp_path)
    assert "(1 timed from their runs here)" in text and re.search(r"squeeze\s+1\s+40 s\s+20 s", text)
