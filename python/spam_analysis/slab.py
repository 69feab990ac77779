"""The planar slab of examples/slab/in.slab: surface tension by the mechanical route.

A liquid slab normal to y (2d) or z (3d) in a periodic box has two interfaces, so

    gamma = (1/2) int_box (P_N - P_T) dn,

and, with the box-averaged pressure tensor, gamma = (L_n / 2)(P_N - P_T) (Kirkwood-Buff).
in.slab writes both ingredients:

- slab.gamma (fix ave/time, scalar mode): block means of P_N, P_T, gamma and the mean T;
- slab.stress (fix ave/chunk, norm none): per bin, the per-atom stress summed over the atoms of
  the bin (units pressure x volume; LAMMPS's stress is minus the pressure);
- slab.profile (fix ave/chunk, norm sample): per bin, the mass density and the mean rho_i and
  T_i of the atoms in it.

The two routes are the same number for the same samples (the per-atom stress sums to the
global virial, and the bins tile the box), so their agreement checks the bookkeeping, not the
physics.  The physics checks are that P_N is flat across the interfaces (mechanical
equilibrium) and equals the vapour pressure, and that the bulk densities sit at coexistence.
The time series get block averages and a drift estimate, because the slab equilibrates slowly.
"""
import re
from collections import namedtuple
from pathlib import Path

import numpy as np

from . import outputs
from .lammpsio import _text, read_ave_time, read_ave_time_scalar

BlockMean = namedtuple("BlockMean", "mean stderr n")
Drift = namedtuple("Drift", "slope stderr")
Bulk = namedtuple("Bulk", "rho_liquid rho_vapour liquid_mask vapour_mask edges")


# ---------------------------------------------------------------- readers

def read_gamma(source):
    """slab.gamma as a dict column -> array (TimeStep, v_pnormal, v_ptangent, v_gamma, f_int[5],
    c_thermo_temp)."""
    return read_ave_time_scalar(source)


def read_chunks(source):
    """A fix ave/chunk file (slab.profile, slab.stress) as (steps, data, columns): data has
    shape (nblocks, nbins, ncolumns), columns the names of the "# Chunk Coord1 ..." header."""
    blocks = read_ave_time(source)
    steps = np.array([step for step, _ in blocks], dtype=int)
    data = np.array([rows for _, rows in blocks], dtype=float)
    return steps, data, list(blocks.columns)


def read_box(log):
    """Box (lo, hi) as two arrays of 3 from a log: in.slab's "slab box lo... to hi..." line (17
    digits), else LAMMPS's "Created orthogonal box" line, whose 7 digits limit the agreement of
    the two routes to ~1e-9."""
    text = _text(log)
    m = re.search(r"^slab box (\S+ \S+ \S+) to (\S+ \S+ \S+)\s*$", text, re.MULTILINE) or \
        re.search(r"Created orthogonal box = \(([^)]*)\) to \(([^)]*)\)", text)
    if m is None:
        raise ValueError("no box in the log")
    return tuple(np.array(g.split(), dtype=float) for g in m.groups())


# ---------------------------------------------------------------- the two routes

def tangential(p_diag, dim):
    """P_T from the diagonal (P_xx, P_yy[, P_zz]) along the last axis: the mean of the dim - 1
    components in the plane of the interface (2d: P_xx; 3d: (P_xx + P_yy)/2)."""
    p_diag = np.asarray(p_diag, dtype=float)
    return p_diag[..., :dim - 1].mean(axis=-1)


def gamma_from_tensor(p_normal, p_tangent, length):
    """gamma = (L_n / 2)(P_N - P_T) from box averages; the 1/2: a slab has two interfaces."""
    return 0.5 * length * (np.asarray(p_normal) - np.asarray(p_tangent))


def pressure_profiles(stress_sums, cross_section, dbin, dim):
    """P_N(n), P_T(n) from per-bin sums of the per-atom stress, shape (..., nbins, 3) with the
    columns xx, yy, zz: pressure = -sum / bin volume, the bin volume being cross_section x dbin
    (cross_section = L_x in 2d, L_x L_y in 3d; LAMMPS's 2d "volume" is an area).  Every bin gets
    the same nominal volume, so that sum(P dbin) is exactly the box integral of the tensor."""
    p = -np.asarray(stress_sums, dtype=float) / (cross_section * dbin)
    return p[..., dim - 1], tangential(p, dim)


def gamma_from_profile(p_normal, p_tangent, dbin):
    """gamma = (1/2) sum_bins (P_N - P_T) dbin over the whole box (two interfaces)."""
    return 0.5 * dbin * np.sum(np.asarray(p_normal) - np.asarray(p_tangent), axis=-1)


def gamma_excess(n, p_normal, p_tangent, dbin, bulk):
    """gamma with the bulk anisotropies removed: (1/2) int [(P_N - P_T) - D(n)] dn, where D is
    the mean of P_N - P_T over the liquid bulk bins on the liquid side of the dividing surfaces
    (bulk.edges, the mid-density crossings) and over the vapour bulk bins on the vapour side.

    A fluid has D = 0 and this is gamma_from_profile.  SPAM particles at rest do not anneal: the
    liquid freezes in whatever arrangement it reached (in.slab's liquid pairs up), and such an
    arrangement carries an anisotropic stress (the SPH sums depend on it) that is not
    interfacial; with it, (L_n/2)(P_N - P_T) grows with the widths of the phases and depends on
    the history (doc/notes/slab.md)."""
    n, pn, pt = (np.asarray(v, dtype=float) for v in (n, p_normal, p_tangent))
    diff = pn - pt
    d_l, d_v = diff[bulk.liquid_mask].mean(), diff[bulk.vapour_mask].mean()
    lo, hi = bulk.edges
    length = len(n) * dbin
    liquid_inside = bulk.liquid_mask[(n > lo) & (n < hi)].any()
    w_l = (hi - lo) if liquid_inside else length - (hi - lo)
    return 0.5 * (dbin * np.sum(diff) - w_l * d_l - (length - w_l) * d_v)


