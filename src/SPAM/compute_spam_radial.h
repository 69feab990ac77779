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
ComputeStyle(spam/radial,ComputeSPAMRadial);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPAM_RADIAL_H
#define LMP_COMPUTE_SPAM_RADIAL_H

#include "compute.h"
#include "spam_kernel.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPAMRadial : public Compute {
 public:
  ComputeSPAMRadial(class LAMMPS *, int, char **);
  ~ComputeSPAMRadial() override;
  void init() override;
  void setup() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  class PairSPAMVdw *pair;
  SPAM::Kernel kernel;    // the pair style's kernel of range h
  double h;              // smoothing length of the pair, the range of the interpolation
  double rmax, dr;       // profile range and bin width
  int nbins;
  double rfar_user;      // far keyword, < 0 if not given
  double rfar;           // far-field radius used
  int nangle;            // points per ring (3d: shell), 0 = automatic
  bigint computed_step;  // step of the last evaluation, shared by vector and array
  static constexpr int NVALUES = 6;    // rho_l rho_g R p_l p_g gamma
  double values[NVALUES];
  double **profile;      // nbins x (r, rho, T, p)

  // owned group atoms, sorted by cell: displacement from the centre, m, m T/rho, m p/rho
  std::vector<double> apos[3], am, amt, amp;
  std::vector<int> cellstart;
  std::vector<double> sums;    // (nbins + 1) x 3 point sums: centre, then the rings

  void find_pair();
  void evaluate();
  void bin_atoms(const double *center, const double *temperature);
  int automatic_points(double r) const;
  void sample_point(double r, int m, int npts, double *point) const;
  void sample(const double *point, double *acc) const;

  struct Axis {
    int periodic, nc;
    double lo, len, cs;
  } axis[3];
};

}    // namespace LAMMPS_NS

#endif
#endif
