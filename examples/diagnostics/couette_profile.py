"""The Couette flow of in.couette: the viscosity from the walls' stress over the shear rate of
the profile's middle (farther than h = 3 from both wall surfaces), and where the fitted profile
reaches the walls' speeds, against the walls' surfaces (half a spacing beyond their last rows).

    /usr/bin/python3 couette_profile.py log.lammps couette.profile
"""
import re
import sys

import numpy as np

H_SHORT = 3.0    # the h of in.couette


def main(log, profile):
    line = [ln for ln in open(log) if ln.startswith("couette: ")][-1]
    value = lambda name: float(re.search(rf"{name} = (\S+)", line).group(1))   # noqa: E731
    U, eta, Lx, Ly = value("U"), value("eta"), value("Lx"), value("Ly")
    low_row, high_row, spacing = map(float, re.search(r"rows (\S+) (\S+) spacing (\S+)", line).groups())
    top, bottom = map(float, re.search(r"force top (\S+) bottom (\S+)", line).groups())
    blocks, rows = [], [ln.split() for ln in open(profile) if not ln.startswith("#")]
    k = 0
    while k < len(rows):
        n = int(rows[k][1])
        blocks.append(np.array(rows[k + 1:k + 1 + n], float))
        k += 1 + n
    y, count, vx = blocks[-1][:, 1] * Ly, blocks[-1][:, 2], blocks[-1][:, 3]
    low, high = low_row + 0.5 * spacing, high_row - 0.5 * spacing
    middle = (count > 0) & (y > low + H_SHORT) & (y < high - H_SHORT)
    rate, offset = np.polyfit(y[middle], vx[middle], 1)
    stress = 0.5 * (bottom - top) / Lx
    print(f"couette: U = {U:g}, eta = {eta:g}: shear rate {rate:.6g} (no slip at the surfaces: "
          f"{2 * U / (high - low):.6g}), wall stress {stress:.6g}, viscosity {stress / rate:.6g} "
          f"({100 * (stress / rate / eta - 1):+.1f} %); the profile reaches -U, +U at "
          f"{(-U - offset) / rate:.3f}, {(U - offset) / rate:.3f}, the walls' surfaces at "
          f"{low:.3f}, {high:.3f}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
