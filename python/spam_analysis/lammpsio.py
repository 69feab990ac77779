"""Readers for LAMMPS output: log files (thermo blocks), text dumps (`dump custom`) and
`fix ave/time` files (vector mode: blocks of rows; scalar mode: one row per step), and what a
log says the run was set up with (`read_setup`: dimension, h, H, kernel, masses, computes and
fixes).

Every reader takes a path (str or Path; '.gz' is read through gzip) or the text itself
(any string containing a newline).
"""
import gzip
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

# printed by spam_analysis.reproduce.lmprun before a `run` that continues the previous one (a long run
# split at a checkpoint): read_log joins the two thermo blocks into one
CONTINUED = "(lmprun: the run continues)"

_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^[-+]?(nan|inf)$", re.IGNORECASE)


def _text(source):
    if isinstance(source, str) and "\n" in source:
        return source
    path = Path(source)
    if path.suffix == ".gz":
        with gzip.open(path, "rt") as fh:
            return fh.read()
    return path.read_text()


def _numeric(tokens):
    return bool(tokens) and all(_NUMBER.match(t) for t in tokens)


class ThermoBlock(dict):
    """One run's thermo output: a dict column name -> numpy array, plus
    .columns (names in order), .data (2d array), .warnings (lines found inside the block) and
    .loop_time (seconds from the "Loop time of ..." line, None if the run did not finish)."""

    def __init__(self, columns, rows, warnings=(), loop_time=None):
        data = np.array(rows, dtype=float).reshape(-1, len(columns))
        super().__init__((c, data[:, i]) for i, c in enumerate(columns))
        self.columns, self.data = list(columns), data
        self.warnings, self.loop_time = list(warnings), loop_time

    def __repr__(self):
        return f"ThermoBlock({len(self.data)} rows, columns={self.columns})"

    def extended(self, other):
        """This block followed by other, a continuation of the same run: other's first row (its
        set-up at the step where this block ended) is left out."""
        rows = other.data[1:] if len(other.data) and len(self.data) and \
            other.data[0, 0] == self.data[-1, 0] else other.data
        loop = None if other.loop_time is None else (self.loop_time or 0.0) + other.loop_time
        return ThermoBlock(self.columns, np.vstack([self.data, rows]), self.warnings + other.warnings, loop)


def read_log(source):
    """All thermo blocks of a LAMMPS log (one per `run`/`minimize`) as a list of ThermoBlock.

    A block starts at a header line whose first word is "Step" and holds the following rows of
    numbers with as many fields as the header; WARNING lines inside it are kept aside; it ends
    at "Loop time of", or at the first other line that is not such a row (e.g. a run that
    crashed, or a half-written last row).  A block after the line CONTINUED is the rest of the
    previous run (split by spam_analysis.reproduce.lmprun) and is joined to it."""
    lines = _text(source).splitlines()
    blocks, i, continued = [], 0, False
    while i < len(lines):
        header = lines[i].split()
        if lines[i].strip() == CONTINUED:
            continued = bool(blocks)
        if not header or header[0] != "Step" or any(_NUMBER.match(t) for t in header):
            i += 1
            continue
        rows, warnings, loop_time = [], [], None
        i += 1
        while i < len(lines):
            line = lines[i]
            tokens = line.split()
            if line.lstrip().startswith("WARNING"):
                warnings.append(line.strip())
            elif len(tokens) == len(header) and _numeric(tokens):
                rows.append([float(t) for t in tokens])
            else:
                if line.startswith("Loop time of"):
                    loop_time = float(tokens[3])
                break
            i += 1
        block = ThermoBlock(header, rows, warnings, loop_time)
        if continued and blocks[-1].columns == block.columns:
            blocks[-1] = blocks[-1].extended(block)
        else:
            blocks.append(block)
        continued = False
    return blocks


class Snapshot:
    """One dump snapshot: .timestep, .natoms, .box (3 x 2 array of lo, hi; for a triclinic box
    3 x 3 with the tilt factors in the last column, as LAMMPS writes it), .boundary (e.g.
    "pp pp pp"), and the per-atom columns, sorted by id if there is an id column, by name:
    snap["x"], or snap.columns (dict)."""

    def __init__(self, timestep, box, boundary, columns):
        self.timestep, self.box, self.boundary, self.columns = timestep, box, boundary, columns
        self.natoms = len(next(iter(columns.values()))) if columns else 0

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __repr__(self):
        return f"Snapshot(timestep={self.timestep}, natoms={self.natoms}, columns={list(self.columns)})"


def read_dump(source):
    """All snapshots of a text dump (`dump custom` / `dump atom`) as a list of Snapshot.
    Columns named id, type, mol, proc, procp1 become integer arrays, the rest float."""
    lines = _text(source).splitlines()
    snaps, i = [], 0
    timestep, natoms, box, boundary = None, 0, None, ""
    while i < len(lines):
        line = lines[i].strip()
        if line == "ITEM: TIMESTEP":
            timestep = int(lines[i + 1].split()[0])
            i += 2
        elif line == "ITEM: NUMBER OF ATOMS":
            natoms = int(lines[i + 1])
            i += 2
        elif line.startswith("ITEM: BOX BOUNDS"):
            words = line.split()[3:]
            boundary = " ".join(w for w in words if w not in ("xy", "xz", "yz", "abc", "origin"))
            box = np.array([[float(t) for t in lines[i + j].split()] for j in (1, 2, 3)])
            i += 4
        elif line.startswith("ITEM: ATOMS"):
            names = line.split()[2:]
            body = " ".join(lines[i + 1:i + 1 + natoms]).split()
            data = np.array(body, dtype=float).reshape(natoms, len(names))
            if "id" in names:
                data = data[np.argsort(data[:, names.index("id")], kind="stable")]
            cols = {}
            for j, name in enumerate(names):
                cols[name] = data[:, j].astype(int) if name in ("id", "type", "mol", "proc", "procp1") \
                    else data[:, j]
            snaps.append(Snapshot(timestep, box, boundary, cols))
            i += 1 + natoms
        else:
            i += 1
    return snaps


