"""The restart record of pair_style spam/vdw: version 5 (a header with magic number, version and
field counts, integers stored as integers, the kernel and the conduction form among them, then
per type pair I <= J setflag, wallflag and the fluid-wall a) is written and read back; a version
4 record (version 5 without the conduction form: the gradient form), a version 3 record (version
4 without the type pairs: all types fluid), a version 2 record (version 3 without the kernel) and
a version 1 record (13 doubles, written before the record was versioned;
data/pair_spam_vdw_v1.restart, made by data/in.pair_spam_vdw_v1) are still read, with Lucy's
kernel; a newer or unknown record is refused with a message that names the version.  Walls
through a restart: test_walls.py."""
import re
import shutil
import struct

import numpy as np

from conftest import REPO, run_lmp

DATA = REPO / "unittest" / "python" / "data"
VERSION = 5
MAGIC = struct.pack("<ii", 0x4D415053, VERSION)
PAIR_TABLE = 16    # one type pair (the legacy set-up has one type): 2 ints and a double
LEGACY_SETUP = (DATA / "in.pair_spam_vdw_v1").read_text().replace("write_restart   legacy_v1.restart\n", "")
CONTINUE = """
comm_modify     vel yes
neighbor        1.0 bin
fix             int all spam/rk4 temp 0.54
velocity        all create 0.3 4928 dist gaussian loop geom
compute         e all property/atom esph
run             30
write_dump      all custom final.dump id x y vx vy c_e modify sort id format float %.17g
"""


def final_state(path):
    return np.loadtxt(path, skiprows=9)


def error_line(proc):
    return next((line for line in proc.stdout.splitlines() if line.startswith("ERROR")), "")


def test_version_1_record_is_read(tmp_path):
    """The legacy file holds h 3, H 6, caloric local, work own: the run after read_restart
    equals one set up with those coefficients (a dropped caloric or work choice would not)."""
    (tmp_path / "fresh").mkdir()
    run_lmp(LEGACY_SETUP.replace("fix             int all spam/rk4 temp 0.54\nrun             0\n", "")
            + CONTINUE.replace("comm_modify     vel yes\nneighbor        1.0 bin\n", ""), tmp_path / "fresh")
    shutil.copy(DATA / "pair_spam_vdw_v1.restart", tmp_path)
    run_lmp("read_restart pair_spam_vdw_v1.restart\n" + CONTINUE, tmp_path)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), final_state(tmp_path / "fresh/final.dump"),
                               rtol=1e-10, atol=1e-11)
    assert MAGIC not in (DATA / "pair_spam_vdw_v1.restart").read_bytes()


def write_v5(tmp_path, setup=LEGACY_SETUP):
    run_lmp(setup + "write_restart v5.restart\n", tmp_path)
    data = (tmp_path / "v5.restart").read_bytes()
    assert data.count(MAGIC) == 1
    return data


def record_fields(data, magic=MAGIC):
    """The integer and floating-point settings fields of the record in data."""
    head = data.index(magic) + 8
    nint, ndouble = struct.unpack("<ii", data[head:head + 8])
    ints = struct.unpack(f"<{nint}i", data[head + 8:head + 8 + 4 * nint])
    doubles = struct.unpack(f"<{ndouble}d", data[head + 8 + 4 * nint:head + 8 + 4 * nint + 8 * ndouble])
    return ints, doubles


def fields_end(data, magic=MAGIC):
    """Where the settings fields of the record in data end."""
    head = data.index(magic) + 8
    nint, ndouble = struct.unpack("<ii", data[head:head + 8])
    return head + 8 + 4 * nint + 8 * ndouble


def write_v4(tmp_path):
    """A version 4 record: version 5 without its last integer, the conduction form."""
    data = write_v5(tmp_path)
    head = data.index(MAGIC)
    fields = head + 16
    return (data[:head] + struct.pack("<iiii", 0x4D415053, 4, 4, 10) + data[fields:fields + 16]
            + data[fields + 20:])


def write_v3(tmp_path):
    """A version 3 record: version 4 without its type pairs."""
    data = write_v4(tmp_path)
    magic4 = struct.pack("<ii", 0x4D415053, 4)
    end = fields_end(data, magic4)
    return (data[:end] + data[end + PAIR_TABLE:]).replace(magic4, struct.pack("<ii", 0x4D415053, 3))


