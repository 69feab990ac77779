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
   Counter-based random numbers for the thermal fluctuations of fix
   spam/rk4: a pair's random number is a function of the two atom IDs, the
   step and the seed only, so it is the same on every MPI rank that sees
   the pair, for any number of ranks, with newton on or off, and after a
   restart.
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_RANDOM_H
#define LMP_SPAM_RANDOM_H

#include <cmath>
#include <cstdint>

namespace LAMMPS_NS {
namespace SPAM {

  /* Philox4x32-10 (Salmon, Moraes, Dror & Shaw, "Parallel random numbers: as easy as 1, 2, 3",
     SC11), as in Random123: 10 rounds of two 32 x 32 -> 64 bit multiplications and a
     permutation, the key bumped by the Weyl constants before rounds 2..10.  The unit test
     checks the known-answer vectors of Random123's kat_vectors. */
  inline void philox4x32(const uint32_t counter[4], const uint32_t key[2], uint32_t out[4])
  {
    constexpr uint32_t M0 = 0xD2511F53u, M1 = 0xCD9E8D57u;
    constexpr uint32_t W0 = 0x9E3779B9u, W1 = 0xBB67AE85u;
    uint32_t c0 = counter[0], c1 = counter[1], c2 = counter[2], c3 = counter[3];
    uint32_t k0 = key[0], k1 = key[1];
    for (int round = 0; round < 10; round++) {
      if (round > 0) {
        k0 += W0;
        k1 += W1;
      }
      const uint64_t p0 = (uint64_t) M0 * c0;
      const uint64_t p1 = (uint64_t) M1 * c2;
      const uint32_t hi0 = (uint32_t) (p0 >> 32), lo0 = (uint32_t) p0;
      const uint32_t hi1 = (uint32_t) (p1 >> 32), lo1 = (uint32_t) p1;
      c0 = hi1 ^ c1 ^ k0;
      c1 = lo1;
      c2 = hi0 ^ c3 ^ k1;
      c3 = lo0;
    }
    out[0] = c0;
    out[1] = c1;
    out[2] = c2;
    out[3] = c3;
  }

  /* Two independent standard normal numbers for the unordered pair of atoms (a, b) at step
     `step` of the stream `seed`, symmetric in a and b.  The counter holds the two IDs (smaller
     first) and the step, the key the seed and the IDs' high words (zero for 32-bit IDs);
     Box-Muller turns two of Philox's four words into the two numbers. */
  inline void pair_normals(uint32_t seed, int64_t a, int64_t b, int64_t step, double normal[2])
  {
    const uint64_t lo = (uint64_t) (a < b ? a : b), hi = (uint64_t) (a < b ? b : a);
    const uint64_t ustep = (uint64_t) step;
    const uint32_t counter[4] = {(uint32_t) lo, (uint32_t) hi, (uint32_t) ustep,
                                 (uint32_t) (ustep >> 32)};
    const uint32_t key[2] = {seed, (uint32_t) (lo >> 32) ^ ((uint32_t) (hi >> 32) * 0x9E3779B9u)};
    uint32_t word[4];
    philox4x32(counter, key, word);
    constexpr double TWO_M32 = 1.0 / 4294967296.0;
    const double u1 = (word[0] + 0.5) * TWO_M32;    // in (0, 1): the logarithm stays finite
    const double angle = 6.283185307179586 * (word[1] * TWO_M32);
    const double radius = std::sqrt(-2.0 * std::log(u1));
    normal[0] = radius * std::cos(angle);
    normal[1] = radius * std::sin(angle);
  }

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
