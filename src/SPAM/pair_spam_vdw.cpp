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
   Smoothed-particle van der Waals fluid of S. Nugent and H. A. Posch,
   Phys. Rev. E 62, 4968 (2000); derivations in doc/pair_spam_vdw.rst
------------------------------------------------------------------------- */

#include "pair_spam_vdw.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "spam_center.h"
#include "spam_simd.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
const char *const CITE_SPAM =
    "pair_style spam/vdw: doi:10.1103/PhysRevE.62.4968\n\n"
    "@Article{Nugent2000,\n"
    " author = {S. Nugent and H. A. Posch},\n"
    " title = {Liquid drops and surface tension with smoothed particle applied mechanics},\n"
    " journal = {Phys.\\ Rev.\\ E},\n"
    " year = 2000,\n"
    " volume = 62,\n"
    " number = 4,\n"
    " pages = {4968--4975},\n"
    " doi = {10.1103/PhysRevE.62.4968}\n"
    "}\n\n";

// the numeric pair_coeff keywords, in the order of PairSPAMVdw::Coeff
const char *const COEFF_NAMES[] = {"a", "b", "A", "s", "kB", "eta", "eta_v", "kappa"};

// the restart record (see write_restart)
constexpr int RESTART_MAGIC = 0x4d415053;    // "SPAM"
constexpr int RESTART_VERSION = 5;
// version 2 ends at RI_KERNEL: its records read as Lucy's kernel, as those of version 1;
// versions 3 and 4 end at RI_CONDUCTION: they read as the gradient conduction
enum RestartInt { RI_EOS, RI_CALORIC, RI_WORK, RI_KERNEL, RI_CONDUCTION, NRESTART_INT };
enum RestartDouble { RD_CUT_H, RD_CUT_HLONG, RD_COEFF, NRESTART_DOUBLE = RD_COEFF + PairSPAMVdw::NCOEFF };

// communication stages: forward (owners to ghosts) and, with newton on, reverse (ghost sums)
enum { COMM_DENSITY, COMM_FLUX, COMM_DENSITY_SUM, COMM_GRADIENT_SUM, COMM_WALL_SUM, COMM_WALL_MIRROR,
       COMM_RATE_SUM };
constexpr int NWALLSUM = 4;      // reverse: the Shepard sums of a wall atom; forward: 3 of them
constexpr int NDENSITY = 2;     // forward: rho, T; reverse: rho, ecoh
constexpr int MAXFLUX = 9;      // forward: P/rho^2 (6 in 3d), Q/rho^2 (3 in 3d)

// the time step limits of RK4 with Lucy's kernel, measured on uniform fluids (doc, "Time step"):
// dt < C h/c, C rho h^2/(eta + eta_v), C rho k h^2/kappa, C sqrt(h/|f/m|); another kernel's
// scale with its rms width sigma (measured too): h sigma/sigma_lucy in place of h
constexpr double CFL_ACOUSTIC = 0.5;
constexpr double CFL_VISCOUS = 0.35;
constexpr double CFL_THERMAL = 0.3;
// the pairwise conduction: dt < C / max_i d_i, d_i = sum_j lambda_ij/C_i.  At C = 1 every
// coefficient of RK4's update of the temperatures is >= 0 (its polynomial's derivatives are at
// -1), so a step makes each T a weighted mean of old ones, and the step is stable (Gershgorin:
// the eigenvalues lie in [-2 d, 0], RK4's interval is 2.785); measured stable up to C = 2.3-2.5
constexpr double CFL_PAIR_THERMAL = 1.0;
constexpr double CFL_FORCE = 0.25;
constexpr double BIG = 1.0e300;    // no limit

// entries of the pressure tensor's upper triangle, stored by rows: ntensor(dim) of them,
// (a, b) with a <= b at tensor_index(dim, a, b)
constexpr int ntensor(int dim)
{
  return dim * (dim + 1) / 2;
}
constexpr int tensor_index(int dim, int a, int b)
{
  return a <= b ? a * dim - a * (a - 1) / 2 + (b - a) : tensor_index(dim, b, a);
}

// small vectors and symmetric tensors of the passes, written out per dimension: the hot loops
// must not depend on the compiler unrolling loops over components
template <int DIM> double dot(const double *a, const double *b);
template <> inline double dot<2>(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1];
}
template <> inline double dot<3>(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// out = P g for the symmetric tensor P stored as its upper triangle by rows
template <int DIM> void tensor_times(const double *p, const double *g, double *out);
template <> inline void tensor_times<2>(const double *p, const double *g, double *out)
{
  out[0] = p[0] * g[0] + p[1] * g[1];
  out[1] = p[1] * g[0] + p[2] * g[1];
}
template <> inline void tensor_times<3>(const double *p, const double *g, double *out)
{
  out[0] = p[0] * g[0] + p[1] * g[1] + p[2] * g[2];
  out[1] = p[1] * g[0] + p[3] * g[1] + p[4] * g[2];
  out[2] = p[2] * g[0] + p[4] * g[1] + p[5] * g[2];
}
}    // namespace

// the members that hold the numeric pair_coeff keywords, in the order of Coeff
double PairSPAMVdw::*const PairSPAMVdw::COEFF_MEMBERS[PairSPAMVdw::NCOEFF] = {
    &PairSPAMVdw::avdw,   &PairSPAMVdw::bvdw, &PairSPAMVdw::aquad, &PairSPAMVdw::sattr,
    &PairSPAMVdw::kboltz, &PairSPAMVdw::eta,  &PairSPAMVdw::eta_v, &PairSPAMVdw::kappa};

/* ---------------------------------------------------------------------- */

PairSPAMVdw::PairSPAMVdw(LAMMPS *lmp) :
    Pair(lmp), dim(2), temperature(nullptr), ecoh(nullptr), gradient(nullptr),
    ptensor(nullptr), qflux(nullptr), pair_rate(nullptr), nwall_types(0), wallflag(nullptr), a_wall(nullptr),
    fluid_numneigh(nullptr), pass_list_build(-1), wall_mirror(nullptr), short_first(nullptr),
    short_num(nullptr), restart_version(0)
{
  if (lmp->citeme) lmp->citeme->add(CITE_SPAM);
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 0;    // pair_coeff I J for a subset of types (with hybrid/overlay); one fluid
  setup_check = 0;
  setup_state = 0;
  manybody_flag = 1;
  comm_forward = MAXFLUX;
  comm_reverse = MAXGRADIENT;
  comm_stage = COMM_DENSITY;
  nmax = 0;
  simd = SPAM::SIMD_NONE;
  short_pairs.resize(1);
  near_scratch.resize(1);

  cut_h = cut_H = 0.0;
  kernel = SPAM::KERNEL_LUCY;
  eos = EOS_VDW;
  avdw = bvdw = aquad = sattr = 0.0;
  kboltz = 1.0;
  eta = eta_v = kappa = 0.0;
  eta_sph = eta_v_sph = kappa_sph = 0.0;
  caloric = CALORIC_PAIR;
  work_split = WORK_SYMMETRIC;
  conduction_form = CONDUCTION_GRADIENT;
}

/* ---------------------------------------------------------------------- */

PairSPAMVdw::~PairSPAMVdw()
{
  memory->destroy(temperature);
  memory->destroy(ecoh);
  memory->destroy(gradient);
  memory->destroy(ptensor);
  memory->destroy(qflux);
  memory->destroy(pair_rate);
  memory->destroy(short_first);
  memory->destroy(short_num);
  memory->destroy(fluid_numneigh);
  memory->destroy(wall_mirror);
  for (auto &pairs : short_pairs) {
    memory->destroy(pairs.j);
    memory->destroy(pairs.grad);
  }
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(wallflag);
    memory->destroy(a_wall);
  }
}

/* ----------------------------------------------------------------------
   one force evaluation, three passes over each pair once (half neighbor list):
   1. long_range_pass over the half neighbor list (range H): densities,
      cohesive energies, the central H-range forces; it also collects the
      pairs closer than h with their kernel gradient (the short pairs)
   2. gradient_pass over the short pairs: grad v, grad T; then P and Q
   3. short_range_force_pass over the short pairs: Eqs. (4) and (5)
   With newton on, sums onto ghosts are reverse-communicated after 1 and 2;
   what the next pass needs of the ghosts is forward-communicated.
   pair_style spam/vdw/omp runs the same passes on threads.
------------------------------------------------------------------------- */

void PairSPAMVdw::compute(int eflag, int vflag)
{
  if (setup_check) check_run_setup();
  ev_init(eflag, vflag);
  grow_arrays();
  prepare_pass_list();
  Sums sums = atom_sums();
  const int inum = pass.inum;

  clear_sums(sums, SUM_DENSITY, 0, nsummed());
  long_range_pass(0, inum, true, sums);
  wall_long_range(true);
  wall_mirror_velocities();
  share_densities();

  clear_sums(sums, SUM_GRADIENT, 0, nsummed());
  gradient_pass(0, inum, sums);
  wall_gradients();
  share_fluxes();

  short_range_force_pass(0, inum, sums);
  wall_short_range_forces();
  tally_internal_energy();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   between the passes: after pass 1, the ghost sums go to their owners, T
   and the state check follow, and rho, T go to the ghosts; after pass 2,
   likewise the gradients, then P and Q of owned atoms go to the ghosts
------------------------------------------------------------------------- */

void PairSPAMVdw::share_densities()
{
  finish_densities();
  check_state();
  comm_stage = COMM_DENSITY;
  comm->forward_comm(this, NDENSITY);
}

void PairSPAMVdw::share_fluxes()
{
  sum_ghost_contributions(COMM_GRADIENT_SUM, ngradient());
  flux_from_gradients();
  comm_stage = COMM_FLUX;
  comm->forward_comm(this, ntensor(dim) + dim);
}

/* ----------------------------------------------------------------------
   rho_i (range h, Eq. 3), cohesive energy per mass and T_i of owned atoms,
   without forces (fix spam/rk4 uses it to set T before the first step)
------------------------------------------------------------------------- */

void PairSPAMVdw::compute_densities()
{
  grow_arrays();
  prepare_pass_list();
  Sums sums = atom_sums();
  clear_sums(sums, SUM_DENSITY, 0, nsummed());
  long_range_pass(0, pass.inum, false, sums);
  wall_long_range(false);
  finish_densities();
}

/* ----------------------------------------------------------------------
   the arrays the serial passes sum into; what they read of the atoms besides
   x and v; how many atoms get sums (with
   newton on, ghosts too); zeroing the sums of pass 1 or 2 for atoms
   first .. last-1 (forces and d(mu)/dt are cleared by LAMMPS or fix omp)
------------------------------------------------------------------------- */

PairSPAMVdw::Sums PairSPAMVdw::atom_sums()
{
  return Sums{atom->rho, ecoh, atom->desph, atom->f, gradient, 0};
}

PairSPAMVdw::PassAtoms PairSPAMVdw::pass_atoms() const
{
  return PassAtoms{pass.ilist, atom->type, atom->mass, atom->nlocal};
}

int PairSPAMVdw::nsummed() const
{
  return force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
}

void PairSPAMVdw::clear_sums(Sums &sums, int which, int first, int last)
{
  for (int i = first; i < last; i++) {
    if (which == SUM_DENSITY) {
      sums.rho[i] = sums.ecoh[i] = 0.0;
    } else {
      for (int c = 0; c < ngradient(); c++) sums.gradient[i][c] = 0.0;
    }
  }
}

/* ----------------------------------------------------------------------
   the vector instruction set of the long-range pass: the best the CPU has,
   capped by the environment variable SPAM_SIMD (see spam_simd.h)
------------------------------------------------------------------------- */

void PairSPAMVdw::choose_simd()
{
  const int requested = SPAM::simd_requested();
  if (requested == SPAM::NSIMD)
    error->all(FLERR, "Pair style spam/vdw: environment variable SPAM_SIMD is {}, not one of {}",
               getenv("SPAM_SIMD"), SPAM::simd_names());
  const int supported = SPAM::simd_supported();
  simd = (requested < 0) ? supported : MIN(requested, supported);
}

/* ----------------------------------------------------------------------
   pass 1 over the pairs closer than H, each once, for ilist[iifrom .. iito-1]:
   the density (Eq. 3), the cohesive energies and, with forces, the central
   H-range forces with their work (see h_range_terms() and add_central());
   the pairs closer than h are stored with grad_i w_h for passes 2 and 3.
------------------------------------------------------------------------- */

void PairSPAMVdw::long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums)
{
  if (dim == 3) long_range_pass<3>(iifrom, iito, with_forces, sums);
  else long_range_pass<2>(iifrom, iito, with_forces, sums);
}

