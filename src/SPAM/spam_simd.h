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
   The vector instruction sets the hot loops of pair_style spam/vdw are
   compiled for, chosen at run time from the CPU, without -march
------------------------------------------------------------------------- */

#ifndef LMP_SPAM_SIMD_H
#define LMP_SPAM_SIMD_H

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

// GCC only: Clang ignores the optimize attribute that keeps multiply-adds unfused (and Intel's
// compilers define __GNUC__ too), so there the build's own code runs
#if defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    !defined(__INTEL_LLVM_COMPILER) && defined(__x86_64__)
#define SPAM_SIMD_X86 1
#include <immintrin.h>
#endif

namespace LAMMPS_NS {
namespace SPAM {

  /* The same source of a pass is compiled three times: for the build's own target (SSE2 on
     x86-64 with LAMMPS's default flags), and with GCC's target attribute for AVX2 and
     for AVX-512F; the pair style picks one when a run starts (no -march needed).  The three do
     the same arithmetic in the same order: the vectorised loops are element-wise (no sum is
     reassociated without -ffast-math), fused multiply-adds are switched off, and sqrt is
     correctly rounded, so every version gives the same bits.  The environment variable
     SPAM_SIMD=none|avx2|avx512 caps the choice (to test the fallback, or to compare the paths);
     it never selects what the CPU lacks. */

  enum SimdLevel { SIMD_NONE, SIMD_AVX2, SIMD_AVX512, NSIMD };

  inline const char *simd_name(int level)
  {
    static const char *const names[NSIMD] = {"none", "avx2", "avx512"};
    return (level >= 0 && level < NSIMD) ? names[level] : "unknown";
  }

  // the best level this CPU runs (valgrind's virtual CPU reports AVX2 but not AVX-512)
  inline int simd_supported()
  {
#ifdef SPAM_SIMD_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return SIMD_AVX512;
    if (__builtin_cpu_supports("avx2")) return SIMD_AVX2;
#endif
    return SIMD_NONE;
  }

  // "none, avx2, avx512", for error messages
  inline std::string simd_names()
  {
    std::string all;
    for (int level = 0; level < NSIMD; level++)
      all += std::string(level ? ", " : "") + simd_name(level);
    return all;
  }

  // the level of SPAM_SIMD (-1 if unset), or NSIMD if it names no level
  inline int simd_requested()
  {
    const char *value = getenv("SPAM_SIMD");
    if (!value || !*value) return -1;
    for (int level = 0; level < NSIMD; level++)
      if (strcmp(value, simd_name(level)) == 0) return level;
    return NSIMD;
  }

}    // namespace SPAM
}    // namespace LAMMPS_NS

#ifdef SPAM_SIMD_X86
// no contraction into fused multiply-adds in any version, also where the build's own flags
// have them (-march=native): every version rounds as a plain SSE2 build does
#define SPAM_NO_CONTRACT __attribute__((optimize("fp-contract=off")))
#define SPAM_TARGET_AVX2 __attribute__((target("avx2"), optimize("fp-contract=off")))
#define SPAM_TARGET_AVX512 __attribute__((target("avx512f"), optimize("fp-contract=off")))
#define SPAM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SPAM_NO_CONTRACT
#define SPAM_TARGET_AVX2
#define SPAM_TARGET_AVX512
#define SPAM_ALWAYS_INLINE inline
#endif

namespace LAMMPS_NS {
namespace SPAM {

  /* r[k] = sqrt(r[k]) for k < n.  GCC vectorises a square root only with -fno-math-errno,
     which LAMMPS's flags do not give (and which the optimize attribute does not switch on), so
     the vector versions call the instruction; sqrt is correctly rounded in every version. */
  template <int LEVEL> struct Roots {
    static void apply(double *r, int n)
    {
      for (int k = 0; k < n; k++) r[k] = sqrt(r[k]);
    }
  };

#ifdef SPAM_SIMD_X86
  template <> struct Roots<SIMD_AVX2> {
    SPAM_TARGET_AVX2 static void apply(double *r, int n)
    {
      int k = 0;
      for (; k + 4 <= n; k += 4) _mm256_storeu_pd(r + k, _mm256_sqrt_pd(_mm256_loadu_pd(r + k)));
      for (; k < n; k++) r[k] = sqrt(r[k]);
    }
  };
  template <> struct Roots<SIMD_AVX512> {
    SPAM_TARGET_AVX512 static void apply(double *r, int n)
    {
      int k = 0;
      for (; k + 8 <= n; k += 8) _mm512_storeu_pd(r + k, _mm512_sqrt_pd(_mm512_loadu_pd(r + k)));
      if (k < n) {
        const __mmask8 rest = (__mmask8) ((1u << (n - k)) - 1u);
        _mm512_mask_storeu_pd(r + k, rest, _mm512_sqrt_pd(_mm512_maskz_loadu_pd(rest, r + k)));
      }
    }
  };
#endif

}    // namespace SPAM
}    // namespace LAMMPS_NS

#endif
