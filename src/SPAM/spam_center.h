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

/* ----------------------------------------------------------------------
   Contributing authors: the SPAM package developers
   Centre of a drop in a periodic box, shared by compute spam/radial and spam/shape
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_CENTER_H
#define LMP_SPAM_CENTER_H

namespace LAMMPS_NS {
class LAMMPS;
namespace SPAM {

  /* Centre of mass c of group igroup (total mass masstotal > 0), defined so that the
     minimum-image displacements d_i = x_i - c of the group atoms have zero mass-weighted
     mean.  It starts from Group::xcm() (unwrapped coordinates) and iterates
     c += sum_i m_i d_i / M, which descends the mean squared minimum-image distance and stops
     after a few steps.  For a compact drop this is the unwrapped centre of mass; unlike it,
     it is not dragged off by vapour atoms whose image flags have run away.  c stays close to
     the unwrapped centre (not remapped into the box), so it is continuous in time.
     wrapped (optional) receives c remapped into the periodic box. */
  void group_center(LAMMPS *lmp, int igroup, double masstotal, double *c, double *wrapped = nullptr);

  /* x - c with c inside the box (wrapped), reduced to the minimum image: |d| <= L/2 in
     periodic dimensions */
  void min_image_displacement(LAMMPS *lmp, const double *x, const double *wrapped, double *d);

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
