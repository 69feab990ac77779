// Unit tests of SPAM's counter-based random numbers (spam_random.h): Philox4x32-10 against the
// known-answer vectors of Random123 (tests/kat_vectors), and the pair normals' symmetry in the
// two atom IDs, their dependence on every key, and their first two moments.

#include "spam_random.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdint>

using namespace LAMMPS_NS::SPAM;

namespace {

struct KnownAnswer {
  uint32_t counter[4], key[2], expected[4];
};

// Random123 kat_vectors, lines "philox4x32 10 CTR[4] KEY[2] EXPECTED[4]"
const KnownAnswer PHILOX_KAT[] = {
    {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
};

TEST(SPAMRandom, PhiloxKnownAnswers)
{
  for (const auto &kat : PHILOX_KAT) {
    uint32_t out[4];
    philox4x32(kat.counter, kat.key, out);
    for (int k = 0; k < 4; k++) EXPECT_EQ(out[k], kat.expected[k]) << "word " << k;
  }
}

TEST(SPAMRandom, PairNormalsAreSymmetricInTheTwoAtoms)
{
  double ab[2], ba[2];
  pair_normals(4711, 17, 912, 300, ab);
  pair_normals(4711, 912, 17, 300, ba);
  EXPECT_EQ(ab[0], ba[0]);
  EXPECT_EQ(ab[1], ba[1]);
}

TEST(SPAMRandom, PairNormalsDependOnEveryKey)
{
  double base[2], other[2];
  pair_normals(4711, 17, 912, 300, base);
  const int64_t big = (int64_t) 1 << 40;    // IDs and steps beyond 32 bits
  const int64_t variants[][4] = {{4712, 17, 912, 300},  {4711, 18, 912, 300},
                                 {4711, 17, 913, 300},  {4711, 17, 912, 301},
                                 {4711, 17 + big, 912, 300}, {4711, 17, 912, 300 + big}};
  for (const auto &v : variants) {
    pair_normals((uint32_t) v[0], v[1], v[2], v[3], other);
    EXPECT_NE(other[0], base[0]);
    EXPECT_NE(other[1], base[1]);
  }
}

TEST(SPAMRandom, PairNormalsHaveZeroMeanAndUnitVariance)
{
  const int n = 200000;
  double sum[2] = {0.0, 0.0}, sumsq[2] = {0.0, 0.0}, cross = 0.0;
  for (int k = 0; k < n; k++) {
    double z[2];
    pair_normals(99, k % 1000, 1000 + k / 1000, 7, z);
    for (int c = 0; c < 2; c++) {
      sum[c] += z[c];
      sumsq[c] += z[c] * z[c];
    }
    cross += z[0] * z[1];
  }
  const double tolerance = 5.0 / std::sqrt((double) n);    // five standard errors
  for (int c = 0; c < 2; c++) {
    EXPECT_NEAR(sum[c] / n, 0.0, tolerance);
    EXPECT_NEAR(sumsq[c] / n, 1.0, 2.0 * tolerance);
  }
  EXPECT_NEAR(cross / n, 0.0, tolerance);
}

}    // namespace
