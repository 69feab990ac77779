"""spam_analysis.lammpsio: the readers of LAMMPS logs, dumps and fix ave/time files (no LAMMPS)."""
import gzip

import numpy as np

from spam_analysis import lammpsio

NEEDS_LAMMPS = False    # pure Python: runs without build/lmp (conftest.py)


LOG = """LAMMPS (4 Feb 2025)
OMP_NUM_THREADS environment is not set. Defaulting to 1 thread. (src/src/comm.cpp:99)
  using 1 OpenMP thread(s) per MPI task
units           lj
dimension       2
atom_style      sph
Created orthogonal box = (0 0 -0.5) to (50 50 0.5)
  1 by 1 by 1 MPI processor grid
Created 2500 atoms
pair_style      spam/vdw h 5.0 H 10.0
thermo_style    custom step time f_int[1] f_int[5]
thermo          100
run             200
Neighbor list info ...
  update: every = 1 steps, delay = 0 steps, check = yes
  master list distance cutoff = 11
Per MPI rank memory allocation (min/avg/max) = 6.805 | 6.805 | 6.805 Mbytes
   Step          Time         f_int[1]       f_int[5]
         0               0              0           0.54
       100               5      16.770878     0.62952636
WARNING: Communication cutoff adjusted to 11 (src/src/comm.cpp:739)
       200              10      27.323412     0.55698095
Loop time of 12.5 on 1 procs for 200 steps with 2500 atoms

Performance: 81153.380 tau/day, 18.786 timesteps/s, 46.964 katom-step/s
Total # of neighbors = 1207208
Neighbor list builds = 34
run             100 post no
Per MPI rank memory allocation (min/avg/max) = 6.805 | 6.805 | 6.805 Mbytes
   Step          Time         f_int[1]       f_int[5]
       200              10      27.323412     0.55698095
       300              15      -nan          1.2e+00
Loop time of 6.25 on 1 procs for 100 steps with 2500 atoms

run 100
   Step          Time         f_int[1]       f_int[5]
       300              15      29.501027     0.62257763
       400              20      23.25
"""


def test_read_log_blocks_warnings_and_truncation(tmp_path):
    blocks = lammpsio.read_log(LOG)
    assert len(blocks) == 3
    b0, b1, b2 = blocks
    assert b0.columns == ["Step", "Time", "f_int[1]", "f_int[5]"]
    np.testing.assert_array_equal(b0["Step"], [0, 100, 200])
    np.testing.assert_allclose(b0["f_int[5]"], [0.54, 0.62952636, 0.55698095])
    assert b0.warnings == ["WARNING: Communication cutoff adjusted to 11 (src/src/comm.cpp:739)"]
    assert b0.loop_time == 12.5 and b1.loop_time == 6.25 and b2.loop_time is None
    assert np.isnan(b1["f_int[1]"][1]) and b1["f_int[5]"][1] == 1.2
    assert len(b2["Step"]) == 1  # a half-written last row is dropped
    assert b0.data.shape == (3, 4)
    path = tmp_path / "log.lammps.gz"
    with gzip.open(path, "wt") as fh:
        fh.write(LOG)
    np.testing.assert_array_equal(lammpsio.read_log(path)[1].data, b1.data)


def test_read_log_matches_the_repository_reference_log():
    from conftest import REPO, thermo_table
    log = sorted((REPO / "examples" / "drop").glob("log.*.drop.g++.1"))[0]
    cols, data = thermo_table(log.read_text())[-1]
    block = lammpsio.read_log(log)[-1]
    assert block.columns == cols
    np.testing.assert_array_equal(block.data, data)


DUMP = """ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS pp pp pp
0.0000000000000000e+00 5.0000000000000000e+01
0.0000000000000000e+00 5.0000000000000000e+01
-5.0000000000000000e-01 5.0000000000000000e-01
ITEM: ATOMS id type x y c_spam[1] c_spam[2]
3 1 30.5 20.0 1.61 0.91
1 1 10.5 20.0 1.65 0.90
2 1 20.5 21.0 0.12 0.93
ITEM: TIMESTEP
200
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS xy xz yz ss ss pp
-1.0 51.0 0.5
0.0 50.0 0.0
-0.5 0.5 0.0
ITEM: ATOMS id type x y c_spam[1] c_spam[2]
2 1 20.7 21.1 0.13 0.94
1 1 10.6 20.1 1.66 0.91
"""


def test_read_dump_sorts_by_id(tmp_path):
    (tmp_path / "dump.drop").write_text(DUMP)
    snaps = lammpsio.read_dump(tmp_path / "dump.drop")
    assert [s.timestep for s in snaps] == [100, 200]
    s0, s1 = snaps
    assert s0.natoms == 3 and s1.natoms == 2
    np.testing.assert_array_equal(s0["id"], [1, 2, 3])
    assert s0["id"].dtype.kind == "i"
    np.testing.assert_allclose(s0["x"], [10.5, 20.5, 30.5])
    np.testing.assert_allclose(s0["c_spam[1]"], [1.65, 0.12, 1.61])  # rows move with their id
    np.testing.assert_allclose(s0.box, [[0, 50], [0, 50], [-0.5, 0.5]])
    assert s0.boundary == "pp pp pp" and s1.boundary == "ss ss pp"
    assert s1.box.shape == (3, 3) and s1.box[0, 2] == 0.5
    np.testing.assert_allclose(s1["c_spam[2]"], [0.91, 0.94])
    assert "y" in s1 and "vx" not in s1


AVE_VECTOR = """# Time-averaged data for fix prof
# TimeStep Number-of-rows
# Row c_rad[1] c_rad[2]
1000 3
1 0.5 1.69
2 1.5 1.68
3 2.5 0.02
2000 3
1 0.5 1.70
2 1.5 1.67
3 2.5 0.03
3000 3
1 0.5 1.71
"""

AVE_CHUNK = """# Chunk-averaged data for fix ring and group all
# Timestep Number-of-chunks Total-count
# Chunk Coord1 Ncount density/mass
500 2 2500
  1 0.5 10 1.69
  2 1.5 30 1.68
"""

AVE_SCALAR = """# Time-averaged data for fix ext
# TimeStep v_xext v_yext
0 40.1 55.2
100 41.0 54.0
200 42.5 52.1
"""


def test_read_ave_time():
    blocks = lammpsio.read_ave_time(AVE_VECTOR)
    assert blocks.columns == ["Row", "c_rad[1]", "c_rad[2]"]
    assert [s for s, _ in blocks] == [1000, 2000]  # the unfinished third block is dropped
    np.testing.assert_allclose(blocks[1][1], [[1, 0.5, 1.70], [2, 1.5, 1.67], [3, 2.5, 0.03]])
    chunk = lammpsio.read_ave_time(AVE_CHUNK)
    assert chunk.columns[-1] == "density/mass" and chunk[0][0] == 500
    np.testing.assert_allclose(chunk[0][1][:, 3], [1.69, 1.68])
    scalar = lammpsio.read_ave_time_scalar(AVE_SCALAR)
    np.testing.assert_array_equal(scalar["TimeStep"], [0, 100, 200])
    np.testing.assert_allclose(scalar["v_yext"], [55.2, 54.0, 52.1])
