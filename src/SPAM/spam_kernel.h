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
   Lucy's smoothing function in 2d and 3d, the one kernel of the SPAM package
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_KERNEL_H
#define LMP_SPAM_KERNEL_H

#include "math_const.h"

namespace LAMMPS_NS {
namespace SPAM {

  /* Lucy's quartic spline, Nugent & Posch Eq. (11), in d = 2 or 3 dimensions, with q = r/h < 1:
       w(r)       = C_d/h^d (1 + 3q) (1 - q)^3 = C_d/h^d (1 - 6q^2 + 8q^3 - 3q^4),
                    C_2 = 5/pi, C_3 = 105/(16 pi), so that w integrates to one over R^d
       (dw/dr)/r  = -12 C_d/h^(d+2) (1 - q)^2     -> grad_i w_ij = (dw/dr)/r * (r_i - r_j)
       omega(r)   = int_r^h r' w(r') dr' = C_d/h^(d-2) (1/10 - G(q)),
                    G(q) = q^2/2 - 3q^4/2 + 8q^5/5 - q^6/2  -> potential of the central force r w(r)
     All vanish for r >= h; callers check r < h. */

  class LucyKernel {
   public:
    explicit LucyKernel(double range = 1.0, int dimension = 2) { set_range(range, dimension); }

    void set_range(double range, int dimension = 2)
    {
      h = range;
      hinv = 1.0 / range;
      dim = dimension;
      if (dim == 3) {
        omega_norm = 105.0 / (16.0 * MathConst::MY_PI * h);
        norm = omega_norm / (h * h);
      } else {
        omega_norm = 5.0 / MathConst::MY_PI;
        norm = 5.0 / (MathConst::MY_PI * h * h);
      }
      dnorm = -12.0 * norm * hinv * hinv;
    }

    double range() const { return h; }
    int dimension() const { return dim; }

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

    // omega(r) = int_r^h r' w(r') dr' for r < h
    double omega(double r) const
    {
      const double q = r * hinv;
      const double q2 = q * q;
      const double g = q2 * (0.5 + q2 * (-1.5 + q * (1.6 - 0.5 * q)));
      return omega_norm * (0.1 - g);
    }

  private:
    double h, hinv, norm, dnorm, omega_norm;
    int dim;
  };

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
