#!/usr/bin/env python3
"""Is one force evaluation per step cheaper than RK4's four?  The stability limit of a
one-evaluation scheme on bench/stability.py's uniform fluids, beside RK4's (fix spam/rk4), and
the evaluations each needs per unit of simulated time.  Not a timing; not run by the tests.

The scheme is the predictor-corrector with which LAMMPS's fix sph integrates an SPH fluid and
its internal energy (a velocity Verlet whose velocity-dependent forces see an extrapolated
velocity), here in Python around one force evaluation of pair_style spam/vdw per step:

    v' = v + dt/2 a,  E' = E + dt/2 dE/dt,  x += dt v'
    evaluate a, dE/dt at x, v + dt a, E + dt dE/dt      (the predicted state)
    v = v' + dt/2 a,  E = E' + dt/2 dE/dt

    PYTHONPATH=build/python python3 bench/one_evaluation.py RHO N T "PAIR_COEFF" DT1,DT2,...
    PYTHONPATH=build/python python3 bench/one_evaluation.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0" 0.4,0.6,0.8,1.0,1.3
    PYTHONPATH=build/python python3 bench/one_evaluation.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 eta 50.0" 0.2,0.3,0.5,0.7
    PYTHONPATH=build/python python3 bench/one_evaluation.py 1.69 30 0.54 "eos vdw a 2.0 b 0.5 kB 1.0 kappa 500.0" 0.02,0.03,0.04,0.05,0.06

Each line: the time step, then for each scheme the relative drift of the total energy over
t = 100 or the error that stopped the run.
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import stability  # noqa: E402  (the fluid and the RK4 run)

T_END = 100.0


def fluid_without_integrator(**kw):
    """stability.TEMPLATE's fluid at temperature T, no fix, atoms never re-sorted (the scheme
    keeps its half-step state in arrays in atom order)."""
    lines = stability.TEMPLATE.format(dt=1.0, steps=0, every=1, **kw).strip().splitlines()
    keep = [ln for ln in lines if not ln.startswith(("fix ", "timestep", "thermo", "run "))]
    return "\n".join(keep + ["atom_modify sort 0 0.0", f"spam_temp all {kw['T']}"])


def one_evaluation_run(dt, t_end=T_END, **kw):
    """(relative energy drift, error text) of the predictor-corrector scheme at time step dt."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        for line in fluid_without_integrator(**kw).splitlines():
            lmp.command(line)
        evaluate = lambda: lmp.command("run 0 post no")    # noqa: E731
        evaluate()
        nlocal = lmp.extract_setting("nlocal")
        arrays = {name: lmp.numpy.extract_atom(name) for name in ("x", "v", "f", "esph", "desph")}
        x, v, f, e, de = (arrays[n][:nlocal] for n in ("x", "v", "f", "esph", "desph"))
        mass = 1.0

        def energy():
            return 0.5 * mass * (v ** 2).sum() + e.sum()

        e0 = energy()
        for _ in range(int(round(t_end / dt))):
            a = f / mass
            v_half, e_half = v + 0.5 * dt * a, e + 0.5 * dt * de
            x += dt * v_half
            v[:] = v + dt * a
            e[:] = e + dt * de
            evaluate()
            v[:] = v_half + 0.5 * dt * f / mass
            e[:] = e_half + 0.5 * dt * de
            if not np.isfinite(e).all():
                return None, "non-finite energy"
        return (energy() - e0) / abs(e0), ""
    except Exception as err:    # the pair style's check of T and rho b stops an unstable run
        return None, str(err).splitlines()[0][:100]
    finally:
        lmp.close()


def main():
    kw = dict(rho=float(sys.argv[1]), n=int(sys.argv[2]), h=5.0, H=10.0, T=float(sys.argv[3]),
              coeff=sys.argv[4], kernel="lucy")
    print("dt | one evaluation: drift or error | RK4: drift or error")
    for dt in map(float, sys.argv[5].split(",")):
        drift1, err1 = one_evaluation_run(dt, **kw)
        _, err4, drift4 = stability.run(dt, tend=T_END, **kw)
        show = lambda drift, err: err or f"{drift:.2e}"    # noqa: E731
        print(f"{dt} | {show(drift1, err1)} | {show(drift4, err4)}", flush=True)


if __name__ == "__main__":
    main()
