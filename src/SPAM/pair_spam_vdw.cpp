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
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
enum { COMM_DENSITY, COMM_FLUX };    // forward-comm stages
constexpr int NDENSITY = 2;          // rho, T
constexpr int NFLUX = 5;             // P/rho^2 (xx, xy, yy), Q/rho^2 (x, y)
}    // namespace

/* ---------------------------------------------------------------------- */

PairSPAMVdw::PairSPAMVdw(LAMMPS *lmp) :
    Pair(lmp), temperature(nullptr), ecoh(nullptr), grad_v(nullptr), grad_t(nullptr),
    ptensor(nullptr), qflux(nullptr)
{
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 1;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;    // full neighbor list: the virial is tallied per pair
  comm_forward = NFLUX;
  comm_stage = COMM_DENSITY;
  nmax = 0;

  cut_h = cut_H = 0.0;
  eos = EOS_VDW;
  avdw = bvdw = aquad = sattr = 0.0;
  kboltz = 1.0;
  eta = eta_v = kappa = 0.0;
}

/* ---------------------------------------------------------------------- */

PairSPAMVdw::~PairSPAMVdw()
{
  memory->destroy(temperature);
  memory->destroy(ecoh);
  memory->destroy(grad_v);
  memory->destroy(grad_t);
  memory->destroy(ptensor);
  memory->destroy(qflux);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ----------------------------------------------------------------------
   one force evaluation: three passes over the full neighbor list, each
   followed by a forward comm of what the next pass needs of the ghosts
------------------------------------------------------------------------- */

void PairSPAMVdw::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  compute_densities();
  check_state();
  comm_stage = COMM_DENSITY;
  comm->forward_comm(this, NDENSITY);

  gradient_pass();
  comm_stage = COMM_FLUX;
  comm->forward_comm(this, NFLUX);

  force_pass();
}

/* ----------------------------------------------------------------------
   rho_i (range h, Eq. 3), cohesive energy per mass and T_i of owned atoms
------------------------------------------------------------------------- */

void PairSPAMVdw::compute_densities()
{
  grow_arrays();
  density_pass();
}

/* ----------------------------------------------------------------------
   pass 1: rho_i = sum_j m_j w_h(r_ij)   (self term included)
   ecoh_i = -sum_j m_j [a w_H(r_ij) + s/(2 h^2) omega_H(r_ij)], the share of
   atom i in the potential energy of the two central H-range forces, so that
   u_i = k T_i + u_cold(rho_i) + ecoh_i  (see doc/pair_spam_vdw.rst)
------------------------------------------------------------------------- */

void PairSPAMVdw::density_pass()
{
  double **x = atom->x;
  double *rho = atom->rho;
  int *type = atom->type;
  double *mass = atom->mass;
  const double cut_hsq = cut_h * cut_h;
  const double cut_Hsq = cut_H * cut_H;
  const double s_half = 0.5 * sattr / (cut_h * cut_h);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xtmp = x[i][0];
    const double ytmp = x[i][1];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];

    double rhoi = mass[type[i]] * kernel_h.w(0.0);
    double cohi = mass[type[i]] * (avdw * kernel_H.w(0.0) + s_half * kernel_H.omega(0.0));

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double rsq = delx * delx + dely * dely;
      if (rsq >= cut_Hsq) continue;
      const double r = sqrt(rsq);
      const double mj = mass[type[j]];
      if (rsq < cut_hsq) rhoi += mj * kernel_h.w(r);
      cohi += mj * (avdw * kernel_H.w(r) + s_half * kernel_H.omega(r));
    }

    rho[i] = rhoi;
    ecoh[i] = -cohi;
    temperature[i] = thermal_energy(i) / kboltz;
  }
}

/* ----------------------------------------------------------------------
   stop with a clear message if an owned atom has T < 0 or rho b >= 1
   (or NaN); reports the lowest offending atom ID on all ranks
------------------------------------------------------------------------- */

