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
ComputeStyle(spam/shape,ComputeSPAMShape);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPAM_SHAPE_H
#define LMP_COMPUTE_SPAM_SHAPE_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSPAMShape : public Compute {
 public:
  ComputeSPAMShape(class LAMMPS *, int, char **);
  void init() override;
  void compute_vector() override;

 private:
  int rhomin_flag;
  double rhomin;    // atoms below this density do not count for the extents
  // xc yc extent_x extent_y aspect Lz I Lz/I count, and in 3d also zc extent_z Lx Ly
  static constexpr int NVALUES2D = 9, NVALUES3D = 13;
  double values[NVALUES3D];
};

}    // namespace LAMMPS_NS

#endif
#endif