template <int DIM>
void PairSPAMVdw::long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums)
{
  switch (kernel) {
    case SPAM::KERNEL_WENDLAND_C2:
      long_range_pass<DIM, SPAM::KERNEL_WENDLAND_C2>(iifrom, iito, with_forces, sums);
      break;
    case SPAM::KERNEL_WENDLAND_C4:
      long_range_pass<DIM, SPAM::KERNEL_WENDLAND_C4>(iifrom, iito, with_forces, sums);
      break;
    default:
      long_range_pass<DIM, SPAM::KERNEL_LUCY>(iifrom, iito, with_forces, sums);
  }
}

template <int DIM, int KERNEL>
void PairSPAMVdw::long_range_pass(int iifrom, int iito, bool with_forces, Sums &sums)
{
  const int newton_pair = force->newton_pair;
  if (!with_forces) {
    if (newton_pair) long_range_pass<DIM, KERNEL, 0, 0, 1>(iifrom, iito, sums);
    else long_range_pass<DIM, KERNEL, 0, 0, 0>(iifrom, iito, sums);
  } else if (evflag) {
    if (newton_pair) long_range_pass<DIM, KERNEL, 1, 1, 1>(iifrom, iito, sums);
    else long_range_pass<DIM, KERNEL, 1, 1, 0>(iifrom, iito, sums);
  } else {
    if (newton_pair) long_range_pass<DIM, KERNEL, 1, 0, 1>(iifrom, iito, sums);
    else long_range_pass<DIM, KERNEL, 1, 0, 0>(iifrom, iito, sums);
  }
}

/* ----------------------------------------------------------------------
   the neighbours of atom i closer than H into the scratch arrays: those
   closer than h to the front (slots 0 .. ninner-1), those between h and H to
   the back (outer_first .. jnum), without branches, since which range a
   neighbour is in is unpredictable; r_ij and del = x_i - x_j for each
------------------------------------------------------------------------- */

template <int DIM, int LEVEL>
SPAM_ALWAYS_INLINE PairSPAMVdw::NearSplit
PairSPAMVdw::split_neighbours(const double *x, const double *xi, const int *jlist, int jnum,
                              NearNeighbours &near) const
{
  const double cut_hsq = cut_h * cut_h;
  const double cut_Hsq = cut_H * cut_H;
  near.grow(jnum + 1);
  int *near_j = near.j.data();
  double *near_r = near.r.data();
  double *near_del[DIM];
  for (int c = 0; c < DIM; c++) near_del[c] = near.del[c].data();

  int ninner = 0, nouter = 0, jj = 0;
#ifdef SPAM_SIMD_X86
  if (LEVEL == SPAM::SIMD_AVX512)
    jj = split_blocks_avx512<DIM>(x, xi, jlist, jnum, near, ninner, nouter);
#endif
  for (; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    double del[DIM];
    for (int c = 0; c < DIM; c++) del[c] = xi[c] - x[3 * j + c];
    const double rsq = dot<DIM>(del, del);
    const int inner = rsq < cut_hsq;
    const int k = inner ? ninner : jnum - nouter;    // slot jnum - nouter is free scratch
    near_j[k] = j;
    for (int c = 0; c < DIM; c++) near_del[c][k] = del[c];
    near_r[k] = rsq;
    ninner += inner;
    nouter += !(rsq >= cut_Hsq) & !inner;    // NaN counts, so that it reaches check_state()
  }
  const NearSplit split{ninner, jnum + 1 - nouter, jnum + 1};
  SPAM::Roots<LEVEL>::apply(near_r, split.ninner);
  SPAM::Roots<LEVEL>::apply(near_r + split.outer_first, nouter);
  return split;
}

#ifdef SPAM_SIMD_X86
/* ----------------------------------------------------------------------
   split_neighbours() for the neighbours in whole blocks of 8, 8 at a time
   with AVX-512: the x_j gathered, each range's lanes compressed in a
   register and stored with a mask (rather than by a compressing store to
   memory, which some CPUs run slowly).  The slots and values are those of
   the scalar loop: the inner lanes in list order from the front, the outer
   ones reversed before they are compressed, so that they fill the back
   downwards as there.  Returns the first neighbour left to the scalar loop.
------------------------------------------------------------------------- */

template <int DIM>
SPAM_TARGET_AVX512 int PairSPAMVdw::split_blocks_avx512(const double *x, const double *xi,
                                                          const int *jlist, int jnum,
                                                          NearNeighbours &near, int &ninner,
                                                          int &nouter) const
{
  int *near_j = near.j.data();
  double *near_r = near.r.data();
  double *near_del[DIM];
  for (int c = 0; c < DIM; c++) near_del[c] = near.del[c].data();
  const __m512d cut_hsq = _mm512_set1_pd(cut_h * cut_h);
  const __m512d cut_Hsq = _mm512_set1_pd(cut_H * cut_H);
  __m512d xi_c[DIM];
  for (int c = 0; c < DIM; c++) xi_c[c] = _mm512_set1_pd(xi[c]);
  const __m512i reverse_pd = _mm512_set_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  // the low 8 of the 16 32-bit lanes reversed (the j of the 8 neighbours are there)
  const __m512i reverse_epi32 =
      _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i neighmask = _mm256_set1_epi32(NEIGHMASK);

  int jj = 0;
  for (; jj + 8 <= jnum; jj += 8) {
    const __m256i j8 = _mm256_and_si256(
        _mm256_loadu_si256(reinterpret_cast<const __m256i *>(jlist + jj)), neighmask);
    const __m256i row = _mm256_add_epi32(j8, _mm256_add_epi32(j8, j8));    // 3 j
    __m512d del[DIM];
    __m512d rsq = _mm512_setzero_pd();
    for (int c = 0; c < DIM; c++) {
      del[c] = _mm512_sub_pd(xi_c[c], _mm512_i32gather_pd(row, x + c, 8));
      const __m512d sq = _mm512_mul_pd(del[c], del[c]);
      rsq = c ? _mm512_add_pd(rsq, sq) : sq;
    }
    const __mmask8 inner = _mm512_cmp_pd_mask(rsq, cut_hsq, _CMP_LT_OQ);
    // not >= H^2, unordered included: a NaN counts, so that it reaches check_state()
    const __mmask8 outer = _mm512_cmp_pd_mask(rsq, cut_Hsq, _CMP_NGE_UQ) & (__mmask8) ~inner;
    const int nin = __builtin_popcount(inner), nout = __builtin_popcount(outer);
    const __m512i jwide = _mm512_castsi256_si512(j8);

    const __mmask8 first_in = (__mmask8) ((1u << nin) - 1u);
    _mm512_mask_storeu_epi32(near_j + ninner, first_in,
                             _mm512_maskz_compress_epi32(inner, jwide));
    for (int c = 0; c < DIM; c++)
      _mm512_mask_storeu_pd(near_del[c] + ninner, first_in,
                            _mm512_maskz_compress_pd(inner, del[c]));
    _mm512_mask_storeu_pd(near_r + ninner, first_in, _mm512_maskz_compress_pd(inner, rsq));

    // the outer lanes, last first, end at slot jnum - nouter
    const __m512d rsq_reversed = _mm512_permutexvar_pd(reverse_pd, rsq);
    const __mmask8 outer_reversed = _mm512_cmp_pd_mask(rsq_reversed, cut_Hsq, _CMP_NGE_UQ) &
        (__mmask8) ~_mm512_cmp_pd_mask(rsq_reversed, cut_hsq, _CMP_LT_OQ);
    const int base = jnum - nouter - nout + 1;
    const __mmask8 first_out = (__mmask8) ((1u << nout) - 1u);
    const __m512i j_reversed = _mm512_permutexvar_epi32(reverse_epi32, jwide);
    _mm512_mask_storeu_epi32(near_j + base, first_out,
                             _mm512_maskz_compress_epi32(outer_reversed, j_reversed));
    for (int c = 0; c < DIM; c++)
      _mm512_mask_storeu_pd(
          near_del[c] + base, first_out,
          _mm512_maskz_compress_pd(outer_reversed, _mm512_permutexvar_pd(reverse_pd, del[c])));
    _mm512_mask_storeu_pd(near_r + base, first_out,
                          _mm512_maskz_compress_pd(outer_reversed, rsq_reversed));
    ninner += nin;
    nouter += nout;
  }
  return jj;
}
#endif

/* ----------------------------------------------------------------------
   the H-range terms of scratch slots kfrom .. kto-1, in a loop the compiler
   vectorises: coh = a w_H + s/(2 h^2) omega_H, the pair's share of the
   potential energy of the two central forces (ecoh_i = -sum_j m_j coh_ij,
   u_i = k T_i + u_cold(rho_i) + ecoh_i, see doc/pair_spam_vdw.rst), and the
   central force per m_i m_j and r_ij: cohesion 2a grad w_H (Eq. 14) and
   attraction -s/h^2 w_H r_ij (Eq. A4)
------------------------------------------------------------------------- */

template <int KERNEL>
SPAM_ALWAYS_INLINE void PairSPAMVdw::h_range_terms(NearNeighbours &near, int kfrom, int kto) const
{
  const SPAM::Kernel kH = kernel_H;
  const double a = avdw;
  const double two_a = 2.0 * avdw;
  const double s_half = 0.5 * sattr / (cut_h * cut_h);
  const double s_h2 = sattr / (cut_h * cut_h);
  const double *near_r = near.r.data();
  double *near_coh = near.coh.data(), *near_fcentral = near.fcentral.data();
  for (int k = kfrom; k < kto; k++) {
    const double r = near_r[k];
    const double wH = kH.w<KERNEL>(r);
    near_coh[k] = a * wH + s_half * kH.omega<KERNEL>(r);
    near_fcentral[k] = two_a * kH.dw_over_r<KERNEL>(r) - s_h2 * wH;
  }
}

template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
SPAM_NO_CONTRACT void PairSPAMVdw::long_range_pass(int iifrom, int iito, Sums &sums)
{
  switch (simd) {
    case SPAM::SIMD_AVX512:
      long_range_pass_avx512<DIM, KERNEL, WITH_FORCES, EVFLAG, NEWTON_PAIR>(iifrom, iito, sums);
      break;
    case SPAM::SIMD_AVX2:
      long_range_pass_avx2<DIM, KERNEL, WITH_FORCES, EVFLAG, NEWTON_PAIR>(iifrom, iito, sums);
      break;
    default:
      long_range_atoms<DIM, KERNEL, WITH_FORCES, EVFLAG, NEWTON_PAIR, SPAM::SIMD_NONE>(iifrom, iito,
                                                                                       sums);
  }
}

