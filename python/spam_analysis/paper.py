"""The paper's reported numbers and a Markdown table "paper vs this run".

PAPER maps a short key to {"value", "where", "note"}: what Nugent & Posch (2000) print, in their
reduced units (m = 1, a = 2, b = 1/2, k = 1 unless stated).  Values marked "derived" in their
note are not printed in the paper but follow from printed ones.
"""
import math

_R_MASS = math.sqrt(2500 / (math.pi * 1.69))  # equimolar radius of N = 2500, m = 1 at rho = 1.69

PAPER = {
    "T_c": {"value": 32 / 27, "where": "Sec. III", "note": "vdW critical temperature (Fig. 1 caption: 1.19)"},
    "rho_c": {"value": 2 / 3, "where": "Sec. III", "note": "vdW critical density"},
    "p_c": {"value": 8 / 27, "where": "Sec. III", "note": "vdW critical pressure"},
    "fig1_T": {"value": (0.2, 0.6, 0.87, 1.05), "where": "Fig. 1",
               "note": "drop temperatures; N = 2500, L = 50, h = 5, H = 10; (b) not fully equilibrated"},
    "fig2_T": {"value": 0.91, "where": "Figs. 2-4", "note": "drop temperature of the radial profiles"},
    "fig6_rel_err": {"value": 0.15, "where": "Fig. 6", "note": "estimated uncertainty of gamma(T)"},
    "sec4_T": {"value": 0.54, "where": "Sec. IV", "note": "temperature of the drop that is deformed"},
    "sec4_rho_l": {"value": 1.69, "where": "Sec. IV",
                   "note": "liquid density of the T = 0.54 drop; Eq. (12) gives p(1.69, 0.54) = 0.176, "
                           "and p = 0.19 at rho = 1.691 (vdW coexistence: 1.679)"},
    "sec4_R": {"value": 22.2, "where": "Sec. IV", "note": "equimolar radius as printed"},
    "sec4_R_mass": {"value": _R_MASS, "where": "Sec. IV (derived)",
                    "note": "sqrt(N m / (pi rho_l)) with N = 2500, m = 1, rho_l = 1.69, no vapour"},
    "sec4_p_g": {"value": 0.0, "where": "Sec. IV", "note": "no particles in the vapour"},
    "sec4_dp": {"value": 0.19, "where": "Sec. IV", "note": "p_l - p_g"},
    "sec4_gamma": {"value": 4.2, "where": "Sec. IV", "note": "Laplace, Eq. (16); 0.19 x 22.2 = 4.22"},
    "fig7_e": {"value": 0.55, "where": "Sec. IV, Eq. (18)", "note": "eccentricity parameter, phi = e pi"},
    "fig7_tau": {"value": 168.0, "where": "Fig. 7", "note": "oscillation period; eta = eta_v = 0, kappa = 5"},
    "fig7_gamma_tau": {"value": 4.1, "where": "Sec. IV, Eq. (19)",
                       "note": "Eq. (19) with tau = 168, rho = 1.69 gives 4.31 for R = 22.2, "
                               "4.03 for R = 21.7"},
    "fig1_Hh": {"value": "fails", "where": "Sec. III",
                "note": "with H = h the particles form an impenetrable interface and low temperatures "
                        "give negative particle temperatures, terminating the run"},
    "fig8_aspect": {"value": 5.0, "where": "Fig. 8", "note": "initial aspect ratio 'close to 5'"},
    "appendix_c": {"value": 1.1e5, "where": "Appendix", "note": "tau = c/h^2 for N = 900"},
    "fig11_c": {"value": 107100.0, "where": "Fig. 11 caption", "note": "the same fit, more digits"},
    "appendix_exponent": {"value": 2.0, "where": "Appendix (derived)",
                          "note": "tau = c/h^2: the exponent of h is 2"},
    "appendix_tau_h15": {"value": 107100.0 / 15.0 ** 2, "where": "Fig. 11 (derived)",
                         "note": "c/h^2 at h = 15 with c = 107100"},
    "appendix_eta_ratio": {"value": 2.0, "where": "Appendix (derived)",
                           "note": "tau strictly proportional to 1/eta: tau(eta/2)/tau(eta) = 2"},
    "appendix_m_900": {"value": 2.778, "where": "Appendix", "note": "particle mass for N = 900 (2500/900)"},
    "appendix_h_range": {"value": (5, 15), "where": "Appendix", "note": "smoothing lengths of Figs. 10, 11"},
}

# the paper's run parameters, for drivers that write input scripts
SETUP = {
    "drop": {"N": 2500, "m": 1.0, "L": 50.0, "h": 5.0, "H": 10.0, "eta": 1.0, "eta_v": 0.1,
             "kappa": 5.0, "dt": 0.05, "a": 2.0, "b": 0.5, "k": 1.0},
    "oscillation": {"T": 0.54, "e": 0.55, "eta": 0.0, "eta_v": 0.0, "kappa": 5.0},
    "appendix": {"eos": "p = rho^2 - 1", "s": 1.0, "H_over_h": 2.0, "eta": 5.0, "eta_v": 1.0,
                 "kappa": 5.0, "T_i": 1.0, "total_mass": 2500.0, "h_fig9": 15.0,
                 "N_fig9": (100, 2500), "N_fig10": 900},
}


def _missing(v):
    return v is None or (isinstance(v, float) and math.isnan(v))


def _fmt(v):
    if _missing(v):
        return "—"
    if isinstance(v, bool) or isinstance(v, (int, str)):
        return str(v)
    if isinstance(v, (tuple, list)):
        return ", ".join(_fmt(x) for x in v)
    return f"{float(v):.4g}"


def deviation(paper, run):
    """(run - paper)/|paper| in percent; None if either is missing or not a number; for
    paper = 0 the absolute difference is returned as a string."""
    if _missing(paper) or _missing(run) or isinstance(paper, (str, tuple, list)) \
            or isinstance(run, (str, tuple, list)):
        return None
    if paper == 0:
        return f"Δ = {float(run):+.3g}"
    return 100.0 * (float(run) - float(paper)) / abs(float(paper))


def row(key, run, quantity=None):
    """A table row for PAPER[key]: (quantity, paper value, run value, where)."""
    entry = PAPER[key]
    return (quantity or key, entry["value"], run, entry["where"])


def paper_table(rows):
    """Markdown table | quantity | paper | this run | deviation | from rows of
    (quantity, paper, run) or (quantity, paper, run, where); a 'where' column is added if any
    row has one.  Missing values (None, nan) print as '—'."""
    rows = [tuple(r) for r in rows]
    where = any(len(r) > 3 for r in rows)
    head = ["quantity", "paper", "this run", "deviation"] + (["where"] if where else [])
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        q, p, v = r[:3]
        d = deviation(p, v)
        dtxt = "—" if d is None else d if isinstance(d, str) else f"{d:+.1f} %"
        cells = [str(q), _fmt(p), _fmt(v), dtxt] + ([r[3] if len(r) > 3 else ""] if where else [])
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"
