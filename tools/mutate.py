#!/usr/bin/env python3
"""Break the physics on purpose and check that the tests guarding it go red.

Each mutation edits one line of src/SPAM, rebuilds build/ (incrementally), runs the tests that
guard it, and restores the source.  A mutation that leaves its tests green is reported as
SURVIVED and the script exits 1.  Not part of tools/test.sh (it rebuilds several times).

    python3 tools/mutate.py            # all mutations
    python3 tools/mutate.py cohesion   # the ones whose name contains "cohesion"
    python3 tools/mutate.py radial     # compute spam/radial (and the drop centre it shares)
    python3 tools/mutate.py harness    # LAMMPS's force-style harness (YAML tests)
"""
import os
import signal
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PAIR = "src/SPAM/pair_spam_vdw.cpp"
FIX = "src/SPAM/fix_spam_rk4.cpp"
KERNEL = "src/SPAM/spam_kernel.h"
OMP = "src/OPENMP/pair_spam_vdw_omp.cpp"
RADIAL = "src/SPAM/compute_spam_radial.cpp"
SHAPE = "src/SPAM/compute_spam_shape.cpp"
CENTER = "src/SPAM/spam_center.cpp"
TEMP = "src/SPAM/compute_spam_temp.cpp"
SPAMTEMP = "src/SPAM/spam_temp.cpp"
RANDOM = "src/SPAM/spam_random.h"
SIMD = "src/SPAM/spam_simd.h"
PLUGIN = "plugin/spamplugin.cpp"    # built in build/plugin (tools/build-plugin.sh), not in build/
PY = "unittest/python/"
WETTING = "python/spam_analysis/wetting.py"
WALL_THEORY = "python/spam_analysis/wall_theory.py"
SHEAR_WAVE_FIT = "examples/diagnostics/shear_wave_fit.py"
ANALYSIS3D = "python/spam_analysis/reproduce/analysis3d.py"
DROPS = "examples/drops/in.drops"

# patterns that occur in more than one pass, pinned down by their indentation and neighbours
COHESION_WORK = "      const double work = 0.5 * dot<DIM>(fij, dv);"
COHESION_WORK_2A = ("      double ddv = 0.0;\n"
                    "      for (int c = 0; c < DIM; c++) ddv += near_del[c][k] * dv[c];\n"
                    "      const double work = 0.5 * (dot<DIM>(fij, dv) + mi * mj * 2.0 * avdw * kernel_H.dw_over_r(near_r[k]) * ddv);")
SHORT_WORK = "        work_i = work_j = 0.5 * fdotv;"
SHORT_REACTION = "      if (NEWTON_PAIR || j < at.nlocal) {\n        for (int c = 0; c < DIM; c++) f[3 * j + c] -= fij[c];"
LONG_TALLY = ("          del[c] = near_del[c][k];\n        }\n"
              "        tally_pair(i, j, at.nlocal, NEWTON_PAIR, f3, del, sums.tid);\n")