template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
SPAM_TARGET_AVX2 void PairSPAMVdw::long_range_pass_avx2(int iifrom, int iito, Sums &sums)
{
  long_range_atoms<DIM, KERNEL, WITH_FORCES, EVFLAG, NEWTON_PAIR, SPAM::SIMD_AVX2>(iifrom, iito,
                                                                                   sums);
}

template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR>
SPAM_TARGET_AVX512 void PairSPAMVdw::long_range_pass_avx512(int iifrom, int iito, Sums &sums)
{
  long_range_atoms<DIM, KERNEL, WITH_FORCES, EVFLAG, NEWTON_PAIR, SPAM::SIMD_AVX512>(iifrom, iito,
                                                                                     sums);
}

template <int DIM, int KERNEL, int WITH_FORCES, int EVFLAG, int NEWTON_PAIR, int LEVEL>
SPAM_ALWAYS_INLINE void PairSPAMVdw::long_range_atoms(int iifrom, int iito, Sums &sums)
{
  // flat views (rows of 3: one load less per access) of arrays that do not overlap
  const double *_noalias const x = atom->x[0];
  const double *_noalias const v = atom->v[0];
  double *_noalias const f = sums.f[0];
  double *_noalias const rho = sums.rho;
  double *_noalias const ecoh_sum = sums.ecoh;
  double *_noalias const desph = sums.desph;
  const PassAtoms at = pass_atoms();
  ShortPairs &pairs = short_pairs[sums.tid];
  NearNeighbours &near = near_scratch[sums.tid];

  // local copy: the compiler cannot keep members in registers across the stores below
  const SPAM::Kernel kh = kernel_h;
  const double rho_self = kh.w<KERNEL>(0.0);
  const double coh_self = avdw * kernel_H.w<KERNEL>(0.0) +
      0.5 * sattr / (cut_h * cut_h) * kernel_H.omega<KERNEL>(0.0);

  int npairs = 0;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = at.ilist[ii];
    double xi[DIM], vi[DIM];
    for (int c = 0; c < DIM; c++) {
      xi[c] = x[3 * i + c];
      vi[c] = v[3 * i + c];
    }
    const double mi = at.mass[at.type[i]];
    const int jnum = pass.numneigh[i];
    if (npairs + jnum > pairs.max) grow_short_pairs(pairs, npairs + jnum);
    const NearSplit split = split_neighbours<DIM, LEVEL>(x, xi, list->firstneigh[i], jnum, near);
    h_range_terms<KERNEL>(near, 0, split.ninner);
    h_range_terms<KERNEL>(near, split.outer_first, split.outer_last);
    const int *near_j = near.j.data();
    const double *near_r = near.r.data(), *near_coh = near.coh.data();
    const double *near_fcentral = near.fcentral.data();
    const double *near_del[DIM];
    for (int c = 0; c < DIM; c++) near_del[c] = near.del[c].data();

    // Eq. (3): rho_i = sum_j m_j w_h(r_ij) over the pairs closer than h, self term included;
    // they are stored with grad_i w_h for passes 2 and 3
    int *short_j = pairs.j + npairs;
    double *short_grad = pairs.grad + DIM * npairs;
    double rhoi = mi * rho_self;
    for (int k = 0; k < split.ninner; k++) {
      const int j = near_j[k];
      const double r = near_r[k];
      const double wh = kh.w<KERNEL>(r);
      rhoi += at.mass[at.type[j]] * wh;
      if (NEWTON_PAIR || j < at.nlocal) rho[j] += mi * wh;
      const double dw = kh.dw_over_r<KERNEL>(r);
      short_j[k] = j;
      for (int c = 0; c < DIM; c++) short_grad[DIM * k + c] = dw * near_del[c][k];
    }

    // the H-range pairs: cohesive energies; with forces, the central forces, whose work
    // f_ij.(v_i - v_j) on the kinetic energy comes half from the internal energy of each
    // partner, which conserves the total energy exactly
    double cohi = mi * coh_self;
    double fi[DIM] = {}, dei = 0.0;
    auto add_central = [&](int k) {
      const int j = near_j[k];
      const double mj = at.mass[at.type[j]];
      const bool j_sums = NEWTON_PAIR || j < at.nlocal;
      cohi += mj * near_coh[k];
      if (j_sums) ecoh_sum[j] -= mi * near_coh[k];
      if (!WITH_FORCES) return;

      const double fcentral = mi * mj * near_fcentral[k];
      double fij[DIM], dv[DIM];
      for (int c = 0; c < DIM; c++) {
        fij[c] = fcentral * near_del[c][k];
        dv[c] = vi[c] - v[3 * j + c];
      }
      const double work = 0.5 * dot<DIM>(fij, dv);
      for (int c = 0; c < DIM; c++) fi[c] += fij[c];
      dei -= work;
      if (j_sums) {
        for (int c = 0; c < DIM; c++) f[3 * j + c] -= fij[c];
        desph[j] -= work;
      }
      if (EVFLAG) {
        double f3[3] = {0.0, 0.0, 0.0}, del[3] = {0.0, 0.0, 0.0};
        for (int c = 0; c < DIM; c++) {
          f3[c] = fij[c];
          del[c] = near_del[c][k];
        }
        tally_pair(i, j, at.nlocal, NEWTON_PAIR, f3, del, sums.tid);
      }
    };
    for (int k = 0; k < split.ninner; k++) add_central(k);
    for (int k = split.outer_first; k < split.outer_last; k++) add_central(k);

    short_first[ii] = npairs;
    short_num[ii] = split.ninner;
    npairs += split.ninner;
    rho[i] += rhoi;
    ecoh_sum[i] -= cohi;
    if (WITH_FORCES) {
      for (int c = 0; c < DIM; c++) f[3 * i + c] += fi[c];
      desph[i] += dei;
    }
  }
}

/* ----------------------------------------------------------------------
   with newton on, add what the passes summed onto ghosts to their owners
------------------------------------------------------------------------- */

void PairSPAMVdw::sum_ghost_contributions(int stage, int nvalues)
{
  if (!force->newton_pair) return;
  comm_stage = stage;
  comm->reverse_comm(this, nvalues);
}

/* ----------------------------------------------------------------------
   after the long-range pass: ghost sums to their owners, then T_i of
   owned atoms from u_i, rho_i and ecoh_i
------------------------------------------------------------------------- */

void PairSPAMVdw::finish_densities()
{
  sum_ghost_contributions(COMM_DENSITY_SUM, NDENSITY);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    temperature[i] = fluid_atom(i) ? thermal_energy(i) / kboltz : 0.0;
  }
}

/* ----------------------------------------------------------------------
   tally the per-pair virial of a long- or short-range pair force
------------------------------------------------------------------------- */

void PairSPAMVdw::tally_pair(int i, int j, int nlocal, int newton_pair, const double *fij,
                             const double *del, int /*tid*/)
{
  ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fij[0], fij[1], fij[2], del[0], del[1],
               del[2]);
}

/* ----------------------------------------------------------------------
   the internal energy sum m_i u_i is the energy this pair style reports
------------------------------------------------------------------------- */

void PairSPAMVdw::tally_internal_energy()
{
  if (!eflag_either) return;
  const double *esph = atom->esph;
  for (int ii = 0; ii < pass.inum; ii++) {
    const int i = pass.ilist[ii];
    if (eflag_global) eng_vdwl += esph[i];
    if (eflag_atom) eatom[i] += esph[i];
  }
}

/* ----------------------------------------------------------------------
   walls: atoms of types that are not fluid but take part in the fluid's
   sums, as boundary particles do in SPH.  A wall atom w adds m_w w_h(r) to
   the density of a fluid atom f closer than h, and the pair has the
   cohesive energy -2 a_fw m_f m_w w_H(r), all of it in f's internal energy,
   which pays the pair force's work f.(v_f - v_w).  Closer than h, the wall
   atom mirrors f's state: its T and rho are f's, its pressure tensor is
   f's, and its velocity continues the fluid's shear into the wall (v'_w of
   wall_mirror_velocities()), so that
     grad v_f += (m_w / rho_f) (v'_w - v_f) (x) grad_f w_h,  no grad T,
     F_f = -2 m_f m_w (P_f / rho_f^2) . grad_f w_h,          no heat,
   and f's internal energy pays all the work F_f.(v_f - v_w).  Against a
   fixed wall the fluid's kinetic + internal energy is then conserved, and
   each pair force acts on both atoms, so the wall takes up the fluid's
   momentum change.  The walls' own rho and T are 0 (doc, "Walls").
------------------------------------------------------------------------- */

bool PairSPAMVdw::fluid_atom(int i) const
{
  return !nwall_types || fluid[atom->type[i]];
}

/* ----------------------------------------------------------------------
   the pass list (see PassList) for the current neighbor list: without
   walls the list itself; with walls, after each build, the fluid atoms of
   ilist in order, each atom's neighbour list partitioned in place (a
   stable partition: fluid neighbours first, in list order, then its wall
   neighbours), and the fluid-wall pairs in list order
------------------------------------------------------------------------- */

void PairSPAMVdw::prepare_pass_list()
{
  if (!nwall_types) {
    pass = PassList{list->inum, list->ilist, list->numneigh};
    return;
  }
  pass = PassList{(int) fluid_ilist.size(), fluid_ilist.data(), fluid_numneigh};
  // ncalls counts the builds; the step of the last build (lastcall) may repeat (reset_timestep)
  if (pass_list_build == neighbor->ncalls) return;
  pass_list_build = neighbor->ncalls;

  const int *type = atom->type;
  fluid_ilist.clear();
  wall_pairs.clear();
  std::vector<int> walls_of_i;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    if (!fluid[type[i]]) {
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (fluid[type[j]]) wall_pairs.push_back(WallPair{j, i});
      }
      continue;
    }
    fluid_ilist.push_back(i);
    walls_of_i.clear();
    int nfluid = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (fluid[type[j]]) {
        jlist[nfluid++] = j;
      } else {
        walls_of_i.push_back(j);
        wall_pairs.push_back(WallPair{i, j});
      }
    }
    for (int k = 0; k < (int) walls_of_i.size(); k++) jlist[nfluid + k] = walls_of_i[k];
    fluid_numneigh[i] = nfluid;
  }
  pass = PassList{(int) fluid_ilist.size(), fluid_ilist.data(), fluid_numneigh};
}

/* ----------------------------------------------------------------------
   after pass 1: the fluid-wall pairs' densities and cohesion and, with
   forces, their central forces; collects those closer than h.  A sum goes
   to an atom that is owned or (newton on) a ghost, as in the passes.
------------------------------------------------------------------------- */

