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

A run whose log does not declare the style (or declares it twice), or a file without the
column, is refused with a MissingOutput that names what was looked for and what is there.
"""
from . import lammpsio

# global vectors, entry 1 first; for spam/shape and spam/rk4 the 3d entries follow the 2d ones
VECTOR = {
    "spam/radial": ("rho_l", "rho_g", "R", "p_l", "p_g", "gamma"),
    "spam/shape": ("x_centre", "y_centre", "x_extent", "y_extent", "aspect", "Lz", "I", "omega", "count",
                   "z_centre", "z_extent", "Lx", "Ly"),
    "spam/rk4": ("kinetic", "internal", "total", "Lz", "T", "Lx", "Ly", "friction_iterations"),
}
VECTOR_2D = {"spam/shape": 9}     # its length in 2d (spam/rk4's L_x and L_y are 0 in 2d)
# global arrays: the columns of a row
ARRAY = {"spam/radial": ("r", "rho", "T", "p")}
# per-atom arrays: compute spam/atom's fields (its keywords select and order them) with their
# widths in dimension d; LAMMPS's compute stress/atom
PERATOM_FIELDS = {"spam/atom": (("rho", 1), ("temp", 1), ("press", 1), ("u", 1), ("gradv", "d*d"),
                                ("gradT", "d"))}
PERATOM = {"stress/atom": ("xx", "yy", "zz", "xy", "xz", "yz")}
PREFIX = {"compute": "c", "fix": "f"}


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
        kind = "fix" if style in ("spam/rk4",) else "compute"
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
    MissingOutput naming where and the columns that are there."""
    try:
        return table[column]
    except KeyError:
        have = getattr(table, "columns", None) or list(table)
        raise MissingOutput(f"{where} has no column {column}; its columns: {', '.join(map(str, have))}") \
            from None


def index_of(columns, column, where):
    """The index of column in the list columns (the header of where), or a MissingOutput."""
    if column not in columns:
        raise MissingOutput(f"{where} has no column {column}; its columns: {', '.join(map(str, columns))}")
    return list(columns).index(column)


def column(blocks, column, where):
    """The index of column in a vector-mode fix ave/time file's rows (AveTimeBlocks)."""
    return index_of(blocks.columns, column, where)
