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
   Shape and rotation of a drop: centre, extents along x and y (Fig. 7 of
   Nugent and Posch), aspect ratio (Fig. 8), angular momentum about the
   centre and its decay (appendix)
------------------------------------------------------------------------- */

#include "compute_spam_shape.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "spam_center.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// an extent below this fraction of the longest is round-off (the counted atoms lie in a plane
// or on a line): the aspect ratio is then undefined, reported as 0
constexpr double FLAT = 1.0e-10;
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPAMShape::ComputeSPAMShape(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), rhomin_flag(0), rhomin(0.0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rhomin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute spam/shape rhomin", error);
      rhomin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (rhomin < 0.0)
        error->all(FLERR, iarg + 1, "Compute spam/shape rhomin must be >= 0, got {}", rhomin);
      rhomin_flag = 1;
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Unknown compute spam/shape keyword: {}", arg[iarg]);
    }
  }

  vector_flag = 1;
  size_vector = (domain->dimension == 3) ? NVALUES3D : NVALUES2D;
  extvector = 0;
  for (double &v : values) v = 0.0;
  vector = values;
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMShape::init()
{
  if (rhomin_flag && !atom->rho_flag)
    error->all(FLERR, "Compute spam/shape rhomin requires the atom attribute rho (atom_style sph)");
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMShape::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (group->count(igroup) == 0)
    error->all(FLERR, "Compute spam/shape group {} has no atoms", group->names[igroup]);
  const double masstotal = group->mass(igroup);
  double center[3], wrapped[3], vcm[3];
  SPAM::group_center(lmp, igroup, masstotal, center, wrapped);
  group->vcm(igroup, masstotal, vcm);

  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  // sums: L (x, y, z), I about the z axis, number counted for the extents;
  // bounds: -min d, max d along x, y, z
  double sums[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  double bounds[6] = {-DBL_MAX, -DBL_MAX, -DBL_MAX, -DBL_MAX, -DBL_MAX, -DBL_MAX};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    double d[3];
    SPAM::min_image_displacement(lmp, x[i], wrapped, d);
    // velocities in the centre-of-mass frame: L is the spin, whatever the drop's drift
    const double vx = v[i][0] - vcm[0], vy = v[i][1] - vcm[1], vz = v[i][2] - vcm[2];
    sums[0] += m * (d[1] * vz - d[2] * vy);
    sums[1] += m * (d[2] * vx - d[0] * vz);
    sums[2] += m * (d[0] * vy - d[1] * vx);
    sums[3] += m * (d[0] * d[0] + d[1] * d[1]);
    if (rhomin_flag && !(atom->rho[i] >= rhomin)) continue;
    sums[4] += 1.0;
    for (int k = 0; k < 3; k++) {
      bounds[k] = std::max(bounds[k], -d[k]);
      bounds[3 + k] = std::max(bounds[3 + k], d[k]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 5, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, bounds, 6, MPI_DOUBLE, MPI_MAX, world);

  // no value is NaN: what is undefined is 0 (the extents without a counted atom, the aspect
  // ratio of a flat set of atoms, L_z / I with I = 0)
  const int dim = domain->dimension;
  const double count = sums[4];
  double extent[3] = {0.0, 0.0, 0.0}, shorter = DBL_MAX, longer = 0.0;
  for (int k = 0; k < dim; k++) {
    if (count > 0.0) extent[k] = bounds[3 + k] + bounds[k];
    shorter = std::min(shorter, extent[k]);
    longer = std::max(longer, extent[k]);
  }
  values[0] = center[0];
  values[1] = center[1];
  values[2] = extent[0];
  values[3] = extent[1];
  values[4] = (shorter > FLAT * longer) ? longer / shorter : 0.0;
  values[5] = sums[2];
  values[6] = sums[3];
  values[7] = sums[3] > 0.0 ? sums[2] / sums[3] : 0.0;
  values[8] = count;
  if (dim == 3) {
    values[9] = center[2];
    values[10] = extent[2];
    values[11] = sums[0];
    values[12] = sums[1];
  }
}
