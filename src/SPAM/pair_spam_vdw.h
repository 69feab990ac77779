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

#include <vector>

namespace LAMMPS_NS {

class PairSPAMVdw : public Pair {
 public:
  enum { EOS_VDW, EOS_QUADRATIC };        // in the order coeff() parses them
  enum { CALORIC_PAIR, CALORIC_LOCAL };
  enum { WORK_SYMMETRIC, WORK_OWN };
  enum { CONDUCTION_GRADIENT, CONDUCTION_PAIRWISE };
  // the numeric pair_coeff keywords a b A s kB eta eta_v kappa
  enum Coeff { COEFF_A, COEFF_B, COEFF_AQUAD, COEFF_S, COEFF_KB, COEFF_ETA, COEFF_ETA_V, COEFF_KAPPA, NCOEFF };

  PairSPAMVdw(class LAMMPS *);
  ~PairSPAMVdw() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  double memory_usage() override;

  // used by fix spam/rk4, the computes and the spam_temp command
  void compute_densities();
  int set_temperature(int groupbit, double temp);
  bool fluid_type(int itype) const { return itype < (int) fluid.size() && fluid[itype]; }
  // wall types: not fluid, but in the fluid's sums (pair_coeff F W wall a <a>; see the doc)
  bool wall_type(int itype) const { return itype < (int) wall.size() && wall[itype]; }
  bool has_walls() const { return nwall_types > 0; }
  struct TimestepLimits {
    double acoustic, viscous, thermal, force;
  };
  TimestepLimits timestep_limits();
  double mean_temperature(int groupbit) const;
  double internal_energy(int i, double temp) const;
  double pressure(int i) const;
  double boltzmann() const { return kboltz; }
  const double *temperature_array() const { return temperature; }
  int dimension() const { return dim; }
  int kernel_kind() const { return kernel; }
  const SPAM::Kernel &short_kernel() const { return kernel_h; }
  // the fluid's transport coefficients (pair_coeff eta, eta_v, kappa); a part of them can be
  // carried by another mechanism (the pairwise friction and conduction of fix spam/rk4
  // fluctuations), which leaves the SPH stress and heat flux max(0, eta - shear),
  // max(0, eta_v - bulk) and max(0, kappa - conduction), until the next init_style()
  double shear_viscosity() const { return eta; }
  double bulk_viscosity() const { return eta_v; }
  double conductivity() const { return kappa; }
  void delegate_transport(double shear, double bulk, double conduction);
  double sph_shear_viscosity() const { return eta_sph; }
  double sph_bulk_viscosity() const { return eta_v_sph; }
  double sph_conductivity() const { return kappa_sph; }
  // per atom, ngradient() columns: dv_a/dx_b at grad_v(a, b), then dT/dx_b at grad_T(b)
  const double *const *gradients() const { return gradient; }
  int ngradient() const { return dim * (dim + 1); }
  int grad_v(int a, int b) const { return a * dim + b; }
  int grad_T(int b) const { return dim * dim + b; }
  static constexpr int MAXGRADIENT = 12;    // 3d

 protected:
  int dim;                    // 2 or 3, from the dimension command
  double cut_h, cut_H;        // short range h of all SPAM terms, long range H of the cohesion
  int kernel;                 // SPAM::KernelKind of both ranges, the pair_style keyword kernel
  SPAM::Kernel kernel_h, kernel_H;
  int eos;                    // EOS_VDW or EOS_QUADRATIC
  int caloric;                // CALORIC_PAIR or CALORIC_LOCAL: which cohesive energy u holds
  int work_split;             // WORK_SYMMETRIC or WORK_OWN: how a pair shares P:grad v
  int conduction_form;        // CONDUCTION_GRADIENT (Eqs. 5, 9, 10) or CONDUCTION_PAIRWISE
  double avdw, bvdw;          // vdW a and b (per unit mass), Eq. (12)
  double aquad;               // A of p = rho^2 - A, Eq. (A3)
  double sattr;               // s of the extra central attraction, Eq. (A4)
  double kboltz;              // k = k_B/m
  double eta, eta_v, kappa;   // shear and bulk viscosity, heat conductivity
  double eta_sph, eta_v_sph, kappa_sph;    // those of the SPH stress and heat flux: see
                                          // delegate_transport()

