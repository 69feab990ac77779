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
   Radial profiles rho(r), T(r), p(r) about the centre of mass of a drop,
   interpolated with the SPAM sum of Eq. (1) of Nugent and Posch, and the
   Laplace surface tension of Eqs. (16)-(17)
------------------------------------------------------------------------- */

#include "compute_spam_radial.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "pair_spam_vdw.h"
#include "spam_center.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using MathConst::MY_2PI;

namespace {
constexpr int NVALUES = 6;    // rho_l rho_g R p_l p_g gamma
constexpr int NCOLS = 4;      // r rho T p
constexpr int MINANGLE = 8;   // fewest points on an automatic ring
constexpr int MAXCELLS = 1024;    // per axis: a stray atom far out must not blow up the grid
const double NaN = std::numeric_limits<double>::quiet_NaN();
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPAMRadial::ComputeSPAMRadial(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), h(0.0), rmax(0.0), dr(0.0), nbins(0), rfar_user(-1.0),
    rfar(0.0), nangle(0), computed_step(-1), profile(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "rmax") && strcmp(key, "nbins") && strcmp(key, "far") && strcmp(key, "nangle"))
      error->all(FLERR, iarg, "Unknown compute spam/radial keyword: {}", key);
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute spam/radial {}", key), error);
    if (strcmp(key, "rmax") == 0) {
      rmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (rmax <= 0.0) error->all(FLERR, iarg + 1, "Compute spam/radial rmax must be > 0, got {}", rmax);
    } else if (strcmp(key, "nbins") == 0) {
      nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbins < 1) error->all(FLERR, iarg + 1, "Compute spam/radial nbins must be >= 1, got {}", nbins);
    } else if (strcmp(key, "far") == 0) {
      rfar_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (rfar_user < 0.0)
        error->all(FLERR, iarg + 1, "Compute spam/radial far must be >= 0, got {}", rfar_user);
    } else {
      nangle = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nangle < 1)
        error->all(FLERR, iarg + 1, "Compute spam/radial nangle must be >= 1, got {}", nangle);
    }
    iarg += 2;
  }
  if (rmax == 0.0) error->all(FLERR, "Compute spam/radial needs the keyword rmax");
  if (nbins == 0) error->all(FLERR, "Compute spam/radial needs the keyword nbins");
  if (rfar_user >= rmax)
    error->all(FLERR, "Compute spam/radial far must be < rmax, got far = {} >= rmax = {}", rfar_user,
               rmax);
  dr = rmax / nbins;

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLS;
  extarray = 0;

  memory->create(profile, nbins, NCOLS, "spam/radial:profile");
  for (int k = 0; k < nbins; k++) {
    profile[k][0] = (k + 0.5) * dr;
    for (int c = 1; c < NCOLS; c++) profile[k][c] = NaN;
  }
  for (double &v : values) v = NaN;
  vector = values;
  array = profile;
}

/* ---------------------------------------------------------------------- */

