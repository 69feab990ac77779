"""Stress of a perfect square SPAM lattice (rho = 1.4573, T = 0.8, m = 1, h = 5, H = 10), isotropic
and strained along y at fixed x: P_yy - P_xx against the strain."""
import numpy as np
from scipy.spatial import cKDTree
h, H, a, b, k, T, m = 5.0, 10.0, 2.0, 0.5, 1.0, 0.8, 1.0
def w(r, s):
    q = r / s; return np.where(q < 1, 5 / (np.pi * s * s) * (1 + 3 * q) * (1 - q) ** 3, 0.0)
def dw(r, s):
    q = r / s; return np.where(q < 1, 5 / (np.pi * s ** 3) * (-12 * q * (1 - q) ** 2), 0.0)
def stress(ax, ay, n=36):
    x = np.array([(i * ax, j * ay) for i in range(n) for j in range(n)]) + 0.1
    L = np.array([n * ax, n * ay])
    t = cKDTree(x, boxsize=L)
    p_ = t.query_pairs(H, output_type="ndarray"); i, j = p_[:, 0], p_[:, 1]
    d = x[i] - x[j]; d -= L * np.round(d / L); r = np.hypot(*d.T)
    rho = np.full(len(x), m * w(0.0, h))
    np.add.at(rho, i, m * w(r, h)); np.add.at(rho, j, m * w(r, h))
    p = rho * k * T / (1 - b * rho)
    f = (-m * m * (p[i] / rho[i] ** 2 + p[j] / rho[j] ** 2) * dw(r, h) + 2 * a * m * m * dw(r, H))[:, None] * d / r[:, None]
    V = L[0] * L[1]
    return (d[:, 0] * f[:, 0]).sum() / V, (d[:, 1] * f[:, 1]).sum() / V, rho.mean()
a0 = (1 / 1.4573) ** 0.5
for eps in (0.0, 0.001, 0.003, -0.003):
    pxx, pyy, rho = stress(a0, a0 * (1 + eps))
    print(f"strain_y {eps:+.3f}: rho_i {rho:.5f} P_xx {pxx:.5f} P_yy {pyy:.5f} P_yy - P_xx {pyy - pxx:+.5f}")
# isotropic expansion for comparison
for eps in (0.003,):
    pxx, pyy, rho = stress(a0 * (1 + eps), a0 * (1 + eps))
    print(f"isotropic {eps:+.3f}: rho_i {rho:.5f} P_xx {pxx:.5f} P_yy {pyy:.5f}")