  static double PairSPAMVdw::*const COEFF_MEMBERS[NCOEFF];

  int nmax;                   // allocated length of the per-atom arrays
  double *temperature;        // T_i
  double *ecoh;               // cohesive energy per mass of atom i (H range)
  double **gradient;          // (grad v)_i Eq. (8), (grad T)_i Eq. (10): see grad_v(), grad_T()
  double **ptensor;           // upper triangle of P_i / rho_i^2 by rows, Eqs. (6)-(7):
                              // 2d (xx, xy, yy), 3d (xx, xy, xz, yy, yz, zz)
  double **qflux;             // Q_i / rho_i^2, Eq. (9)
  double *pair_rate;          // sum_j m_j F_ij / rho_j of the pairwise conduction's time step
  int comm_stage;             // which fields the pack/unpack functions move
  std::vector<char> fluid;    // per type: 1 if the type is SPAM fluid (pair_coeff I I given)
  std::vector<char> wall;     // per type: 1 if a wall type (in a pair_coeff F W wall)
  int nwall_types;
  int **wallflag;             // per type pair: 1 if pair_coeff I J wall
  double **a_wall;            // per type pair: the fluid-wall cohesion a of pair_coeff I J wall
  int setup_check;            // 1 until the first force evaluation of a run has been checked
  int setup_state;            // 1 until check_state() has checked that evaluation

  // where a pass adds its per-atom sums: the atom arrays, or one thread's copies
  struct Sums {
    double *rho, *ecoh, *desph;
    double **f;
    double **gradient;
    int tid;
  };
  enum { SUM_DENSITY, SUM_GRADIENT };

  // the pairs closer than h (each once) with grad_i w_h(r_ij), collected by the long-range pass, one
  // set per thread: partners of ilist[ii] are j[short_first[ii] + k], k < short_num[ii],
  // with the gradient grad[dim (short_first[ii] + k) + c], c < dim
  struct ShortPairs {
    int *j = nullptr;
    double *grad = nullptr;
    int max = 0;
  };
  std::vector<ShortPairs> short_pairs;

  // scratch, one per thread: the neighbours of one atom closer than H with their H-range terms
  struct NearNeighbours {
    std::vector<int> j;
    std::vector<double> del[3], r, coh, fcentral;
    void grow(int n)
    {
      if ((int) j.size() >= n) return;
      j.resize(n);
      for (auto *column : {&del[0], &del[1], &del[2], &r, &coh, &fcentral}) column->resize(n);
    }
  };
  std::vector<NearNeighbours> near_scratch;
  int *short_first, *short_num;
  // the scratch slots of atom i's neighbours: 0 .. ninner-1 closer than h, outer_first ..
  // outer_last-1 between h and H
  struct NearSplit {
    int ninner, outer_first, outer_last;
  };
  template <int DIM, int LEVEL>
  NearSplit split_neighbours(const double *x, const double *xi, const int *jlist, int jnum,
                             NearNeighbours &near) const;
  template <int DIM>
  int split_blocks_avx512(const double *x, const double *xi, const int *jlist, int jnum,
                          NearNeighbours &near, int &ninner, int &nouter) const;
  template <int KERNEL> void h_range_terms(NearNeighbours &near, int kfrom, int kto) const;
  int simd;    // SPAM::SimdLevel the long-range pass runs at, chosen in init_style()
  void choose_simd();

  // what every pass reads of the atoms besides x and v
  struct PassAtoms {
    const int *ilist, *type;
    const double *mass;
    int nlocal;
  };
  PassAtoms pass_atoms() const;