void PairSPAMVdw::wall_long_range(bool with_forces)
{
  wall_short.clear();
  if (!nwall_types) return;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *rho = atom->rho, *desph = atom->desph;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cut_hsq = cut_h * cut_h, cut_Hsq = cut_H * cut_H;

  for (const WallPair &pair : wall_pairs) {
    const int fa = pair.f, w = pair.w;
    double del[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < dim; c++) del[c] = x[fa][c] - x[w][c];
    const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    if (rsq >= cut_Hsq) continue;
    const double r = sqrt(rsq);
    const bool f_sums = newton_pair || fa < nlocal;
    const bool w_sums = newton_pair || w < nlocal;
    const double mf = mass[type[fa]], mw = mass[type[w]];
    const double a = a_wall[type[fa]][type[w]];

    if (rsq < cut_hsq) {
      if (f_sums) rho[fa] += mw * kernel_h.w(r);
      WallShortPair near{fa, w, r, {0.0, 0.0, 0.0}};
      const double dw = kernel_h.dw_over_r(r);
      for (int c = 0; c < dim; c++) near.grad[c] = dw * del[c];
      wall_short.push_back(near);
    }
    if (f_sums) ecoh[fa] -= 2.0 * a * mw * kernel_H.w(r);
    if (!with_forces) continue;

    const double fcentral = 2.0 * a * mf * mw * kernel_H.dw_over_r(r);
    double fij[3] = {0.0, 0.0, 0.0}, work = 0.0;
    for (int c = 0; c < dim; c++) {
      fij[c] = fcentral * del[c];
      work += fij[c] * (v[fa][c] - v[w][c]);
    }
    for (int c = 0; c < dim; c++) {
      if (f_sums) f[fa][c] += fij[c];
      if (w_sums) f[w][c] -= fij[c];
    }
    if (f_sums) desph[fa] -= work;
    if (evflag) PairSPAMVdw::tally_pair(fa, w, nlocal, newton_pair, fij, del, 0);
  }
}

/* ----------------------------------------------------------------------
   the velocity of each wall atom's mirror in the velocity gradients, after
   Adami, Hu & Adams (2012): 2 v_w - (the fluid's velocity at the wall atom,
   the Shepard average over the fluid atoms closer than h), so that the
   shear continues into the wall and the fluid does not slip; v_w where no
   fluid is near.  Sums onto ghost wall atoms go to their owners (newton
   on), the mirror velocities of owned wall atoms to their ghosts.
------------------------------------------------------------------------- */

void PairSPAMVdw::wall_mirror_velocities()
{
  if (!nwall_types) return;
  double **v = atom->v;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < NWALLSUM; c++) wall_mirror[i][c] = 0.0;
  for (const WallShortPair &near : wall_short) {
    const int fa = near.f, w = near.w;
    if (!newton_pair && w >= nlocal) continue;
    const double weight = kernel_h.w(near.r);
    for (int c = 0; c < 3; c++) wall_mirror[w][c] += weight * v[fa][c];
    wall_mirror[w][3] += weight;
  }
  sum_ghost_contributions(COMM_WALL_SUM, NWALLSUM);
  const int *type = atom->type;
  for (int i = 0; i < nlocal; i++) {
    if (!wall[type[i]]) continue;
    double *mirror = wall_mirror[i];
    const double total = mirror[3];
    for (int c = 0; c < 3; c++)
      mirror[c] = total > 0.0 ? 2.0 * v[i][c] - mirror[c] / total : v[i][c];
  }
  comm_stage = COMM_WALL_MIRROR;
  comm->forward_comm(this, 3);
}

/* ----------------------------------------------------------------------
   after pass 2: the wall pairs' share of the fluid atoms' velocity
   gradients; the mirror has f's temperature, so grad T gets nothing
------------------------------------------------------------------------- */

void PairSPAMVdw::wall_gradients()
{
  if (!nwall_types) return;
  double **v = atom->v;
  const double *rho = atom->rho, *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  for (const WallShortPair &near : wall_short) {
    const int fa = near.f, w = near.w;
    if (!newton_pair && fa >= nlocal) continue;
    // the mirror's velocity: no slip at the wall (wall_mirror_velocities())
    const double scale = mass[type[w]] / rho[fa];
    for (int a = 0; a < dim; a++) {
      const double dv = scale * (wall_mirror[w][a] - v[fa][a]);
      for (int b = 0; b < dim; b++) gradient[fa][a * dim + b] += dv * near.grad[b];
    }
  }
}

/* ----------------------------------------------------------------------
   after pass 3: the pressure-tensor force of the wall pairs with the
   mirrored P (P_w = P_f), its work from f's internal energy, no heat
------------------------------------------------------------------------- */

void PairSPAMVdw::wall_short_range_forces()
{
  if (!nwall_types) return;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *desph = atom->desph;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  for (const WallShortPair &near : wall_short) {
    const int fa = near.f, w = near.w;
    const bool f_sums = newton_pair || fa < nlocal;
    const bool w_sums = newton_pair || w < nlocal;
    double fij[3] = {0.0, 0.0, 0.0};
    if (dim == 3) tensor_times<3>(ptensor[fa], near.grad, fij);
    else tensor_times<2>(ptensor[fa], near.grad, fij);
    const double scale = -2.0 * mass[type[fa]] * mass[type[w]];
    double work = 0.0, del[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < dim; c++) {
      fij[c] *= scale;
      work += fij[c] * (v[fa][c] - v[w][c]);
      del[c] = x[fa][c] - x[w][c];
    }
    for (int c = 0; c < dim; c++) {
      if (f_sums) f[fa][c] += fij[c];
      if (w_sums) f[w][c] -= fij[c];
    }
    if (f_sums) desph[fa] -= work;
    if (evflag) PairSPAMVdw::tally_pair(fa, w, nlocal, newton_pair, fij, del, 0);
  }
}

/* ----------------------------------------------------------------------
   stop with a clear message if an owned atom has T < 0 or rho b >= 1
   (or NaN); reports the lowest offending atom ID on all ranks.  At the
   first evaluation of a run (its setup) no step has been taken, so the
   cause is the starting state, not the time step.
------------------------------------------------------------------------- */

void PairSPAMVdw::check_state()
{
  const bool at_setup = setup_state;
  setup_state = 0;
  const double *rho = atom->rho;
  const tagint *tag = atom->tag;
  const double bmax = (eos == EOS_VDW) ? bvdw : 0.0;

  tagint badtag = MAXTAGINT;
  double state[2] = {0.0, 0.0};
  for (int ii = 0; ii < pass.inum; ii++) {
    const int i = pass.ilist[ii];
    const bool ok = (temperature[i] >= 0.0) && (rho[i] * bmax < 1.0) && std::isfinite(rho[i]);
    if (!ok && tag[i] < badtag) {
      badtag = tag[i];
      state[0] = temperature[i];
      state[1] = rho[i];
    }
  }

  tagint badall;
  MPI_Allreduce(&badtag, &badall, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (badall == MAXTAGINT) return;
  if (badtag != badall) state[0] = state[1] = 0.0;
  MPI_Allreduce(MPI_IN_PLACE, state, 2, MPI_DOUBLE, MPI_SUM, world);

  std::string cause;
  if (!at_setup) {
    cause = fmt::format("a likely cause is a timestep (now {:.6g}) above the stability limit "
                        "printed at the start of the run", update->dt);
    // the documented cases where the equations, not the step, take a particle below T = 0
    std::string remedies;
    if (conduction_form == CONDUCTION_GRADIENT && kappa_sph > 0.0)
      remedies = "conduction pairwise (a light vapour particle beside a liquid)";
    if (work_split == WORK_SYMMETRIC)
      remedies += std::string(remedies.empty() ? "" : " or ") + "work own (a cold dense interface)";
    if (state[0] < 0.0 && !remedies.empty())
      cause += "; if a smaller timestep fails at the same time, the equations drained the atom, "
               "and pair_coeff spam/vdw " + remedies + " may keep T >= 0";
  } else if (!(state[1] * bmax < 1.0) || !std::isfinite(state[1]))
    cause = fmt::format("no step has been taken yet, so the cause is the starting density, not "
                        "the timestep: the particles start too close for b = {} (pair_coeff); "
                        "start from a lower density, e.g. a larger lattice spacing", bvdw);
  else
    cause = "no step has been taken yet, so the cause is the starting state, not the timestep: "
            "the atom's internal energy (esph, from spam_temp, fix spam/rk4 temp or set sph/e) "
            "is below that of T = 0 at its density";
  error->all(FLERR,
             "Pair spam/vdw: atom {} is unphysical at step {}: T = {:.8g}, rho = {:.8g}, "
             "rho*b = {:.8g} (needs T >= 0 and rho*b < 1); {}",
             badall, update->ntimestep, state[0], state[1], state[1] * bmax, cause);
}

/* ----------------------------------------------------------------------
   at the first force evaluation of a run: every fluid atom must have an
   internal energy (esph = 0 is the value of an atom no one has set, whose
   T would be -ecoh/k, supercritical), and only fix spam/rk4 may integrate
   fluid atoms (fix nve and the like leave out the energy equation)
------------------------------------------------------------------------- */

void PairSPAMVdw::check_run_setup()
{
  setup_check = 0;
  const int *mask = atom->mask;
  for (auto &ifix : modify->get_fix_list()) {
    if (!ifix->time_integrate || utils::strmatch(ifix->style, "^spam/rk4")) continue;
    int mine = 0;
    for (int ii = 0; ii < list->inum && !mine; ii++) {
      const int i = list->ilist[ii];
      mine = fluid_atom(i) && (mask[i] & ifix->groupbit);
    }
    int any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR,
                 "Pair style spam/vdw: fix {} (style {}) integrates fluid atoms without their "
                 "internal energy; integrate them with fix spam/rk4 (atoms without an "
                 "integrator stay frozen)",
                 ifix->id, ifix->style);
  }

  tagint unset = MAXTAGINT;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (fluid_atom(i) && atom->esph[i] == 0.0) unset = MIN(unset, atom->tag[i]);
  }
  tagint unset_all;
  MPI_Allreduce(&unset, &unset_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (unset_all != MAXTAGINT)
    error->all(FLERR,
               "Pair style spam/vdw: atom {} has no internal energy (esph = 0), as have atoms "
               "whose temperature no one set; set it with the spam_temp command or the temp "
               "keyword of fix spam/rk4",
               unset_all);
}

/* ----------------------------------------------------------------------
   esph = m u(T) for the owned fluid atoms of a group, at the densities of
   the last density pass (compute_densities() or a force evaluation);
   returns how many were set
------------------------------------------------------------------------- */

int PairSPAMVdw::set_temperature(int groupbit, double temp)
{
  double *esph = atom->esph;
  const int *mask = atom->mask;
  const int *type = atom->type;
  int nset = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if ((mask[i] & groupbit) && fluid_atom(i)) {
      esph[i] = atom->mass[type[i]] * internal_energy(i, temp);
      temperature[i] = temp;
      nset++;
    }
  }
  return nset;
}

/* ----------------------------------------------------------------------
   mass-weighted mean T of the fluid atoms of a group (0 if it has none)
------------------------------------------------------------------------- */

double PairSPAMVdw::mean_temperature(int groupbit) const
{
  const int *mask = atom->mask;
  const int *type = atom->type;
  double local[2] = {0.0, 0.0}, global[2];
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit) || !fluid_atom(i)) continue;
    const double m = atom->mass[type[i]];
    local[0] += m * temperature[i];
    local[1] += m;
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

/* ----------------------------------------------------------------------
   the largest stable RK4 time step by each mechanism, from the state of
   the last force evaluation (doc, "Time step"): sound at the adiabatic
   speed of the range-h pressure, viscous and thermal diffusion, and the
   acceleration (the cohesion and any other force) across h
------------------------------------------------------------------------- */

