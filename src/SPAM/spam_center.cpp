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
------------------------------------------------------------------------- */

#include "spam_center.h"

#include "atom.h"
#include "domain.h"
#include "group.h"
#include "lammps.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace {
constexpr int MAXITER = 100;    // each step lowers a piecewise quadratic: it ends in a few

// c remapped into the periodic box, so that x - c needs at most one image shift
void wrap(const Domain *domain, const double *c, double *cw)
{
  for (int k = 0; k < 3; k++) {
    cw[k] = c[k];
    if (k < domain->dimension && domain->periodicity[k]) {
      const double len = domain->prd[k];
      cw[k] -= len * std::floor((c[k] - domain->boxlo[k]) / len);
    }
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

void SPAM::min_image_displacement(LAMMPS *lmp, const double *x, const double *wrapped, double *d)
{
  d[0] = x[0] - wrapped[0];
  d[1] = x[1] - wrapped[1];
  d[2] = (lmp->domain->dimension == 3) ? x[2] - wrapped[2] : 0.0;
  lmp->domain->minimum_image(d[0], d[1], d[2]);
}

/* ---------------------------------------------------------------------- */

int SPAM::short_periodic_axis(LAMMPS *lmp, double length)
{
  const Domain *domain = lmp->domain;
  for (int k = 0; k < domain->dimension; k++)
    if (domain->periodicity[k] && domain->prd[k] < length) return k;
  return -1;
}

/* ---------------------------------------------------------------------- */

void SPAM::group_center(LAMMPS *lmp, int igroup, double masstotal, double *c, double *wrapped)
{
  Domain *domain = lmp->domain;
  Atom *atom = lmp->atom;
  const int dim = domain->dimension;
  lmp->group->xcm(igroup, masstotal, c);
  double cw[3];
  wrap(domain, c, cw);

  bool periodic = false;
  for (int k = 0; k < dim; k++) periodic = periodic || domain->periodicity[k];
  if (periodic && masstotal > 0.0) {
    const int groupbit = lmp->group->bitmask[igroup];
    const double tol = 1.0e-13 * std::max(std::max(domain->xprd, domain->yprd),
                                          dim == 3 ? domain->zprd : 0.0);
    for (int iter = 0; iter < MAXITER; iter++) {
      double local[3] = {0.0, 0.0, 0.0}, shift[3];
      for (int i = 0; i < atom->nlocal; i++) {
        if (!(atom->mask[i] & groupbit)) continue;
        const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
        double d[3];
        min_image_displacement(lmp, atom->x[i], cw, d);
        for (int k = 0; k < dim; k++) local[k] += m * d[k];
      }
      MPI_Allreduce(local, shift, dim, MPI_DOUBLE, MPI_SUM, lmp->world);
      bool converged = true;
      for (int k = 0; k < dim; k++) {
        shift[k] /= masstotal;
        c[k] += shift[k];
        converged = converged && std::fabs(shift[k]) <= tol;
      }
      wrap(domain, c, cw);
      if (converged) break;
    }
  }
  if (wrapped)
    for (int k = 0; k < 3; k++) wrapped[k] = cw[k];
}
