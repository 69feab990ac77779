"""compute spam/shape: centre, extents, aspect ratio, angular momentum about the centre.

Exact values on a 20 x 10 rectangle of the unit lattice: at rest, rotating rigidly with a drift,
moved across the periodic boundaries, with a few vapour particles (rhomin), with runaway image
flags; no NaN where a value is undefined; then input errors.  (1 and 4 ranks: test_radial.py::test_independent_of_rank_count.)
"""
import re

import numpy as np
import pytest

from conftest import commands, gather, new_lammps, run_lmp, system

RECT = system().replace("region          square block 10 29.9 10 29.9", "region          square block 10 29.9 10 19.9")
START = "fix int all spam/rk4 temp 0.54\n"
OMEGA, VX, VY = 0.0137, 0.21, -0.08


def shape(lmp, cid="shape"):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return np.array(lmp.numpy.extract_compute(cid, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))


def rectangle(extra="", options=""):
    lmp = new_lammps()
    commands(lmp, RECT + START + extra + f"\ncompute shape all spam/shape {options}\nrun 0")
    return lmp


def inertia():
    x, y = np.meshgrid(np.arange(10.0, 30.0), np.arange(10.0, 20.0))
    return ((x - 19.5) ** 2 + (y - 14.5) ** 2).sum()


def test_rectangle_at_rest():
    lmp = rectangle()
    xc, yc, ex, ey, aspect, lz, moment, omega, count = shape(lmp)
    lmp.close()
    assert (xc, yc) == (pytest.approx(19.5, abs=1e-12), pytest.approx(14.5, abs=1e-12))
    assert (ex, ey) == (pytest.approx(19.0, abs=1e-12), pytest.approx(9.0, abs=1e-12))
    assert aspect == pytest.approx(19.0 / 9.0, rel=1e-13)
    assert moment == pytest.approx(inertia(), rel=1e-13)
    assert lz == 0.0 and omega == 0.0 and count == 200


ROTATE = f"""
variable        vx atom -{OMEGA}*(y-14.5)+{VX}
variable        vy atom {OMEGA}*(x-19.5)+{VY}
velocity        all set v_vx v_vy NULL units box
"""


@pytest.mark.parametrize("move", [(0.0, 0.0), (25.0, 27.0), (-13.0, 31.5)])
def test_rigid_rotation_across_boundaries(move):
    """v = omega z x (r - c) + V: L_z / I = omega exactly, whatever the drift and the position."""
    lmp = rectangle(ROTATE + f"displace_atoms all move {move[0]} {move[1]} 0 units box")
    xc, yc, ex, ey, aspect, lz, moment, omega, count = shape(lmp)
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    lz_fix = lmp.extract_fix("int", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 3)    # from unwrapped x
    lmp.close()
    assert lz == pytest.approx(lz_fix, rel=1e-12)
    # the centre is continuous (unwrapped), not remapped into the box
    assert xc == pytest.approx(19.5 + move[0], abs=1e-11) and yc == pytest.approx(14.5 + move[1], abs=1e-11)
    assert (ex, ey) == (pytest.approx(19.0, abs=1e-11), pytest.approx(9.0, abs=1e-11))
    assert moment == pytest.approx(inertia(), rel=1e-12)
    assert omega == pytest.approx(OMEGA, rel=1e-12)
    assert lz == pytest.approx(OMEGA * inertia(), rel=1e-12)


VAPOUR = "create_atoms 1 single 35.2 36.1 0 units box\ncreate_atoms 1 single 3.3 31.7 0 units box\n"


def test_rhomin_ignores_vapour():
    lmp = rectangle(VAPOUR, "rhomin 0.5")
    commands(lmp, "compute all all spam/shape\nrun 0")
    dense, every = shape(lmp), shape(lmp, "all")
    rho = gather(lmp, "rho", 1)[:, 0]
    lmp.close()
    assert np.sort(rho)[:2].max() < 0.2 < 0.5 < rho[:200].min()    # two isolated atoms
    assert dense[8] == 200 and every[8] == 202
    assert (dense[2], dense[3]) == (pytest.approx(19.0, abs=1e-12), pytest.approx(9.0, abs=1e-12))
    assert every[2] > 25.0 and every[3] > 20.0
    np.testing.assert_array_equal(dense[[0, 1, 5, 6, 7]], every[[0, 1, 5, 6, 7]])    # all atoms