PairSPAMVdw::TimestepLimits PairSPAMVdw::timestep_limits()
{
  double local[3] = {0.0, 0.0, -BIG};    // max c, max |a|, -min rho
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!fluid_atom(i)) continue;
    const double *fi = atom->f[i];
    const double acc = sqrt(fi[0] * fi[0] + fi[1] * fi[1] + fi[2] * fi[2]) * force->ftm2v /
        atom->mass[atom->type[i]];
    local[0] = MAX(local[0], sound_speed(i));
    local[1] = MAX(local[1], acc);
    local[2] = MAX(local[2], -atom->rho[i]);
  }
  double global[3];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, world);
  const double rho_min = -global[2];
  const double h = cut_h * kernel_h.width_over_lucy();
  TimestepLimits limits;
  limits.acoustic = global[0] > 0.0 ? CFL_ACOUSTIC * h / global[0] : BIG;
  const double viscosity = eta_sph + eta_v_sph;
  limits.viscous = viscosity > 0.0 ? CFL_VISCOUS * rho_min * h * h / viscosity : BIG;
  if (conduction_form == CONDUCTION_PAIRWISE) {
    const double rate = max_pair_conduction_rate();
    limits.thermal = rate > 0.0 ? CFL_PAIR_THERMAL / rate : BIG;
  } else {
    limits.thermal = kappa_sph > 0.0 ? CFL_THERMAL * rho_min * kboltz * h * h / kappa_sph : BIG;
  }
  limits.force = global[1] > 0.0 ? CFL_FORCE * sqrt(h / global[1]) : BIG;
  return limits;
}

/* ----------------------------------------------------------------------
   the fastest relaxation of the pairwise conduction, max over fluid atoms of
   sum_j lambda_ij / C_i = (2 kappa / (kB rho_i)) sum_j m_j F(r_ij) / rho_j at
   the current positions (the state of the last evaluation): it is the
   Gershgorin radius of the conduction's matrix (see CFL_PAIR_THERMAL); a
   bound from rho_min alone would be far too small
   for a lone vapour particle, whose few neighbours exchange little heat
------------------------------------------------------------------------- */

double PairSPAMVdw::max_pair_conduction_rate()
{
  if (!(kappa_sph > 0.0)) return 0.0;
  const double *const *x = atom->x;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cut_hsq = cut_h * cut_h;
  const int nsum = nsummed();
  for (int i = 0; i < nsum; i++) pair_rate[i] = 0.0;
  for (int ii = 0; ii < pass.inum; ii++) {
    const int i = pass.ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < pass.numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= cut_hsq) continue;
      const double F = -kernel_h.dw_over_r(sqrt(rsq));
      pair_rate[i] += mass[type[j]] * F / rho[j];
      if (newton_pair || j < nlocal) pair_rate[j] += mass[type[i]] * F / rho[i];
    }
  }
  sum_ghost_contributions(COMM_RATE_SUM, 1);
  double local = 0.0, global;
  for (int ii = 0; ii < pass.inum; ii++) {
    const int i = pass.ilist[ii];
    local = MAX(local, 2.0 * kappa_sph * pair_rate[i] / (kboltz * rho[i]));
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}

/* ----------------------------------------------------------------------
   adiabatic sound speed of the range-h pressure of owned atom i:
   vdw c^2 = 2 k T/(1 - rho b)^2 (with k dT = p^h/rho^2 drho at constant
   entropy), quadratic c^2 = 2 rho; the cohesion softens the fluid at long
   wavelengths only, so it is left out
------------------------------------------------------------------------- */

double PairSPAMVdw::sound_speed(int i) const
{
  const double rhoi = atom->rho[i];
  if (eos == EOS_QUADRATIC) return sqrt(2.0 * rhoi);
  const double compress = 1.0 - rhoi * bvdw;
  return sqrt(2.0 * kboltz * MAX(temperature[i], 0.0)) / compress;
}

/* ----------------------------------------------------------------------
   pass 2 over the short pairs: velocity gradient Eq. (8) and temperature
   gradient Eq. (10) with grad_i w_ij = (dw/dr)/r (r_i - r_j) = -grad_j w_ji,
   so both partners get (v_j - v_i) (x) grad_i w_ij, weighted by their
   partner's mass
------------------------------------------------------------------------- */

void PairSPAMVdw::gradient_pass(int iifrom, int iito, Sums &sums)
{
  const int newton_pair = force->newton_pair;
  if (dim == 3) {
    if (newton_pair) gradient_pass<3, 1>(iifrom, iito, sums);
    else gradient_pass<3, 0>(iifrom, iito, sums);
  } else {
    if (newton_pair) gradient_pass<2, 1>(iifrom, iito, sums);
    else gradient_pass<2, 0>(iifrom, iito, sums);
  }
}

template <int DIM, int NEWTON_PAIR>
void PairSPAMVdw::gradient_pass(int iifrom, int iito, Sums &sums)
{
  constexpr int NGRAD = DIM * (DIM + 1);
  const double *_noalias const v = atom->v[0];
  const double *rho = atom->rho;
  const PassAtoms at = pass_atoms();
  double **grad = sums.gradient;
  const ShortPairs &pairs = short_pairs[sums.tid];

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = at.ilist[ii];
    const double mi = at.mass[at.type[i]];
    double vi[DIM];
    for (int c = 0; c < DIM; c++) vi[c] = v[3 * i + c];
    const double ti = temperature[i];
    const double rhoi = rho[i];
    const int *short_j = pairs.j + short_first[ii];
    const double *short_grad = pairs.grad + DIM * short_first[ii];
    double gi[NGRAD] = {};

    for (int k = 0; k < short_num[ii]; k++) {
      const int j = short_j[k];
      const double *gw = short_grad + DIM * k;
      const double dt = temperature[j] - ti;
      // g = (v_j - v_i) (x) grad_i w (row a: component a of v), then (T_j - T_i) grad_i w
      double g[NGRAD];
      for (int a = 0; a < DIM; a++) {
        const double dv = v[3 * j + a] - vi[a];
        for (int b = 0; b < DIM; b++) g[a * DIM + b] = dv * gw[b];
      }
      for (int b = 0; b < DIM; b++) g[DIM * DIM + b] = dt * gw[b];
      const double scale = 2.0 / (rhoi + rho[j]);
      const double ci = at.mass[at.type[j]] * scale;
      for (int c = 0; c < NGRAD; c++) gi[c] += ci * g[c];
      if (NEWTON_PAIR || j < at.nlocal) {
        const double cj = mi * scale;
        for (int c = 0; c < NGRAD; c++) grad[j][c] += cj * g[c];
      }
    }
    for (int c = 0; c < NGRAD; c++) grad[i][c] += gi[c];
  }
}

/* ----------------------------------------------------------------------
   P_i/rho_i^2 from Eqs. (6)-(7) and Q_i/rho_i^2 from Eq. (9), owned atoms:
   P = p 1 - sigma - eta_v div(v) 1, with the traceless shear stress
   sigma = eta (grad v + grad v^T - (2/d) div(v) 1), Q = -kappa grad T
------------------------------------------------------------------------- */

void PairSPAMVdw::flux_from_gradients()
{
  if (dim == 3) flux_from_gradients<3>();
  else flux_from_gradients<2>();
}

template <int DIM> void PairSPAMVdw::flux_from_gradients()
{
  const double *rho = atom->rho;
  for (int ii = 0; ii < pass.inum; ii++) {
    const int i = pass.ilist[ii];
    const double *gv = gradient[i];
    const double *gt = gradient[i] + DIM * DIM;
    const double p = short_range_pressure(rho[i], temperature[i]);
    const double rhosqinv = 1.0 / (rho[i] * rho[i]);
    double *pt = ptensor[i];

    if (DIM == 2) {    // sigma_xx = -sigma_yy = eta (dvx/dx - dvy/dy)
      const double div = gv[0] + gv[3];
      const double sxx = eta_sph * (gv[0] - gv[3]);
      const double sxy = eta_sph * (gv[1] + gv[2]);
      pt[0] = (p - sxx - eta_v_sph * div) * rhosqinv;
      pt[1] = -sxy * rhosqinv;
      pt[2] = (p + sxx - eta_v_sph * div) * rhosqinv;
    } else {
      double div = 0.0;
      for (int a = 0; a < DIM; a++) div += gv[a * DIM + a];
      const double diagonal = p - eta_v_sph * div + eta_sph * (2.0 / DIM) * div;
      for (int a = 0; a < DIM; a++)
        for (int b = a; b < DIM; b++) {
          const double sigma = eta_sph * (gv[a * DIM + b] + gv[b * DIM + a]);
          pt[tensor_index(DIM, a, b)] = ((a == b ? diagonal : 0.0) - sigma) * rhosqinv;
        }
    }
    const double kappa_flux = (conduction_form == CONDUCTION_GRADIENT) ? kappa_sph : 0.0;
    for (int c = 0; c < DIM; c++) qflux[i][c] = -kappa_flux * gt[c] * rhosqinv;
  }
}

/* ----------------------------------------------------------------------
   the heat i gets from j by the pairwise conduction (Cleary & Monaghan,
   J. Comput. Phys. 148, 227, 1999), c = 2 kappa m_i m_j:
     q_ij = c F(r_ij) (T_j - T_i) / (rho_i rho_j),  F = -w'(r)/r >= 0,
   Brookshaw's Laplacian of T: it conserves energy pair by pair, and heat
   flows only from the hotter particle to the colder, so conduction does
   not cool a particle below its coldest neighbour (the gradient form can)
------------------------------------------------------------------------- */

template <int DIM>
double PairSPAMVdw::pair_heat(int i, int j, const double *gw, double c, const double *x,
                              const double *rho) const
{
  double del[DIM];
  for (int d = 0; d < DIM; d++) del[d] = x[3 * i + d] - x[3 * j + d];
  const double rsq = dot<DIM>(del, del);
  if (rsq == 0.0) return 0.0;    // coincident particles: F cannot be read from grad w = 0
  // grad_i w = w'(r) del / r, so F = -(grad_i w . del) / r^2
  const double F = -dot<DIM>(gw, del) / rsq;
  return c * F * (temperature[j] - temperature[i]) / (rho[i] * rho[j]);
}

/* ----------------------------------------------------------------------
   pass 3 over the short pairs: pressure-tensor force Eq. (4) and heat flux
   Eq. (5) or the pairwise conduction; the pair's work f_ij.v_ij split half and half as in pass 1, or
   (work own) by each particle's own P/rho^2.  f_ji = -f_ij and the heat i
   gets is the heat j loses.
------------------------------------------------------------------------- */

void PairSPAMVdw::short_range_force_pass(int iifrom, int iito, Sums &sums)
{
  if (dim == 3) short_range_force_pass<3>(iifrom, iito, sums);
  else short_range_force_pass<2>(iifrom, iito, sums);
}

template <int DIM> void PairSPAMVdw::short_range_force_pass(int iifrom, int iito, Sums &sums)
{
  const int newton_pair = force->newton_pair;
  const bool own = work_split == WORK_OWN;
  if (evflag) {
    if (newton_pair) {
      if (own) short_range_force_pass<DIM, 1, 1, 1>(iifrom, iito, sums);
      else short_range_force_pass<DIM, 1, 1, 0>(iifrom, iito, sums);
    } else {
      if (own) short_range_force_pass<DIM, 1, 0, 1>(iifrom, iito, sums);
      else short_range_force_pass<DIM, 1, 0, 0>(iifrom, iito, sums);
    }
  } else {
    if (newton_pair) {
      if (own) short_range_force_pass<DIM, 0, 1, 1>(iifrom, iito, sums);
      else short_range_force_pass<DIM, 0, 1, 0>(iifrom, iito, sums);
    } else {
      if (own) short_range_force_pass<DIM, 0, 0, 1>(iifrom, iito, sums);
      else short_range_force_pass<DIM, 0, 0, 0>(iifrom, iito, sums);
    }
  }
}

