"""The outputs of SPAM's computes and fix by name, and what a run's own log says about them.

LAMMPS names a global value by its position, c_ID[n] or f_ID[n], and the order is the style's:
the tables below are that order, as the styles publish it (the "Output info" of
doc/<style>.rst and the enums of the C++ sources, which unittest/python/test_outputs.py
compares with these tables).  An analysis never writes c_rad[3]: it asks a run's Outputs for
("spam/radial", "R") and gets the column name of that run, from the compute IDs its log
declares, e.g.

    out = outputs.of_run("runs/drops_T0.6/log.lammps")
    a = read_ave_time_scalar("runs/drops_T0.6/drops.laplace")
    R = outputs.value(a, out.vector("spam/radial", "R"), "drops.laplace")

A thermo table is read with out.thermo(style, name) instead: the examples rename the entries
they print with `thermo_modify colname` to the names of COLUMN (c_rad[3] is R_e, f_int[5] is
T_spam), and a log written before they did, or by an input that does not, heads them c_rad[3];
value() takes whichever of the two the table holds:

    blk = lammpsio.read_log("runs/rotation/log.lammps")[-1]
    L = outputs.value(blk, out.thermo("spam/shape", "Lz"), "log.lammps")   # L_z_shape or c_shape[6]

fix ave/time files always head the values c_ID[n] (LAMMPS has no colname for them).

A run whose log does not declare the style (or declares it twice), or a file without the
column, is refused with a MissingOutput that names what was looked for and what is there.
"""
from . import lammpsio

# global vectors, entry 1 first; for spam/shape and spam/rk4 the 3d entries follow the 2d ones
VECTOR = {
    "spam/radial": ("rho_l", "rho_g", "R", "p_l", "p_g", "gamma"),
    "spam/shape": ("x_centre", "y_centre", "x_extent", "y_extent", "aspect", "Lz", "I", "omega", "count",
                   "z_centre", "z_extent", "Lx", "Ly"),
    "spam/rk4": ("kinetic", "internal", "total", "Lz", "T", "Lx", "Ly", "friction_iterations",
                 "wall_impulse_x", "wall_impulse_y", "wall_impulse_z", "wall_work"),
}
VECTOR_2D = {"spam/shape": 9}     # its length in 2d (spam/rk4's L_x and L_y are 0 in 2d)
# the thermo column names of these entries: every example renames the entries it prints with
# `thermo_modify colname c_rad[3] R_e ...` to these (unittest/python/test_outputs.py checks the
# inputs against this table), so that a log's header says what each column is; they are unique
# across the three styles, so one thermo line can hold them all
COLUMN = {
    "spam/radial": ("rho_l", "rho_g", "R_e", "p_l", "p_g", "gamma_Laplace"),
    "spam/shape": ("x_centre", "y_centre", "x_extent", "y_extent", "aspect", "L_z_shape", "I_shape",
                   "omega_shape", "n_counted", "z_centre", "z_extent", "L_x_shape", "L_y_shape"),
    "spam/rk4": ("E_kin", "E_int", "E_tot", "L_z", "T_spam", "L_x", "L_y", "friction_iter",
                 "J_wall_x", "J_wall_y", "J_wall_z", "W_wall"),
}
# the IDs the examples give the styles (c_rad, c_shape, f_int)
EXAMPLE_ID = {"spam/radial": "rad", "spam/shape": "shape", "spam/rk4": "int"}
# global arrays: the columns of a row
ARRAY = {"spam/radial": ("r", "rho", "T", "p")}
# per-atom arrays: compute spam/atom's fields (its keywords select and order them) with their
# widths in dimension d; LAMMPS's compute stress/atom
PERATOM_FIELDS = {"spam/atom": (("rho", 1), ("temp", 1), ("press", 1), ("u", 1), ("gradv", "d*d"),
                                ("gradT", "d"))}
PERATOM = {"stress/atom": ("xx", "yy", "zz", "xy", "xz", "yz")}
PREFIX = {"compute": "c", "fix": "f"}
FIXES = ("spam/rk4",)         # the styles above that are fixes (the others are computes)


class MissingOutput(KeyError):
    """An output an analysis reads is not where the run should have written it."""

    def __str__(self):
        return str(self.args[0])


def _index(names, name, what):
    if name not in names:
        raise MissingOutput(f"{what} has no output {name!r}; its outputs: {', '.join(names)}")
    return names.index(name) + 1


