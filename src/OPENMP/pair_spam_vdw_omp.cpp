/* ----------------------------------------------------------------------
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
   The passes of pair_style spam/vdw on OpenMP threads: each thread takes a
   fixed range of the neighbor list (the same in every pass, so that it
   finds the short pairs it collected) and sums into its own copies of the
   per-atom arrays, which are added up after each pass.  Communication and
   the state check run between the parallel regions, on the master thread.
------------------------------------------------------------------------- */

#include "pair_spam_vdw_omp.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_omp.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "suffix.h"
#include "thr_data.h"

#include "omp_compat.h"

#include <exception>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairSPAMVdwOMP::PairSPAMVdwOMP(LAMMPS *lmp) :
    PairSPAMVdw(lmp), ThrOMP(lmp, THR_PAIR), nmax_thr(0), nthreads_thr(0), rho_thr(nullptr), ecoh_thr(nullptr),
    gradient_thr(nullptr)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

PairSPAMVdwOMP::~PairSPAMVdwOMP()
{
  memory->destroy(rho_thr);
  memory->destroy(ecoh_thr);
  memory->destroy(gradient_thr);
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdwOMP::compute(int eflag, int vflag)
{
  if (setup_check) check_run_setup();
  ev_init(eflag, vflag);
  grow_arrays();
  prepare_pass_list();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = pass.inum;
  const int nsum = nsummed();
  thread_error.clear();
  if ((int) short_pairs.size() < nthreads) short_pairs.resize(nthreads);
  if ((int) near_scratch.size() < nthreads) near_scratch.resize(nthreads);

  // pass 1: densities, cohesive energies, central forces, short pairs
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    Sums sums = thread_sums(thr, tid, nall);
    clear_sums(sums, SUM_DENSITY, 0, nsum);
    try {    // growing the short-pair buffers may fail; no exception may leave the region
      long_range_pass(ifrom, ito, true, sums);
    } catch (std::exception &e) {
#if defined(_OPENMP)
#pragma omp critical
#endif
      if (thread_error.empty()) thread_error = e.what();
    }
    reduce_thread_copies(atom->rho, rho_thr, nsum, nall, tid);
    reduce_thread_copies(ecoh, ecoh_thr, nsum, nall, tid);
    thr->timer(Timer::PAIR);
  }
  if (!thread_error.empty()) error->one(FLERR, "Pair spam/vdw/omp: {}", thread_error);
  // the wall pairs on the master thread, into the arrays of thread 0 (those of the atoms)
  wall_long_range(true);
  wall_mirror_velocities();
  share_densities();

  // pass 2: gradients
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    Sums sums = thread_sums(thr, tid, nall);
    clear_sums(sums, SUM_GRADIENT, 0, nsum);
    gradient_pass(ifrom, ito, sums);
    reduce_thread_copies(gradient[0], gradient_thr[0], ngradient() * nsum, ngradient() * nall, tid);
    thr->timer(Timer::PAIR);
  }
  wall_gradients();
  share_fluxes();
  // before pass 3, so that the threads' reduction (and f dot r) includes the wall forces
  wall_short_range_forces();

  // pass 3: short-range forces and heat; then forces, energies, virial of all threads
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    Sums sums = thread_sums(thr, tid, nall);
    short_range_force_pass(ifrom, ito, sums);
    thr->timer(Timer::PAIR);
    data_reduce_thr(atom->desph, nall, nthreads, 1, tid);
    reduce_thr(this, eflag, vflag, thr);
  }
  tally_internal_energy();
}

/* ----------------------------------------------------------------------
   thread tid's targets: its copies of rho, ecoh and the gradients, and the
   force and d(mu)/dt copies that fix omp clears before each evaluation
------------------------------------------------------------------------- */

PairSPAMVdw::Sums PairSPAMVdwOMP::thread_sums(ThrData *thr, int tid, int nall)
{
  return Sums{rho_thr + (bigint) tid * nall, ecoh_thr + (bigint) tid * nall, thr->get_de(),
              thr->get_f(), gradient_thr + (bigint) tid * nall, tid};
}

/* ----------------------------------------------------------------------
   target[m] = sum over threads t of copies[t * stride + m], m < n; each
   thread adds up its own slice after all threads have finished summing
------------------------------------------------------------------------- */

void PairSPAMVdwOMP::reduce_thread_copies(double *target, const double *copies, int n, int stride,
                                          int tid)
{
  const int nthreads = comm->nthreads;
  sync_threads();
  const int delta = n / nthreads + 1;
  const int from = tid * delta;
  const int to = MIN(n, from + delta);
  for (int m = from; m < to; m++) {
    double sum = 0.0;
    for (int t = 0; t < nthreads; t++) sum += copies[(bigint) t * stride + m];
    target[m] = sum;
  }
  sync_threads();
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdwOMP::grow_arrays()
{
  PairSPAMVdw::grow_arrays();
  if (nmax_thr >= nmax && nthreads_thr == comm->nthreads) return;
  nmax_thr = nmax;
  nthreads_thr = comm->nthreads;
  const bigint ncopies = (bigint) comm->nthreads * nmax;
  if (ncopies * ngradient() > MAXSMALLINT)
    error->one(FLERR, "Pair spam/vdw/omp: too many atoms x threads on one rank ({})", ncopies);
  memory->destroy(rho_thr);
  memory->destroy(ecoh_thr);
  memory->destroy(gradient_thr);
  memory->create(rho_thr, ncopies, "pair:rho_thr");
  memory->create(ecoh_thr, ncopies, "pair:ecoh_thr");
  memory->create(gradient_thr, ncopies, ngradient(), "pair:gradient_thr");
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdwOMP::tally_pair(int i, int j, int nlocal, int newton_pair, const double *fij,
                                const double *del, int tid)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, 0.0, 0.0, fij[0], fij[1], fij[2], del[0],
                   del[1], del[2], fix->get_thr(tid));
}

/* ---------------------------------------------------------------------- */

double PairSPAMVdwOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairSPAMVdw::memory_usage();
  bytes += (double) nthreads_thr * nmax_thr * (2 + ngradient()) * sizeof(double);
  return bytes;
}