template <int DIM, int EVFLAG, int NEWTON_PAIR, int WORK_OWN_PRESSURE>
void PairSPAMVdw::short_range_force_pass(int iifrom, int iito, Sums &sums)
{
  constexpr int NT = ntensor(DIM);
  const double *_noalias const x = atom->x[0];
  const double *_noalias const v = atom->v[0];
  const double *_noalias const rho = atom->rho;
  double *_noalias const f = sums.f[0];
  double *_noalias const desph = sums.desph;
  const PassAtoms at = pass_atoms();
  const ShortPairs &pairs = short_pairs[sums.tid];
  // the pairwise conduction's 2 kappa, 0 with the gradient form (its heat is in Q)
  const double pair_conduction = (conduction_form == CONDUCTION_PAIRWISE) ? 2.0 * kappa_sph : 0.0;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = at.ilist[ii];
    const double mi = at.mass[at.type[i]];
    double vi[DIM], pi[NT], qi[DIM];
    for (int c = 0; c < DIM; c++) {
      vi[c] = v[3 * i + c];
      qi[c] = qflux[i][c];
    }
    for (int c = 0; c < NT; c++) pi[c] = ptensor[i][c];
    const int *short_j = pairs.j + short_first[ii];
    const double *short_grad = pairs.grad + DIM * short_first[ii];
    double fi[DIM] = {}, dei = 0.0;

    for (int k = 0; k < short_num[ii]; k++) {
      const int j = short_j[k];
      const double *gw = short_grad + DIM * k;
      const double mimj = mi * at.mass[at.type[j]];
      const double *pj = ptensor[j];
      const double *qj = qflux[j];
      // f = -m_i m_j (P_i + P_j) / rho^2 . grad w; the heat likewise with Q
      double psum[NT], qsum[DIM], dv[DIM], fij[DIM];
      for (int c = 0; c < NT; c++) psum[c] = pi[c] + pj[c];
      for (int c = 0; c < DIM; c++) {
        qsum[c] = qi[c] + qj[c];
        dv[c] = vi[c] - v[3 * j + c];
      }
      tensor_times<DIM>(psum, gw, fij);
      for (int c = 0; c < DIM; c++) fij[c] *= -mimj;
      double heat = -mimj * dot<DIM>(qsum, gw);
      if (pair_conduction > 0.0) heat += pair_heat<DIM>(i, j, gw, mimj * pair_conduction, x, rho);
      const double fdotv = dot<DIM>(fij, dv);
      // the work f.v_ij the pair takes from the internal energy: half each (Eq. 5), or each
      // particle the part of its own P/rho^2 (work own)
      double work_i, work_j;
      if (WORK_OWN_PRESSURE) {
        double own[DIM];
        tensor_times<DIM>(pi, gw, own);
        work_i = -mimj * dot<DIM>(own, dv);
        work_j = fdotv - work_i;
      } else {
        work_i = work_j = 0.5 * fdotv;
      }
      for (int c = 0; c < DIM; c++) fi[c] += fij[c];
      dei += heat - work_i;
      if (NEWTON_PAIR || j < at.nlocal) {
        for (int c = 0; c < DIM; c++) f[3 * j + c] -= fij[c];
        desph[j] -= heat + work_j;
      }
      if (EVFLAG) {
        double f3[3] = {0.0, 0.0, 0.0}, del[3] = {0.0, 0.0, 0.0};
        for (int c = 0; c < DIM; c++) {
          f3[c] = fij[c];
          del[c] = x[3 * i + c] - x[3 * j + c];
        }
        tally_pair(i, j, at.nlocal, NEWTON_PAIR, f3, del, sums.tid);
      }
    }

    for (int c = 0; c < DIM; c++) f[3 * i + c] += fi[c];
    desph[i] += dei;
  }
}

/* ----------------------------------------------------------------------
   thermal part k T_i of the internal energy per mass of owned atom i
------------------------------------------------------------------------- */

double PairSPAMVdw::thermal_energy(int i) const
{
  const double ui = atom->esph[i] / atom->mass[atom->type[i]];
  return ui - cold_energy(atom->rho[i]) - potential_energy(i);
}

/* ----------------------------------------------------------------------
   the part of u_i due to the cohesion: atom i's share of the H-range pair
   energy (caloric pair), or -a rho_i with the range-h density (caloric
   local, Eq. 13 as printed)
------------------------------------------------------------------------- */

double PairSPAMVdw::potential_energy(int i) const
{
  return (caloric == CALORIC_PAIR) ? ecoh[i] : -avdw * atom->rho[i];
}

/* ----------------------------------------------------------------------
   density-dependent part of u besides the cohesion: 0 (vdw), rho + A/rho
   (quadratic: from du = p/rho^2 drho at constant entropy, see the doc)
------------------------------------------------------------------------- */

double PairSPAMVdw::cold_energy(double rho) const
{
  return (eos == EOS_QUADRATIC) ? rho + aquad / rho : 0.0;
}

/* ----------------------------------------------------------------------
   pressure of the range-h terms: vdw repulsion rho k T/(1 - rho b), or
   rho^2 - A; the vdw cohesion -a rho^2 acts through the H-range force
------------------------------------------------------------------------- */

double PairSPAMVdw::short_range_pressure(double rho, double temp) const
{
  return (eos == EOS_VDW) ? rho * kboltz * temp / (1.0 - rho * bvdw) : rho * rho - aquad;
}

/* ----------------------------------------------------------------------
   internal energy per mass of owned atom i at temperature temp, at the
   densities of the last density pass
------------------------------------------------------------------------- */

double PairSPAMVdw::internal_energy(int i, double temp) const
{
  return kboltz * temp + cold_energy(atom->rho[i]) + potential_energy(i);
}

/* ----------------------------------------------------------------------
   full EOS pressure of owned atom i: Eq. (12) or Eq. (A3) (a = 0 there)
------------------------------------------------------------------------- */

double PairSPAMVdw::pressure(int i) const
{
  const double rhoi = atom->rho[i];
  return short_range_pressure(rhoi, temperature[i]) - avdw * rhoi * rhoi;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::grow_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->grow(temperature, nmax, "pair:temperature");
  memory->grow(ecoh, nmax, "pair:ecoh");
  memory->grow(gradient, nmax, ngradient(), "pair:gradient");
  memory->grow(ptensor, nmax, ntensor(dim), "pair:ptensor");
  memory->grow(qflux, nmax, dim, "pair:qflux");
  memory->grow(pair_rate, nmax, "pair:pair_rate");
  memory->grow(short_first, nmax, "pair:short_first");
  memory->grow(short_num, nmax, "pair:short_num");
  if (nwall_types) grow_wall_arrays();
}

void PairSPAMVdw::grow_wall_arrays()
{
  memory->grow(fluid_numneigh, nmax, "pair:fluid_numneigh");
  memory->grow(wall_mirror, nmax, NWALLSUM, "pair:wall_mirror");
}

/* ----------------------------------------------------------------------
   room for at least npairs short pairs (grown by half again, so that
   growing is rare); may be called from several threads, each on its own
------------------------------------------------------------------------- */

void PairSPAMVdw::grow_short_pairs(ShortPairs &pairs, bigint npairs)
{
  if (npairs <= pairs.max) return;
  const bigint want = MAX(npairs, (bigint) (1.5 * pairs.max));
  if (want > MAXSMALLINT / 2)
    error->one(FLERR, "Pair spam/vdw: too many pairs closer than h on one rank ({})", want);
  pairs.max = (int) want;
  memory->grow(pairs.j, pairs.max, "pair:short_j");
  memory->grow(pairs.grad, (bigint) dim * pairs.max, "pair:short_grad");
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(wallflag, np1, np1, "pair:wallflag");
  memory->create(a_wall, np1, np1, "pair:a_wall");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) {
      setflag[i][j] = wallflag[i][j] = 0;
      a_wall[i][j] = 0.0;
    }
}

/* ----------------------------------------------------------------------
   pair_style spam/vdw h <h> [H <H>] [kernel lucy|wendland/c2|wendland/c4]
------------------------------------------------------------------------- */

void PairSPAMVdw::settings(int narg, char **arg)
{
  double h = 0.0, hlong = 0.0;
  int nkernel = -1;
  int iarg = 0;
  while (iarg < narg) {
    const bool known = !strcmp(arg[iarg], "h") || !strcmp(arg[iarg], "H") ||
        !strcmp(arg[iarg], "kernel");
    if (!known) error->all(FLERR, iarg + 1, "Unknown pair_style spam/vdw keyword: {}", arg[iarg]);
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_style spam/vdw {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "h") == 0) {
      h = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (h <= 0.0) error->all(FLERR, iarg + 2, "Pair style spam/vdw h must be > 0, got {}", h);
    } else if (strcmp(arg[iarg], "H") == 0) {
      hlong = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (hlong <= 0.0)
        error->all(FLERR, iarg + 2, "Pair style spam/vdw H must be > 0, got {}", hlong);
    } else if (strcmp(arg[iarg], "kernel") == 0) {
      if (nkernel >= 0)
        error->all(FLERR, iarg + 1, "Pair style spam/vdw keyword kernel is given twice");
      nkernel = SPAM::kernel_kind(arg[iarg + 1]);
      if (nkernel < 0)
        error->all(FLERR, iarg + 2, "Unknown pair_style spam/vdw kernel {}: use one of {}",
                   arg[iarg + 1], SPAM::kernel_names());
    }
    iarg += 2;
  }
  if (h == 0.0) error->all(FLERR, "Pair style spam/vdw needs the keyword h (smoothing length)");
  if (hlong == 0.0) hlong = 2.0 * h;
  if (hlong < h) error->all(FLERR, "Pair style spam/vdw needs H >= h, got H = {} < h = {}", hlong, h);

  cut_h = h;
  cut_H = hlong;
  kernel = (nkernel < 0) ? SPAM::KERNEL_LUCY : nkernel;
}

/* ----------------------------------------------------------------------
   pair_coeff I J eos vdw a <a> b <b> | eos quadratic A <A>
              [s <s>] [kB <k>] [eta <eta>] [eta_v <eta_v>] [kappa <kappa>]
              [caloric pair|local] [work symmetric|own]
   I J is * * or, beside other styles of hybrid/overlay, the fluid's types:
   all of them make one fluid with one set of parameters
------------------------------------------------------------------------- */

