"""The shear viscosity of in.shear_wave2d's decaying wave, and the shares of it that the stresses
carry: the decay's eta = rho / (tau k^2) from an exponential fit of v_as(t), and each measured
stress share (v_sigma_pair, v_sigma_kin) as its time integral over k times that of v_as, in the
same window.  The friction of fix spam/rk4 fluctuations acts through impulses, not a stress, so
its share is the one the fix states in the log; the decay's eta should be their sum.

    PYTHONPATH=<repo>/python /usr/bin/python3 shear_wave_fit.py log.lammps [T0 T1 ...]

Each pair of times T0 T1 is a fitting window (default 10 60 0 60 20 80 10 100: the stress
takes t ~ 10 to build up); the first is the one reported as "eta".
"""
import re
import sys

import numpy as np

from spam_analysis.fits import fit_exponential
from spam_analysis.lammpsio import read_log

WINDOWS = ((10.0, 60.0), (0.0, 60.0), (20.0, 80.0), (10.0, 100.0))


def wave_number(log_text):
    return float(re.search(r"^wave: L_y = \S+ k = (\S+) U = ", log_text, re.M).group(1))


def stated_friction(log_text):
    """The friction's shear viscosity fix spam/rk4 states (0 without fluctuations) and the SPH
    shear viscosity left beside it (the fluid's eta without fluctuations)."""
    m = re.search(r"pair friction of shear viscosity (\S+) .*; SPH eta now (\S+),", log_text)
    if m:
        return float(m.group(1)), float(m.group(2))
    return 0.0, float(re.search(r"^Pair spam/vdw: eta = (\S+),", log_text, re.M).group(1))


def shares(block, k, window):
    """eta of the decay and of each stress share in one window of the wave's thermo block."""
    t = block["Time"]
    inside = (t >= window[0]) & (t <= window[1])
    rho = float(np.mean(block["c_rho"]))
    fit = fit_exponential(t[inside], block["v_as"][inside])
    rate = k * np.trapz(block["v_as"][inside], t[inside])
    return {"decay": rho / (fit.tau * k * k),
            "pair": float(np.trapz(block["v_sigma_pair"][inside], t[inside]) / rate),
            "kinetic": float(np.trapz(block["v_sigma_kin"][inside], t[inside]) / rate)}


def main(log, windows=WINDOWS):
    text = open(log).read()
    k = wave_number(text)
    friction, sph = stated_friction(text)
    block = read_log(text)[-1]
    readings = [shares(block, k, w) for w in windows]
    first = readings[0]
    total = friction + first["pair"] + first["kinetic"]
    others = ", ".join(f"{w[0]:g}-{w[1]:g}: {r['decay']:.4g}" for w, r in zip(windows[1:], readings[1:]))
    print(f"shear wave: eta {first['decay']:.4g} from the decay over t = {windows[0][0]:g}-{windows[0][1]:g}"
          + (f" ({others})" if others else "")
          + f"; shares: friction {friction:g} (stated), pair stress {first['pair']:.4g} (SPH eta {sph:g} "
          f"among it), kinetic {first['kinetic']:.4g}; their sum {total:.4g}, the decay's eta "
          f"{100 * (first['decay'] / total - 1):+.1f} % from it")
    return first, total


if __name__ == "__main__":
    args = [float(x) for x in sys.argv[2:]]
    main(sys.argv[1], tuple(zip(args[::2], args[1::2])) if args else WINDOWS)