def fresh_run(tmp_path, setup=LEGACY_SETUP):
    (tmp_path / "fresh").mkdir()
    run_lmp(setup.replace("fix             int all spam/rk4 temp 0.54\nrun             0\n", "")
            + CONTINUE.replace("comm_modify     vel yes\nneighbor        1.0 bin\n", ""), tmp_path / "fresh")
    return final_state(tmp_path / "fresh/final.dump")


def test_version_5_record_round_trip(tmp_path):
    data = write_v5(tmp_path)
    ints, doubles = record_fields(data)
    assert ints == (0, 1, 1, 0, 0)    # eos vdw, caloric local, work own, kernel lucy, gradient conduction
    assert doubles == (3.0, 6.0, 2.0, 0.5, 0.0, 0.0, 1.0, 1.0, 0.1, 5.0)
    end = fields_end(data)
    assert struct.unpack("<iid", data[end:end + PAIR_TABLE]) == (1, 0, 0.0)   # 1 1: fluid
    run_lmp("read_restart v5.restart\n" + CONTINUE, tmp_path)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), fresh_run(tmp_path),
                               rtol=1e-10, atol=1e-11)


def test_version_5_record_keeps_the_pairwise_conduction(tmp_path):
    pairwise = LEGACY_SETUP.replace("work own\n", "work own conduction pairwise\n")
    assert pairwise != LEGACY_SETUP
    ints, _ = record_fields(write_v5(tmp_path, pairwise))
    assert ints[4] == 1
    run_lmp("read_restart v5.restart\n" + CONTINUE, tmp_path)
    assert "kappa = 5 (conduction pairwise)" in (tmp_path / "log.lammps").read_text()
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), fresh_run(tmp_path, pairwise),
                               rtol=1e-10, atol=1e-11)


def test_version_4_record_reads_as_the_gradient_conduction(tmp_path):
    (tmp_path / "v4.restart").write_bytes(write_v4(tmp_path))
    run_lmp("read_restart v4.restart\n" + CONTINUE, tmp_path)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), fresh_run(tmp_path),
                               rtol=1e-10, atol=1e-11)


def test_version_3_record_reads_with_all_types_fluid(tmp_path):
    (tmp_path / "v3.restart").write_bytes(write_v3(tmp_path))
    run_lmp("read_restart v3.restart\n" + CONTINUE, tmp_path)
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), fresh_run(tmp_path),
                               rtol=1e-10, atol=1e-11)


def test_version_2_record_reads_as_lucy(tmp_path):
    """A version 2 record is a version 3 one without its last integer, the kernel."""
    data = write_v3(tmp_path)
    magic3 = struct.pack("<ii", 0x4D415053, 3)
    head = data.index(magic3)
    fields = head + 16
    v2 = (data[:head] + struct.pack("<iiii", 0x4D415053, 2, 3, 10) + data[fields:fields + 12]
          + data[fields + 16:])
    (tmp_path / "v2.restart").write_bytes(v2)
    run_lmp("read_restart v2.restart\n" + CONTINUE, tmp_path)
    assert "Pair spam/vdw: kernel lucy, h = 3, H = 6" in (tmp_path / "log.lammps").read_text()
    np.testing.assert_allclose(final_state(tmp_path / "final.dump"), fresh_run(tmp_path),
                               rtol=1e-10, atol=1e-11)


def test_newer_version_is_refused(tmp_path):
    data = write_v5(tmp_path)
    (tmp_path / "v6.restart").write_bytes(data.replace(MAGIC, struct.pack("<ii", 0x4D415053, 6)))
    proc = run_lmp("read_restart v6.restart\nrun 0\n", tmp_path, check=False)
    assert re.search(r"ERROR: Pair style spam/vdw cannot read this restart file: its pair record is "
                     r"of version 6, newer than this code's 5", error_line(proc)), proc.stdout[-2000:]


def test_unknown_record_is_refused(tmp_path):
    data = write_v5(tmp_path)
    head = data.index(MAGIC)
    wrong_count = data[:head + 8] + struct.pack("<ii", 4, 10) + data[head + 16:]
    wrong_kernel = data[:head + 16 + 12] + struct.pack("<i", 7) + data[head + 16 + 16:]
    wrong_conduction = data[:head + 16 + 16] + struct.pack("<i", 2) + data[head + 16 + 20:]
    for name, bad in (("count", wrong_count), ("kernel", wrong_kernel), ("conduction", wrong_conduction)):
        (tmp_path / f"{name}.restart").write_bytes(bad)
        proc = run_lmp(f"read_restart {name}.restart\nrun 0\n", tmp_path, check=False)
        assert "its pair record is of an unknown format" in error_line(proc), proc.stdout[-2000:]