void PairSPAMVdw::coeff(int narg, char **arg)
{
  const bool wall_pair = (narg >= 3 && strcmp(arg[2], "wall") == 0);
  if (narg < 4 && !wall_pair) utils::missing_cmd_args(FLERR, "pair_coeff spam/vdw", error);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (wall_pair) {
    coeff_wall(narg, arg, ilo, ihi, jlo, jhi);
    return;
  }

  int neos = -1;
  int ncaloric = CALORIC_PAIR;
  int nwork = WORK_SYMMETRIC;
  int nconduction = CONDUCTION_GRADIENT;
  double values[NCOEFF];
  bool given[NCOEFF];
  for (int k = 0; k < NCOEFF; k++) {
    values[k] = (k == COEFF_KB) ? 1.0 : 0.0;
    given[k] = false;
  }

  // the value of a two-word keyword (eos, caloric, work): 0 for the first word, 1 for the
  // second, as the enums EOS_*, CALORIC_* and WORK_* count
  auto choice = [&](int iarg, const char *first, const char *second) {
    if (strcmp(arg[iarg + 1], first) == 0) return 0;
    if (strcmp(arg[iarg + 1], second) != 0)
      error->all(FLERR, iarg + 1, "Unknown pair_coeff spam/vdw {} {}: use {} or {}", arg[iarg],
                 arg[iarg + 1], first, second);
    return 1;
  };

  for (int iarg = 2; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff spam/vdw {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "eos") == 0) {
      neos = choice(iarg, "vdw", "quadratic");
      continue;
    }
    if (strcmp(arg[iarg], "caloric") == 0) {
      ncaloric = choice(iarg, "pair", "local");
      continue;
    }
    if (strcmp(arg[iarg], "work") == 0) {
      nwork = choice(iarg, "symmetric", "own");
      continue;
    }
    if (strcmp(arg[iarg], "conduction") == 0) {
      nconduction = choice(iarg, "gradient", "pairwise");
      continue;
    }
    int k = 0;
    while (k < NCOEFF && strcmp(arg[iarg], COEFF_NAMES[k]) != 0) k++;
    if (k == NCOEFF) error->all(FLERR, iarg, "Unknown pair_coeff spam/vdw keyword: {}", arg[iarg]);
    values[k] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    given[k] = true;
    const bool positive = (k == COEFF_KB);
    if (values[k] < 0.0 || (positive && values[k] == 0.0))
      error->all(FLERR, iarg + 1, "Pair_coeff spam/vdw {} must be {}, got {}", COEFF_NAMES[k],
                 positive ? "> 0" : ">= 0", values[k]);
  }

  if (neos < 0) error->all(FLERR, "Pair_coeff spam/vdw needs the keyword eos (vdw or quadratic)");
  if (neos == EOS_VDW) {
    if (!given[COEFF_A] || !given[COEFF_B])
      error->all(FLERR, "Pair_coeff spam/vdw eos vdw needs a and b");
    if (given[COEFF_AQUAD])
      error->all(FLERR, "Pair_coeff spam/vdw keyword A belongs to eos quadratic");
  } else {
    if (!given[COEFF_AQUAD]) error->all(FLERR, "Pair_coeff spam/vdw eos quadratic needs A");
    if (given[COEFF_A] || given[COEFF_B])
      error->all(FLERR, "Pair_coeff spam/vdw keywords a and b belong to eos vdw");
  }

  // type pairs this command does not cover keep their setting: they must agree with it
  bool others = false;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const bool covered = (i >= ilo && i <= ihi && j >= jlo && j <= jhi) ||
          (j >= ilo && j <= ihi && i >= jlo && i <= jhi);
      if (setflag[i][j] && !covered && !wallflag[i][j]) others = true;
    }
  if (others && !same_fluid(neos, ncaloric, nwork, nconduction, values))
    error->all(FLERR,
               "Pair_coeff spam/vdw {} {}: the parameters differ from those of an earlier "
               "pair_coeff; all types of the fluid share one set (change them with * *)",
               arg[0], arg[1]);

  eos = neos;
  caloric = ncaloric;
  work_split = nwork;
  conduction_form = nconduction;
  for (int k = 0; k < NCOEFF; k++) this->*COEFF_MEMBERS[k] = values[k];

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      setflag[i][j] = 1;
      wallflag[i][j] = 0;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff {} {}", arg[0], arg[1]);
}

/* ----------------------------------------------------------------------
   pair_coeff W W wall: the types W are walls (needed by pair_style
   spam/vdw alone; beside hybrid/overlay, pair_coeff W W none does too);
   pair_coeff F W wall a <a>: the fluid-wall cohesion of fluid types F and
   wall types W (which type of the pair is the wall: see check_walls())
------------------------------------------------------------------------- */

void PairSPAMVdw::coeff_wall(int narg, char **arg, int ilo, int ihi, int jlo, int jhi)
{
  const std::string command = fmt::format("pair_coeff {} {} spam/vdw wall", arg[0], arg[1]);
  double a = -1.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "a") != 0)
      error->all(FLERR, iarg, "Unknown {} keyword: {} (a wall pair takes only a)", command,
                 arg[iarg]);
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, command + " a", error);
    if (a >= 0.0) error->all(FLERR, iarg, "{}: keyword a is given twice", command);
    a = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (a < 0.0) error->all(FLERR, iarg + 1, "{} a must be >= 0, got {}", command, a);
  }
  const bool self = (ilo == jlo && ihi == jhi);
  if (self && a >= 0.0)
    error->all(FLERR, "{} makes types {} walls and takes no keyword; the fluid-wall cohesion "
               "a belongs to pair_coeff F W wall a <a> with a fluid type F", command, arg[0]);
  if (!self && a < 0.0)
    error->all(FLERR, "{} needs the keyword a (the fluid-wall cohesion; 0 for none)", command);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      if (i == j && !self)
        error->all(FLERR, "{} covers type pair {} {}: a fluid-wall pair needs two types",
                   command, i, i);
      setflag[i][j] = wallflag[i][j] = 1;
      a_wall[i][j] = self ? 0.0 : a;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: {}", command);
}

/* ----------------------------------------------------------------------
   init_style(): the wall types from the wall pairs, each a fluid type and
   a type that is not fluid; a_wall filled in both orders
------------------------------------------------------------------------- */

void PairSPAMVdw::check_walls()
{
  const int ntypes = atom->ntypes;
  wall.assign(ntypes + 1, 0);
  for (int i = 1; i <= ntypes; i++) wall[i] = wallflag[i][i];
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++) {
      if (!wallflag[i][j]) continue;
      if (fluid[i] == fluid[j])
        error->all(FLERR,
                   "Pair_coeff {} {} spam/vdw wall needs one fluid type (with pair_coeff I I "
                   "eos ...) and one that is not fluid; types {} and {} are {}",
                   i, j, i, j, fluid[i] ? "both fluid" : "neither fluid");
      wall[fluid[i] ? j : i] = 1;
      a_wall[j][i] = a_wall[i][j];
    }
  nwall_types = 0;
  for (int i = 1; i <= ntypes; i++) nwall_types += wall[i];
  if (nwall_types && caloric != CALORIC_PAIR)
    error->all(FLERR, "Pair style spam/vdw walls need caloric pair: with caloric local the "
                      "fluid-wall cohesion has no place in the internal energy");
  pass_list_build = -1;
  if (nwall_types && nmax > 0) grow_wall_arrays();
}

/* ---------------------------------------------------------------------- */

bool PairSPAMVdw::same_fluid(int neos, int ncaloric, int nwork, int nconduction,
                             const double *values) const
{
  if (neos != eos || ncaloric != caloric || nwork != work_split) return false;
  if (nconduction != conduction_form) return false;
  for (int k = 0; k < NCOEFF; k++)
    if (values[k] != this->*COEFF_MEMBERS[k]) return false;
  return true;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::init_style()
{
  if (update->whichflag == 2)
    error->all(FLERR, "Pair style spam/vdw does not support minimize: its energy includes the "
                      "internal energy, which minimize cannot change; use fix spam/rk4 with "
                      "fix viscous to relax a configuration");
  // the layout of the per-atom arrays follows the dimension, fixed once the box exists
  dim = domain->dimension;
  kernel_h.set(cut_h, dim, kernel);
  kernel_H.set(cut_H, dim, kernel);
  choose_simd();
  if (!atom->rho_flag || !atom->esph_flag)
    error->all(FLERR, "Pair style spam/vdw requires atom attributes rho and esph (atom_style sph)");
  if (atom->rmass_flag) error->all(FLERR, "Pair style spam/vdw requires per-type masses");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style spam/vdw requires ghost velocities: use comm_modify vel yes");
  if (strcmp(update->unit_style, "lj") != 0)
    error->all(FLERR, "Pair style spam/vdw requires units lj (reduced units), not {}",
               update->unit_style);
  // LAMMPS sums the pairs over every image, so the sums are those of the replicated box at any
  // period; in a period shorter than h, though, every particle lies inside its own kernel
  // through its images, bound to copies of itself closer than h: a layer or column of images,
  // not a fluid of the dimension (the 2d box with dimension 3 is one)
  const int thin = SPAM::short_periodic_axis(lmp, cut_h);
  if (thin >= 0)
    error->all(FLERR,
               "Pair style spam/vdw needs periodic box lengths >= h = {}, got {} along {}: in a "
               "shorter period each particle lies inside its own kernel through its periodic "
               "images{}",
               cut_h, domain->prd[thin], "xyz"[thin],
               (dim == 3 && thin == 2) ? "; for a 2d fluid use dimension 2" : "");

  // the fluid's types: SPAM sums over all of them, so each pair of them must be spam/vdw
  const int ntypes = atom->ntypes;
  fluid.assign(ntypes + 1, 0);
  for (int i = 1; i <= ntypes; i++) fluid[i] = setflag[i][i] && !wallflag[i][i];
  check_walls();
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++)
      if (fluid[i] && fluid[j] && !setflag[i][j])
        error->all(FLERR,
                   "Pair style spam/vdw acts on types {} and {}, which make one fluid: "
                   "pair_coeff {} {} spam/vdw is missing",
                   i, j, i, j);
  delegate_transport(0.0, 0.0, 0.0);
  if (update->whichflag == 1 && comm->me == 0) print_fluid();
  setup_check = 1;
  setup_state = 1;
  neighbor->add_request(this);
}

/* ----------------------------------------------------------------------
   at the start of each run: the kernel and every coefficient of the fluid,
   defaults included, naming the transport coefficients that are 0 (a
   keyword left out of pair_coeff gives no viscosity or no conduction)
------------------------------------------------------------------------- */