MUTATIONS = [
    # name, file, original text, broken text, tests that must fail
    ("kernel normalisation 5/pi -> 6/pi", KERNEL, "NUM[NKERNEL][2] = {{5.0, 105.0},",
     "NUM[NKERNEL][2] = {{6.0, 105.0},", ["ctest"]),
    ("transposed velocity gradient", PAIR, "g[a * DIM + b] = dv * gw[b];",
     "g[b * DIM + a] = dv * gw[b];", [PY + "test_gradients.py"]),
    ("3d: transposed velocity gradient", PAIR, "g[a * DIM + b] = dv * gw[b];",
     "g[b * DIM + a] = dv * gw[b];", [PY + "test_3d.py::test_velocity_and_temperature_gradients_of_linear_fields_are_exact"]),
    ("temperature gradient sign", PAIR, "const double dt = temperature[j] - ti;",
     "const double dt = ti - temperature[j];", [PY + "test_gradients.py"]),
    ("gradient sum of the partner j with the wrong sign", PAIR, "grad[j][c] += cj * g[c];",
     "grad[j][c] -= cj * g[c];", [PY + "test_gradients.py"]),
    ("cohesion energy term 2a as printed in Eq. (15)", PAIR, COHESION_WORK, COHESION_WORK_2A,
     [PY + "test_conservation.py::test_total_energy_drift_at_dt_005"]),
    ("cohesion energy term 2a, temperature test", PAIR, COHESION_WORK, COHESION_WORK_2A,
     [PY + "test_cohesion.py"]),
    ("attraction (A4) twice as strong as its potential", PAIR, "const double s_h2 = sattr / (cut_h * cut_h);",
     "const double s_h2 = 2.0 * sattr / (cut_h * cut_h);", [PY + "test_cohesion.py"]),
    ("cohesive energy share with the h-range density", PAIR,
     "near_coh[k] = a * wH + s_half * kH.omega<KERNEL>(r);",
     "near_coh[k] = a * kernel_h.w(r) * (r < cut_h) + s_half * kH.omega<KERNEL>(r);",
     [PY + "test_cohesion.py"]),
    ("caloric local with half the cohesive energy", PAIR,
     "return (caloric == CALORIC_PAIR) ? ecoh[i] : -avdw * atom->rho[i];",
     "return (caloric == CALORIC_PAIR) ? ecoh[i] : -0.5 * avdw * atom->rho[i];",
     [PY + "test_caloric.py"]),
    ("caloric keyword ignored", PAIR, "  caloric = ncaloric;\n", "",
     [PY + "test_caloric.py"]),
    ("work term without the factor 1/2", PAIR, SHORT_WORK, SHORT_WORK.replace("0.5 * ", ""),
     [PY + "test_conservation.py::test_total_energy_drift_at_dt_005"]),
    ("work own with the neighbour's pressure", PAIR,
     "tensor_times<DIM>(pi, gw, own);", "tensor_times<DIM>(pj, gw, own);",
     [PY + "test_work.py"]),
    ("work own: the pair's work not all taken", PAIR, "work_j = fdotv - work_i;",
     "work_j = work_i;", [PY + "test_work.py", PY + "test_conservation.py"]),
    ("work keyword ignored", PAIR, "  work_split = nwork;\n", "", [PY + "test_work.py"]),
    ("work not read from restart files", PAIR, "  work_split = ints[RI_WORK];\n", "",
     [PY + "test_parallel.py::test_restart_keeps_the_caloric_and_work_choices"]),
    ("heat flux sign", PAIR, "double heat = -mimj * dot<DIM>(qsum, gw);",
     "double heat = mimj * dot<DIM>(qsum, gw);",
     [PY + "test_transport.py::test_heat_conduction_rate"]),
    ("pairwise conduction: heat from the colder particle to the hotter", PAIR,
     "return c * F * (temperature[j] - temperature[i]) / (rho[i] * rho[j]);",
     "return c * F * (temperature[i] - temperature[j]) / (rho[i] * rho[j]);",
     [PY + "test_transport.py::test_pairwise_heat_conduction_rate",
      PY + "test_conduction.py::test_pairwise_form_keeps_the_light_vapour_warm"]),
    ("pairwise conduction keeps the gradient heat flux as well", PAIR,
     "const double kappa_flux = (conduction_form == CONDUCTION_GRADIENT) ? kappa_sph : 0.0;",
     "const double kappa_flux = kappa_sph;",
     [PY + "test_transport.py::test_pairwise_heat_conduction_rate",
      PY + "test_conduction.py::test_pairwise_form_keeps_the_light_vapour_warm"]),
    ("pairwise conduction: the partner does not lose the heat", PAIR,
     "        desph[j] -= heat + work_j;\n",
     "        desph[j] -= heat + work_j - (pair_conduction > 0.0 ? pair_heat<DIM>(i, j, gw, mimj * pair_conduction, x, rho) : 0.0);\n",
     [PY + "test_conduction.py::test_pairwise_form_conserves_energy",
      PY + "test_3d.py::test_pairwise_conduction_conserves_energy"]),
    ("conduction keyword ignored", PAIR, "  conduction_form = nconduction;\n", "",
     [PY + "test_transport.py::test_pairwise_heat_conduction_rate", PY + "test_conduction.py"]),
    ("conduction not read from restart files", PAIR, "  conduction_form = ints[RI_CONDUCTION];\n", "",
     [PY + "test_restart.py::test_version_5_record_keeps_the_pairwise_conduction"]),
    ("pairwise conduction's time step: ghost rate sums not reverse-communicated", PAIR,
     "  sum_ghost_contributions(COMM_RATE_SUM, 1);\n", "",
     [PY + "test_timestep.py::test_pairwise_conduction_estimate_is_the_largest_row_sum"]),
    ("pairwise conduction's time step: the wall neighbours counted too", PAIR,
     "    for (int jj = 0; jj < pass.numneigh[i]; jj++) {\n      const int j = jlist[jj] & NEIGHMASK;\n      const double dx",
     "    for (int jj = 0; jj < list->numneigh[i]; jj++) {\n      const int j = jlist[jj] & NEIGHMASK;\n      const double dx",
     [PY + "test_walls.py::test_pairwise_conduction_estimate_counts_the_fluid_pairs_only"]),
    ("pairwise conduction's time step from the gradient form's formula", PAIR,
     "    limits.thermal = rate > 0.0 ? CFL_PAIR_THERMAL / rate : BIG;",
     "    limits.thermal = rate > 0.0 ? CFL_THERMAL * rho_min * kboltz * h * h / kappa_sph : BIG;",
     [PY + "test_timestep.py::test_pairwise_conduction_estimate_is_the_largest_row_sum"]),
    ("unphysical-atom error: the remedies named for a density error too", PAIR,
     "    if (state[0] < 0.0 && !remedies.empty())", "    if (!remedies.empty())",
     [PY + "test_errors.py::test_unphysical_state_during_a_run_names_atom_and_step"]),
    ("unphysical-atom error: conduction pairwise not named", PAIR,
     '      remedies = "conduction pairwise (a light vapour particle beside a liquid)";',
     '      remedies = "";',
     [PY + "test_conduction.py::test_gradient_form_cools_a_light_vapour_particle_below_zero"]),
    ("version 4 restart records read as the pairwise conduction", PAIR,
     "ints[RI_CONDUCTION] = CONDUCTION_GRADIENT;\n    utils::sfread(FLERR, ints,",
     "ints[RI_CONDUCTION] = CONDUCTION_PAIRWISE;\n    utils::sfread(FLERR, ints,",
     [PY + "test_restart.py::test_version_4_record_reads_as_the_gradient_conduction"]),
    ("shear viscosity doubled", PAIR, "const double sxx = eta_sph * (gv[0] - gv[3]);",
     "const double sxx = eta_sph * (gv[0] - gv[3]);\n    const double eta_sph = 2.0 * this->eta_sph;",
     [PY + "test_transport.py::test_shear_viscosity_rate"]),
    ("short-range reaction forces not put on ghosts", PAIR, SHORT_REACTION, SHORT_REACTION.replace("NEWTON_PAIR || ", ""),
     [PY + "test_parallel.py::test_independent_of_ranks_and_newton"]),
    ("shear stress sign", PAIR, "const double sxy = eta_sph * (gv[1] + gv[2]);",
     "const double sxy = eta_sph * (gv[1] - gv[2]);", [PY + "test_conservation.py::test_angular_momentum_decays_with_shear_viscosity"]),
    ("ghost density sums not reverse-communicated", PAIR, "  sum_ghost_contributions(COMM_DENSITY_SUM, NDENSITY);\n",
     "", [PY + "test_parallel.py::test_independent_of_ranks_and_newton"]),
    ("ghost gradient sums not reverse-communicated", PAIR, "  sum_ghost_contributions(COMM_GRADIENT_SUM, ngradient());\n",
     "", [PY + "test_parallel.py::test_independent_of_ranks_and_newton"]),
    ("virial f.r left out with newton on", PAIR, "  if (vflag_fdotr) virial_fdotr_compute();\n", "",
     [PY + "test_virial.py"]),
    ("long-range virial not tallied per pair", PAIR, LONG_TALLY, "          del[c] = near_del[c][k];\n        }\n",
     [PY + "test_virial.py"]),
    ("omp: thread copies of d(mu)/dt not added up", OMP, "    data_reduce_thr(atom->desph, nall, nthreads, 1, tid);\n",
     "", [PY + "test_omp.py"]),
    ("omp: thread copies of the cohesive energy not added up", OMP,
     "    reduce_thread_copies(ecoh, ecoh_thr, nsum, nall, tid);\n", "", [PY + "test_omp.py"]),
    ("omp: threads share one neighbour scratch", PAIR, "near_scratch[sums.tid];", "near_scratch[0];",
     [PY + "test_omp.py"]),
    ("omp: fix omp not cleared in the RK4 stages", FIX, "  for (auto &ifix : thread_fixes) ifix->pre_force(0);\n",
     "", [PY + "test_omp.py"]),
    ("speed only: a wasted second long-range pass", PAIR,
     "  clear_sums(sums, SUM_DENSITY, 0, nsummed());\n  long_range_pass(0, inum, true, sums);\n",
     "  long_range_pass(0, inum, false, sums);\n  clear_sums(sums, SUM_DENSITY, 0, nsummed());\n"
     "  long_range_pass(0, inum, true, sums);\n", [PY + "test_budget.py"]),
    ("RK4 weights 1/6,2/6,2/6,1/6 -> 1/4 each", FIX, "stage(2.0 / 6.0, 0.5 * dt, maxdispsq);",
     "stage(1.0 / 6.0, 0.5 * dt, maxdispsq);", [PY + "test_conservation.py::test_total_energy_drift_scales_as_dt4"]),
    ("RK4 third stage at dt/2 instead of dt", FIX, "stage(2.0 / 6.0, dt, maxdispsq);",
     "stage(2.0 / 6.0, 0.5 * dt, maxdispsq);", [PY + "test_conservation.py::test_total_energy_drift_scales_as_dt4"]),
    ("force fixes left out of the RK4 stages", FIX, "for (auto &ifix : stage_fixes) ifix->post_force(0);",
     "", [PY + "test_runs.py::test_addforce_acts_in_every_stage"]),
    ("thermostat left out of the RK4 stages", FIX,
     "  for (auto &ifix : stage_fixes) ifix->post_force(0);\n  add_thermostat(advance - update->dt);",
     "  for (auto &ifix : stage_fixes) ifix->post_force(0);",
     [PY + "test_runs.py::test_thermostat_relaxes_each_particle_exponentially"]),
    ("timestep cached instead of read each step", FIX, "  grow_arrays();\n  const double dt = update->dt;",
     "  grow_arrays();\n  static const double dt = update->dt;", [PY + "test_runs.py::test_changed_timestep_is_used"]),
    ("ghost temperatures not communicated", PAIR, "      temperature[i] = buf[m++];", "      m++;",
     [PY + "test_parallel.py::test_independent_of_ranks_and_newton"]),
    ("restart: version 1 coefficients read one slot off", PAIR,
     "for (int k = 0; k < NCOEFF; k++) doubles[RD_COEFF + k] = v1[3 + k];",
     "for (int k = 0; k < NCOEFF; k++) doubles[RD_COEFF + k] = v1[2 + k];", [PY + "test_restart.py"]),
    ("restart: a newer version read as if it were this one", PAIR,
     "    if (version > RESTART_VERSION) return -(version + 1);\n", "", [PY + "test_restart.py"]),
    ("minimize not refused", PAIR, "  if (update->whichflag == 2)\n", "  if (false)\n",
     [PY + "test_errors.py"]),
    ("temp keyword applied again after read_restart", FIX, "  temp_applied = (int) list[0];",
     "  temp_applied = 0 * (int) list[0];", [PY + "test_parallel.py::test_restart_mid_run_equals_uninterrupted_run"]),
    ("no negative-temperature check", PAIR, "(temperature[i] >= 0.0) &&", "(temperature[i] >= -1e300) &&",
     [PY + "test_errors.py"]),
    ("radial: equimolar radius without the factor 2 of Eq. (17)", RADIAL,
     "const double rpow = dim * integral / (rho_l - rho_g);", "const double rpow = integral / (rho_l - rho_g);",
     [PY + "test_radial.py"]),
    ("radial: no minimum image between sample point and atom", RADIAL, "if (len[k] > 0.0) {", "if (false) {",
     [PY + "test_radial.py"]),
    ("radial: ring points outside the minimum-image cell kept", RADIAL,
     "if (domain->periodicity[c] && fabs(point[c]) > 0.5 * domain->prd[c]) inside = false;", "",
     [PY + "test_radial.py"]),
    ("radial: T(r) without the 1/rho_j of Eq. (1)", RADIAL, "wt.push_back(m * temperature[i] / atom->rho[i]);",
     "wt.push_back(m * temperature[i]);", [PY + "test_radial.py"]),
    ("radial: far field not area-weighted", RADIAL,
     "const double wk = (dim == 3 ? r * r : r) * nvalid[k] / npoints[k];", "const double wk = nvalid[k];",
     [PY + "test_radial.py"]),
    ("3d radial: far field weighted by r instead of r^2", RADIAL,
     "const double wk = (dim == 3 ? r * r : r) * nvalid[k] / npoints[k];",
     "const double wk = r * nvalid[k] / npoints[k];", [PY + "test_3d_analysis.py"]),
    ("3d radial: shell volume r dr instead of r^2 dr in Eq. (17)", RADIAL,
     "const double f = (profile[k][1] - rho_g) * (dim == 3 ? r * r : r);",
     "const double f = (profile[k][1] - rho_g) * r;", [PY + "test_3d_analysis.py"]),
    ("3d radial: Laplace dp = gamma / R instead of 2 gamma / R", RADIAL,
     "values[5] = (p_l - p_g) * radius / (dim - 1);", "values[5] = (p_l - p_g) * radius;",
     [PY + "test_3d_analysis.py"]),
    ("3d radial: interpolation with the 2d kernel", RADIAL,
     "kernel.set(h, domain->dimension, pair->kernel_kind());", "kernel.set(h, 2, pair->kernel_kind());",
     [PY + "test_3d_analysis.py"]),
    ("radial: interpolation with range H instead of h", RADIAL, 'pair->extract("h", dim)',
     'pair->extract("H", dim)', [PY + "test_radial.py"]),
    ("radial: profiles cached across runs at the same step", RADIAL, "  computed_step = -1;\n", "",
     [PY + "test_radial.py::test_new_run_at_same_step_reevaluates"]),
    ("compute spam/atom field temp gives rho", "src/SPAM/compute_spam_atom.cpp",
     "else if (field == FIELD_TEMP) *out++ = temperature[i];",
     "else if (field == FIELD_TEMP) *out++ = atom->rho[i];", [PY + "test_fields.py"]),
    ("shape: extents without the minimum image", SHAPE, "SPAM::min_image_displacement(lmp, x[i], wrapped, d);",
     "d[0] = x[i][0] - wrapped[0], d[1] = x[i][1] - wrapped[1], d[2] = 0.0;", [PY + "test_shape.py"]),
    ("shape: rhomin ignored", SHAPE, "if (rhomin_flag && !(atom->rho[i] >= rhomin)) continue;", "",
     [PY + "test_shape.py"]),
    ("shape: L_z with vx and vy swapped", SHAPE, "sums[2] += m * (d[0] * vy - d[1] * vx);",
     "sums[2] += m * (d[0] * vx - d[1] * vy);", [PY + "test_shape.py"]),
    ("3d shape: L_x with the wrong sign", SHAPE, "sums[0] += m * (d[1] * vz - d[2] * vy);",
     "sums[0] += m * (d[2] * vy - d[1] * vz);", [PY + "test_3d_analysis.py"]),
    ("3d shape: displacement without z", CENTER, "d[2] = (lmp->domain->dimension == 3) ? x[2] - wrapped[2] : 0.0;",
     "d[2] = 0.0;", [PY + "test_3d_analysis.py"]),
    ("3d kernel constant 105/(16 pi) -> 105/(15 pi)", KERNEL,
     "DEN[NKERNEL][2] = {{1.0, 16.0},", "DEN[NKERNEL][2] = {{1.0, 15.0},", ["ctest"]),
    ("3d kernel constant, physics tests", KERNEL,
     "DEN[NKERNEL][2] = {{1.0, 16.0},", "DEN[NKERNEL][2] = {{1.0, 15.0},",
     [PY + "test_3d.py::test_interior_density_is_the_lattice_density"]),
    # the Wendland kernels: each broken in the header, caught by the kernel's C++ unit tests and
    # by the physics tests of test_kernels.py
    ("wendland/c2 2d normalisation 7/pi -> 8/pi", KERNEL, "{7.0, 21.0}", "{8.0, 21.0}", ["ctest"]),
    ("wendland/c2 2d normalisation, lattice density", KERNEL, "{7.0, 21.0}", "{8.0, 21.0}",
     [PY + "test_kernels.py::test_interior_density_is_the_lattice_density"]),
    ("wendland/c4 3d normalisation 495/(32 pi) -> 495/(31 pi)", KERNEL, "{1.0, 2.0}, {1.0, 32.0}}",
     "{1.0, 2.0}, {1.0, 31.0}}", [PY + "test_kernels.py::test_interior_density_is_the_lattice_density"]),
    ("wendland/c2 derivative -20 -> -19", KERNEL, "DFACTOR[NKERNEL] = {12.0, 20.0, 56.0 / 3.0};",
     "DFACTOR[NKERNEL] = {12.0, 19.0, 56.0 / 3.0};", ["ctest"]),
    # a gradient that is not the derivative of w conserves the energy (the work the forces do
    # is taken from u whatever grad w is) but not the thermodynamics: the adiabat, and the
    # temperature of two particles that only feel the cohesion
    ("wendland/c2 derivative, adiabat", KERNEL, "DFACTOR[NKERNEL] = {12.0, 20.0, 56.0 / 3.0};",
     "DFACTOR[NKERNEL] = {12.0, 19.0, 56.0 / 3.0};",
     [PY + "test_work.py::test_work_own_keeps_the_adiabat_with_each_kernel"]),
    ("wendland/c4 derivative without its factor (1 + 5q)", KERNEL,
     "return dnorm * s2 * s2 * s * (1.0 + 5.0 * r * hinv);", "return dnorm * s2 * s2 * s;",
     [PY + "test_cohesion.py"]),
    ("wendland/c4 derivative, lattice gradients", KERNEL,
     "return dnorm * s2 * s2 * s * (1.0 + 5.0 * r * hinv);", "return dnorm * s2 * s2 * s * (1.0 + 4.0 * r * hinv);",
     [PY + "test_kernels.py::test_gradients_of_linear_fields_are_exact"]),
    ("wendland/c2 potential omega 4/7 -> 5/7", KERNEL, "(1.0 + s * (-1.5 + s * (4.0 / 7.0)))",
     "(1.0 + s * (-1.5 + s * (5.0 / 7.0)))", ["ctest"]),
    ("wendland/c2 potential omega, temperature of the attraction", KERNEL,
     "(1.0 + s * (-1.5 + s * (4.0 / 7.0)))", "(1.0 + s * (-1.5 + s * (5.0 / 7.0)))", [PY + "test_cohesion.py"]),
    ("wendland/c4 potential omega 41/3 -> 40/3", KERNEL, "(8.0 + s * (-18.0 + s * (41.0 / 3.0 - 3.5 * s)))",
     "(8.0 + s * (-18.0 + s * (40.0 / 3.0 - 3.5 * s)))", [PY + "test_cohesion.py"]),
    ("time step estimate without the kernel's width", PAIR,
     "const double h = cut_h * kernel_h.width_over_lucy();", "const double h = cut_h;",
     [PY + "test_timestep.py::test_estimate_follows_the_formulas"]),
    ("kernel rms width of c4 in 2d", KERNEL, "{7.0 / 66.0, 2.0 / 13.0}", "{7.0 / 60.0, 2.0 / 13.0}", ["ctest"]),
    ("kernel keyword ignored", PAIR, "  kernel = (nkernel < 0) ? SPAM::KERNEL_LUCY : nkernel;",
     "  kernel = SPAM::KERNEL_LUCY;", [PY + "test_kernels.py::test_the_kernel_keyword_acts"]),
    ("kernel not read from restart files", PAIR, "  kernel = ints[RI_KERNEL];\n", "",
     [PY + "test_kernels.py::test_restart_mid_run_keeps_the_kernel"]),
    ("long-range pass: wendland/c2 evaluated as Lucy's", PAIR,
     "      long_range_pass<DIM, SPAM::KERNEL_WENDLAND_C2>(iifrom, iito, with_forces, sums);",
     "      long_range_pass<DIM, SPAM::KERNEL_LUCY>(iifrom, iito, with_forces, sums);",
     [PY + "test_kernels.py::test_interior_density_is_the_lattice_density"]),
    ("radial: Lucy's kernel whatever the pair style's", RADIAL,
     "kernel.set(h, domain->dimension, pair->kernel_kind());", "kernel.set(h, domain->dimension, 0);",
     [PY + "test_radial.py::test_matches_direct_evaluation"]),
    ("restart: a version 2 record with a kernel that is not Lucy's", PAIR,
     "    ints[RI_KERNEL] = SPAM::KERNEL_LUCY;\n    utils::sfread", "    ints[RI_KERNEL] = 1;\n    utils::sfread",
     [PY + "test_restart.py::test_version_2_record_reads_as_lucy"]),
    ("kernel given twice accepted", PAIR, "      if (nkernel >= 0)\n", "      if (false)\n",
     [PY + "test_errors.py"]),
    ("3d: shear stress with 2/d = 1 as in 2d", PAIR,
     "const double diagonal = p - eta_v_sph * div + eta_sph * (2.0 / DIM) * div;",
     "const double diagonal = p - eta_v_sph * div + eta_sph * (2.0 / 2) * div;",
     [PY + "test_3d.py::test_pressure_tensor_from_the_per_atom_virial"]),
    ("3d: shear stress not symmetrised", PAIR, "const double sigma = eta_sph * (gv[a * DIM + b] + gv[b * DIM + a]);",
     "const double sigma = eta_sph * 2.0 * gv[a * DIM + b];",
     [PY + "test_3d.py::test_pressure_tensor_from_the_per_atom_virial"]),
    ("3d: z component of the short-range reaction force left out", PAIR,
     "        for (int c = 0; c < DIM; c++) f[3 * j + c] -= fij[c];\n        desph[j] -= heat + work_j;",
     "        for (int c = 0; c < 2; c++) f[3 * j + c] -= fij[c];\n        desph[j] -= heat + work_j;",
     [PY + "test_3d.py::test_linear_momentum_to_round_off"]),
    ("3d: fix spam/rk4 L_x and L_y swapped", FIX, "return angmom[n == VEC_LX ? 0 : (n == VEC_LY ? 1 : 2)];",
     "return angmom[n == VEC_LX ? 1 : (n == VEC_LY ? 0 : 2)];", [PY + "test_3d.py::test_fix_angular_momentum_entries"]),
    ("shape and radial: centre is the unwrapped centre of mass, not refined", CENTER,
     "for (int iter = 0; iter < MAXITER; iter++) {", "for (int iter = 0; iter < 0; iter++) {",
     [PY + "test_shape.py"]),
    # issue 12: how users set and control the temperature, and the time step
    ("thermostat ramp at the step's end in every stage", FIX, "add_thermostat(advance - update->dt);",
     "add_thermostat(0.0);", [PY + "test_temperature_control.py::test_thermostat_ramps_the_target_over_the_run"]),
    ("fix_modify thermostat off ignored", FIX, "    thermostat = 0;\n    return 2;", "    return 2;",
     [PY + "test_temperature_control.py::test_fix_modify_changes_and_switches_off_the_thermostat"]),
    ("compute spam/temp without its degrees of freedom", TEMP,
     "dof = scalar > 0.0 ? twice_ke / (force->boltz * scalar) : 0.0;", "dof = 0.0;",
     [PY + "test_temperature_control.py::test_compute_spam_temp_as_thermo_temp_keeps_ke_and_pressure"]),
    ("spam_temp sets nothing", SPAMTEMP, "nlocal_set = pair->set_temperature(group->bitmask[igroup], temp);",
     "nlocal_set = 0;",
     [PY + "test_temperature_control.py::test_spam_temp_sets_the_same_state_as_the_fix_temp_keyword"]),
    ("atoms without internal energy let through", PAIR, "if (atom->esph[i] == 0.0) unset = MIN(unset, atom->tag[i]);",
     "if (atom->esph[i] == -1.0) unset = MIN(unset, atom->tag[i]);", [PY + "test_errors.py"]),
    ("fix nve on fluid atoms let through", PAIR, "    if (any)\n", "    if (any && false)\n", [PY + "test_errors.py"]),
    ("sound speed without the factor 2", PAIR, "return sqrt(2.0 * kboltz * MAX(temperature[i], 0.0)) / compress;",
     "return sqrt(kboltz * MAX(temperature[i], 0.0)) / compress;",
     [PY + "test_timestep.py::test_estimate_follows_the_formulas"]),
    ("timestep checked only at set-up", FIX, "  if (update->ntimestep % TIMESTEP_CHECK == 0) check_timestep(false);\n", "",
     [PY + "test_timestep.py::test_condensing_drop_at_a_too_large_timestep_warns_during_the_run"]),
    ("hybrid: fluid types without spam/vdw between them let through", PAIR,
     "      if (fluid[i] && fluid[j] && !setflag[i][j])", "      if (fluid[i] && fluid[j] && !setflag[i][j] && false)",
     [PY + "test_errors.py"]),
    ("hybrid: a later pair_coeff may change the fluid's parameters", PAIR,
     "  if (others && !same_fluid(neos, ncaloric, nwork, values))", "  if (false)", [PY + "test_errors.py"]),
    ("fix_modify stage_fixes: the list left empty", FIX, "      styles += name;\n", "",
     [PY + "test_stage_fixes.py"]),
    # thermal fluctuations (fix spam/rk4 fluctuations)
    ("fluctuations: noise variance gamma KB T instead of 2 gamma KB T", FIX,
     "const double noise = sqrt(2.0 * gamma * fluct.kb * theta * dt) * normal[0];",
     "const double noise = sqrt(gamma * fluct.kb * theta * dt) * normal[0];",
     [PY + "test_fluctuations.py::test_equipartition_in_a_uniform_liquid"]),
    ("fluctuations: explicit friction (gamma dt for the Crank-Nicolson gamma dt/2)", FIX,
     "fp.half_gamma_dt = 0.5 * gamma * drift * dt;", "fp.half_gamma_dt = gamma * drift * dt;",
     [PY + "test_fluctuations.py::test_equipartition_in_a_uniform_liquid"]),
    ("fluctuations: the friction's Ito drift term left out", FIX,
     "? 1.0 + 0.25 * fluct.kb * theta * theta", "? 1.0 + 0.0 * fluct.kb * theta * theta",
     [PY + "test_fluctuations.py::test_equipartition_in_a_uniform_liquid"]),
    ("fluctuations: SPH viscosity and conduction kept beside the pair friction", FIX,
     "pair->delegate_transport(shear, bulk, kappa);", "pair->delegate_transport(0.0, 0.0, 0.0);",
     [PY + "test_fluctuations.py::test_equipartition_in_a_uniform_liquid"]),
    ("fluctuations: friction heat with the wrong sign", FIX,
     "const double half_heat = -0.25 * fp.impulse * relative;",
     "const double half_heat = 0.25 * fp.impulse * relative;",
     [PY + "test_fluctuations.py::test_total_energy_drift_is_small_and_falls_with_dt"]),
    ("fluctuations: random heat not antisymmetric", FIX,
     "const double heat_sign = tag[i] < tag[j] ? 1.0 : -1.0;", "const double heat_sign = 1.0;",
     [PY + "test_fluctuations.py::test_independent_of_ranks_and_newton"]),
    ("fluctuations: no reaction impulse on the partner", FIX,
     "for (int k = 0; k < DIM; k++) imp[j][k] -= p * fp->e[k];",
     "for (int k = 0; k < DIM; k++) imp[j][k] -= 0.0 * p * fp->e[k];",
     [PY + "test_fluctuations.py::test_momentum_and_angular_momentum"]),
    ("fluctuations: pair random numbers keyed by the ordered pair", RANDOM,
     "const uint64_t lo = (uint64_t) (a < b ? a : b), hi = (uint64_t) (a < b ? b : a);",
     "const uint64_t lo = (uint64_t) a, hi = (uint64_t) b;",
     [PY + "test_fluctuations.py::test_independent_of_ranks_and_newton"]),
    ("fluctuations: random numbers not keyed by the step", RANDOM,
     "const uint64_t ustep = (uint64_t) step;", "const uint64_t ustep = 0 * (uint64_t) step;",
     ["ctest"]),
    ("fluctuations: reset_timestep allowed", FIX,
     "    time_depend = 1;    // the random numbers are keyed by the step: no reset_timestep\n", "",
     [PY + "test_fluctuations.py::test_reset_timestep_is_refused_while_the_noise_is_keyed_by_the_step"]),
    ("fluctuations: Philox multiplier", RANDOM, "M0 = 0xD2511F53u", "M0 = 0xD2511F55u", ["ctest"]),
    ("fluctuations: conduction's implicit half", FIX,
     "fp.half_lambda_dt = 0.5 * lambda * dt;", "fp.half_lambda_dt = 0.0 * lambda * dt;",
     [PY + "test_fluctuations.py::test_equipartition_in_a_uniform_liquid"]),
    # the traps a new user hit
    ("run log: the fluid's coefficients not printed", PAIR,
     "  if (update->whichflag == 1 && comm->me == 0) print_fluid();\n", "", [PY + "test_run_log.py"]),
    ("run log: a transport coefficient of 0 not named", PAIR,
     ': fmt::format("{} = 0 (no {})", name, what);', ': fmt::format("{} = 0", name + 0 * (what != 0));',
     [PY + "test_run_log.py"]),
    ("pair style: periodic box thinner than h let through", PAIR,
     "  if (thin >= 0)\n    error->all(FLERR,\n               \"Pair style spam/vdw needs",
     "  if (false)\n    error->all(FLERR,\n               \"Pair style spam/vdw needs", [PY + "test_errors.py"]),
    ("pair style: periodic length bound h/2 instead of h", PAIR, "SPAM::short_periodic_axis(lmp, cut_h);",
     "SPAM::short_periodic_axis(lmp, 0.5 * cut_h);", [PY + "test_errors.py"]),
    ("pair style: periodic length bound 2h instead of h", PAIR, "SPAM::short_periodic_axis(lmp, cut_h);",
     "SPAM::short_periodic_axis(lmp, 2.0 * cut_h);", [PY + "test_errors.py"]),
    ("radial: periodic length bound h instead of 2h", RADIAL, "SPAM::short_periodic_axis(lmp, 2.0 * h);",
     "SPAM::short_periodic_axis(lmp, h);", [PY + "test_radial.py::test_box_shorter_than_2h"]),
    ("radial: box shorter than 2h let through", RADIAL,
     "  if (thin >= 0)\n    error->all(FLERR, \"Compute spam/radial needs",
     "  if (false)\n    error->all(FLERR, \"Compute spam/radial needs",
     [PY + "test_radial.py::test_box_shorter_than_2h"]),
    ("shape: aspect ratio of a round-off extent (1e15)", SHAPE,
     "values[4] = (shorter > FLAT * longer) ? longer / shorter : 0.0;",
     "values[4] = (shorter > 0.0) ? longer / shorter : 0.0;", [PY + "test_shape.py"]),
    ("shape: extents without a counted atom", SHAPE, "    if (count > 0.0) extent[k] = bounds[3 + k] + bounds[k];",
     "    extent[k] = bounds[3 + k] + bounds[k];", [PY + "test_shape.py"]),
    ("shape: L_z / I of one atom NaN", SHAPE, "values[7] = sums[3] > 0.0 ? sums[2] / sums[3] : 0.0;",
     "values[7] = sums[2] / sums[3];", [PY + "test_shape.py"]),
    ("unphysical start of a run blamed on the time step", PAIR, "  setup_state = 1;\n", "",
     [PY + "test_errors.py"]),
    ("unphysical start: T < 0 described as a density", PAIR,
     "  else if (!(state[1] * bmax < 1.0) || !std::isfinite(state[1]))",
     "  else if (true)", [PY + "test_errors.py"]),
    ("plugin: Loading plugin printed for every style", PLUGIN,
     "const bool quiet = count++ > 0 && !known(lmp, kind, name);", "const bool quiet = false;",
     [PY + "test_plugin.py::test_plugin_load_prints_one_line"]),
    ("plugin: LAMMPS's messages on a second load hidden", PLUGIN,
     "const bool quiet = count++ > 0 && !known(lmp, kind, name);", "const bool quiet = count++ > 0;",
     [PY + "test_plugin.py::test_plugin_load_prints_one_line"]),
    # the vector paths of the long-range pass (caught only on a CPU that has AVX-512)
    ("avx512: multiply-adds fused", SIMD,
     '#define SPAM_TARGET_AVX512 __attribute__((target("avx512f"), optimize("fp-contract=off")))',
     '#define SPAM_TARGET_AVX512 __attribute__((target("avx512f")))', [PY + "test_simd.py"]),
    ("avx512: the neighbours between h and H in list order", PAIR,
     "  const __m512i reverse_pd = _mm512_set_epi64(0, 1, 2, 3, 4, 5, 6, 7);\n"
     "  // the low 8 of the 16 32-bit lanes reversed (the j of the 8 neighbours are there)\n"
     "  const __m512i reverse_epi32 =\n      _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 0, 1, 2, 3, 4, 5, 6, 7);",
     "  const __m512i reverse_pd = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);\n"
     "  const __m512i reverse_epi32 =\n      _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);",
     [PY + "test_simd.py"]),
    # LAMMPS's force-style harness (ctest AtomicPairStyle:spam_*, YAML in unittest/force-styles)
    ("harness: 3d shear stress with 2/d = 1", PAIR,
     "const double diagonal = p - eta_v_sph * div + eta_sph * (2.0 / DIM) * div;",
     "const double diagonal = p - eta_v_sph * div + eta_sph * (2.0 / 2) * div;", ["harness"]),
    ("harness: heat flux with the wrong sign (seen only after the run)", PAIR,
     "for (int c = 0; c < DIM; c++) qflux[i][c] = -kappa_sph * gt[c] * rhosqinv;",
     "for (int c = 0; c < DIM; c++) qflux[i][c] = kappa_sph * gt[c] * rhosqinv;", ["harness"]),
    ("wall: the cohesion's work not taken from the fluid", PAIR,
     "      work += fij[c] * (v[fa][c] - v[w][c]);\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];\n      if (w_sums) f[w][c] -= fij[c];\n    }\n"
     "    if (f_sums) desph[fa] -= work;",
     "      work += fij[c] * (v[fa][c] - v[w][c]);\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];\n      if (w_sums) f[w][c] -= fij[c];\n    }\n"
     "    if (f_sums) desph[fa] -= 0.5 * work;",
     [PY + "test_walls.py::test_energy_conserved_against_a_fixed_wall"]),
    ("wall: the pressure force's work taken half", PAIR,
     "      del[c] = x[fa][c] - x[w][c];\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];\n      if (w_sums) f[w][c] -= fij[c];\n    }\n"
     "    if (f_sums) desph[fa] -= work;",
     "      del[c] = x[fa][c] - x[w][c];\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];\n      if (w_sums) f[w][c] -= fij[c];\n    }\n"
     "    if (f_sums) desph[fa] -= 0.5 * work;",
     [PY + "test_walls.py::test_energy_conserved_against_a_fixed_wall"]),
    ("wall: no reaction on the wall from the pressure force", PAIR,
     "      del[c] = x[fa][c] - x[w][c];\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];\n      if (w_sums) f[w][c] -= fij[c];",
     "      del[c] = x[fa][c] - x[w][c];\n    }\n    for (int c = 0; c < dim; c++) {\n"
     "      if (f_sums) f[fa][c] += fij[c];",
     [PY + "test_walls.py::test_wall_takes_up_the_fluid_momentum_change"]),
    ("wall: pressure not mirrored (the fluid atom's P/rho^2 once)", PAIR,
     "const double scale = -2.0 * mass[type[fa]] * mass[type[w]];",
     "const double scale = -1.0 * mass[type[fa]] * mass[type[w]];",
     [PY + "test_walls.py::test_a_wall_that_continues_the_fluid_leaves_it_at_rest"]),
    ("wall: the wall's own velocity in the gradient (the fluid slips)", PAIR,
     "const double dv = scale * (wall_mirror[w][a] - v[fa][a]);",
     "const double dv = scale * (v[w][a] - v[fa][a]);",
     [PY + "test_walls.py::test_the_mirror_velocity_continues_the_shear_into_the_wall"]),
    ("wall: the mirror velocity without the fluid's", PAIR,
     "mirror[c] = total > 0.0 ? 2.0 * v[i][c] - mirror[c] / total : v[i][c];",
     "mirror[c] = total > 0.0 ? 2.0 * v[i][c] : v[i][c];",
     [PY + "test_walls.py::test_a_wall_that_continues_the_fluid_leaves_it_at_rest"]),
    ("wall: the mirror's Shepard sums not summed over ranks", PAIR,
     "  sum_ghost_contributions(COMM_WALL_SUM, NWALLSUM);\n", "",
     [PY + "test_walls.py::test_walls_independent_of_ranks_and_newton"]),
    ("wall: no wall mass in the fluid's density", PAIR,
     "if (f_sums) rho[fa] += mw * kernel_h.w(r);", "",
     [PY + "test_walls.py::test_a_wall_that_continues_the_fluid_leaves_it_at_rest"]),
    ("wall: half the fluid-wall cohesion", PAIR,
     "const double fcentral = 2.0 * a * mf * mw * kernel_H.dw_over_r(r);",
     "const double fcentral = a * mf * mw * kernel_H.dw_over_r(r);",
     [PY + "test_walls.py::test_a_wall_that_continues_the_fluid_leaves_it_at_rest"]),
    ("wall: fluid-wall cohesive energy not in the internal energy", PAIR,
     "if (f_sums) ecoh[fa] -= 2.0 * a * mw * kernel_H.w(r);", "",
     [PY + "test_walls.py::test_the_fluid_wall_cohesive_energy_is_all_the_fluid_atoms"]),
    ("wall: wall pairs not in the fluid view (partition ignored)", PAIR,
     "    const int jnum = pass.numneigh[i];", "    const int jnum = list->numneigh[i];",
     [PY + "test_walls.py::test_a_wall_that_continues_the_fluid_leaves_it_at_rest"]),
    ("wall: a_wall not restored from a restart", PAIR, "      a_wall[i][j] = a;\n    }\n}", "    }\n}",
     [PY + "test_walls.py::test_restart_with_walls_equals_uninterrupted_run"]),
    ("walls keyword: moving walls left at the step's start in the stages", FIX,
     "      for (int k = 0; k < 3; k++) x[i][k] = x0[i][k] + advance * v[i][k];\n      maxdispsq",
     "      maxdispsq",
     [PY + "test_walls.py::test_the_fluid_beside_a_moving_wall_keeps_its_order"]),
    ("walls keyword: the walls' work with the wrong sign", FIX,
     "wall_step[3] -= weight * f[i][k] * v[i][k];", "wall_step[3] += weight * f[i][k] * v[i][k];",
     [PY + "test_walls.py::test_a_moving_wall_changes_the_fluid_energy_by_its_work"]),
    ("walls keyword: the walls' impulse without the stage weights", FIX,
     "wall_step[k] += weight * f[i][k];", "wall_step[k] += f[i][k] / 6.0;",
     [PY + "test_walls.py::test_the_walls_take_up_the_fluid_momentum_change_over_a_run"]),
    ("3d reproduction: fix spam/rk4 fluctuations not taken as thermal motion", ANALYSIS3D,
     'return d["kTnoise"] > 0.0 or d.get("KB", 0.0) > 0.0', 'return d["kTnoise"] > 0.0',
     [PY + "test_reproduce_analysis.py::test_3d_oscillation_with_fix_fluctuations_is_compared_with_the_mechanical_laplace_gamma"]),
    ("drops: the disc's start not jittered with the seed", DROPS,
     '"displace_atoms all random $(0.1*v_side/sqrt(v_N)) $(0.1*v_side/sqrt(v_N)) 0 ${seed} units box"',
     '"displace_atoms all random 0 0 0 ${seed} units box"',
     [PY + "test_paper_examples.py::test_drops_start_as_a_disc_of_mass_M"]),
    ("drops: the disc's mass per particle M/N instead of M/count", DROPS,
     '"variable m equal $(v_M/count(all))"', '"variable m equal $(v_M/v_N)"',
     [PY + "test_paper_examples.py::test_drops_start_as_a_disc_of_mass_M"]),
    ("shear wave: the decay's viscosity with k instead of k^2", SHEAR_WAVE_FIT,
     '"decay": rho / (fit.tau * k * k),', '"decay": rho / (fit.tau * k),',
     [PY + "test_diagnostics.py::test_shear_wave_fit_recovers_the_decay_and_the_stress_shares"]),
    ("shear wave: a stress share over the velocity amplitude, not the shear rate", SHEAR_WAVE_FIT,
     'rate = k * np.trapz(block["v_as"][inside], t[inside])', 'rate = np.trapz(block["v_as"][inside], t[inside])',
     [PY + "test_diagnostics.py::test_shear_wave_fit_recovers_the_decay_and_the_stress_shares"]),
    ("wetting: the outermost crossing of the mid density", WETTING,
     "k = int(np.argmin(inside)) - 1", "k = int(np.flatnonzero(inside)[-1])",
     [PY + "test_wetting.py::test_a_satellite_droplet_is_not_the_drop"]),
    ("wetting: a bridge's tangent at the top wall leaving it upwards", WETTING,
     '(("bottom", bottom, 1.0), ("top", top, -1.0))', '(("bottom", bottom, 1.0), ("top", top, 1.0))',
     [PY + "test_wetting.py::test_a_tilted_bridge_advances_and_recedes_by_its_tilt"]),
    ("wetting: a bridge's meniscus fitted by a straight line", WETTING,
     "c, b, a = np.polyfit(pts[:, 1] - mid, pts[:, 0], 2)",
     "c, (b, a) = 0.0, np.polyfit(pts[:, 1] - mid, pts[:, 0], 1)",
     [PY + "test_wetting.py::test_a_concave_bridge_meets_both_walls_at_the_angle_of_its_menisci"]),
    ("wetting: the contact angle outside the liquid", WETTING,
     "cos_theta = (wall - c[-1]) / R", "cos_theta = (c[-1] - wall) / R", [PY + "test_wetting.py"]),
    ("wall theory: the mirror's field left out", WALL_THEORY, "U = M @ d1", "U = 0.0 * (M @ d1)",
     [PY + "test_wall_theory.py::test_a_wall_that_continues_the_liquid_leaves_it_uniform"]),
    ("wall theory: the wall's cohesion a_fw instead of 2 a_fw", WALL_THEORY,
     "- 2.0 * a_fw * rHw", "- a_fw * rHw",
     [PY + "test_wall_theory.py::test_a_wall_that_continues_the_liquid_leaves_it_uniform"]),
    ("wall theory: p_T with half the cohesion", WALL_THEORY,
     "- a * rho * rho_H", "- 0.5 * a * rho * rho_H",
     [PY + "test_wall_theory.py::test_the_mechanical_tension_of_the_free_interface_is_the_variational_one"]),
    ("wall theory: the mirror's force on the fluid halved", WALL_THEORY,
     "U = M @ d1", "U = 0.5 * (M @ d1)",
     [PY + "test_wall_theory.py::test_the_wall_holds_up_the_fluid_with_its_pressure"]),
    ("wall theory: a finite drop at coexistence", WALL_THEORY,
     "    return brentq(excess, lo, 2.0 * first, xtol=1e-15)", "    return 0.0",
     [PY + "test_wall_theory.py::test_a_finite_drop_approaches_young_angle_as_gibbs_adsorption_says"]),
    ("wall theory: a sphere's Laplace pressure taken as a circle's", WALL_THEORY,
     "jump = (dim - 1) * gamma_lv / R", "jump = gamma_lv / R",
     [PY + "test_wall_theory.py::test_a_finite_drop_approaches_young_angle_as_gibbs_adsorption_says"]),
    ("harness: cohesive force a instead of 2a", PAIR,
     "near_fcentral[k] = two_a * kH.dw_over_r<KERNEL>(r) - s_h2 * wH;",
     "near_fcentral[k] = avdw * kH.dw_over_r<KERNEL>(r) - s_h2 * wH;", ["harness"]),
    ("harness: reaction forces not put on ghosts (newton off)", PAIR, SHORT_REACTION,
     SHORT_REACTION.replace("NEWTON_PAIR || ", ""), ["harness"]),
    ("harness: /omp thread copies summed over one thread too few", OMP,
     "for (int t = 0; t < nthreads; t++) sum += copies[(bigint) t * stride + m];",
     "for (int t = 1; t < nthreads; t++) sum += copies[(bigint) t * stride + m];", ["harness"]),
]


