"""compute spam/atom with named fields: the columns of the fields asked for, in that order, equal
the columns of the default output (all fields), in 2d and 3d; and the default columns are what
they say (rho and u against the atom arrays, T against the mean temperature of fix spam/rk4)."""
import numpy as np
import pytest

from conftest import commands, gather, new_lammps, system, system3d

# default columns of each field in 2d and 3d
COLUMNS = {2: {"rho": [0], "temp": [1], "press": [2], "u": [3], "gradv": [4, 5, 6, 7], "gradT": [8, 9]},
           3: {"rho": [0], "temp": [1], "press": [2], "u": [3], "gradv": list(range(4, 13)),
               "gradT": [13, 14, 15]}}


@pytest.mark.parametrize("dim,fields", [(2, "temp rho gradT"), (2, "gradv u press"), (3, "gradT gradv rho")])
def test_named_fields_are_the_default_columns_in_their_order(dim, fields):
    lmp = new_lammps()
    commands(lmp, (system() if dim == 2 else system3d()) + "fix int all spam/rk4 temp 0.54\n"
             "velocity all create 0.3 4928 dist gaussian loop geom\n"
             f"compute all all spam/atom\ncompute some all spam/atom {fields}\nrun 3")
    ncols = 10 if dim == 2 else 16
    everything = gather(lmp, "c_all", ncols)
    wanted = [c for f in fields.split() for c in COLUMNS[dim][f]]
    some = gather(lmp, "c_some", len(wanted))
    rho, esph = gather(lmp, "rho", 1)[:, 0], gather(lmp, "esph", 1)[:, 0]
    mean_temp = lmp.extract_fix("int", 0, 1, 4)
    lmp.close()
    np.testing.assert_array_equal(everything[:, 0], rho)
    np.testing.assert_allclose(everything[:, 3], esph, rtol=1e-14)          # mass 1
    assert everything[:, 1].mean() == pytest.approx(mean_temp, rel=1e-12)  # equal masses
    assert np.ptp(everything[:, 1]) > 1e-4
    assert np.abs(everything[:, wanted]).min(axis=0).max() > 0.0    # not all zero
    np.testing.assert_array_equal(some, everything[:, wanted])