void PairSPAMVdw::print_fluid() const
{
  std::string types;
  int nfluid = 0;
  for (int i = 1; i < (int) fluid.size(); i++)
    if (fluid[i]) {
      types += fmt::format(" {}", i);
      nfluid++;
    }
  if (nfluid == atom->ntypes && nfluid > 1) types = "all types";
  else types = (nfluid > 1 ? "types" : "type") + types;
  const std::string state = (eos == EOS_VDW) ? fmt::format("eos vdw a = {}, b = {}", avdw, bvdw)
                                             : fmt::format("eos quadratic A = {}", aquad);
  auto transport = [](const char *name, double value, const char *what) {
    return value > 0.0 ? fmt::format("{} = {}", name, value)
                       : fmt::format("{} = 0 (no {})", name, what);
  };
  const bool zero = !(eta > 0.0) || !(eta_v > 0.0) || !(kappa > 0.0);
  utils::logmesg(lmp,
                 "Pair spam/vdw: kernel {}, h = {}, H = {}, self-density w(0) h^{} = {:.4g}\n"
                 "Pair spam/vdw: fluid of {}: {}, s = {}, kB = {}, caloric {}, work {}\n"
                 "Pair spam/vdw: {}, {}, {}{}{}\n",
                 kernel_h.name(), cut_h, cut_H, dim, kernel_h.w(0.0) * pow(cut_h, dim), types,
                 state, sattr, kboltz, caloric == CALORIC_PAIR ? "pair" : "local",
                 work_split == WORK_SYMMETRIC ? "symmetric" : "own",
                 transport("eta", eta, "shear viscosity"),
                 transport("eta_v", eta_v, "bulk viscosity"),
                 transport("kappa", kappa, "heat conduction"),
                 conduction_form == CONDUCTION_PAIRWISE ? " (conduction pairwise)" : "",
                 zero ? "; a keyword left out of pair_coeff is 0" : "");
  for (int w = 1; w < (int) wall.size(); w++) {
    if (!wall[w]) continue;
    std::string with;
    for (int i = 1; i < (int) fluid.size(); i++)
      if (fluid[i] && wallflag[MIN(i, w)][MAX(i, w)])
        with += fmt::format("{}a = {} with type {}", with.empty() ? "" : ", ", a_wall[i][w], i);
    utils::logmesg(lmp,
                   "Pair spam/vdw: wall type {}: mass {} in the fluid's density, its "
                   "pressure mirrored, no heat; fluid-wall cohesion {}\n",
                   w, atom->mass[w], with);
  }
  const int supported = SPAM::simd_supported();
  utils::logmesg(lmp, "Pair spam/vdw: vector instructions {} ({})\n", SPAM::simd_name(simd),
                 simd == supported ? std::string("the best this CPU has")
                                   : fmt::format("SPAM_SIMD={}; this CPU has {}",
                                                 getenv("SPAM_SIMD"), SPAM::simd_name(supported)));
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::delegate_transport(double shear, double bulk, double conduction)
{
  eta_sph = MAX(0.0, eta - shear);
  eta_v_sph = MAX(0.0, eta_v - bulk);
  kappa_sph = MAX(0.0, kappa - conduction);
}

/* ---------------------------------------------------------------------- */

double PairSPAMVdw::init_one(int i, int j)
{
  if (wall_type(i) && wall_type(j)) return 0.0;    // walls do not see each other
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair style spam/vdw needs pair_coeff for types {} {} (pair_coeff * * eos ..., or "
               "pair_style hybrid/overlay for types that are not fluid)",
               i, j);
  return cut_H;
}

/* ----------------------------------------------------------------------
   restart record, version 5: RESTART_MAGIC, the version, the counts of the
   integer and the floating-point fields, then the fields in the order of
   RestartInt and RestartDouble (the settings record; versions 3 and 4 lack
   the conduction form, and read as the gradient form).
   Version 2 (the same without the kernel) and version 1 (13 doubles, no
   header: h, H, eos, a, b, A, s, kB, eta, eta_v, kappa, caloric, work)
   are still read, with Lucy's kernel.  The settings record holds the one
   fluid's coefficients too.  Alone (pair_style spam/vdw), version 4 on adds
   for each type pair I <= J setflag, wallflag (2 ints) and a_wall; an older
   record makes all types fluid.  As a sub-style of hybrid only the settings
   are written, and the pair_coeff commands are re-issued.
------------------------------------------------------------------------- */

void PairSPAMVdw::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const int flags[2] = {setflag[i][j], wallflag[i][j]};
      fwrite(flags, sizeof(int), 2, fp);
      fwrite(&a_wall[i][j], sizeof(double), 1, fp);
    }
}

void PairSPAMVdw::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      int flags[2] = {1, 0};
      double a = 0.0;
      if (restart_version >= 4 && comm->me == 0) {
        utils::sfread(FLERR, flags, sizeof(int), 2, fp, nullptr, error);
        utils::sfread(FLERR, &a, sizeof(double), 1, fp, nullptr, error);
      }
      MPI_Bcast(flags, 2, MPI_INT, 0, world);
      MPI_Bcast(&a, 1, MPI_DOUBLE, 0, world);
      setflag[i][j] = flags[0];
      wallflag[i][j] = flags[1];
      a_wall[i][j] = a;
    }
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::write_restart_settings(FILE *fp)
{
  const int header[4] = {RESTART_MAGIC, RESTART_VERSION, NRESTART_INT, NRESTART_DOUBLE};
  int ints[NRESTART_INT];
  ints[RI_EOS] = eos;
  ints[RI_CALORIC] = caloric;
  ints[RI_WORK] = work_split;
  ints[RI_KERNEL] = kernel;
  ints[RI_CONDUCTION] = conduction_form;
  double doubles[NRESTART_DOUBLE];
  doubles[RD_CUT_H] = cut_h;
  doubles[RD_CUT_HLONG] = cut_H;
  for (int k = 0; k < NCOEFF; k++) doubles[RD_COEFF + k] = this->*COEFF_MEMBERS[k];
  fwrite(header, sizeof(int), 4, fp);
  fwrite(ints, sizeof(int), NRESTART_INT, fp);
  fwrite(doubles, sizeof(double), NRESTART_DOUBLE, fp);
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::read_restart_settings(FILE *fp)
{
  int ints[NRESTART_INT];
  double doubles[NRESTART_DOUBLE];
  int version = 0;
  if (comm->me == 0) version = read_restart_record(fp, ints, doubles);
  MPI_Bcast(&version, 1, MPI_INT, 0, world);
  restart_version = version;
  if (version < 0)
    error->all(FLERR, "Pair style spam/vdw cannot read this restart file: its pair record {}",
               version == -1 ? "is of an unknown format (written before version 1?)"
                             : fmt::format("is of version {}, newer than this code's {}", -version - 1,
                                           RESTART_VERSION));
  MPI_Bcast(ints, NRESTART_INT, MPI_INT, 0, world);
  MPI_Bcast(doubles, NRESTART_DOUBLE, MPI_DOUBLE, 0, world);
  eos = ints[RI_EOS];
  caloric = ints[RI_CALORIC];
  work_split = ints[RI_WORK];
  kernel = ints[RI_KERNEL];
  conduction_form = ints[RI_CONDUCTION];
  cut_h = doubles[RD_CUT_H];
  cut_H = doubles[RD_CUT_HLONG];
  for (int k = 0; k < NCOEFF; k++) this->*COEFF_MEMBERS[k] = doubles[RD_COEFF + k];
}

/* ----------------------------------------------------------------------
   rank 0: the fields of a version 5, 4, 3, 2 or 1 record; returns the
   version, -1 for a record it cannot recognise, -(v + 1) for a version
   v newer than RESTART_VERSION
------------------------------------------------------------------------- */

int PairSPAMVdw::read_restart_record(FILE *fp, int *ints, double *doubles)
{
  int header[2];
  utils::sfread(FLERR, header, sizeof(int), 2, fp, nullptr, error);
  int version = 1;
  if (header[0] == RESTART_MAGIC) {
    version = header[1];
    if (version > RESTART_VERSION) return -(version + 1);
    int counts[2];
    utils::sfread(FLERR, counts, sizeof(int), 2, fp, nullptr, error);
    const int nints = (version >= 5) ? NRESTART_INT : (version >= 3) ? RI_CONDUCTION : RI_KERNEL;
    if (counts[0] != nints || counts[1] != NRESTART_DOUBLE) return -1;
    ints[RI_KERNEL] = SPAM::KERNEL_LUCY;
    ints[RI_CONDUCTION] = CONDUCTION_GRADIENT;
    utils::sfread(FLERR, ints, sizeof(int), nints, fp, nullptr, error);
    utils::sfread(FLERR, doubles, sizeof(double), NRESTART_DOUBLE, fp, nullptr, error);
  } else {
    // version 1, 13 doubles: h H eos, the NCOEFF coefficients, caloric work; the two ints just
    // read are the first double
    double v1[13];
    memcpy(&v1[0], header, sizeof(double));
    utils::sfread(FLERR, &v1[1], sizeof(double), 12, fp, nullptr, error);
    doubles[RD_CUT_H] = v1[0];
    doubles[RD_CUT_HLONG] = v1[1];
    for (int k = 0; k < NCOEFF; k++) doubles[RD_COEFF + k] = v1[3 + k];
    const double v1_int[RI_KERNEL] = {v1[2], v1[11], v1[12]};
    for (int k = 0; k < RI_KERNEL; k++) {
      if (v1_int[k] != 0.0 && v1_int[k] != 1.0) return -1;
      ints[k] = (int) v1_int[k];
    }
    ints[RI_KERNEL] = SPAM::KERNEL_LUCY;
    ints[RI_CONDUCTION] = CONDUCTION_GRADIENT;
  }
  if (ints[RI_CONDUCTION] != CONDUCTION_GRADIENT && ints[RI_CONDUCTION] != CONDUCTION_PAIRWISE)
    return -1;
  if (ints[RI_KERNEL] < 0 || ints[RI_KERNEL] >= SPAM::NKERNEL) return -1;
  if (!(doubles[RD_CUT_H] > 0.0) || !(doubles[RD_CUT_HLONG] >= doubles[RD_CUT_H])) return -1;
  return version;
}

/* ---------------------------------------------------------------------- */

int PairSPAMVdw::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == COMM_DENSITY) {
    for (int k = 0; k < n; k++) {
      const int j = list[k];
      buf[m++] = atom->rho[j];
      buf[m++] = temperature[j];
    }
  } else if (comm_stage == COMM_WALL_MIRROR) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < 3; c++) buf[m++] = wall_mirror[list[k]][c];
  } else {
    const int nt = ntensor(dim);
    for (int k = 0; k < n; k++) {
      const int j = list[k];
      for (int c = 0; c < nt; c++) buf[m++] = ptensor[j][c];
      for (int c = 0; c < dim; c++) buf[m++] = qflux[j][c];
    }
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  if (comm_stage == COMM_DENSITY) {
    for (int i = first; i < last; i++) {
      atom->rho[i] = buf[m++];
      temperature[i] = buf[m++];
    }
  } else if (comm_stage == COMM_WALL_MIRROR) {
    for (int i = first; i < last; i++)
      for (int c = 0; c < 3; c++) wall_mirror[i][c] = buf[m++];
  } else {
    const int nt = ntensor(dim);
    for (int i = first; i < last; i++) {
      for (int c = 0; c < nt; c++) ptensor[i][c] = buf[m++];
      for (int c = 0; c < dim; c++) qflux[i][c] = buf[m++];
    }
  }
}

/* ---------------------------------------------------------------------- */

int PairSPAMVdw::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  for (int i = first; i < last; i++) {
    if (comm_stage == COMM_DENSITY_SUM) {
      buf[m++] = atom->rho[i];
      buf[m++] = ecoh[i];
    } else if (comm_stage == COMM_WALL_SUM) {
      for (int c = 0; c < NWALLSUM; c++) buf[m++] = wall_mirror[i][c];
    } else if (comm_stage == COMM_RATE_SUM) {
      buf[m++] = pair_rate[i];
    } else {
      for (int c = 0; c < ngradient(); c++) buf[m++] = gradient[i][c];
    }
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    if (comm_stage == COMM_DENSITY_SUM) {
      atom->rho[j] += buf[m++];
      ecoh[j] += buf[m++];
    } else if (comm_stage == COMM_WALL_SUM) {
      for (int c = 0; c < NWALLSUM; c++) wall_mirror[j][c] += buf[m++];
    } else if (comm_stage == COMM_RATE_SUM) {
      pair_rate[j] += buf[m++];
    } else {
      for (int c = 0; c < ngradient(); c++) gradient[j][c] += buf[m++];
    }
  }
}

/* ---------------------------------------------------------------------- */

void *PairSPAMVdw::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "h") == 0) return (void *) &cut_h;
  if (strcmp(str, "H") == 0) return (void *) &cut_H;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void *PairSPAMVdw::extract_peratom(const char *str, int &ncol)
{
  ncol = 0;
  if (strcmp(str, "temperature") == 0) return (void *) temperature;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairSPAMVdw::memory_usage()
{
  double bytes = (double) nmax * (3 + ngradient() + ntensor(dim) + dim) * sizeof(double);
  bytes += (double) nmax * 2 * sizeof(int);
  if (nwall_types) bytes += (double) nmax * (sizeof(int) + NWALLSUM * sizeof(double));
  for (const auto &pairs : short_pairs)
    bytes += (double) pairs.max * (sizeof(int) + dim * sizeof(double));
  for (const auto &near : near_scratch)
    bytes += (double) near.j.size() * (sizeof(int) + 6 * sizeof(double));
  return bytes;
}