def test_centre_ignores_runaway_image_flags():
    """Atoms that left and re-entered the box many times shift the unwrapped centre of mass;
    the minimum-image centre stays on the drop."""
    lmp = rectangle("set atom 1*5 image 3 -2 0\nset atom 150 image -7 1 0")
    xc, yc, ex, ey = shape(lmp)[:4]
    lmp.close()
    assert xc == pytest.approx(19.5, abs=1e-11) and yc == pytest.approx(14.5, abs=1e-11)
    assert (ex, ey) == (pytest.approx(19.0, abs=1e-11), pytest.approx(9.0, abs=1e-11))


ATOMIC = """
units           lj
dimension       2
atom_style      atomic
boundary        p p p
lattice         sq 1.0
region          box block 0 40 0 40 -0.5 0.5 units box
create_box      1 box
region          square block 10 29.9 10 19.9 -0.5 0.5 units box
create_atoms    1 region square
mass            * 2.0
pair_style      zero 3.0
pair_coeff      * *
"""


def test_any_atom_style_without_rhomin():
    lmp = new_lammps()
    commands(lmp, ATOMIC + "compute shape all spam/shape\nrun 0")
    values = shape(lmp)
    lmp.close()
    np.testing.assert_allclose(values[[0, 1, 2, 3, 6, 8]], [19.5, 14.5, 19.0, 9.0, 2 * inertia(), 200],
                               rtol=1e-13)


# a 10 x 10 layer of the unit lattice at z = 5 in 3d, without a fluid
FLAT3D = """
units           lj
dimension       3
atom_style      atomic
atom_modify     map array
lattice         sc 1.0
region          box block 0 20 0 20 0 20 units box
create_box      1 box
region          layer block 5 14.9 5 14.9 4.9 5.1 units box
create_atoms    1 region layer
mass            * 1.0
pair_style      zero 3.0
pair_coeff      * *
compute         shape all spam/shape
group           one id 1
compute         single one spam/shape
"""


@pytest.mark.parametrize("offset", [0.0, 1e-14])
def test_no_value_is_nan_for_a_flat_layer_or_one_atom(offset):
    """A layer of atoms has a z extent of 0 (or of round-off, once an atom moves by 1e-14): its
    aspect ratio is undefined, 0, not NaN or 1e15; one atom has I = 0, so L_z / I is 0 too."""
    lmp = new_lammps()
    commands(lmp, FLAT3D + f"displace_atoms one move 0 0 {offset} units box\nrun 0")
    layer, single = shape(lmp), shape(lmp, "single")
    lmp.close()
    assert np.isfinite(layer).all() and np.isfinite(single).all()
    np.testing.assert_allclose(layer[[2, 3, 10]], [9.0, 9.0, offset], atol=1e-12)
    assert layer[4] == 0.0 and layer[8] == 100
    assert single[2] == single[3] == single[10] == 0.0
    assert single[4] == single[6] == single[7] == 0.0 and single[8] == 1


def test_no_value_is_nan_without_a_counted_atom():
    lmp = rectangle(options="rhomin 100")
    values = shape(lmp)
    lmp.close()
    assert np.isfinite(values).all()
    np.testing.assert_array_equal(values[[2, 3, 4, 8]], 0.0)
    assert values[6] == pytest.approx(inertia(), rel=1e-13)


THERMO = "thermo_style custom step c_shape[1]\nrun 0\n"
ERRORS = {
    "unknown keyword": (RECT + "compute shape all spam/shape rho 0.5\n", r"Unknown compute spam/shape keyword: rho"),
    "rhomin value missing": (RECT + "compute shape all spam/shape rhomin\n",
                             r"Illegal compute spam/shape rhomin command: missing argument"),
    "rhomin < 0": (RECT + "compute shape all spam/shape rhomin -0.1\n", r"rhomin must be >= 0, got -0.1"),
    "rhomin not a number": (RECT + "compute shape all spam/shape rhomin x\n", r"Expected floating point.*'x'"),
    "rhomin without rho": (ATOMIC + "compute shape all spam/shape rhomin 0.5\n" + THERMO,
                           r"Compute spam/shape rhomin requires the atom attribute rho \(atom_style sph\)"),
    "empty group": (RECT + START + "group none empty\ncompute shape none spam/shape\n" + THERMO,
                    r"Compute spam/shape group none has no atoms"),
}


@pytest.mark.parametrize("name", ERRORS)
def test_bad_input_gives_clear_error(tmp_path, name):
    script, message = ERRORS[name]
    proc = run_lmp(script, tmp_path, check=False)
    assert proc.returncode != 0
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    assert errors, proc.stdout[-2000:]
    assert re.search(message, errors[0]), errors[0]
