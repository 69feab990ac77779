/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(spam/atom,ComputeSPAMAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPAM_ATOM_H
#define LMP_COMPUTE_SPAM_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPAMAtom : public Compute {
 public:
  ComputeSPAMAtom(class LAMMPS *, int, char **);
  ~ComputeSPAMAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  class PairSPAMVdw *pair;
  int nmax;
  int ncolumns;               // of all fields
  double **values;
  std::vector<int> fields;    // the fields of the columns, in output order
};

}    // namespace LAMMPS_NS

#endif
#endif