void PairSPAMVdw::check_state()
{
  const double *rho = atom->rho;
  const tagint *tag = atom->tag;
  const double bmax = (eos == EOS_VDW) ? bvdw : 0.0;

  tagint badtag = MAXTAGINT;
  double state[2] = {0.0, 0.0};
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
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

  error->all(FLERR,
             "Pair spam/vdw: atom {} is unphysical at step {}: T = {:.8g}, rho = {:.8g}, "
             "rho*b = {:.8g} (needs T >= 0 and rho*b < 1)",
             badall, update->ntimestep, state[0], state[1], state[1] * bmax);
}

/* ----------------------------------------------------------------------
   pass 2 (range h): velocity gradient Eq. (8) and temperature gradient
   Eq. (10), grad_i w_ij = (dw/dr)/r (r_i - r_j); then P_i/rho_i^2 from
   Eqs. (6)-(7) and Q_i/rho_i^2 from Eq. (9)
------------------------------------------------------------------------- */

void PairSPAMVdw::gradient_pass()
{
  double **x = atom->x;
  double **v = atom->v;
  double *rho = atom->rho;
  int *type = atom->type;
  double *mass = atom->mass;
  const double cut_hsq = cut_h * cut_h;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xtmp = x[i][0];
    const double ytmp = x[i][1];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];

    double gv[4] = {0.0, 0.0, 0.0, 0.0};
    double gt[2] = {0.0, 0.0};

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double rsq = delx * delx + dely * dely;
      if (rsq >= cut_hsq) continue;
      const double c = mass[type[j]] * kernel_h.dw_over_r(sqrt(rsq)) * 2.0 / (rho[i] + rho[j]);
      const double dvx = v[j][0] - v[i][0];
      const double dvy = v[j][1] - v[i][1];
      const double dt = temperature[j] - temperature[i];
      gv[0] += c * dvx * delx;
      gv[1] += c * dvx * dely;
      gv[2] += c * dvy * delx;
      gv[3] += c * dvy * dely;
      gt[0] += c * dt * delx;
      gt[1] += c * dt * dely;
    }

    for (int k = 0; k < 4; k++) grad_v[i][k] = gv[k];
    grad_t[i][0] = gt[0];
    grad_t[i][1] = gt[1];

    // P = p 1 - sigma - eta_v div(v) 1, sigma = eta (grad v + grad v^T - div(v) 1) in 2d
    const double div = gv[0] + gv[3];
    const double sxx = eta * (gv[0] - gv[3]);
    const double sxy = eta * (gv[1] + gv[2]);
    const double p = short_range_pressure(rho[i], temperature[i]);
    const double rhosqinv = 1.0 / (rho[i] * rho[i]);
    ptensor[i][0] = (p - sxx - eta_v * div) * rhosqinv;
    ptensor[i][1] = -sxy * rhosqinv;
    ptensor[i][2] = (p + sxx - eta_v * div) * rhosqinv;
    qflux[i][0] = -kappa * gt[0] * rhosqinv;
    qflux[i][1] = -kappa * gt[1] * rhosqinv;
  }
}

/* ----------------------------------------------------------------------
   pass 3: force on i from j (range h: Eq. 4; range H: cohesion Eq. 14 and
   the attraction Eq. A4) and d(m_i u_i)/dt.  Every force f_ij does work
   f_ij.(v_i - v_j) on the kinetic energy; half of its negative goes into
   the internal energy of i (and of j, from j's own loop), which conserves
   the total energy exactly.  The heat flux term is Eq. (5).
------------------------------------------------------------------------- */

