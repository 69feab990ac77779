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
   Centre of a drop in a periodic box, shared by compute spam/radial and spam/shape,
   and the periodic box lengths they and pair_style spam/vdw need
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

  /* the first axis (0, 1, 2; within the dimension) along which the box is periodic and
     shorter than length, or -1.  pair_style spam/vdw needs h: in a shorter period a particle
     lies inside its own kernel through its images.  compute spam/radial needs 2h: in a period
     shorter than the kernel's diameter the minimum image of a displacement no longer finds
     every particle within h of a point. */
  int short_periodic_axis(LAMMPS *lmp, double length);

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
