"""Helpers shared by the test modules (a test module never imports another: test_layers.py):
independent re-implementations of the kernels, the standard small runs, what runs compared across
rank counts and builds share, and the examples' reference logs.  LAMMPS itself: conftest.py."""
import math

import numpy as np

from spam_analysis import outputs
from conftest import REPO, VDW, commands, new_lammps, system, system3d, thermo_table


# ---- Lucy's 2d kernel, independent of the C++ code (from test_gradients.py)

def lucy_dw_over_r(r, h):
    q = r / h
    return np.where(q < 1.0, -60.0 / (np.pi * h**4) * (1.0 - q) ** 2, 0.0)


def lucy_w(r, h):
    q = r / h
    return np.where(q < 1.0, 5.0 / (np.pi * h * h) * (1.0 + 3.0 * q) * (1.0 - q) ** 3, 0.0)


def square_lattice(h):
    """The unit square lattice around an atom at the origin, out to h + 1: x, y, r and the
    atom's density with Lucy's kernel (m = 1)."""
    n = int(h) + 1
    g = np.arange(-n, n + 1, dtype=float)
    x, y = (a.ravel() for a in np.meshgrid(g, g))
    r = np.hypot(x, y)
    return x, y, r, lucy_w(r, h).sum()


# ---- runs sampled at equal intervals

def sampled_run(lmp, dt, t_end, nout, sample):
    """Runs lmp for t_end in nout equal parts (after a run 0) and returns the rows sample(lmp,
    n, type) after each part, n the local atom count and type their types, as an array; closes
    lmp."""
    steps = int(round(t_end / dt))
    out = []
    for k in range(nout + 1):
        lmp.command("run 0" if k == 0 else f"run {steps // nout} pre no post no")
        n = lmp.extract_global("nlocal")
        out.append(sample(lmp, n, lmp.numpy.extract_atom("type")[:n]))
    lmp.close()
    return np.array(out)


# ---- 3d: Lucy's kernel, the 512-particle cube (from test_3d.py)

def lucy3_w(r, h):
    q = r / h
    return np.where(q < 1.0, 105.0 / (16.0 * np.pi * h**3) * (1.0 + 3.0 * q) * (1.0 - q) ** 3, 0.0)


def run_cube(dt, coeff=VDW, boundary="p p p", spin=(0.0, 0.0, 0.0), kick=0.0, t_end=10.0, nout=50,
             kernel=None):
    """The 512-particle cube at T = 0.54 (+ random velocities, a rigid rotation with angular
    velocity spin and a drift); returns the fix vector [ke, u, e, Lz, T, Lx, Ly] and the total
    momentum at nout+1 times."""
    lmp = new_lammps()
    commands(lmp, system3d(boundary=boundary, dt=dt, coeff=coeff, kernel=kernel))
    commands(lmp, "fix int all spam/rk4 temp 0.54")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n]
    v = lmp.numpy.extract_atom("v")
    rng = np.random.default_rng(11)
    v[:n] = np.cross(np.asarray(spin), x - x.mean(axis=0)) + kick * rng.standard_normal((n, 3))
    v[:n, 0] += 0.05                      # net drift, so momentum conservation is not trivial
    return sampled_run(lmp, dt, t_end, nout, lambda lmp, n, _: [
        lmp.extract_fix("int", 0, 1, i) for i in range(7)] + list(lmp.numpy.extract_atom("v")[:n].sum(axis=0)))


SPIN = (0.004, -0.006, 0.01)    # an oblique axis: all three components of L are large


# ---- 2d: the 400-particle square (from test_conservation.py)

T_END = 20.0


def run_drop(dt, coeff=VDW, boundary="p p p", spin=0.0, kick=0.0, t_end=T_END, nout=100,
             kernel=None):
    """Square of 400 particles at T = 0.54 (+ random velocities / rigid rotation); returns
    the fix spam/rk4 vector [ke, u, e, Lz, T] and the total momentum at nout+1 times."""
    lmp = new_lammps()
    commands(lmp, system(boundary=boundary, dt=dt, coeff=coeff, kernel=kernel))
    commands(lmp, "fix int all spam/rk4 temp 0.54")
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")
    v = lmp.numpy.extract_atom("v")
    rng = np.random.default_rng(7)
    centre = x[:n, :2].mean(axis=0)
    v[:n, 0] = -spin * (x[:n, 1] - centre[1]) + kick * rng.standard_normal(n)
    v[:n, 1] = spin * (x[:n, 0] - centre[0]) + kick * rng.standard_normal(n)
    v[:n, 0] += 0.05                      # net drift, so momentum conservation is not trivial
    return sampled_run(lmp, dt, t_end, nout, lambda lmp, n, _: [
        lmp.extract_fix("int", 0, 1, i) for i in range(5)] + list(lmp.numpy.extract_atom("v")[:n, :2].sum(axis=0)))


# ---- runs compared across ranks and builds (2d) (from test_parallel.py)

DYNAMICS = """
fix             int all spam/rk4 temp 0.54
velocity        all create 0.3 4928 dist gaussian loop geom
compute         e all property/atom esph
"""


