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

#ifdef FIX_CLASS
// clang-format off
FixStyle(spam/rk4,FixSPAMRK4);
// clang-format on
#else

#ifndef LMP_FIX_SPAM_RK4_H
#define LMP_FIX_SPAM_RK4_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPAMRK4 : public Fix {
 public:
  FixSPAMRK4(class LAMMPS *, int, char **);
  ~FixSPAMRK4() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  int modify_param(int, char **) override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 private:
  class PairSPAMVdw *pair;
  std::vector<Fix *> stage_fixes;     // post_force fixes that act in every RK4 stage
  std::vector<Fix *> thread_fixes;    // fix omp (package omp): clears the thread copies
  double temp_init;                  // temp keyword: initial temperature, < 0 if not given
  int temp_applied;                  // 1 once temp_init has been set (saved in restarts)
  int timestep_warned;               // 1 once this run has warned about the time step
  int thermostat;                    // 1 if the thermostat keyword was given
  struct Target {                    // Tstart or Tstop: a number or an equal-style variable
    double value = 0.0;
    std::string variable;
    int ivariable = -1;
  } temp_start, temp_stop;
  double temp_damp;
  double start_value, stop_value;    // the variables' values at the start of this step

  int nmax;
  double **x0, **v0, *e0;            // state at the start of the step
  double **xsum, **vsum, *esum;      // weighted sum of the stage derivatives
  int moving_group, movingbit;       // keyword walls: wall atoms moved at their velocities
  double wall_step[4];               // this step's weighted stage sums of the force on the
                                     // walls (x, y, z) and of their power on the fluid
  double wall_totals[4];             // the impulse the walls took up, the work they did

  // thermal fluctuations (keyword fluctuations): a pairwise friction with its random impulse
  // and a pairwise conduction with its random heat
  struct Fluctuations {
    double kb = 0.0;                 // the particles' Boltzmann constant KB, 0 = off
    int seed = 0;
    double friction = -1.0;          // the friction's shear viscosity, < 0: the fluid's eta
    double coefficient = 0.0;        // gamma_ij = coefficient m_i m_j F(r)/(rho_i rho_j)
    double conduction = 0.0;         // lambda_ij = conduction m_i m_j F(r)/(rho_i rho_j)
  } fluct;
  struct FrictionPair {              // a pair closer than h, for one friction step
    int i, j;
    double e[3];                     // (x_i - x_j)/r
    double half_gamma_dt;            // gamma_ij dt/2
    double self;                     // gamma_ij dt/(2 mu_ij), mu_ij the reduced mass
    double fixed;                    // the random impulse on i along e minus the friction of
                                     // the velocities before the step: R_ij - gamma dt/2 e.v_ij
    double impulse;                  // the impulse on i along e of the last iteration
    double half_lambda_dt;           // lambda_ij dt/2 of the pairwise conduction
    double heat_noise;               // the random heat i gets from j
  };
  std::vector<FrictionPair> friction_pairs;
  int nmax_ghost;                    // allocated length of the arrays below, ghosts included
  double **vstart, **vtrial;         // velocities before and during the friction step
  double **impulse, *heat;           // per-atom sums of the pair impulses and heats
  double **tsums;                    // per-atom sums of the conduction step
  double *ttrial, *tdiag, *trhs;     // T' during the conduction step, its equation's terms
  int comm_mode;                     // what the fix's pack/unpack functions move
  int iterations_last;               // iterations of the last friction step

  int parse_fluctuations(int narg, char **arg, int iarg);
  void init_fluctuations();
  void fluctuation_step();
  void build_friction_pairs();
  double friction_iteration();
  template <int DIM> void pair_impulses();
  void friction_heat();
  void conduction_step();
  template <typename Terms> void conduction_sums(int ncolumn, Terms terms);
  struct FrictionRates {
    double coupling, heat_noise;
  };
  FrictionRates friction_rates();
  void grow_ghost_arrays();

  void grow_arrays();
  void stage(double weight, double advance, double &maxdispsq);
  void wall_stage(double weight, double advance, double &maxdispsq);
  void sum_wall_exchange(double dt);
  void check_groups();
  void evaluate_forces(double advance);
  int parse_thermostat(int narg, char **arg, int iarg, const char *command);
  void parse_target(const char *text, Target &target, const char *command);
  void evaluate_targets();
  void add_thermostat(double advance);
  void check_timestep(bool report);
  double displacement_sq(int i, double **xhold) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
