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
   The smoothing functions of the SPAM package in 2d and 3d: Lucy's and
   Wendland's C2 and C4, the one place where a kernel is evaluated
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_KERNEL_H
#define LMP_SPAM_KERNEL_H

#include "math_const.h"

#include <cmath>
#include <cstring>
#include <string>

namespace LAMMPS_NS {
namespace SPAM {

  /* With q = r/h < 1 and W(q) the shape, each kernel is w(r) = C_d/h^d W(q), normalised so that
     it integrates to one over R^d (d = 2 or 3):
       lucy         W = (1 + 3q)(1 - q)^3 = 1 - 6q^2 + 8q^3 - 3q^4   C_2 = 5/pi, C_3 = 105/(16 pi)
                    (Nugent & Posch Eq. (11); the 1d Wendland C2 function)
       wendland/c2  W = (1 - q)^4 (1 + 4q)                            C_2 = 7/pi, C_3 = 21/(2 pi)
       wendland/c4  W = (1 - q)^6 (1 + 6q + 35q^2/3)                  C_2 = 9/pi, C_3 = 495/(32 pi)
     (the Wendland functions of 3d, positive definite in 2d and 3d: their Fourier transform is
     positive, so they do not pair particles; Dehnen & Aly, MNRAS 425, 1068 (2012)).
     What the package uses of a kernel, each vanishing for r >= h (callers check r < h):
       w(r)
       (dw/dr)/r   -> grad_i w_ij = (dw/dr)/r (r_i - r_j)
                    lucy -12 C/h^(d+2) (1-q)^2, c2 -20 C/h^(d+2) (1-q)^3,
                    c4 -(56/3) C/h^(d+2) (1 + 5q)(1-q)^5
       omega(r)    = int_r^h r' w(r') dr', the potential of the central force r w(r):
                    C/h^(d-2) times, with s = 1 - q,
                    lucy 1/10 - (q^2/2 - 3q^4/2 + 8q^5/5 - q^6/2),
                    c2 s^5 (1 - 3s/2 + 4s^2/7), c4 s^7 (8 - 18s + 41s^2/3 - 7s^3/2)/3
     The rms width sigma = (int r^2 w d^d r)^(1/2) sets how stiff a kernel is at a given h (the
     stable RK4 time step of sound scales with sigma, that of diffusion with sigma^2):
     sigma^2/h^2 = lucy 5/28 (2d), 1/4 (3d); c2 5/36, 1/5; c4 7/66, 2/13.
     The hot loops call w<KIND>() and the like, compiled once per kernel with its branches
     resolved; other code calls the run-time forms w(), dw_over_r(), omega(). */

  enum KernelKind { KERNEL_LUCY, KERNEL_WENDLAND_C2, KERNEL_WENDLAND_C4, NKERNEL };

  // the names the pair_style keyword kernel takes, in the order of KernelKind
  inline const char *kernel_name(int kind)
  {
    static const char *const names[NKERNEL] = {"lucy", "wendland/c2", "wendland/c4"};
    return (kind >= 0 && kind < NKERNEL) ? names[kind] : "unknown";
  }

  // the kind of a kernel name, -1 if there is none of that name
  inline int kernel_kind(const char *name)
  {
    for (int k = 0; k < NKERNEL; k++)
      if (strcmp(name, kernel_name(k)) == 0) return k;
    return -1;
  }

  // the valid names, for error messages: "lucy, wendland/c2, wendland/c4"
  inline std::string kernel_names()
  {
    std::string all;
    for (int k = 0; k < NKERNEL; k++) all += std::string(k ? ", " : "") + kernel_name(k);
    return all;
  }

  class Kernel {
   public:
    explicit Kernel(double range = 1.0, int dimension = 2, int kind = KERNEL_LUCY)
    {
      set(range, dimension, kind);
    }

