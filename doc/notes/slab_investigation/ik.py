"""Method-of-planes P_N(y) of a final.dump of in.slab (2d), from the pair forces of spam/vdw at
rest: f_ij = [-m_i m_j (p_i/rho_i^2 + p_j/rho_j^2) w_h'(r) + 2a m_i m_j w_H'(r)] r_hat_ij,
p = rho k T / (1 - b rho) (viscous stress left out: the slab is nearly at rest).
usage: ik.py DIR [h H]"""
import sys
sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from scipy.spatial import cKDTree
from spam_analysis import slab, lammpsio, vdw

d = sys.argv[1]
h = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
H = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
a, b, k = 2.0, 0.5, 1.0
snap = lammpsio.read_dump(f"{d}/final.dump")[-1]
lo, hi = slab.read_box(f"{d}/log.lammps")
L = (hi - lo)[:2]
x = np.column_stack([snap["x"], snap["y"]]) - lo[:2]
x %= L
m, rho, T = snap["mass"], snap["c_spam[1]"], snap["c_spam[2]"]
p = rho * k * T / (1 - b * rho)
# copies along x so that the tiled period exceeds 2H (LAMMPS counts every image within H)
ntile = 1 if L[0] > 2 * H else 2 * int(np.ceil(H / L[0])) + 1
N = len(x)
xt = np.vstack([x + [c * L[0], 0.0] for c in range(ntile)])
Lt = np.array([ntile * L[0], L[1]])
tree = cKDTree(xt, boxsize=Lt)
pairs = tree.query_pairs(H, output_type="ndarray")
it, jt = pairs[:, 0], pairs[:, 1]
# each pair of the periodic system appears ntile times among the tiled pairs: weight 1/ntile
wgt = np.full(len(it), 1.0 / ntile)
i, j = it % N, jt % N
dx = xt[it] - xt[jt]
dx -= Lt * np.round(dx / Lt)
r = np.hypot(dx[:, 0], dx[:, 1])
def dw(r, s):
    q = r / s
    return np.where(q < 1, 5.0 / (np.pi * s ** 3) * (-12.0 * q * (1 - q) ** 2), 0.0)
fmag = -m[i] * m[j] * (p[i] / rho[i] ** 2 + p[j] / rho[j] ** 2) * dw(r, h) + 2 * a * m[i] * m[j] * dw(r, H)
f = (wgt * fmag)[:, None] * dx / r[:, None]          # force on i from j (weighted)
V = L[0] * L[1]
vir = np.array([np.sum(dx[:, 0] * f[:, 0]), np.sum(dx[:, 1] * f[:, 1])])
kin = np.array([np.sum(m * snap["vx"] ** 2), np.sum(m * snap["vy"] ** 2)])
P = (vir + kin) / V
print(f"global from pairs: P_xx {P[0]:.6f} P_yy {P[1]:.6f} gamma {0.5 * L[1] * (P[1] - P[0]):.5f} (kinetic part of gamma {0.5*L[1]*(kin[1]-kin[0])/V:.5f})")
# planes y0: pairs whose segment crosses y0 (i at y_i, j at y_i - dy)
planes = np.arange(0.0, L[1], 1.0)
yi = xt[it, 1]
yj = yi - dx[:, 1]
pn = []
for y0 in planes:
    # crossing if y0 lies between yj and yi, periodically: shift y0 into [min, min+L)
    ymin = np.minimum(yi, yj); ymax = np.maximum(yi, yj)
    y0s = y0 + L[1] * np.floor((ymax - y0) / L[1])       # the image of y0 just below ymax
    cross = (y0s > ymin) & (y0s <= ymax)
    sgn = np.sign(dx[cross, 1])                           # +1 if i above
    pn.append(np.sum(sgn * f[cross, 1]) / L[0])
pn = np.array(pn) + kin[1] / V    # kinetic part spread uniformly (small)
co = vdw.coexistence(0.8)
yc = planes + lo[1]
print(f"P_N (method of planes, {len(planes)} planes): mean {pn.mean():.6f} min {pn.min():.6f} max {pn.max():.6f} "
      f"flatness {slab.flatness(pn, co.p_sat):.4f}; mean over planes vs global P_yy: {pn.mean() - P[1]:.2e}")
for lo_, hi_ in ((-70, -40), (-40, -15), (-15, 15), (15, 40), (40, 70)):
    s = (yc >= lo_) & (yc < hi_)
    print(f"  y in [{lo_},{hi_}): P_N {pn[s].mean():.6f} +- {pn[s].std():.6f}")
np.savetxt(f"{d}/pn_mop.txt", np.column_stack([yc, pn]), header="y P_N(method of planes)")
# Irving-Kirkwood P_T(y): each pair's x f_x spread uniformly along its segment's y extent
dbin = 2.0
edges = np.arange(0.0, L[1] + 1e-9, dbin)
nb = len(edges) - 1
ya, yb = np.minimum(yi, yj), np.maximum(yi, yj)
wxx = dx[:, 0] * f[:, 0]
pt_ik = np.zeros(nb)
span = yb - ya
flat_pairs = span < 1e-9
for shift in (-L[1], 0.0, L[1]):
    lo_ = np.clip(ya[:, None] + shift, edges[None, :-1], edges[None, 1:])
    hi_ = np.clip(yb[:, None] + shift, edges[None, :-1], edges[None, 1:])
    frac = np.where(flat_pairs[:, None], 0.0, (hi_ - lo_) / np.where(flat_pairs, 1.0, span)[:, None])
    pt_ik += (frac * wxx[:, None]).sum(axis=0)
    ym = ya[flat_pairs] + shift
    k = np.floor(ym / dbin).astype(int)
    ok = (k >= 0) & (k < nb)
    np.add.at(pt_ik, k[ok], wxx[flat_pairs][ok])
pt_ik = pt_ik / (L[0] * dbin) + kin[0] / V
print(f"IK P_T: box mean {pt_ik.mean():.6f} vs global P_xx {P[0]:.6f}")
centres = edges[:-1] + 0.5 * dbin + lo[1]
pn_bins = np.interp(centres, yc, pn)      # P_N is flat: its value at the bin centres
rho_prof = np.histogram(x[:, 1], bins=edges, weights=m)[0] / (L[0] * dbin)
bulk = slab.bulk_densities(centres, rho_prof, 15.0)
diff = pn_bins - pt_ik
print(f"IK bulk P_N - P_T: liquid {diff[bulk.liquid_mask].mean():.5f} +- {diff[bulk.liquid_mask].std():.5f}, "
      f"vapour {diff[bulk.vapour_mask].mean():.5f} +- {diff[bulk.vapour_mask].std():.5f}")
print(f"IK gamma: profile {slab.gamma_from_profile(pn_bins, pt_ik, dbin):.5f}, "
      f"excess {slab.gamma_excess(centres, pn_bins, pt_ik, dbin, bulk):.5f}")
np.savetxt(f"{d}/ik_profile.txt", np.column_stack([centres, rho_prof, pn_bins, pt_ik]), header="y rho P_N P_T (IK, one snapshot)")
