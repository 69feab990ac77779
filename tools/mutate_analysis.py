#!/usr/bin/env python3
"""Break python/spam_analysis on purpose and check that its tests go red (the pure-Python tests
of the library, TEST, or the test file a mutation names, e.g. test_slab.py).

Each mutation edits one place of the package, runs the analysis tests (pure Python, a few
seconds, no LAMMPS) and restores the file.  A mutation that leaves the tests green is reported
as SURVIVED and the script exits 1.  Not part of tools/test.sh.

    /usr/bin/python3 tools/mutate_analysis.py          # all mutations
    /usr/bin/python3 tools/mutate_analysis.py maxwell  # the ones whose name contains "maxwell"
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PKG = "python/spam_analysis/"
DRIVER = PKG + "reproduce/"
VDW, IO, FITS, PAPER = PKG + "vdw.py", PKG + "lammpsio.py", PKG + "fits.py", PKG + "paper.py"
SLAB, FIG6, A3D = PKG + "slab.py", DRIVER + "analysis_fig6.py", DRIVER + "analysis3d.py"
LAYERS, OUTPUTS = "unittest/python/test_layers.py", "unittest/python/test_outputs.py"
TH, TEST_TH = PKG + "theory.py", "unittest/python/test_theory.py"
TEST = [f"unittest/python/test_{m}.py" for m in ("vdw", "lammpsio", "fits", "figures", "paper", "reproduce_analysis")]

MUTATIONS = [
    # name, file, original text, broken text
    ("EOS: excluded area doubled", VDW, "return rho * (k * T / (1.0 - b * rho) - a * rho + theta)",
     "return rho * (k * T / (1.0 - 2 * b * rho) - a * rho + theta)"),
    ("EOS: cohesion halved", VDW, "return rho * (k * T / (1.0 - b * rho) - a * rho + theta)",
     "return rho * (k * T / (1.0 - b * rho) - 0.5 * a * rho + theta)"),
    ("Kelvin: the liquid at the vapour's pressure", VDW, "rl = _liquid_density(pg + jump, T, rho_2, a, b, k, theta)",
     "rl = _liquid_density(pg, T, rho_2, a, b, k, theta)"),
    ("free energy: sign of ln rho", VDW, "(np.log1p(-b * rho) - np.log(rho))", "(np.log1p(-b * rho) + np.log(rho))"),
    ("free energy: thermal part dropped", VDW, "k * T * (1.0 - np.log(T)) - k * T", "- k * T"),
    ("maxwell: mu with 2a rho", VDW, "+ k * T / (1.0 - b * rho) - a * rho", "+ k * T / (1.0 - b * rho) - 2 * a * rho"),
    ("maxwell: mu without 1/(1 - b rho)", VDW, "+ k * T / (1.0 - b * rho) - a * rho", "+ k * T - a * rho"),
    ("maxwell: loose outer tolerance", VDW, "math.log(p_hi), xtol=1e-14, rtol=1e-15))",
     "math.log(p_hi), xtol=1e-3, rtol=1e-15))"),
    ("maxwell: gas bracket too high", VDW, "math.log(p / (3.0 * k * T + 4.0 * theta))",
     "math.log(2 * p / (k * T + theta))"),
    ("critical point: spinodal temperature a instead of 2a", VDW,
     "return (2.0 * a * rho - theta) * (1.0 - b * rho) ** 2 / k", "return (a * rho - theta) * (1.0 - b * rho) ** 2 / k"),
    ("critical point: d2p/drho2 factor 2 dropped", VDW, "return 2.0 * b * k * T / (1.0 - b * np.asarray",
     "return b * k * T / (1.0 - b * np.asarray"),
    ("Laplace without R", VDW, "return (p_liquid - p_gas) * R", "return (p_liquid - p_gas) * R / 2"),
    ("Rayleigh 6 -> 3 in both directions", VDW, "return l * (l * l - 1) if dim == 2",
     "return l * (l * l - 1) / 2 if dim == 2"),
    ("Rayleigh inverse 6 -> 3", VDW, "rho_eff / rayleigh_factor(dim)\n", "rho_eff / (0.5 * rayleigh_factor(dim))\n"),
    ("equimolar: no r = 0 point", VDW, "    if r[0] > 0:\n        r = np.concatenate", "    if False:\n        r = np.concatenate"),
    ("equimolar: factor 2 dropped", VDW, "power = dim * integral / (rho_l - rho_g)",
     "power = integral / (rho_l - rho_g)"),
    ("log: warnings end the block", IO, 'if line.lstrip().startswith("WARNING"):', 'if False:'),
    ("log: loop time from the wrong field", IO, "loop_time = float(tokens[3])", "loop_time = float(tokens[5])"),
    ("dump: not sorted by id", IO, 'if "id" in names:', 'if False:'),
    ("ave/time: rows off by one", IO, "rows = body[i + 1:i + 1 + nrows]", "rows = body[i:i + nrows]"),
    ("fit: damping rate doubled in the model", FITS, "return c + A * np.exp(-rate * t) * np.cos(omega * t + phi)",
     "return c + A * np.exp(-2 * rate * t) * np.cos(omega * t + phi)"),
    ("fit: period error not converted from omega", FITS, '"tau": sig[3] * tau / omega', '"tau": sig[3]'),
    ("fit: the control run added instead of subtracted", FITS,
     "return np.asarray(L, float) - np.interp(", "return np.asarray(L, float) + np.interp("),
    ("fit xy: mean is the x period", FITS, "tau = 0.5 * (fx.tau + fy.tau)", "tau = fx.tau"),
    ("exponential: drift sign", FITS, "drift = (rates[1] - rates[0]) / (-slope)", "drift = (rates[0] - rates[1]) / (-slope)"),
    ("exponential: residual from the log-linear tau", FITS,
     "resid = np.max(np.abs(L - L0 * np.exp(-t / tau))) / abs(L0)", "resid = 0.0"),
    ("power law: 1/h instead of 1/h^2", FITS, "x = 1.0 / h ** 2", "x = 1.0 / h"),
    ("paper: deviation sign", PAPER, "return 100.0 * (float(run) - float(paper))", "return 100.0 * (float(paper) - float(run))"),
    ("paper: R = 21.7 recorded as the printed radius", PAPER, '"sec4_R": {"value": 22.2', '"sec4_R": {"value": 21.7'),
    ("paper: missing shown as 0", PAPER, '        return "—"\n    if isinstance(v, bool)', '        return "0"\n    if isinstance(v, bool)'),
    # Fig. 6 of the reproduction (analysis_fig6)
    ("fig6: error of the mean without 1/sqrt(n)", SLAB, "err = x.std(ddof=1) / np.sqrt(n) if n > 1",
     "err = x.std(ddof=1) if n > 1"),
    ("fig6: non-circular drops averaged in", FIG6, 'if d.get("state") == "circular drop" and "gamma" in d]',
     'if "gamma" in d]'),
    ("fig6: theory at h = 5 for every drop", FIG6, "theory_gamma(T, h, run", "theory_gamma(T, 5.0, run"),
    ("fig6: drops compared with the slab without the similarity scale", FIG6,
     'its_slab["gamma_excess"], s["gamma_h5"], "fig6"', 'its_slab["gamma_excess"], s["gamma"], "fig6"'),
    ("fig6: drops compared with the Lucy slab whatever their kernel", FIG6,
     'its_slab = slab_for(slab, s["T_set"], s["kernel"], s.get("m"))',
     'its_slab = slab_for(slab, s["T_set"], "lucy", s.get("m"))'),
    ("fig6: drops compared with a slab of another particle mass", FIG6,
     "math.isclose(m_s, m, rel_tol=SAME_MASS)", "True"),
    ("fig6: a disc's particle mass must equal the slab's exactly", FIG6,
     "math.isclose(m_s, m, rel_tol=SAME_MASS)", "m_s == m"),
    ("fig6: the jump at the surface of tension without the Tolman factor", FIG6,
     'd["gamma_jump"] * (1.0 - s["delta"] / d["R"])', 'd["gamma_jump"]'),
    ("fig6: similarity scale h/5 instead of 5/h", FIG6, 's[k + "_h5"] = UNITS_H / h * s[k]', 's[k + "_h5"] = h / UNITS_H * s[k]'),
    ("fig6: the theory row not scaled to h = 5", FIG6, 'theory = UNITS_H / s["h"] * s["gamma_theory"]',
     'theory = s["gamma_theory"]'),
    ("fig6: blocks over the whole run, not its averaging window", FIG6,
     'in_window = step > step[-1] - float(res.job.var("nave"))', "in_window = step >= 0"),
    ("fig6: interface width between 0 and rho_l", FIG6, 'r[ok], rho[ok], d["rho_g"], d["rho_l"]',
     'r[ok], rho[ok], 0.0, d["rho_l"]'),
    ("fig6: surface of tension at R_e + delta", FIG6, 'R_s = s["R"] - s["delta"]', 'R_s = s["R"] + s["delta"]'),
    ("fig6: drop radius of 2.5 interface widths", FIG6, "RADIUS_IN_WIDTHS = 5.0", "RADIUS_IN_WIDTHS = 2.5",
     "unittest/python/test_reproduce_resume.py"),
    ("fig6: the drops start as squares", FIG6, 'start="disc"', 'start="square"',
     "unittest/python/test_reproduce_resume.py"),
    ("fig6: the vapour's criterion on the liquid's density", FIG6, "m * self_density <= c.rho_gas",
     "m * self_density <= c.rho_liquid", "unittest/python/test_reproduce_resume.py"),
    ("fig6: drops sized by Lucy's interface whatever the kernel", FIG6,
     "theory.planar_interface(T, h=h, H=H, kernel=kernel).width", "theory.planar_interface(T, h=h, H=H).width"),
    ("fig6: the two drop series summarised together", FIG6,
     'ds = [d for d in drops if (d["series"], d["T_set"], d["h"], d["kernel"]) == (series, T, h, kernel)]',
     'ds = [d for d in drops if (d["T_set"], d["h"], d["kernel"]) == (T, h, kernel)]'),
    ("fig6: Kelvin's vapour from the jump gamma R", FIG6, 'jump = (run["dim"] - 1) * s["gamma_theory"] / s["R"]',
     'jump = (run["dim"] - 1) * s["gamma_theory"] * s["R"]'),
    ("fig6: the slab's vapour without Kelvin's rise", FIG6,
     'its_slab["rho_g"] * s["kelvin_rho_g"] / s["maxwell_rho_g"]', 'its_slab["rho_g"]'),
    ("fig6: a stopped drop's kernel from a log without pair_style", DRIVER + "analysis2d.py",
     '"kernel": setup.kernel if ran("kernel") else res.job.var("kernel"),', '"kernel": setup.kernel if out else None,'),
    ("fig6: a slab that did not run left out of the rows", FIG6,
     'R.append((f"Fig. 6: slab {tag}", "γ_excess", d["status"], "fig6"))', "pass"),
    ("slab: rows named by T alone", DRIVER + "analysis_slab.py", 'at = f"T = {d[\'T_set\']:g}{mass_label(d)}"',
     'at = f"T = {d[\'T_set\']:g}"'),
    ("fig6: the sized drops and slabs with Lucy's kernel", FIG6, 'SIZED_KERNEL = "wendland/c2"',
     'SIZED_KERNEL = "lucy"', "unittest/python/test_reproduce_resume.py"),
    ("fig6: the slabs at m = 1 whatever the drops' mass", FIG6,
     'c, m = vdw.coexistence(T), drop_size(T, kernel=kernel)["m"]', "c, m = vdw.coexistence(T), 1.0",
     "unittest/python/test_reproduce_resume.py"),
    ("fig6: the paper's drops held to the five widths", FIG6, 'if s["series"] == SIZED:', "if True:"),
    ("fig6: the paper's drops of twice its particles", FIG6, "T=T, N=PAPER_N,", "T=T, N=2 * PAPER_N,",
     "unittest/python/test_reproduce_resume.py"),
    ("figures: Fig. 6 drops the series past its markers", PKG + "figures.py",
     "in enumerate(series):", "in enumerate(series[:len(SERIES_MARKERS)]):", "unittest/python/test_figures.py"),
    ("report: Fig. 6's theory curves all Lucy's", DRIVER + "report.py",
     "dim=2, kernel=k) for t in Ts]", "dim=2) for t in Ts]", "unittest/python/test_figures.py"),
    ("report: Fig. 6's fig6 slabs left out", DRIVER + "report.py",
     'list(slabs.values()) + list(F6.get("slabs", {}).values())', "list(slabs.values())",
     "unittest/python/test_figures.py"),
    ("droppressure: P_xy term of P_rr - P_tt doubled", DRIVER + "droppressure.py", "+ 2.0 * xy * np.sin",
     "+ 4.0 * xy * np.sin", "unittest/python/test_droppressure.py"),
    ("droppressure: interfacial stress over 2 pi r^2", DRIVER + "droppressure.py",
     "(2.0 * np.pi * r[inside] ** (1 + power))", "(2.0 * np.pi * r[inside] ** (2 + power))",
     "unittest/python/test_droppressure.py"),
    ("fig6: the jump's error from the core's gamma", FIG6, 'for k in MECHANICAL_GAMMAS:\n                    s[k], s[k + "_err"] = mean_and_error([d[k] for d in ok])',
     'for k in MECHANICAL_GAMMAS:\n                    s[k], s[k + "_err"] = mean_and_error([d["gamma_mech" if k == "gamma_jump" else k] for d in ok])'),
    ("droppressure: core pressure over twice the area", DRIVER + "droppressure.py",
     "trace[core].sum() / (np.pi * r_core ** 2)", "trace[core].sum() / (2 * np.pi * r_core ** 2)",
     "unittest/python/test_droppressure.py"),
    # the planar slab (a name ending in .py: the test file that must fail)
    ("slab: tensor route without the 1/2 of two interfaces", SLAB,
     "return 0.5 * length * (np.asarray(p_normal)", "return length * (np.asarray(p_normal)", "unittest/python/test_slab.py"),
    ("slab: pressure = +stress / volume", SLAB, "p = -np.asarray(stress_sums, dtype=float)",
     "p = np.asarray(stress_sums, dtype=float)", "unittest/python/test_slab.py"),
    ("slab: 3d P_T from P_xx alone", SLAB, "return p_diag[..., :dim - 1].mean(axis=-1)",
     "return p_diag[..., 0]", "unittest/python/test_slab.py"),
    ("slab: excess with the vapour's anisotropy over the liquid's width", SLAB,
     "- w_l * d_l - (length - w_l) * d_v)", "- w_l * d_l - w_l * d_v)", "unittest/python/test_slab.py"),
    ("slab: drift error without the degrees of freedom", SLAB, "/ (len(x) - 2) / sxx)", "/ len(x) / sxx)",
     "unittest/python/test_slab.py"),
    ("3d late period: over the whole record", A3D, "LATE_START = 0.4 ", "LATE_START = 0.0 ",
     "unittest/python/test_reproduce_analysis.py"),
    ("3d late period: no signal-to-noise check", A3D, "signal > 3.0 and ", "signal > 0.0 and ",
     "unittest/python/test_reproduce_analysis.py"),
    ("3d late period: no antiphase check", A3D, "fit.antiphase and signal", "True and signal",
     "unittest/python/test_reproduce_analysis.py"),
    ("3d rotation: sizes mixed in one h scan", A3D, 'if "tau" in d and d["n"] == n]', 'if "tau" in d]',
     "unittest/python/test_reproduce_analysis.py"),
    ("3d rotation: c = tau h", A3D, "c=fit.tau * d[\"h\"] ** 2", "c=fit.tau * d[\"h\"]",
     "unittest/python/test_reproduce_analysis.py"),
    # the mean-field theory's kernels (kernel=)
    ("theory kernels: Lucy 3d normalisation 105/15", TH, "norm={2: (5.0, 1.0), 3: (105.0, 16.0)}",
     "norm={2: (5.0, 1.0), 3: (105.0, 15.0)}", TEST_TH),
    ("theory kernels: C2 2d normalisation 6/pi", TH, "norm={2: (7.0, 1.0), 3: (21.0, 2.0)}",
     "norm={2: (6.0, 1.0), 3: (21.0, 2.0)}", TEST_TH),
    ("theory kernels: C4 3d normalisation 495/30", TH, "norm={2: (9.0, 1.0), 3: (495.0, 32.0)}",
     "norm={2: (9.0, 1.0), 3: (495.0, 30.0)}", TEST_TH),
    ("theory kernels: C4 polynomial 35q^2/3 -> 35q^2/4", TH, "(1.0 + q * (6.0 + 35.0 / 3.0 * q))",
     "(1.0 + q * (6.0 + 35.0 / 4.0 * q))", TEST_TH),
    ("theory kernels: C2 2d projection, log coefficient 35/2 -> 17", TH,
     "+ 17.5 * (t ** 4 * (6.0 + t * t) * lg)", "+ 17.0 * (t ** 4 * (6.0 + t * t) * lg)", TEST_TH),
    ("theory kernels: C4 2d projection, t^8 term dropped", TH, "(2639.0 + 256.0 * t * t)",
     "(2639.0 + 0.0 * t * t)", TEST_TH),
    ("theory kernels: C2 3d projection (1 - t)^4", TH, "1.5 / h * (1.0 - t) ** 5",
     "1.5 / h * (1.0 - t) ** 4", TEST_TH),
    ("theory kernels: C4 3d projection 21t^3 -> 20t^3", TH, "(19.0 + 21.0 * t)))",
     "(19.0 + 20.0 * t)))", TEST_TH),
    ("theory kernels: C2 3d second moment h^2/16", TH, "m2={2: (5.0, 72.0), 3: (1.0, 15.0)}",
     "m2={2: (5.0, 72.0), 3: (1.0, 16.0)}", TEST_TH),
    ("theory kernels: C4 2d second moment 7/130", TH, "m2={2: (7.0, 132.0), 3: (2.0, 39.0)}",
     "m2={2: (7.0, 130.0), 3: (2.0, 39.0)}", TEST_TH),
    ("theory kernels: unknown names are Lucy's", TH, "        return _KERNELS[kernel]",
     "        return _KERNELS.get(kernel, _KERNELS[\"lucy\"])", TEST_TH),
    ("theory kernels: Wendland's 3d band at Lucy's kh = 9", TH,
     "band={2: 12.0, 3: 12.0}),             # W-hat > 0",
     "band={2: 12.0, 3: 9.0}),             # W-hat > 0", TEST_TH),
    ("theory kernels: w_h always Lucy's in the planar solver", TH,
     "self.Wh = kernel_transform(self.k, h, dim, kernel=kernel)",
     "self.Wh = kernel_transform(self.k, h, dim)", TEST_TH),
    ("theory kernels: w_H always Lucy's in the planar solver", TH,
     "self.WH = kernel_transform(self.k, H, dim, kernel=kernel)",
     "self.WH = kernel_transform(self.k, H, dim)", TEST_TH),
    ("theory kernels: Tolman's first moments with Lucy's kernel", TH,
     "derivative=True, kernel=it.kernel)", "derivative=True)", TEST_TH),
    ("theory kernels: square gradient's m2(h) Lucy's", TH, "- second_moment(h, dim, kernel) * k",
     "- second_moment(h, dim) * k", TEST_TH),
    ("theory kernels: C4 3d projection at h = 5 whatever the range", TH,
     "55.0 / (32.0 * h) * (1.0 - t) ** 7", "55.0 / (32.0 * 5.0) * (1.0 - t) ** 7",
     TEST_TH + "::test_wendland_gamma_scales_with_the_kernel_ranges"),
    ("theory kernels (the transform alone): C2 2d projection's log coefficient", TH,
     "+ 17.5 * (t ** 4 * (6.0 + t * t) * lg)", "+ 17.4 * (t ** 4 * (6.0 + t * t) * lg)",
     TEST_TH + "::test_fourier_transform_sign"),
    ("theory kernels (the real-space check alone): w_H Lucy's", TH,
     "self.WH = kernel_transform(self.k, H, dim, kernel=kernel)",
     "self.WH = kernel_transform(self.k, H, dim)",
     TEST_TH + "::test_wendland_gamma_against_a_real_space_minimisation"),
    ("theory kernels (the real-space check alone): C4 3d projection 21t^3 -> 20.9t^3", TH,
     "(19.0 + 21.0 * t)))", "(19.0 + 20.9 * t)))",
     TEST_TH + "::test_wendland_gamma_against_a_real_space_minimisation"),
    ("theory kernels: the drop's kernels Lucy's", TH,
     "Wh, WH = kernel_transform(q, h, 3, kernel=kernel), kernel_transform(q, H, 3, kernel=kernel)",
     "Wh, WH = kernel_transform(q, h, 3), kernel_transform(q, H, 3)", TEST_TH),
    # the named outputs (test_outputs.py)
    ("outputs: R and gamma swapped in compute spam/radial's table", PKG + "outputs.py",
     '"spam/radial": ("rho_l", "rho_g", "R", "p_l", "p_g", "gamma")',
     '"spam/radial": ("rho_l", "rho_g", "gamma", "p_l", "p_g", "R")', OUTPUTS),
    ("outputs: a missing column read as zeros", PKG + "outputs.py", "        except KeyError:\n            continue\n",
     "        except KeyError:\n            return 0.0 * next(iter(table.values()))\n", OUTPUTS),
    ("outputs: the examples' named thermo columns not read", PKG + "outputs.py",
     "return COLUMN[style][VECTOR[style].index(name)], positional", "return (positional,)", OUTPUTS),
    ("outputs: old logs' positional thermo columns not read", PKG + "outputs.py",
     "return COLUMN[style][VECTOR[style].index(name)], positional",
     "return (COLUMN[style][VECTOR[style].index(name)],)", OUTPUTS),
    ("outputs: the examples' E_kin and E_int names swapped", PKG + "outputs.py",
     '"spam/rk4": ("E_kin", "E_int",', '"spam/rk4": ("E_int", "E_kin",', OUTPUTS),
    ("outputs: an old log's column not found under its position", PKG + "outputs.py",
     'return name, f"{PREFIX[_kind(style)]}_{EXAMPLE_ID[style]}[{names.index(name) + 1}]"',
     'return name, f"{PREFIX[_kind(style)]}_{EXAMPLE_ID[style]}[{names.index(name)}]"', OUTPUTS),
    ("outputs: the first of two computes of a style taken", PKG + "outputs.py", "        if len(ids) != 1:",
     "        if not ids:", OUTPUTS),
    ("outputs: the rk4 mean T read by its position again", DRIVER + "analysis2d.py",
     'outputs.value(a, out.vector("spam/rk4", "T"), path.name)', 'outputs.value(a, "f_int[5]", path.name)', OUTPUTS),
    # the LAMMPS packages the examples declare (test_dependencies.py)
    ("dependencies: the rotation's EXTRA-FIX not declared", "examples/rotation/in.rotation",
     "(atom_style sph) and EXTRA-FIX\n# (fix addtorque).", "(atom_style sph).", "unittest/python/test_dependencies.py"),
    ("dependencies: DPD-BASIC left out of the plugin's notes", "plugin/CMakeLists.txt",
     "DPD-BASIC for -var kTnoise", "and for -var kTnoise", "unittest/python/test_dependencies.py"),
    # --plan's time per group (test_reproduce_plan.py)
    ("plan: a finished run timed from the table", DRIVER + "timings.py", "            if done is not None:",
     "            if False:", "unittest/python/test_reproduce_plan.py"),
    ("plan: a group's time not scaled by its steps", DRIVER + "timings.py", "cpu += rate * job.steps",
     "cpu += cpu_meas", "unittest/python/test_reproduce_plan.py"),
    ("plan: the wall time not divided over the cores", DRIVER + "timings.py",
     "{clock(t.cpu):>12s} {clock(t.cpu / cores):>12s}", "{clock(t.cpu):>12s} {clock(t.cpu):>12s}",
     "unittest/python/test_reproduce_plan.py"),
    ("outputs: spam/shape's 3d entries in 2d", PKG + "outputs.py",
     "if self.setup.dimension == 2 and style in VECTOR_2D:", "if False:", OUTPUTS),
    ("run parameters: the slab's theory at a literal h, H and dim again", DRIVER + "analysis_slab.py",
     'surface_tension(T, **d["model"])', 'surface_tension(T, h=5.0, H=10.0, dim=2)',
     "unittest/python/test_run_parameters.py"),
    ("run parameters: the first echo of a command taken", PKG + "lammpsio.py",
     '        if "${" in line or "$(" in line:      # echoed before its variables were substituted\n            continue\n',
     "", OUTPUTS),
    ("run parameters: H not 2h by default", PKG + "lammpsio.py", 'float(kw.get("H", 2.0 * h))', 'float(kw.get("H", h))',
     OUTPUTS),
    # the runner's stateless fixes from the package (test_stage_fixes.py)
    ("stage fixes: a second list in the runner again", DRIVER + "lmprun.py",
     'RESTART_COMPLETE = frozenset({"spam/rk4", "nve",', 'RESTART_COMPLETE = frozenset({"spam/rk4", "addforce", "nve",',
     "unittest/python/test_stage_fixes.py"),
    ("stage fixes: the package not asked", DRIVER + "lmprun.py",
     '        return frozenset(lmp.extract_variable("_stage_fixes").split())', '        return frozenset()',
     "unittest/python/test_stage_fixes.py"),
    # the fluctuations' KB from the run's log, and theta = KB T/m
    ("setup: fix spam/rk4 fluctuations KB not read", IO,
     '        return float(words[words.index("fluctuations") + 1])', '        return 0.0', OUTPUTS),
    ("setup: theta without the mass", IO, "return self.kb * T / self.mass if self.kb > 0.0 else 0.0",
     "return self.kb * T if self.kb > 0.0 else 0.0", OUTPUTS),
    ("oscillation: the dpd/tstat T_kin taken for a run with fluctuations", A3D,
     "    if setup.kb > 0.0:\n        return setup.kb * d[\"T\"]", "    if False:\n        return setup.kb * d[\"T\"]",
     OUTPUTS),
    # the layers of python/ (test_layers.py) and the installed package (test_install.py)
    ("layers: an import cycle through a function-level import", DRIVER + "scripts.py",
     "from .. import vdw\n", "from .. import vdw\n\n\ndef _jobs():\n    from . import jobs\n    return jobs\n", LAYERS),
    ("layers: a library module imports the driver", SLAB, "from .lammpsio import _text",
     "from .reproduce import scripts  # noqa: F401\nfrom .lammpsio import _text", LAYERS),
    ("layers: a test module imports another again", "unittest/python/test_omp.py",
     "from helpers import DUMP, DYNAMICS, TOL, final_state", "from test_parallel import DUMP, DYNAMICS, TOL, final_state",
     LAYERS + "::test_no_test_module_imports_another"),
    ("install: the example scripts not packaged", "python/pyproject.toml",
     '"spam_analysis.reproduce" = ["examples/*/in.*"]', '"spam_analysis.reproduce" = []',
     "unittest/python/test_install.py"),
    ("theory: equimolar Laplace gamma with Tolman's surface-of-tension correction", TH,
     "return gamma_inf * (1.0 - (dim - 2) * delta / np.asarray(R, float))",
     "return gamma_inf * (1.0 - (dim - 1) * delta / np.asarray(R, float))", TEST_TH),
    # the manual and the README (not the library, but Python-checked text)
    ("manual: any :doc: target sent to LAMMPS's manual", "doc/_ext/lammps_manual.py",
     "if pages is not None and target not in pages:", "if False:",
     "unittest/python/test_docs.py::test_lammps_page_resolves_and_typo_fails"),
    ("manual: LAMMPS's lexer not registered", "doc/_ext/lammps_manual.py",
     'lexers["LAMMPS"] = LAMMPSLexer.LAMMPSLexer(startinline=True)\n            return',
     "pass", "unittest/python/test_docs.py::test_lammps_code_blocks_are_highlighted"),
    ("README: first input without its averaged gamma", "README.md",
     "fix             avg all ave/time", "#ix             avg all ave/time",
     "unittest/python/test_readme.py"),
    ("user pages: a dated entry in the guide", "doc/guide/limitations.md",
     "# Known limitations of the method\n", "# Known limitations of the method (17 Dec 2026)\n",
     "unittest/python/test_user_pages.py"),
]


def main(filters):
    # no bytecode caches: a mutated file and its restored original can share size and mtime
    env = dict(os.environ, SPAM_BUILD=os.environ.get("SPAM_BUILD", str(REPO / "build")),
               PYTHONDONTWRITEBYTECODE="1")
    for cache in (REPO / PKG / "__pycache__", REPO / DRIVER / "__pycache__"):
        shutil.rmtree(cache, ignore_errors=True)
    survived = []
    for name, rel, old, new, *tests in MUTATIONS:
        if filters and not any(f in name for f in filters):
            continue
        path = REPO / rel
        text = path.read_text()
        if text.count(old) != 1:
            print(f"STALE     {name}: original text found {text.count(old)} times in {rel}")
            survived.append(name)
            continue
        try:
            path.write_text(text.replace(old, new))
            proc = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *(tests or TEST)],
                                  cwd=REPO, env=env, capture_output=True, text=True)
        finally:
            path.write_text(text)
        failed = proc.returncode != 0
        first = [ln.split()[1].split("::")[-1] for ln in proc.stdout.splitlines() if ln.startswith("FAILED")]
        print(f"{'caught  ' if failed else 'SURVIVED'}  {name}" + (f"  ({first[0]})" if first else ""))
        if not failed:
            survived.append(name)
    print(f"{len(survived)} survived" if survived else "all caught")
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
