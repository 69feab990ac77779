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
constexpr int NCOLS = 4;      // r rho T p
constexpr int MINANGLE = 8;   // fewest points on an automatic ring
constexpr int MINSPHERE = 32;    // fewest points on an automatic 3d shell
constexpr int MAXCELLS = 1024;    // per axis: a stray atom far out must not blow up the grid
constexpr int MAXCELLS3D = 128;
const double GOLDEN_ANGLE = MathConst::MY_PI * (3.0 - std::sqrt(5.0));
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
  kernel.set(h, domain->dimension, pair->kernel_kind());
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
  const int dim = domain->dimension;
  const int thin = SPAM::short_periodic_axis(lmp, 2.0 * h);
  if (thin >= 0)
    error->all(FLERR, "Compute spam/radial needs periodic box lengths >= 2h = {}, got {} along {}",
               2.0 * h, domain->prd[thin], "xyz"[thin]);
  for (int k = 0; k < dim; k++) {
    if (!domain->periodicity[k]) continue;
    if (dim == 3 && rmax > 0.5 * domain->prd[k])
      error->all(FLERR,
                 "Compute spam/radial rmax = {} exceeds half the periodic box length {} along {}: "
                 "in 3d the shells must lie inside the minimum-image cell",
                 rmax, domain->prd[k], "xyz"[k]);
  }

  double center[3], wrapped[3];
  SPAM::group_center(lmp, igroup, group->mass(igroup), center, wrapped);
  bin_atoms(wrapped, temperature);

  // sums[0..2] at the centre, sums[3(k+1)..] over the points of ring (shell) k; a point
  // outside the minimum-image cell about the centre is nearer to another image of the
  // centre, so it is no sample of distance r: it is skipped
  sums.assign(3 * (nbins + 1), 0.0);
  std::vector<int> npoints(nbins), nvalid(nbins, 0);
  const double origin[3] = {0.0, 0.0, 0.0};
  sample(origin, &sums[0]);
  for (int k = 0; k < nbins; k++) {
    const double r = (k + 0.5) * dr;
    npoints[k] = nangle ? nangle : automatic_points(r);
    for (int m = 0; m < npoints[k]; m++) {
      double point[3];
      sample_point(r, m, npoints[k], point);
      bool inside = true;
      for (int c = 0; c < dim; c++)
        if (domain->periodicity[c] && fabs(point[c]) > 0.5 * domain->prd[c]) inside = false;
      if (!inside) continue;
      nvalid[k]++;
      sample(point, &sums[3 * (k + 1)]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);

  for (int k = 0; k < nbins; k++)
    for (int c = 0; c < 3; c++)
      profile[k][1 + c] = nvalid[k] ? sums[3 * (k + 1) + c] / nvalid[k] : NaN;

  // far field: area- (volume-) weighted mean over the rings (shells) that reach beyond rfar;
  // a point stands for the area 2 pi r dr / npoints of its annulus (4 pi r^2 dr / npoints)
  double wsum = 0.0, rhosum = 0.0, psum = 0.0;
  for (int k = 0; k < nbins; k++) {
    if ((k + 1) * dr <= rfar || nvalid[k] == 0) continue;
    const double r = profile[k][0];
    const double wk = (dim == 3 ? r * r : r) * nvalid[k] / npoints[k];
    wsum += wk;
    rhosum += wk * profile[k][1];
    psum += wk * profile[k][3];
  }
  const double rho_l = sums[0], p_l = sums[2];
  const double rho_g = wsum > 0.0 ? rhosum / wsum : NaN;
  const double p_g = wsum > 0.0 ? psum / wsum : NaN;

  // equimolar radius, first equality of Eq. (17) in d dimensions,
  // R^d = d / (rho_l - rho_g) int (rho - rho_g) r^(d-1) dr: trapezoid rule on the nodes r = 0
  // and the bin centres with valid points; the integrand vanishes at r = 0
  double integral = 0.0, rprev = 0.0, fprev = 0.0;
  for (int k = 0; k < nbins; k++) {
    if (nvalid[k] == 0) continue;
    const double r = profile[k][0];
    const double f = (profile[k][1] - rho_g) * (dim == 3 ? r * r : r);
    integral += 0.5 * (f + fprev) * (r - rprev);
    rprev = r;
    fprev = f;
  }
  const double rpow = dim * integral / (rho_l - rho_g);
  double radius = NaN;
  if (rpow > 0.0 && std::isfinite(rpow)) radius = (dim == 3) ? cbrt(rpow) : sqrt(rpow);

  values[0] = rho_l;
  values[1] = rho_g;
  values[2] = radius;
  values[3] = p_l;
  values[4] = p_g;
  values[5] = (p_l - p_g) * radius / (dim - 1);    // Laplace, Eq. (16): dp = (d - 1) gamma / R
  computed_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   default number of points on ring (shell) r: arc spacing <= h/4 in 2d;
   in 3d an area of at most (h/2)^2 per point (the field is smooth on the
   scale h, and the shells have many more points)
------------------------------------------------------------------------- */

int ComputeSPAMRadial::automatic_points(double r) const
{
  if (domain->dimension == 3)
    return std::max(MINSPHERE, (int) std::ceil(4.0 * MY_2PI * 2.0 * r * r / (h * h)));
  return std::max(MINANGLE, (int) std::ceil(4.0 * MY_2PI * r / h));
}

/* ----------------------------------------------------------------------
   point m of npts on the ring (shell) of radius r about the centre: equal
   angles in 2d; in 3d the Fibonacci lattice on the sphere, equal areas
   (z equally spaced) with the azimuth advancing by the golden angle
------------------------------------------------------------------------- */

void ComputeSPAMRadial::sample_point(double r, int m, int npts, double *point) const
{
  if (domain->dimension == 3) {
    const double z = 1.0 - (2.0 * m + 1.0) / npts;
    const double rxy = sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = GOLDEN_ANGLE * m;
    point[0] = r * rxy * cos(phi);
    point[1] = r * rxy * sin(phi);
    point[2] = r * z;
  } else {
    const double theta = MY_2PI * m / npts;
    point[0] = r * cos(theta);
    point[1] = r * sin(theta);
    point[2] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   owned group atoms by cells of size >= h in the frame of the centre, so
   that a sample point needs at most 3 cells per axis.  Periodic axes span
   the minimum-image cell [-L/2, L/2], the others the atoms' extent.
------------------------------------------------------------------------- */

void ComputeSPAMRadial::bin_atoms(const double *center, const double *temperature)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  std::vector<double> coord[3], wm, wt, wp;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double d[3];
    SPAM::min_image_displacement(lmp, atom->x[i], center, d);
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    for (int k = 0; k < 3; k++) coord[k].push_back(d[k]);
    wm.push_back(m);
    wt.push_back(m * temperature[i] / atom->rho[i]);
    wp.push_back(m * pair->pressure(i) / atom->rho[i]);
  }
  const int n = (int) wm.size();

  for (int k = 0; k < 3; k++) {
    Axis &a = axis[k];
    a.periodic = (k < dim) && domain->periodicity[k];
    if (k >= dim) {    // 2d: one cell along z
      a.lo = -0.5 * h;
      a.len = h;
    } else if (a.periodic) {
      a.lo = -0.5 * domain->prd[k];
      a.len = domain->prd[k];
    } else if (n > 0) {
      const auto mm = std::minmax_element(coord[k].begin(), coord[k].end());
      a.lo = *mm.first;
      a.len = *mm.second - *mm.first;
    } else {
      a.lo = a.len = 0.0;
    }
    a.nc = (k < dim) ? std::max(1, std::min(dim == 3 ? MAXCELLS3D : MAXCELLS, (int) (a.len / h)))
                     : 1;
    a.cs = a.len > 0.0 ? a.len / a.nc : h;
  }

  auto cell_of = [this](int k, double v) {
    const Axis &a = axis[k];
    return std::min(a.nc - 1, std::max(0, (int) ((v - a.lo) / a.cs)));
  };
  const int ncell = axis[0].nc * axis[1].nc * axis[2].nc;
  std::vector<int> cell(n);
  cellstart.assign(ncell + 1, 0);
  for (int j = 0; j < n; j++) {
    const int cz = (dim == 3) ? cell_of(2, coord[2][j]) : 0;
    cell[j] = (cz * axis[1].nc + cell_of(1, coord[1][j])) * axis[0].nc + cell_of(0, coord[0][j]);
    cellstart[cell[j] + 1]++;
  }
  for (int c = 0; c < ncell; c++) cellstart[c + 1] += cellstart[c];
  std::vector<int> fill(cellstart.begin(), cellstart.end() - 1);
  for (auto &a : apos) a.resize(n);
  am.resize(n);
  amt.resize(n);
  amp.resize(n);
  for (int j = 0; j < n; j++) {
    const int s = fill[cell[j]]++;
    for (int k = 0; k < 3; k++) apos[k][s] = coord[k][j];
    am[s] = wm[j];
    amt[s] = wt[j];
    amp[s] = wp[j];
  }
}

/* ----------------------------------------------------------------------
   Eq. (1) at the point s relative to the centre, over the owned atoms:
   acc += sum_j w_h(r_j) (m_j, m_j T_j / rho_j, m_j p_j / rho_j)
------------------------------------------------------------------------- */

void ComputeSPAMRadial::sample(const double *s, double *acc) const
{
  const int dim = domain->dimension;
  int first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
  for (int k = 0; k < dim; k++) {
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
  double len[3], half[3];
  for (int k = 0; k < 3; k++) {
    len[k] = axis[k].periodic ? axis[k].len : 0.0;
    half[k] = 0.5 * len[k];
  }
  const double hsq = h * h;
  double rho = 0.0, temp = 0.0, press = 0.0;
  for (int iz = first[2]; iz <= last[2]; iz++) {
    const int cz = (iz + axis[2].nc) % axis[2].nc;
    for (int iy = first[1]; iy <= last[1]; iy++) {
      const int cy = cz * axis[1].nc + (iy + axis[1].nc) % axis[1].nc;
      for (int ix = first[0]; ix <= last[0]; ix++) {
        const int c = cy * axis[0].nc + (ix + axis[0].nc) % axis[0].nc;
        for (int j = cellstart[c]; j < cellstart[c + 1]; j++) {
          double rsq = 0.0;
          for (int k = 0; k < dim; k++) {
            double del = s[k] - apos[k][j];
            if (len[k] > 0.0) {
              if (del > half[k]) del -= len[k];
              else if (del < -half[k]) del += len[k];
            }
            rsq += del * del;
          }
          if (rsq >= hsq) continue;
          const double w = kernel.w(sqrt(rsq));
          rho += w * am[j];
          temp += w * amt[j];
          press += w * amp[j];
        }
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
      (double) (6 * am.capacity() + sums.capacity()) * sizeof(double) +
      (double) cellstart.capacity() * sizeof(int);
}
