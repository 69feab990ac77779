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
   Lucy's 2d smoothing function, the one kernel of the SPAM package
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_KERNEL_H
#define LMP_SPAM_KERNEL_H

#include "math_const.h"

namespace LAMMPS_NS {
namespace SPAM {

  /* Lucy's quartic spline in 2d, Nugent & Posch Eq. (11), with q = r/h < 1:
       w(r)       = 5/(pi h^2) (1 + 3q) (1 - q)^3 = 5/(pi h^2) (1 - 6q^2 + 8q^3 - 3q^4)
       (dw/dr)/r  = -60/(pi h^4) (1 - q)^2         -> grad_i w_ij = (dw/dr)/r * (r_i - r_j)
       omega(r)   = int_r^h r' w(r') dr'           -> potential of the central force r w(r)
     All vanish for r >= h; callers check r < h. w integrates to one over the plane. */

  class LucyKernel {
   public:
    explicit LucyKernel(double range = 1.0) { set_range(range); }

    void set_range(double range)
    {
      h = range;
      hinv = 1.0 / range;
      norm = 5.0 / (MathConst::MY_PI * h * h);
      dnorm = -12.0 * norm * hinv * hinv;
    }

    double range() const { return h; }

    // w(r) for r < h
    double w(double r) const
    {
      const double q = r * hinv;
      return norm * (1.0 + q * q * (-6.0 + q * (8.0 - 3.0 * q)));
    }

    // (dw/dr)/r for r < h
    double dw_over_r(double r) const
    {
      const double omq = 1.0 - r * hinv;
      return dnorm * omq * omq;
    }

    // omega(r) = int_r^h r' w(r') dr' = (5/pi) (1/10 - G(q)),  G(q) = q^2/2 - 3q^4/2 + 8q^5/5 - q^6/2
    double omega(double r) const
    {
      const double q = r * hinv;
      const double q2 = q * q;
      const double g = q2 * (0.5 + q2 * (-1.5 + q * (1.6 - 0.5 * q)));
      return (5.0 / MathConst::MY_PI) * (0.1 - g);
    }

   private:
    double h, hinv, norm, dnorm;
  };

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