  // the neighbor list as the fluid passes see it: the neighbor list itself without walls; with
  // walls, its fluid atoms only, each with its fluid neighbours first (numneigh counts those)
  // and the fluid-wall pairs apart, in wall_pairs (see prepare_pass_list())
  struct PassList {
    int inum;
    const int *ilist, *numneigh;
  };
  PassList pass;
  std::vector<int> fluid_ilist;
  int *fluid_numneigh;
  bigint pass_list_build;    // neighbor->ncalls when the list was last partitioned
  void prepare_pass_list();
  bool fluid_atom(int i) const;    // not a wall atom

  // the fluid-wall pairs of the neighbor list; those closer than h with grad_f w_h(r_fw), for
  // the mirrored state of passes 2 and 3
  struct WallPair {
    int f, w;
  };
  struct WallShortPair {
    int f, w;
    double r;
    double grad[3];
  };
  std::vector<WallPair> wall_pairs;
  std::vector<WallShortPair> wall_short;
  // per wall atom: the Shepard sums sum_f w_h(r_wf) v_f (0-2) and sum_f w_h(r_wf) (3) of the
  // fluid atoms closer than h, then the velocity of its mirror in the gradients (0-2)
  double **wall_mirror;
  void wall_long_range(bool with_forces);
  void wall_mirror_velocities();
  void wall_gradients();
  void wall_short_range_forces();
  void check_walls();

  virtual void grow_arrays();
  void grow_wall_arrays();
  void grow_short_pairs(ShortPairs &pairs, bigint npairs);
  Sums atom_sums();
  int nsummed() const;
  void clear_sums(Sums &sums, int which, int first, int last);
  void long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums);
  template <int DIM> void long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums);
  template <int DIM, int KERNEL>
  void long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums);
  template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
  void long_range_pass(int iifrom, int iito, Sums &sums);
  // the pass compiled for each SPAM::SimdLevel (spam_simd.h), with the same arithmetic
  template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR, int LEVEL>
  void long_range_atoms(int iifrom, int iito, Sums &sums);
  template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
  void long_range_pass_avx2(int iifrom, int iito, Sums &sums);
  template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
  void long_range_pass_avx512(int iifrom, int iito, Sums &sums);
  void sum_ghost_contributions(int stage, int nvalues);
  void finish_densities();
  void check_state();
  void check_run_setup();
  void print_fluid() const;
  double sound_speed(int i) const;
  void gradient_pass(int iifrom, int iito, Sums &sums);
  template <int DIM, int NEWTON_PAIR> void gradient_pass(int iifrom, int iito, Sums &sums);
  void flux_from_gradients();
  template <int DIM> void flux_from_gradients();
  void share_densities();
  void share_fluxes();
  void short_range_force_pass(int iifrom, int iito, Sums &sums);
  template <int DIM> void short_range_force_pass(int iifrom, int iito, Sums &sums);
  template <int DIM, int EVFLAG, int NEWTON_PAIR, int WORK_OWN_PRESSURE>
  void short_range_force_pass(int iifrom, int iito, Sums &sums);
  double max_pair_conduction_rate();
  template <int DIM>
  double pair_heat(int i, int j, const double *gw, double c, const double *x,
                   const double *rho) const;
  // fij and del have 3 components (z = 0 in 2d)
  virtual void tally_pair(int i, int j, int nlocal, int newton_pair, const double *fij,
                          const double *del, int tid);
  void tally_internal_energy();
  void allocate();
  int read_restart_record(FILE *fp, int *ints, double *doubles);
  int restart_version;    // of the record read_restart_settings() read last
  void coeff_wall(int narg, char **arg, int ilo, int ihi, int jlo, int jhi);
  bool same_fluid(int neos, int ncaloric, int nwork, int nconduction, const double *values) const;
  double thermal_energy(int i) const;
  double potential_energy(int i) const;
  double cold_energy(double rho) const;
  double short_range_pressure(double rho, double temp) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
