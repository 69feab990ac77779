"""Summary of one in.slab run directory: python3 analyse.py DIR [T] [dim] [margin]"""
import sys
sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from spam_analysis import slab, vdw

d = sys.argv[1]
T = float(sys.argv[2]) if len(sys.argv) > 2 else 0.8
dim = int(sys.argv[3]) if len(sys.argv) > 3 else 2
margin = float(sys.argv[4]) if len(sys.argv) > 4 else 15.0
co = vdw.coexistence(T)
dt = float(sys.argv[5]) if len(sys.argv) > 5 else 0.1
r = slab.read_run(d, dim=dim, dt=dt)
print(f"# {d}: coexistence rho_g {co.rho_gas:.5f} rho_l {co.rho_liquid:.5f} p_sat {co.p_sat:.5f}")
print("gamma blocks (t, gamma, P_N, P_T, T):")
for row in zip(r.t, r.gamma_blocks, r.pn_blocks, r.pt_blocks, r.T_blocks):
    print("  %7.1f %8.4f %9.5f %9.5f %7.4f" % row)
print("profile blocks: t, gamma_prof, gamma_excess, D_liq, D_vap, rho_l, rho_g, <rho_i>_vap, P_N vap, P_N liq, flat, T_liq, T_vap, edges")
gxs = []
for k, step in enumerate(r.profile_steps):
    b = slab.bulk_densities(r.n, r.rho[k], margin)
    pnv = r.P_N[k][b.vapour_mask].mean(); pnl = r.P_N[k][b.liquid_mask].mean()
    ri = np.nansum(r.rho_i[k][b.vapour_mask] * r.count[k][b.vapour_mask]) / r.count[k][b.vapour_mask].sum()
    diff = r.P_N[k] - r.P_T[k]
    gx = slab.gamma_excess(r.n, r.P_N[k], r.P_T[k], r.n[1] - r.n[0], b)
    wl = b.edges[1] - b.edges[0]; L = len(r.n) * (r.n[1] - r.n[0])
    egx = 0.5 * np.hypot(wl * diff[b.liquid_mask].std(ddof=1) / np.sqrt(b.liquid_mask.sum()),
                         (L - wl) * diff[b.vapour_mask].std(ddof=1) / np.sqrt(b.vapour_mask.sum()))
    gxs.append((step * dt, gx, egx))
    print("  %7.1f %8.4f %8.4f %8.5f %8.5f %8.5f %8.5f %8.5f %9.5f %9.5f %6.3f %7.4f %7.4f %s" % (
        step * dt, r.gamma_profile[k], gx, diff[b.liquid_mask].mean(), diff[b.vapour_mask].mean(), b.rho_liquid, b.rho_vapour, ri, pnv, pnl,
        slab.flatness(r.P_N[k], co.p_sat), np.nanmean(r.T_i[k][b.liquid_mask]),
        np.nanmean(r.T_i[k][b.vapour_mask]), np.round(b.edges, 2)))
gxs = np.array(gxs)
print("gamma_excess error from the scatter of the bulk bins (last block): +- %.4f" % gxs[-1, 2])
for start in (0.0, 500.0, 1000.0):
    sel = r.t > start
    if sel.sum() > 3:
        g = slab.block_average(r.gamma_blocks[sel]); pn = slab.block_average(r.pn_blocks[sel])
        dr = slab.drift(r.t[sel], r.gamma_blocks[sel])
        g4 = slab.block_average(r.gamma_blocks[sel], nblocks=4)
        print(f"t > {start}: gamma {g.mean:.4f} +- {g.stderr:.4f} (n={g.n}; 4 blocks: +- {g4.stderr:.4f}), "
              f"drift {dr.slope*1000:.4f} +- {dr.stderr*1000:.4f} per 1000, P_N {pn.mean:.5f} +- {pn.stderr:.5f}")