    void set(double range, int dimension, int kind)
    {
      // by kind (and d = 2, 3): C_d = NUM/(DEN pi), the factor of w'/r, sigma^2/h^2
      static constexpr double NUM[NKERNEL][2] = {{5.0, 105.0}, {7.0, 21.0}, {9.0, 495.0}};
      static constexpr double DEN[NKERNEL][2] = {{1.0, 16.0}, {1.0, 2.0}, {1.0, 32.0}};
      static constexpr double DFACTOR[NKERNEL] = {12.0, 20.0, 56.0 / 3.0};
      static constexpr double WIDTH2[NKERNEL][2] = {
          {5.0 / 28.0, 1.0 / 4.0}, {5.0 / 36.0, 1.0 / 5.0}, {7.0 / 66.0, 2.0 / 13.0}};
      h = range;
      hinv = 1.0 / range;
      dim = dimension;
      which = (kind >= 0 && kind < NKERNEL) ? kind : KERNEL_LUCY;
      const double num = NUM[which][dim == 3], den = DEN[which][dim == 3];
      if (dim == 3) {
        omega_norm = num / (den * MathConst::MY_PI * h);
        norm = omega_norm / (h * h);
      } else {
        omega_norm = num / (den * MathConst::MY_PI);
        norm = num / (den * MathConst::MY_PI * h * h);
      }
      dnorm = -DFACTOR[which] * norm * hinv * hinv;
      width = h * std::sqrt(WIDTH2[which][dim == 3]);
      width_lucy = h * std::sqrt(WIDTH2[KERNEL_LUCY][dim == 3]);
    }

    double range() const { return h; }
    int dimension() const { return dim; }
    int kind() const { return which; }
    const char *name() const { return kernel_name(which); }
    // the rms width sigma, and its ratio to Lucy's at the same h and d
    double rms_width() const { return width; }
    double width_over_lucy() const { return width / width_lucy; }

    // w(r) for r < h
    template <int KIND> double w(double r) const
    {
      const double q = r * hinv;
      if (KIND == KERNEL_LUCY) return norm * (1.0 + q * q * (-6.0 + q * (8.0 - 3.0 * q)));
      const double s = 1.0 - q;
      const double s2 = s * s;
      if (KIND == KERNEL_WENDLAND_C2) return norm * s2 * s2 * (1.0 + 4.0 * q);
      return norm * s2 * s2 * s2 * (1.0 + q * (6.0 + q * (35.0 / 3.0)));
    }

    // (dw/dr)/r for r < h
    template <int KIND> double dw_over_r(double r) const
    {
      const double s = 1.0 - r * hinv;
      const double s2 = s * s;
      if (KIND == KERNEL_LUCY) return dnorm * s2;
      if (KIND == KERNEL_WENDLAND_C2) return dnorm * s2 * s;
      return dnorm * s2 * s2 * s * (1.0 + 5.0 * r * hinv);
    }

    // omega(r) = int_r^h r' w(r') dr' for r < h
    template <int KIND> double omega(double r) const
    {
      const double q = r * hinv;
      if (KIND == KERNEL_LUCY) {
        const double q2 = q * q;
        const double g = q2 * (0.5 + q2 * (-1.5 + q * (1.6 - 0.5 * q)));
        return omega_norm * (0.1 - g);
      }
      const double s = 1.0 - q;
      const double s2 = s * s;
      if (KIND == KERNEL_WENDLAND_C2)
        return omega_norm * s2 * s2 * s * (1.0 + s * (-1.5 + s * (4.0 / 7.0)));
      return omega_norm * s2 * s2 * s2 * s *
          ((8.0 + s * (-18.0 + s * (41.0 / 3.0 - 3.5 * s))) * (1.0 / 3.0));
    }

    // the same, for the kernel chosen at run time (outside the hot loops)
    double w(double r) const
    {
      switch (which) {
        case KERNEL_WENDLAND_C2: return w<KERNEL_WENDLAND_C2>(r);
        case KERNEL_WENDLAND_C4: return w<KERNEL_WENDLAND_C4>(r);
        default: return w<KERNEL_LUCY>(r);
      }
    }
    double dw_over_r(double r) const
    {
      switch (which) {
        case KERNEL_WENDLAND_C2: return dw_over_r<KERNEL_WENDLAND_C2>(r);
        case KERNEL_WENDLAND_C4: return dw_over_r<KERNEL_WENDLAND_C4>(r);
        default: return dw_over_r<KERNEL_LUCY>(r);
      }
    }
    double omega(double r) const
    {
      switch (which) {
        case KERNEL_WENDLAND_C2: return omega<KERNEL_WENDLAND_C2>(r);
        case KERNEL_WENDLAND_C4: return omega<KERNEL_WENDLAND_C4>(r);
        default: return omega<KERNEL_LUCY>(r);
      }
    }

   private:
    double h, hinv, norm, dnorm, omega_norm, width, width_lucy;
    int dim, which;
  };

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