class AveTimeBlocks(list):
    """`fix ave/time` vector-mode output: a list of (step, 2d array) with .columns, the names
    from the "# Row ..." header line (the first column is the row index)."""

    def __init__(self, blocks, columns):
        super().__init__(blocks)
        self.columns = columns


def _comment_headers(lines):
    return [ln[1:].split() for ln in lines if ln.startswith("#")]


def read_ave_time(source):
    """Vector-mode `fix ave/time` output (also `fix ave/chunk`, whose block lines carry a third
    number): lines "step nrows [...]" each followed by nrows rows.  Returns AveTimeBlocks, a
    list of (step, array of shape (nrows, ncols))."""
    lines = _text(source).splitlines()
    headers = _comment_headers(lines)
    columns = headers[-1] if headers else []
    body = [ln.split() for ln in lines if ln.strip() and not ln.startswith("#")]
    blocks, i = [], 0
    while i < len(body):
        step, nrows = int(body[i][0]), int(body[i][1])
        rows = body[i + 1:i + 1 + nrows]
        if len(rows) < nrows:  # a file cut short while being written
            break
        blocks.append((step, np.array(rows, dtype=float)))
        i += 1 + nrows
    return AveTimeBlocks(blocks, columns)


def read_ave_time_scalar(source):
    """Scalar-mode `fix ave/time` output ("# TimeStep c_a v_b ..." then one row per step) as a
    dict column name -> numpy array."""
    lines = _text(source).splitlines()
    names = _comment_headers(lines)[-1]
    rows = [ln.split() for ln in lines if ln.strip() and not ln.startswith("#")]
    rows = [r for r in rows if len(r) == len(names)]
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {n: data[:, j] for j, n in enumerate(names)}


# --- what a run was set up with -----------------------------------------------------------------

@dataclass
class RunSetup:
    """What a run's log says it was set up with, from the commands LAMMPS echoes into it (each
    command's last echo, with its variables substituted): the dimension, pair_style spam/vdw's
    h, H (default 2h) and kernel (default lucy), the time step, the masses ({type or "*": mass}), the IDs
    of the computes and fixes with their styles and arguments, and the particles' Boltzmann
    constant KB of the last fix spam/rk4 (its keyword fluctuations; 0 without)."""
    dimension: int = 3
    h: float = None
    H: float = None
    kernel: str = None
    timestep: float = None
    masses: dict = field(default_factory=dict)
    computes: dict = field(default_factory=dict)        # ID -> style
    fixes: dict = field(default_factory=dict)
    compute_args: dict = field(default_factory=dict)    # ID -> the words after the style
    fix_args: dict = field(default_factory=dict)        # ID -> the words after the style
    pair_coeffs: dict = field(default_factory=dict)     # (I, J) -> the words after them
    kb: float = 0.0

    def theta(self, T):
        """The kinetic pressure's theta = KB T/m of particles at temperature T (theory's and
        vdw's theta; 0 without fluctuations)."""
        return self.kb * T / self.mass if self.kb > 0.0 else 0.0

    @property
    def mass(self):
        """The particles' mass, when all have the same."""
        values = set(self.masses.values())
        if len(values) != 1:
            raise ValueError(f"the run's masses are not one: {self.masses}")
        return values.pop()


def _fluctuations_kb(words):
    """KB of fix spam/rk4's keyword fluctuations KB SEED among its words, 0 without it."""
    if "fluctuations" in words[:-1]:
        return float(words[words.index("fluctuations") + 1])
    return 0.0


def _spam_vdw(words):
    """h, H and kernel of a pair_style line's spam/vdw part (hybrid/overlay too)."""
    if "spam/vdw" not in words and "spam/vdw/omp" not in words:
        return None
    i = words.index("spam/vdw" if "spam/vdw" in words else "spam/vdw/omp") + 1
    kw = {}
    while i + 1 < len(words) and words[i] in ("h", "H", "kernel"):
        kw[words[i]] = words[i + 1]
        i += 2
    h = float(kw["h"])
    return h, float(kw.get("H", 2.0 * h)), kw.get("kernel", "lucy")


def read_setup(source):
    """The RunSetup of a LAMMPS log (path or text)."""
    s = RunSetup()
    for line in _text(source).splitlines():
        if "${" in line or "$(" in line:      # echoed before its variables were substituted
            continue
        words = line.split("#")[0].split()
        if len(words) < 2:
            continue
        cmd = words[0]
        if cmd == "dimension":
            s.dimension = int(words[1])
        elif cmd == "timestep":
            s.timestep = float(words[1])
        elif cmd == "pair_style":
            got = _spam_vdw(words[1:])
            if got:
                s.h, s.H, s.kernel = got
        elif cmd == "mass" and len(words) == 3:
            s.masses[words[1]] = float(words[2])
        elif cmd == "pair_coeff" and len(words) >= 3:
            s.pair_coeffs[(words[1], words[2])] = words[3:]
        elif cmd in ("compute", "fix") and len(words) >= 4:
            (s.computes if cmd == "compute" else s.fixes)[words[1]] = words[3]
            (s.compute_args if cmd == "compute" else s.fix_args)[words[1]] = words[4:]
            if words[3] == "spam/rk4":
                s.kb = _fluctuations_kb(words[4:])
    return s
