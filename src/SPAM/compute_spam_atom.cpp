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

#include <cstring>

using namespace LAMMPS_NS;

namespace {
// the fields, in their default order: rho T p u, then grad v (d^2 columns, by rows) and grad T
// (d columns)
enum { FIELD_RHO, FIELD_TEMP, FIELD_PRESS, FIELD_U, FIELD_GRADV, FIELD_GRADT, NFIELDS };
const char *const FIELD_NAMES[NFIELDS] = {"rho", "temp", "press", "u", "gradv", "gradT"};

int field_columns(int field, int dimension)
{
  if (field == FIELD_GRADV) return dimension * dimension;
  if (field == FIELD_GRADT) return dimension;
  return 1;
}
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPAMAtom::ComputeSPAMAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0), values(nullptr)
{
  // optional field names select and order the columns; default: all, in FIELD_NAMES order
  for (int iarg = 3; iarg < narg; iarg++) {
    int field = 0;
    while (field < NFIELDS && strcmp(arg[iarg], FIELD_NAMES[field]) != 0) field++;
    if (field == NFIELDS)
      error->all(FLERR, iarg,
                 "Unknown compute spam/atom field: {} (use rho, temp, press, u, gradv or gradT)",
                 arg[iarg]);
    fields.push_back(field);
  }
  if (fields.empty())
    for (int field = 0; field < NFIELDS; field++) fields.push_back(field);
  peratom_flag = 1;
  ncolumns = 0;
  for (int field : fields) ncolumns += field_columns(field, domain->dimension);
  size_peratom_cols = (ncolumns == 1) ? 0 : ncolumns;    // one column: a per-atom vector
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
    memory->create(values, nmax, ncolumns, "spam/atom:values");
    array_atom = values;
    vector_atom = values[0];    // rows of one column are contiguous
  }

  const double *temperature = pair->temperature_array();
  if (!temperature)
    error->all(FLERR, "Compute spam/atom needs a force evaluation of pair spam/vdw first (run 0)");
  const double *const *gradients = pair->gradients();
  const int *mask = atom->mask;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double *row = values[i];
    for (int c = 0; c < ncolumns; c++) row[c] = 0.0;
    if (!(mask[i] & groupbit) || !pair->fluid_type(type[i])) continue;
    double *out = row;
    for (int field : fields) {
      if (field == FIELD_RHO) *out++ = atom->rho[i];
      else if (field == FIELD_TEMP) *out++ = temperature[i];
      else if (field == FIELD_PRESS) *out++ = pair->pressure(i);
      else if (field == FIELD_U) *out++ = atom->esph[i] / atom->mass[type[i]];
      else {
        const int dim = pair->dimension();
        const double *g = gradients[i] + (field == FIELD_GRADV ? pair->grad_v(0, 0) : pair->grad_T(0));
        for (int c = 0; c < field_columns(field, dim); c++) *out++ = g[c];
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPAMAtom::memory_usage()
{
  return (double) nmax * ncolumns * sizeof(double);
}
