"""Analysis of SPAM runs against Nugent & Posch, Phys. Rev. E 62, 4968 (2000).

    vdw       van der Waals theory: EOS, critical point, Maxwell coexistence, Laplace, Rayleigh,
              equimolar radius (2d and 3d)
    lammpsio  LAMMPS log, dump and fix ave/time readers
    fits      damped-cosine, exponential-decay and c/h^2 fits
    figures   Figs. 1-11 as PNG files (matplotlib, Agg); import it explicitly:
              from spam_analysis import figures
    paper     the paper's numbers (PAPER) and the "paper vs this run" Markdown table
    theory, slab   the mean-field theory of the model, the planar slab's analysis (import them
              explicitly)
    wetting   contact angles of sessile drops from the SPH density (import it explicitly)
    wall_theory  the mean-field fluid against a SPAM wall and Young's contact angle (import it
              explicitly)

The reproduction of the paper (job list, runner, per-group analyses, report) is the package
spam_analysis.reproduce on top of these; no module here imports it.
"""
from .vdw import (pressure, internal_energy, helmholtz, chemical_potential, critical_point,
                  spinodal, spinodal_curve, coexistence, coexistence_curve, gamma_laplace,
                  rayleigh_period, gamma_tau, equimolar_radius, liquid_density)
from .lammpsio import read_log, read_dump, read_ave_time, read_ave_time_scalar
from .fits import fit_damped_cosine, fit_period_xy, fit_exponential, fit_inverse_square
from .paper import PAPER, SETUP, paper_table, row

__all__ = [
    "pressure", "internal_energy", "helmholtz", "chemical_potential", "critical_point",
    "spinodal", "spinodal_curve", "coexistence", "coexistence_curve", "gamma_laplace",
    "rayleigh_period", "gamma_tau", "equimolar_radius", "liquid_density",
    "read_log", "read_dump", "read_ave_time", "read_ave_time_scalar",
    "fit_damped_cosine", "fit_period_xy", "fit_exponential", "fit_inverse_square",
    "PAPER", "SETUP", "paper_table", "row",
]
