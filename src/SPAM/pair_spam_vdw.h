/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(spam/vdw,PairSPAMVdw);
// clang-format on
#else

#ifndef LMP_PAIR_SPAM_VDW_H
#define LMP_PAIR_SPAM_VDW_H

#include "pair.h"
#include "spam_kernel.h"

namespace LAMMPS_NS {

class PairSPAMVdw : public Pair {
 public:
  enum { EOS_VDW, EOS_QUADRATIC };

  PairSPAMVdw(class LAMMPS *);
  ~PairSPAMVdw() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  double memory_usage() override;

  // used by fix spam/rk4 and compute spam/atom
  void compute_densities();
  double internal_energy(int i, double temp) const;
  double pressure(int i) const;
  double boltzmann() const { return kboltz; }
  const double *temperature_array() const { return temperature; }
  // per atom: dvx/dx, dvx/dy, dvy/dx, dvy/dy, dT/dx, dT/dy
  const double *const *gradients() const { return gradient; }
  static constexpr int NGRADIENT = 6;

 protected:
  double cut_h, cut_H;        // short range h of all SPAM terms, long range H of the cohesion
  SPAM::LucyKernel kernel_h, kernel_H;
  int eos;                    // EOS_VDW or EOS_QUADRATIC
  double avdw, bvdw;          // vdW a and b (per unit mass), Eq. (12)
  double aquad;               // A of p = rho^2 - A, Eq. (A3)
  double sattr;               // s of the extra central attraction, Eq. (A4)
  double kboltz;              // k = k_B/m
  double eta, eta_v, kappa;   // shear and bulk viscosity, heat conductivity

  int nmax;                   // allocated length of the per-atom arrays
  double *temperature;        // T_i
  double *ecoh;               // cohesive energy per mass of atom i (H range)
  double **gradient;          // (dvx/dx, dvx/dy, dvy/dx, dvy/dy)_i Eq. (8), (dT/dx, dT/dy)_i Eq. (10)
  double **ptensor;           // (Pxx, Pxy, Pyy)_i / rho_i^2, Eqs. (6)-(7)
  double **qflux;             // (Qx, Qy)_i / rho_i^2, Eq. (9)
  int comm_stage;             // which fields the pack/unpack functions move

  // pairs i < j closer than h, collected by the long-range pass: partners of
  // ilist[ii] are short_j[short_first[ii] .. short_first[ii+1]-1], with
  // grad_i w_h(r_ij) = (short_grad[2k], short_grad[2k+1])
  int *short_first;
  int *short_j;
  double *short_grad;
  int max_short_first, max_short;

  void allocate();
  void grow_arrays();
  void grow_short_pairs(int ninum, bigint npairs = 0);
  void long_range_pass(bool with_forces);
  void sum_ghost_contributions(int stage, int nvalues);
  void finish_densities();
  void check_state();
  void gradient_pass();
  void flux_from_gradients();
  void short_range_force_pass();
  double thermal_energy(int i) const;
  double cold_energy(double rho) const;
  double short_range_pressure(double rho, double temp) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
