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
   Per-atom fields of pair spam/vdw from its last force evaluation
------------------------------------------------------------------------- */

#include "compute_spam_atom.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_spam_vdw.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
// rho T p u, then grad v (d^2 columns) and grad T (d columns)
constexpr int NSCALAR = 4;
int ncols(int dimension)
{
  return NSCALAR + dimension * (dimension + 1);
}
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPAMAtom::ComputeSPAMAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0), values(nullptr)
{
  if (narg > 3) error->all(FLERR, 3, "Unknown compute spam/atom keyword: {}", arg[3]);
  peratom_flag = 1;
  size_peratom_cols = ncols(domain->dimension);
}

/* ---------------------------------------------------------------------- */

ComputeSPAMAtom::~ComputeSPAMAtom()
{
  memory->destroy(values);
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMAtom::init()
{
  pair = dynamic_cast<PairSPAMVdw *>(force->pair_match("^spam/vdw", 0));
  if (!pair) error->all(FLERR, "Compute spam/atom requires pair_style spam/vdw");
}

/* ---------------------------------------------------------------------- */

void ComputeSPAMAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  init();    // the library interface may invoke the compute before init() or after a new pair_style
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(values);
    memory->create(values, nmax, size_peratom_cols, "spam/atom:values");
    array_atom = values;
  }

  const double *temperature = pair->temperature_array();
  if (!temperature)
    error->all(FLERR, "Compute spam/atom needs a force evaluation of pair spam/vdw first (run 0)");
  const double *const *gradients = pair->gradients();
  const int *mask = atom->mask;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double *row = values[i];
    for (int c = 0; c < size_peratom_cols; c++) row[c] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    row[0] = atom->rho[i];
    row[1] = temperature[i];
    row[2] = pair->pressure(i);
    row[3] = atom->esph[i] / atom->mass[type[i]];
    for (int c = 0; c < pair->ngradient(); c++) row[NSCALAR + c] = gradients[i][c];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPAMAtom::memory_usage()
{
  return (double) nmax * size_peratom_cols * sizeof(double);
}