DUMP = "write_dump all custom {name} id x y vx vy c_e modify sort id format float %.17g\n"


TOL = dict(rtol=1e-10, atol=1e-11)


def final_state(path):
    return np.loadtxt(path, skiprows=9)


# ---- the kernels of pair_style spam/vdw, independent of the C++ code (from test_kernels.py)

# w = C_d/h^d W(q), (dw/dr)/r = C_d/h^(d+2) W'(q)/q, from Wendland's functions (Dehnen & Aly
# 2012, Table 1): W, W'(q)/q and C_2, C_3
SHAPES = {
    "wendland/c2": (lambda q: (1 - q) ** 4 * (1 + 4 * q), lambda q: -20 * (1 - q) ** 3,
                    {2: 7 / np.pi, 3: 21 / (2 * np.pi)}),
    "wendland/c4": (lambda q: (1 - q) ** 6 * (1 + 6 * q + 35 * q * q / 3),
                    lambda q: -56 / 3 * (1 + 5 * q) * (1 - q) ** 5,
                    {2: 9 / np.pi, 3: 495 / (32 * np.pi)}),
}


def kernel_w(kernel, r, h, dim):
    shape, _, norm = SHAPES[kernel]
    q = np.minimum(r / h, 1.0)
    return np.where(r < h, norm[dim] / h**dim * shape(q), 0.0)


# ---- compute spam/radial from Python (from test_radial.py)

def extract(lmp, cid):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR
    vec = np.array(lmp.numpy.extract_compute(cid, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))
    arr = np.array(lmp.numpy.extract_compute(cid, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY))
    return vec, arr


# ---- two particles apart by less than H (from test_cohesion.py)

TWO = """
units lj
dimension 2
atom_style sph
atom_modify map array
boundary f f p
comm_modify vel yes
region box block 0 20 0 20 -0.5 0.5 units box
create_box 1 box
create_atoms 1 single {xleft} 10.0 0.0 units box
create_atoms 1 single {xright} 10.0 0.0 units box
mass * 1.0
pair_style spam/vdw h 3.0 H 6.0 kernel {kernel}
pair_coeff * * {coeff}
fix int all spam/rk4 temp 0.5
compute spam all spam/atom
timestep 0.05
"""


def two(coeff, kernel="lucy", half=2.5):
    """TWO with the particles 2 half apart about x = 10"""
    return TWO.format(coeff=coeff, kernel=kernel, xleft=10.0 - half, xright=10.0 + half)


# ---- the examples' reference logs (from test_paper_examples.py)

EXAMPLES = REPO / "examples"


# the first stage shortened to 400 steps, the rest to a few steps
SHORT = {
    "drops": dict(nprep=400, nrun=100, nave=100),
    "oscillation": dict(nprep=400, nrelax=100, nave=100, nosc=10),
    "squeeze": dict(nprep=400, nrelax=0, ratio0=1.2, nhold=0, nfree=0),
    "rotation": dict(nprep=400, nsettle=0, nspin=10, ndecay=10),
    "drop3d": dict(nprep=200, nrun=100, nave=100, image="no"),
    "oscillation3d": dict(nprep=200, nrelax=100, nave=100, nosc=10),
    "rotation3d": dict(nprep=400, nsettle=0, nspin=10, ndecay=10),
    "wall": dict(nprep=200, nrun=10),
    "wetting": dict(nprep=400, nspread=0, nrun=0),
    "wetting3d": dict(nprep=200, nspread=0, nrun=0, image="no"),
    "sheared_drop": dict(nprep=400, nsettle=0, nshear=0, image="no"),
}


def example_reference(name, nprocs):
    logs = sorted((EXAMPLES / name).glob(f"log.*.{name}.g++.{nprocs}"))
    assert len(logs) == 1, logs
    return thermo_table(logs[0].read_text())


def column_index(cols, name):
    """The index of the thermo column name in cols: an example's output by its colname
    (spam_analysis.outputs.COLUMN, e.g. "R_e"), found under its positional name (c_rad[3]) in
    a log written before the examples named them; any other column by its header."""
    for n in outputs.example_column(name):
        if n in cols:
            return cols.index(n)
    raise KeyError(f"no column {name} in {cols}")


def column(block, name):
    cols, data = block
    return data[:, column_index(cols, name)]


# ---- sessile drops (test_wetting.py, test_reproduce_wetting.py)

def cap(theta, R, spacing, dim):
    """Lattice sites (spacing apart, offset by half a spacing from the wall) inside the cap of
    radius R and contact angle theta (degrees) on the wall at 0."""
    yc = -R * math.cos(math.radians(theta))
    g = np.arange(-R - spacing, R + spacing, spacing) + 0.5 * spacing
    up = np.arange(0.5 * spacing, R + yc + spacing, spacing)
    grids = np.meshgrid(*([g] * (dim - 1) + [up]), indexing="ij")
    sites = np.column_stack([a.ravel() for a in grids])
    centre = np.zeros(dim)
    centre[-1] = yc
    return sites[np.linalg.norm(sites - centre, axis=1) < R]