class Outputs:
    """The named outputs of one run, from its RunSetup (lammpsio.read_setup)."""

    def __init__(self, setup):
        self.setup = setup

    def _id(self, style):
        kind = _kind(style)
        table = self.setup.fixes if kind == "fix" else self.setup.computes
        ids = [i for i, s in table.items() if s == style]
        if len(ids) != 1:
            raise MissingOutput(f"the run declares {len(ids)} {kind}s of style {style} "
                                f"({', '.join(ids) or 'none'}), not one; its {kind}s: "
                                + ", ".join(f"{i} {s}" for i, s in table.items()))
        return PREFIX[kind] + "_" + ids[0]

    def vector(self, style, name):
        """The column name of the global vector entry name of style, e.g. c_rad[3]."""
        names = VECTOR[style]
        if self.setup.dimension == 2 and style in VECTOR_2D:
            names = names[:VECTOR_2D[style]]
        return f"{self._id(style)}[{_index(names, name, f'{style} in {self.setup.dimension}d')}]"

    def thermo(self, style, name):
        """The thermo columns of the global vector entry name of style: (its COLUMN name, the
        positional name), e.g. ("R_e", "c_rad[3]"), for value(), which reads the one there is."""
        positional = self.vector(style, name)
        return COLUMN[style][VECTOR[style].index(name)], positional

    def array(self, style, name):
        """The column name of column name of style's global array (as fix ave/time mode vector
        heads it), e.g. c_rad[2]."""
        return f"{self._id(style)}[{_index(ARRAY[style], name, f'the array of {style}')}]"

    def peratom(self, style, name):
        """The dump column of the per-atom quantity name of style, e.g. c_spam[1]."""
        cid = self._id(style)
        if style in PERATOM:
            return f"{cid}[{_index(PERATOM[style], name, style)}]"
        d = self.setup.dimension
        fields = dict(PERATOM_FIELDS[style])
        chosen = [w for w in self.setup.compute_args[cid[2:]] if w in fields] or list(fields)
        if name not in chosen:
            raise MissingOutput(f"compute {cid[2:]} ({style}) has no field {name!r}; its fields: "
                                + ", ".join(chosen))
        width = lambda f: {1: 1, "d": d, "d*d": d * d}[fields[f]]      # noqa: E731
        if len(chosen) == 1 and width(name) == 1:
            return cid
        return f"{cid}[{1 + sum(width(f) for f in chosen[:chosen.index(name)])}]"


    def vector_values(self, table, style, where, names=None):
        """{name: table[column]} for the entries names (default: all) of style's vector."""
        names = names or VECTOR[style][:VECTOR_2D.get(style, 99) if self.setup.dimension == 2 else None]
        return {n: value(table, self.vector(style, n), where) for n in names}

    def array_values(self, blocks, style, where, block=-1):
        """{name: column} of style's global array in one block (default: the last) of a vector-mode
        fix ave/time file (AveTimeBlocks)."""
        rows = blocks[block][1]
        return {n: rows[:, column(blocks, self.array(style, n), where)] for n in ARRAY[style]}


def of_run(log):
    """The Outputs of the run whose log (path or text) this is."""
    return Outputs(lammpsio.read_setup(log))


def value(table, column, where):
    """table[column] (a dict of a thermo block, a dump snapshot or a fix ave/time file), or a
    MissingOutput naming where and the columns that are there.  column may be a tuple of names
    of the same value (Outputs.thermo: the colname and the positional name): the first that the
    table holds is read."""
    names = (column,) if isinstance(column, str) else tuple(column)
    for name in names:
        try:
            return table[name]
        except KeyError:
            continue
    have = getattr(table, "columns", None) or list(table)
    raise MissingOutput(f"{where} has no column {' or '.join(names)}; its columns: "
                        f"{', '.join(map(str, have))}") from None


def example_column(name):
    """The thermo columns of an example's output named name, a COLUMN name such as "R_e" or
    "T_spam": (name, its positional name with the examples' IDs, c_rad[3]); any other name
    (Step, c_rhocore, v_tau_now) as (name,).  For reading the examples' reference logs, old
    (c_ID[n]) and new (named) alike."""
    for style, names in COLUMN.items():
        if name in names:
            return name, f"{PREFIX[_kind(style)]}_{EXAMPLE_ID[style]}[{names.index(name) + 1}]"
    return (name,)


def _kind(style):
    return "fix" if style in FIXES else "compute"


def index_of(columns, column, where):
    """The index of column in the list columns (the header of where), or a MissingOutput."""
    if column not in columns:
        raise MissingOutput(f"{where} has no column {column}; its columns: {', '.join(map(str, columns))}")
    return list(columns).index(column)


def column(blocks, column, where):
    """The index of column in a vector-mode fix ave/time file's rows (AveTimeBlocks)."""
    return index_of(blocks.columns, column, where)
