"""Conservation laws of the SPAM equations of motion under fix spam/rk4.

- linear momentum: every pair force is antisymmetric, so P is conserved to round-off;
- total energy sum m (v^2/2 + u): conserved by the equations of motion for any eta, eta_v,
  kappa; RK4 leaves a drift that shrinks like dt^4;
- angular momentum: with eta = 0 every force is central, so L_z is conserved up to the RK4
  error (again ~dt^4); with eta > 0 the viscous forces are non-central and L_z decays.
"""
import numpy as np
import pytest

from conftest import VDW
from helpers import run_drop

DTS = (0.1, 0.05, 0.025)


def test_linear_momentum_to_round_off():
    data = run_drop(0.05, kick=0.2, t_end=5.0)
    p = data[:, 5:7]
    scale = 400 * 0.3
    assert np.abs(p - p[0]).max() < 1e-12 * scale


@pytest.fixture(scope="module")
def energy_runs():
    return {dt: run_drop(dt, kick=0.2) for dt in DTS}


def max_drift(data, column):
    return np.abs(data[:, column] - data[0, column]).max()


def convergence_order(runs, column):
    """Slope of log(max drift) against log(dt)."""
    dts = sorted(runs)
    return np.polyfit(np.log(dts), np.log([max_drift(runs[dt], column) for dt in dts]), 1)[0]


def test_total_energy_drift_at_dt_005(energy_runs):
    drift = max_drift(energy_runs[0.05], 2) / abs(energy_runs[0.05][0, 2])
    # measured 5.7e-8 over t = 20 (max over 100 samples)
    assert drift < 2e-7


def test_total_energy_drift_scales_as_dt4(energy_runs):
    # measured order 3.86 (drift ratios 14.0 and 15.1 per halving of dt)
    assert 3.5 < convergence_order(energy_runs, 2) < 4.5


def test_energy_moves_between_kinetic_and_internal(energy_runs):
    assert np.ptp(energy_runs[0.05][:, 0]) > 1e4 * max_drift(energy_runs[0.05], 2)


@pytest.mark.parametrize("choice", ["caloric local", "work own"])
def test_total_energy_conserved_with_the_other_pair_coeff_choices(choice):
    data = run_drop(0.05, coeff=f"{VDW} {choice}", kick=0.2)
    assert max_drift(data, 2) / abs(data[0, 2]) < 2e-7      # as with the defaults (above)
    assert np.ptp(data[:, 0]) > 1e4 * max_drift(data, 2)


INVISCID = "eos vdw a 2.0 b 0.5 kB 1.0 eta 0.0 eta_v 0.1 kappa 5.0"


@pytest.fixture(scope="module")
def spin_runs():
    return {dt: run_drop(dt, coeff=INVISCID, boundary="s s p", spin=0.01) for dt in DTS}


def test_angular_momentum_conserved_without_shear_viscosity(spin_runs):
    lz = spin_runs[0.05][:, 3]
    assert abs(lz[0]) > 1.0
    assert max_drift(spin_runs[0.05], 3) < 1e-6 * abs(lz[0])


def test_angular_momentum_error_scales_as_dt4(spin_runs):
    # measured order 3.7 (ratios 13.3, 11.6 per halving; 14.1 for 0.025 -> 0.0125): the Lucy
    # kernel is only C2 at r = h, so particles crossing the cutoffs cost a little of the 4th order
    assert 3.5 < convergence_order(spin_runs, 3) < 4.5


def test_angular_momentum_decays_with_shear_viscosity(spin_runs):
    lz = run_drop(0.05, boundary="s s p", spin=0.01)[:, 3]
    # eta = 1: L_z falls by ~1 % over t = 20, far beyond the inviscid integration error
    assert lz[-1] < lz[0] - 1e4 * max_drift(spin_runs[0.05], 3)


APPENDIX = "eos quadratic A 1.0 s 1.0 kB 1.0 eta 5.0 eta_v 1.0 kappa 5.0"


@pytest.fixture(scope="module")
def appendix_runs():
    return {dt: run_drop(dt, coeff=APPENDIX, boundary="s s p", spin=0.01, kick=0.05) for dt in DTS}


def test_appendix_model_conserves_energy(appendix_runs):
    # eos quadratic with the extra attraction (A4)/(A5): measured 4.1e-8, order 4.2
    assert max_drift(appendix_runs[0.05], 2) < 2e-7 * abs(appendix_runs[0.05][0, 2])
    assert 3.5 < convergence_order(appendix_runs, 2) < 4.5


def test_appendix_model_angular_momentum(appendix_runs):
    # eta = 0: central forces only, measured 1.2e-11; eta = 5: L_z falls by 4.6 % over t = 20
    inviscid = run_drop(0.05, coeff=APPENDIX.replace("eta 5.0", "eta 0.0"), boundary="s s p",
                        spin=0.01, kick=0.05)
    assert max_drift(inviscid, 3) < 1e-9 * abs(inviscid[0, 3])
    lz = appendix_runs[0.05][:, 3]
    assert lz[-1] < 0.97 * lz[0]