void PairSPAMVdw::force_pass()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *esph = atom->esph;
  double *desph = atom->desph;
  int *type = atom->type;
  double *mass = atom->mass;
  const double cut_hsq = cut_h * cut_h;
  const double cut_Hsq = cut_H * cut_H;
  const double two_a = 2.0 * avdw;
  const double s_h2 = sattr / (cut_h * cut_h);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xtmp = x[i][0];
    const double ytmp = x[i][1];
    const double mi = mass[type[i]];
    const double *pi = ptensor[i];
    const double *qi = qflux[i];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];

    double fxi = 0.0, fyi = 0.0, dei = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double rsq = delx * delx + dely * dely;
      if (rsq >= cut_Hsq) continue;
      const double r = sqrt(rsq);
      const double mimj = mi * mass[type[j]];

      // central H-range forces: cohesion 2a m_i m_j grad w_H and attraction -s/h^2 m_i m_j w_H r_ij
      const double fcentral = mimj * (two_a * kernel_H.dw_over_r(r) - s_h2 * kernel_H.w(r));
      double fx = fcentral * delx;
      double fy = fcentral * dely;
      double heat = 0.0;

      if (rsq < cut_hsq) {
        const double dw = kernel_h.dw_over_r(r);
        const double gx = dw * delx;
        const double gy = dw * dely;
        const double *pj = ptensor[j];
        const double *qj = qflux[j];
        fx -= mimj * ((pi[0] + pj[0]) * gx + (pi[1] + pj[1]) * gy);
        fy -= mimj * ((pi[1] + pj[1]) * gx + (pi[2] + pj[2]) * gy);
        heat = -mimj * ((qi[0] + qj[0]) * gx + (qi[1] + qj[1]) * gy);
      }

      const double dvx = v[i][0] - v[j][0];
      const double dvy = v[i][1] - v[j][1];
      fxi += fx;
      fyi += fy;
      dei += heat - 0.5 * (fx * dvx + fy * dvy);

      if (evflag) ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, 0.0, delx, dely, 0.0);
    }

    f[i][0] += fxi;
    f[i][1] += fyi;
    desph[i] += dei;

    // the internal energy sum m_i u_i is the energy this pair style reports
    if (eflag_global) eng_vdwl += esph[i];
    if (eflag_atom) eatom[i] += esph[i];
  }
}

/* ----------------------------------------------------------------------
   thermal part k T_i of the internal energy per mass of owned atom i
------------------------------------------------------------------------- */

double PairSPAMVdw::thermal_energy(int i) const
{
  const double ui = atom->esph[i] / atom->mass[atom->type[i]];
  return ui - cold_energy(atom->rho[i]) - ecoh[i];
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
  return kboltz * temp + cold_energy(atom->rho[i]) + ecoh[i];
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
  memory->grow(grad_v, nmax, 4, "pair:grad_v");
  memory->grow(grad_t, nmax, 2, "pair:grad_t");
  memory->grow(ptensor, nmax, 3, "pair:ptensor");
  memory->grow(qflux, nmax, 2, "pair:qflux");
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_style spam/vdw h <h> [H <H>]
------------------------------------------------------------------------- */

void PairSPAMVdw::settings(int narg, char **arg)
{
  double h = 0.0, hlong = 0.0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "h") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spam/vdw h", error);
      h = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (h <= 0.0) error->all(FLERR, iarg + 2, "Pair style spam/vdw h must be > 0, got {}", h);
    } else if (strcmp(arg[iarg], "H") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spam/vdw H", error);
      hlong = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (hlong <= 0.0)
        error->all(FLERR, iarg + 2, "Pair style spam/vdw H must be > 0, got {}", hlong);
    } else
      error->all(FLERR, iarg + 1, "Unknown pair_style spam/vdw keyword: {}", arg[iarg]);
    iarg += 2;
  }
  if (h == 0.0) error->all(FLERR, "Pair style spam/vdw needs the keyword h (smoothing length)");
  if (hlong == 0.0) hlong = 2.0 * h;
  if (hlong < h) error->all(FLERR, "Pair style spam/vdw needs H >= h, got H = {} < h = {}", hlong, h);

  cut_h = h;
  cut_H = hlong;
  kernel_h.set_range(cut_h);
  kernel_H.set_range(cut_H);
}

/* ----------------------------------------------------------------------
   pair_coeff * * eos vdw a <a> b <b> | eos quadratic A <A>
              [s <s>] [kB <k>] [eta <eta>] [eta_v <eta_v>] [kappa <kappa>]
------------------------------------------------------------------------- */