ComputeSPAMRadial::~ComputeSPAMRadial()
{
  memory->destroy(profile);
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMRadial::init()
{
  find_pair();
  if (domain->triclinic) error->all(FLERR, "Compute spam/radial does not support triclinic boxes");
}

/* ----------------------------------------------------------------------
   also called before each evaluation: the library interface may invoke
   the compute before init() or after a new pair_style command
------------------------------------------------------------------------- */

void ComputeSPAMRadial::find_pair()
{
  pair = dynamic_cast<PairSPAMVdw *>(force->pair_match("^spam/vdw", 0));
  if (!pair) error->all(FLERR, "Compute spam/radial requires pair_style spam/vdw");
  int dim;
  h = *static_cast<double *>(pair->extract("h", dim));
  kernel.set_range(h);
  rfar = (rfar_user >= 0.0) ? rfar_user : std::max(0.0, rmax - h);
}

/* ----------------------------------------------------------------------
   a new run may start at the step of the last evaluation with other atoms
------------------------------------------------------------------------- */

void ComputeSPAMRadial::setup()
{
  computed_step = -1;
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMRadial::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (computed_step != update->ntimestep) evaluate();
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMRadial::compute_array()
{
  invoked_array = update->ntimestep;
  if (computed_step != update->ntimestep) evaluate();
}

/* ----------------------------------------------------------------------
   profiles at the centre and on nbins rings, then the Laplace analysis
------------------------------------------------------------------------- */

void ComputeSPAMRadial::evaluate()
{
  find_pair();
  const double *temperature = pair->temperature_array();
  if (!temperature)
    error->all(FLERR, "Compute spam/radial needs a force evaluation of pair spam/vdw first (run 0)");
  if (group->count(igroup) == 0)
    error->all(FLERR, "Compute spam/radial group {} has no atoms", group->names[igroup]);
  const int periodic[2] = {domain->xperiodic, domain->yperiodic};
  for (int k = 0; k < 2; k++)
    if (periodic[k] && domain->prd[k] < 2.0 * h)
      error->all(FLERR, "Compute spam/radial needs periodic box lengths >= 2h = {}, got {}", 2.0 * h,
                 domain->prd[k]);

  double center[3], wrapped[3];
  SPAM::group_center(lmp, igroup, group->mass(igroup), center, wrapped);
  bin_atoms(wrapped, temperature);

  // sums[0..2] at the centre, sums[3(k+1)..] over the points of ring k; a ring point outside
  // the minimum-image cell about the centre is nearer to another image of the centre, so it
  // is no sample of distance r: it is skipped
  sums.assign(3 * (nbins + 1), 0.0);
  std::vector<int> npoints(nbins), nvalid(nbins, 0);
  sample(0.0, 0.0, &sums[0]);
  for (int k = 0; k < nbins; k++) {
    const double r = (k + 0.5) * dr;
    npoints[k] = nangle ? nangle : std::max(MINANGLE, (int) std::ceil(4.0 * MY_2PI * r / h));
    for (int m = 0; m < npoints[k]; m++) {
      const double theta = MY_2PI * m / npoints[k];
      const double sx = r * cos(theta), sy = r * sin(theta);
      if (periodic[0] && fabs(sx) > domain->xprd_half) continue;
      if (periodic[1] && fabs(sy) > domain->yprd_half) continue;
      nvalid[k]++;
      sample(sx, sy, &sums[3 * (k + 1)]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);

  for (int k = 0; k < nbins; k++)
    for (int c = 0; c < 3; c++)
      profile[k][1 + c] = nvalid[k] ? sums[3 * (k + 1) + c] / nvalid[k] : NaN;

  // far field: area-weighted mean over the rings that reach beyond rfar; a ring point
  // stands for the area 2 pi r dr / npoints of its annulus
  double wsum = 0.0, rhosum = 0.0, psum = 0.0;
  for (int k = 0; k < nbins; k++) {
    if ((k + 1) * dr <= rfar || nvalid[k] == 0) continue;
    const double wk = profile[k][0] * nvalid[k] / npoints[k];
    wsum += wk;
    rhosum += wk * profile[k][1];
    psum += wk * profile[k][3];
  }
  const double rho_l = sums[0], p_l = sums[2];
  const double rho_g = wsum > 0.0 ? rhosum / wsum : NaN;
  const double p_g = wsum > 0.0 ? psum / wsum : NaN;

  // equimolar radius, first equality of Eq. (17): trapezoid rule on the nodes r = 0 and the
  // bin centres with valid points; the integrand (rho - rho_g) r vanishes at r = 0
  double integral = 0.0, rprev = 0.0, fprev = 0.0;
  for (int k = 0; k < nbins; k++) {
    if (nvalid[k] == 0) continue;
    const double r = profile[k][0];
    const double f = (profile[k][1] - rho_g) * r;
    integral += 0.5 * (f + fprev) * (r - rprev);
    rprev = r;
    fprev = f;
  }
  const double rsq = 2.0 * integral / (rho_l - rho_g);
  const double radius = (rsq > 0.0 && std::isfinite(rsq)) ? sqrt(rsq) : NaN;

  values[0] = rho_l;
  values[1] = rho_g;
  values[2] = radius;
  values[3] = p_l;
  values[4] = p_g;
  values[5] = (p_l - p_g) * radius;    // Laplace, Eq. (16)
  computed_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   owned group atoms by cells of size >= h in the frame of the centre, so
   that a sample point needs at most 3 x 3 cells.  Periodic axes span the
   minimum-image cell [-L/2, L/2], the others the atoms' extent.
------------------------------------------------------------------------- */

void ComputeSPAMRadial::bin_atoms(const double *center, const double *temperature)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  std::vector<double> dx, dy, wm, wt, wp;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double d[3];
    SPAM::min_image_displacement(lmp, atom->x[i], center, d);
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    dx.push_back(d[0]);
    dy.push_back(d[1]);
    wm.push_back(m);
    wt.push_back(m * temperature[i] / atom->rho[i]);
    wp.push_back(m * pair->pressure(i) / atom->rho[i]);
  }
  const int n = (int) dx.size();

  const int periodic[2] = {domain->xperiodic, domain->yperiodic};
  const std::vector<double> *coord[2] = {&dx, &dy};
  for (int k = 0; k < 2; k++) {
    Axis &a = axis[k];
    a.periodic = periodic[k];
    if (a.periodic) {
      a.lo = -0.5 * domain->prd[k];
      a.len = domain->prd[k];
    } else if (n > 0) {
      const auto mm = std::minmax_element(coord[k]->begin(), coord[k]->end());
      a.lo = *mm.first;
      a.len = *mm.second - *mm.first;
    } else {
      a.lo = a.len = 0.0;
    }
    a.nc = std::max(1, std::min(MAXCELLS, (int) (a.len / h)));
    a.cs = a.len > 0.0 ? a.len / a.nc : h;
  }

  auto cell_of = [this](int k, double v) {
    const Axis &a = axis[k];
    return std::min(a.nc - 1, std::max(0, (int) ((v - a.lo) / a.cs)));
  };
  const int ncell = axis[0].nc * axis[1].nc;
  std::vector<int> cell(n);
  cellstart.assign(ncell + 1, 0);
  for (int j = 0; j < n; j++) {
    cell[j] = cell_of(1, dy[j]) * axis[0].nc + cell_of(0, dx[j]);
    cellstart[cell[j] + 1]++;
  }
  for (int c = 0; c < ncell; c++) cellstart[c + 1] += cellstart[c];
  std::vector<int> fill(cellstart.begin(), cellstart.end() - 1);
  ax.resize(n);
  ay.resize(n);
  am.resize(n);
  amt.resize(n);
  amp.resize(n);
  for (int j = 0; j < n; j++) {
    const int s = fill[cell[j]]++;
    ax[s] = dx[j];
    ay[s] = dy[j];
    am[s] = wm[j];
    amt[s] = wt[j];
    amp[s] = wp[j];
  }
}

/* ----------------------------------------------------------------------
   Eq. (1) at the point (sx, sy) relative to the centre, over the owned
   atoms: acc += sum_j w_h(r_j) (m_j, m_j T_j / rho_j, m_j p_j / rho_j)
------------------------------------------------------------------------- */

void ComputeSPAMRadial::sample(double sx, double sy, double *acc) const
{
  const double s[2] = {sx, sy};
  int first[2], last[2];
  for (int k = 0; k < 2; k++) {
    const Axis &a = axis[k];
    first[k] = (int) std::floor((s[k] - h - a.lo) / a.cs);
    last[k] = (int) std::floor((s[k] + h - a.lo) / a.cs);
    if (a.periodic) {
      if (last[k] - first[k] + 1 >= a.nc) {
        first[k] = 0;
        last[k] = a.nc - 1;
      }
    } else {
      first[k] = std::max(first[k], 0);
      last[k] = std::min(last[k], a.nc - 1);
      if (first[k] > last[k]) return;
    }
  }

  // both the point and the atoms lie in the minimum-image cell: one shift at most
  const double len[2] = {axis[0].periodic ? axis[0].len : 0.0, axis[1].periodic ? axis[1].len : 0.0};
  const double half[2] = {0.5 * len[0], 0.5 * len[1]};
  const double hsq = h * h;
  double rho = 0.0, temp = 0.0, press = 0.0;
  for (int iy = first[1]; iy <= last[1]; iy++) {
    const int cy = (iy + axis[1].nc) % axis[1].nc;
    for (int ix = first[0]; ix <= last[0]; ix++) {
      const int c = cy * axis[0].nc + (ix + axis[0].nc) % axis[0].nc;
      for (int j = cellstart[c]; j < cellstart[c + 1]; j++) {
        double delx = sx - ax[j];
        double dely = sy - ay[j];
        if (len[0] > 0.0) {
          if (delx > half[0]) delx -= len[0];
          else if (delx < -half[0]) delx += len[0];
        }
        if (len[1] > 0.0) {
          if (dely > half[1]) dely -= len[1];
          else if (dely < -half[1]) dely += len[1];
        }
        const double rsq = delx * delx + dely * dely;
        if (rsq >= hsq) continue;
        const double w = kernel.w(sqrt(rsq));
        rho += w * am[j];
        temp += w * amt[j];
        press += w * amp[j];
      }
    }
  }
  acc[0] += rho;
  acc[1] += temp;
  acc[2] += press;
}

/* ---------------------------------------------------------------------- */

double ComputeSPAMRadial::memory_usage()
{
  return (double) nbins * NCOLS * sizeof(double) +
      (double) (5 * ax.capacity() + sums.capacity()) * sizeof(double) +
      (double) cellstart.capacity() * sizeof(int);
}
