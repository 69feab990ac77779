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

/* ----------------------------------------------------------------------
   Contributing authors: the SPAM package developers
   OpenMP version of pair_style spam/vdw: the same passes on threads
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(spam/vdw/omp,PairSPAMVdwOMP);
// clang-format on
#else

#ifndef LMP_PAIR_SPAM_VDW_OMP_H
#define LMP_PAIR_SPAM_VDW_OMP_H

#include "pair_spam_vdw.h"
#include "thr_omp.h"

#include <string>

namespace LAMMPS_NS {

class PairSPAMVdwOMP : public PairSPAMVdw, public ThrOMP {
 public:
  PairSPAMVdwOMP(class LAMMPS *);
  ~PairSPAMVdwOMP() override;

  void compute(int, int) override;
  double memory_usage() override;

 protected:
  int nmax_thr, nthreads_thr;    // allocated atoms per thread and threads of the copies below
  double *rho_thr;       // per-thread copies of the sums, thread t at offset t * nall
  double *ecoh_thr;
  double **gradient_thr;
  std::string thread_error;    // what a thread caught in the long-range pass

  void grow_arrays() override;
  Sums thread_sums(ThrData *thr, int tid, int nall);
  void reduce_thread_copies(double *target, const double *copies, int n, int stride, int tid);
  void tally_pair(int i, int j, int nlocal, int newton_pair, const double *fij, const double *del,
                  int tid) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
