"""Pairing in a drop: python3 drop_pairing.py final.dump (atoms within 10 of the centre of mass)."""
import sys; sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from scipy.spatial import cKDTree
from spam_analysis import lammpsio
s = lammpsio.read_dump(sys.argv[1])[-1]
x = np.column_stack([s["x"], s["y"]]); m = s["mass"]
c = (m[:, None] * x).sum(0) / m.sum()
dist, idx = cKDTree(x).query(x, k=2); nn = dist[:, 1]
rho = s["c_spam[1]"]
core = np.hypot(*(x - c).T) < 10
a0 = (m[0] / np.median(rho[core])) ** 0.5
print(f"{sys.argv[1]}: N {len(x)}, core (r < 10) {core.sum()} atoms, rho_i median {np.median(rho[core]):.4f}, a0 {a0:.4f}")
print("  nearest/a0 quantiles 5,25,50,75,95 %:", np.round(np.percentile(nn[core] / a0, [5, 25, 50, 75, 95]), 3),
      " paired (< 0.5 a0):", np.mean(nn[core] < 0.5 * a0).round(3))