# ---------------------------------------------------------------- time series

def block_average(values, nblocks=None):
    """Mean of a series of block means and its standard error std/sqrt(n).  With nblocks, the
    series (dropping its first len % nblocks entries, the earliest) is first regrouped into that
    many longer blocks: the error of correlated block means is underestimated, and grows towards
    its true value as the blocks get longer."""
    x = np.asarray(values, dtype=float)
    if nblocks is not None:
        k = len(x) // nblocks
        x = x[len(x) - k * nblocks:].reshape(nblocks, k).mean(axis=1)
    n = len(x)
    err = x.std(ddof=1) / np.sqrt(n) if n > 1 else np.nan
    return BlockMean(x.mean(), err, n)


def drift(t, values):
    """Least-squares slope of the block means against time, with its standard error: a slope
    many errors from zero says the series is not stationary and its mean is not a result."""
    t, x = np.asarray(t, dtype=float), np.asarray(values, dtype=float)
    dt = t - t.mean()
    sxx = np.sum(dt ** 2)
    slope = np.sum(dt * (x - x.mean())) / sxx
    resid = x - x.mean() - slope * dt
    err = np.sqrt(np.sum(resid ** 2) / (len(x) - 2) / sxx) if len(x) > 2 else np.nan
    return Drift(slope, err)


# ---------------------------------------------------------------- profile checks

def flatness(p_normal, p_ref):
    """max |P_N - mean P_N| / p_ref: mechanical equilibrium of a planar slab needs a flat P_N
    (d P_N / dn = 0); p_ref is the scale, e.g. p_sat."""
    pn = np.asarray(p_normal, dtype=float)
    return np.max(np.abs(pn - pn.mean())) / p_ref


def bulk_densities(n, rho, margin):
    """Liquid and vapour densities of a slab profile rho(n) (periodic, one slab).  The two
    interfaces are where rho crosses (max + min)/2 (linear interpolation between bins); the
    liquid bulk is the bins more than margin inside them, the vapour bulk those more than margin
    outside (through the periodic boundary).  Returns Bulk(rho_liquid, rho_vapour, masks,
    edges)."""
    n, rho = np.asarray(n, dtype=float), np.asarray(rho, dtype=float)
    mid = 0.5 * (rho.max() + rho.min())
    up = rho > mid
    i = np.flatnonzero(up[1:] != up[:-1])
    if len(i) != 2:
        raise ValueError(f"expected one slab (2 crossings of the mid density), found {len(i)}")
    edges = n[i] + (mid - rho[i]) * (n[i + 1] - n[i]) / (rho[i + 1] - rho[i])
    lo, hi = edges
    if up[i[0] + 1]:       # liquid between the crossings
        liquid = (n > lo + margin) & (n < hi - margin)
        vapour = (n < lo - margin) | (n > hi + margin)
    else:                  # liquid through the periodic boundary
        vapour = (n > lo + margin) & (n < hi - margin)
        liquid = (n < lo - margin) | (n > hi + margin)
    if not liquid.any() or not vapour.any():
        raise ValueError("margin leaves no bulk bins")
    return Bulk(rho[liquid].mean(), rho[vapour].mean(), liquid, vapour, edges)


# ---------------------------------------------------------------- one run

Slab = namedtuple("Slab", "t gamma_blocks pn_blocks pt_blocks T_blocks T_kin_blocks gamma_tensor "
                          "profile_steps n P_N P_T gamma_profile rho rho_i T_i count")


def read_run(directory, dim=None, dt=None, log="log.lammps", gamma="slab.gamma",
             profile="slab.profile", stress="slab.stress"):
    """Everything of one in.slab run in `directory` as a Slab: the block series of slab.gamma
    (t in time units from the start of stage 2; T the mean T_i, T_kin the particles' kinetic
    temperature), and per profile block the P_N, P_T profiles, their gamma, and the density,
    rho_i and T_i profiles (arrays (nblocks, nbins)).  The dimension and the time step are the
    run's own (its log) unless given; every column is found by its name (outputs)."""
    d = Path(directory)
    out = outputs.of_run(d / log)
    dim = out.setup.dimension if dim is None else dim
    dt = out.setup.timestep if dt is None else dt
    lo, hi = read_box(d / log)
    side = hi - lo
    cross = side[0] if dim == 2 else side[0] * side[1]
    g = read_gamma(d / gamma)
    steps, st, cols = read_chunks(d / stress)
    n = st[0, :, cols.index("Coord1")]
    dbin = n[1] - n[0]
    S = st[..., [outputs.index_of(cols, out.peratom("stress/atom", k), stress) for k in ("xx", "yy", "zz")]]
    pn, pt = pressure_profiles(S, cross, dbin, dim)
    psteps, pr, pcols = read_chunks(d / profile)
    col = lambda name: pr[..., outputs.index_of(pcols, name, profile)]  # noqa: E731
    val = lambda name: outputs.value(g, name, gamma)                   # noqa: E731
    return Slab(val("TimeStep") * dt, val("v_gamma"), val("v_pnormal"), val("v_ptangent"),
                val(out.vector("spam/rk4", "T")), val("c_thermo_temp"),
                gamma_from_tensor(g["v_pnormal"], g["v_ptangent"], side[dim - 1]),
                psteps, n, pn, pt, gamma_from_profile(pn, pt, dbin),
                col("density/mass"), col(out.peratom("spam/atom", "rho")), col(out.peratom("spam/atom", "temp")),
                col("Ncount"))
