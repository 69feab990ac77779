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
   spam_temp group-ID T: set the SPAM temperature of a group's fluid atoms
------------------------------------------------------------------------- */

#include "spam_temp.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neighbor.h"
#include "pair_spam_vdw.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the internal energy m u(T, rho_i, ecoh_i) needs the densities, hence the
   neighbor list and ghosts: set up as a run would (as delete_atoms overlap)
------------------------------------------------------------------------- */

void SPAMTemp::command(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "Illegal spam_temp command: use spam_temp group-ID T");
  if (domain->box_exist == 0) error->all(FLERR, "Spam_temp command before simulation box is defined");
  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "Spam_temp: could not find group ID {}", arg[0]);
  const double temp = utils::numeric(FLERR, arg[1], false, lmp);
  if (temp < 0.0) error->all(FLERR, "Spam_temp: T must be >= 0, got {}", temp);
  auto pair = dynamic_cast<PairSPAMVdw *>(force->pair_match("^spam/vdw", 0));
  if (!pair) error->all(FLERR, "Spam_temp requires pair_style spam/vdw");

  lmp->init();
  if (domain->triclinic) domain->x2lamda(atom->nlocal);
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  if (domain->triclinic) domain->lamda2x(atom->nlocal + atom->nghost);
  neighbor->build(1);

  pair->compute_densities();
  const bigint nlocal_set = pair->set_temperature(group->bitmask[igroup], temp);
  bigint nset = 0;
  MPI_Allreduce(&nlocal_set, &nset, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "Spam_temp: T = {} for {} fluid atoms of group {}\n", temp, nset, arg[0]);
}