void PairSPAMVdw::coeff(int narg, char **arg)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "pair_coeff spam/vdw", error);
  if (!allocated) allocate();

  int neos = -1;
  double values[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  bool given[8] = {false, false, false, false, false, false, false, false};
  static const char *const names[8] = {"a", "b", "A", "s", "kB", "eta", "eta_v", "kappa"};

  for (int iarg = 2; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff spam/vdw {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "eos") == 0) {
      if (strcmp(arg[iarg + 1], "vdw") == 0)
        neos = EOS_VDW;
      else if (strcmp(arg[iarg + 1], "quadratic") == 0)
        neos = EOS_QUADRATIC;
      else
        error->all(FLERR, iarg + 1, "Unknown pair_coeff spam/vdw eos {}: use vdw or quadratic",
                   arg[iarg + 1]);
      continue;
    }
    int k = 0;
    while (k < 8 && strcmp(arg[iarg], names[k]) != 0) k++;
    if (k == 8) error->all(FLERR, iarg, "Unknown pair_coeff spam/vdw keyword: {}", arg[iarg]);
    values[k] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    given[k] = true;
    if (values[k] < 0.0 || (k == 4 && values[k] == 0.0))
      error->all(FLERR, iarg + 1, "Pair_coeff spam/vdw {} must be {}, got {}", names[k],
                 k == 4 ? "> 0" : ">= 0", values[k]);
  }

  if (neos < 0) error->all(FLERR, "Pair_coeff spam/vdw needs the keyword eos (vdw or quadratic)");
  if (neos == EOS_VDW) {
    if (!given[0] || !given[1]) error->all(FLERR, "Pair_coeff spam/vdw eos vdw needs a and b");
    if (given[2]) error->all(FLERR, "Pair_coeff spam/vdw keyword A belongs to eos quadratic");
  } else {
    if (!given[2]) error->all(FLERR, "Pair_coeff spam/vdw eos quadratic needs A");
    if (given[0] || given[1])
      error->all(FLERR, "Pair_coeff spam/vdw keywords a and b belong to eos vdw");
  }

  eos = neos;
  avdw = values[0];
  bvdw = values[1];
  aquad = values[2];
  sattr = values[3];
  kboltz = values[4];
  eta = values[5];
  eta_v = values[6];
  kappa = values[7];

  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair style spam/vdw requires a 2d simulation (dimension 2)");
  if (!atom->rho_flag || !atom->esph_flag)
    error->all(FLERR, "Pair style spam/vdw requires atom attributes rho and esph (atom_style sph)");
  if (atom->rmass_flag) error->all(FLERR, "Pair style spam/vdw requires per-type masses");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style spam/vdw requires ghost velocities: use comm_modify vel yes");
  if (strcmp(update->unit_style, "lj") != 0)
    error->all(FLERR, "Pair style spam/vdw requires units lj (reduced units), not {}",
               update->unit_style);
  neighbor->add_request(this, NeighConst::REQ_FULL);
}

/* ---------------------------------------------------------------------- */

double PairSPAMVdw::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair style spam/vdw needs pair_coeff * * eos ... before the run");
  return cut_H;
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::write_restart(FILE *fp)
{
  double values[11] = {cut_h, cut_H, (double) eos, avdw, bvdw, aquad,
                       sattr, kboltz, eta, eta_v, kappa};
  fwrite(values, sizeof(double), 11, fp);
}

/* ---------------------------------------------------------------------- */

void PairSPAMVdw::read_restart(FILE *fp)
{
  double values[11];
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 11, fp, nullptr, error);
  MPI_Bcast(values, 11, MPI_DOUBLE, 0, world);
  cut_h = values[0];
  cut_H = values[1];
  eos = (int) values[2];
  avdw = values[3];
  bvdw = values[4];
  aquad = values[5];
  sattr = values[6];
  kboltz = values[7];
  eta = values[8];
  eta_v = values[9];
  kappa = values[10];
  kernel_h.set_range(cut_h);
  kernel_H.set_range(cut_H);

  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 1;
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
  } else {
    for (int k = 0; k < n; k++) {
      const int j = list[k];
      for (int c = 0; c < 3; c++) buf[m++] = ptensor[j][c];
      buf[m++] = qflux[j][0];
      buf[m++] = qflux[j][1];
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
  } else {
    for (int i = first; i < last; i++) {
      for (int c = 0; c < 3; c++) ptensor[i][c] = buf[m++];
      qflux[i][0] = buf[m++];
      qflux[i][1] = buf[m++];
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
  return (double) nmax * 13 * sizeof(double);
}