def run(cmd):
    env = dict(os.environ, PYTHONPATH=str(REPO / "build/python"))
    return subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True).returncode


def build(rel):
    """Rebuild what the file rel is part of: build/, and build/plugin for the plugin's source."""
    status = run(["cmake", "--build", "build", "-j2"])
    if rel == PLUGIN:
        status = status or run(["cmake", "--build", "build/plugin", "-j2"])
    return status


def main():
    # a terminated run still restores the source it broke (the finally clause below)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    selected = [m for m in MUTATIONS if len(sys.argv) < 2 or sys.argv[1] in m[0]]
    survived = []
    for name, rel, old, new, tests in selected:
        path = REPO / rel
        original = path.read_text()
        assert original.count(old) == 1, f"{name}: pattern not found once in {rel}"
        try:
            path.write_text(original.replace(old, new))
            if build(rel) != 0:
                print(f"BUILD FAILED  {name}")
                survived.append(name)
                continue
            if tests == ["ctest"]:
                red = run(["ctest", "--test-dir", "build"]) != 0
            elif tests == ["harness"]:
                red = run(["ctest", "--test-dir", "build", "-R", "PairStyle"]) != 0
            else:
                red = run(["/usr/bin/python3", "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *tests]) != 0
            print(f"{'KILLED   ' if red else 'SURVIVED '} {name}")
            if not red:
                survived.append(name)
        finally:
            path.write_text(original)
    build(PLUGIN if any(m[1] == PLUGIN for m in selected) else PAIR)
    sys.exit(1 if survived else 0)


if __name__ == "__main__":
    main()
