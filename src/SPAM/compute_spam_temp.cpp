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
   The SPAM temperature as a temperature compute
------------------------------------------------------------------------- */

#include "compute_spam_temp.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_spam_vdw.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the scalar is the mass-weighted mean T_i of the group's fluid atoms; the
   vector is the flow's kinetic energy tensor, and dof is set so that
   dof k_B T / 2 is the flow's kinetic energy: thermo ke and the pressure,
   which LAMMPS derives from a temperature compute's dof and vector, keep
   their meaning (the thermal pressure is in the pair virial)
------------------------------------------------------------------------- */

ComputeSPAMTemp::ComputeSPAMTemp(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute spam/temp command: no arguments after the group");
  scalar_flag = vector_flag = 1;
  size_vector = 6;
  extscalar = 0;
  extvector = 1;
  tempflag = 1;
  tempbias = 0;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeSPAMTemp::~ComputeSPAMTemp()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMTemp::init()
{
  pair = dynamic_cast<PairSPAMVdw *>(force->pair_match("^spam/vdw", 0));
  if (!pair) error->all(FLERR, "Compute spam/temp requires pair_style spam/vdw");
}

/* ---------------------------------------------------------------------- */

double ComputeSPAMTemp::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (!pair || !pair->temperature_array())
    error->all(FLERR, "Compute spam/temp needs a force evaluation of pair spam/vdw first (run 0)");
  compute_vector();
  const double twice_ke = vector[0] + vector[1] + vector[2];
  scalar = pair->mean_temperature(groupbit);
  dof = scalar > 0.0 ? twice_ke / (force->boltz * scalar) : 0.0;
  return scalar;
}

/* ----------------------------------------------------------------------
   sum of m v_a v_b over the group: xx, yy, zz, xy, xz, yz, as compute temp
------------------------------------------------------------------------- */

void ComputeSPAMTemp::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double t[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = atom->mass[type[i]];
    t[0] += m * v[i][0] * v[i][0];
    t[1] += m * v[i][1] * v[i][1];
    t[2] += m * v[i][2] * v[i][2];
    t[3] += m * v[i][0] * v[i][1];
    t[4] += m * v[i][0] * v[i][2];
    t[5] += m * v[i][1] * v[i][2];
  }
  MPI_Allreduce(t, vector, 6, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 6; k++) vector[k] *= force->mvv2e;
}
