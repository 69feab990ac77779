// Unit tests of Lucy's kernel (spam_kernel.h): normalisation, derivative, potential.

#include "spam_kernel.h"

#include "gtest/gtest.h"

#include <cmath>

using LAMMPS_NS::SPAM::LucyKernel;

namespace {

// integral of f over [0, h] by composite Gauss-Legendre (3 points per panel, exact for
// polynomials up to degree 5 per panel; the integrands here are of degree <= 7)
template <typename F> double integrate(F f, double h, int panels = 200)
{
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double width = h / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; p++) {
    const double mid = (p + 0.5) * width;
    for (int k = 0; k < 3; k++) sum += weights[k] * f(mid + 0.5 * width * nodes[k]);
  }
  return 0.5 * width * sum;
}

}    // namespace

TEST(LucyKernel, NormalisedOverThePlane)
{
  for (double h : {0.5, 1.0, 5.0, 10.0, 15.0}) {
    LucyKernel k(h);
    const double total = integrate([&](double r) { return 2.0 * M_PI * r * k.w(r); }, h);
    EXPECT_NEAR(total, 1.0, 1e-13) << "h = " << h;
  }
}

TEST(LucyKernel, ValueAtOriginAndEdge)
{
  LucyKernel k(5.0);
  EXPECT_DOUBLE_EQ(k.w(0.0), 5.0 / (M_PI * 25.0));
  EXPECT_NEAR(k.w(5.0), 0.0, 1e-16);
  EXPECT_NEAR(k.dw_over_r(5.0), 0.0, 1e-16);
  EXPECT_NEAR(k.omega(5.0), 0.0, 1e-15);
}

TEST(LucyKernel, GradientMatchesFiniteDifference)
{
  LucyKernel k(5.0);
  const double eps = 1e-5;
  for (double r = 0.05; r < 4.99; r += 0.1) {
    const double numeric = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.dw_over_r(r) * r, numeric, 1e-10 * std::fabs(k.w(0.0))) << "r = " << r;
  }
}

TEST(LucyKernel, GradientIsTheLucyFormula)
{
  // dw/dr = -60/(pi h^5) r (1 - r/h)^2 in closed form
  const double h = 2.0;
  LucyKernel k(h);
  for (double r = 0.1; r < h; r += 0.3)
    EXPECT_NEAR(k.dw_over_r(r), -60.0 / (M_PI * std::pow(h, 4)) * std::pow(1.0 - r / h, 2), 1e-14);
}

TEST(LucyKernel, OmegaIsThePotentialOfRw)
{
  LucyKernel k(10.0);
  // omega(0) = int_0^H r w dr = 1/(2 pi) by the normalisation
  EXPECT_NEAR(k.omega(0.0), 1.0 / (2.0 * M_PI), 1e-15);
  const double eps = 1e-5;
  for (double r = 0.1; r < 9.9; r += 0.37) {
    const double numeric = (k.omega(r + eps) - k.omega(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(-numeric, r * k.w(r), 1e-9) << "r = " << r;    // |r w| <= 0.03 here
  }
}

// ---- 3d: w = 105/(16 pi h^3) (1 + 3q)(1 - q)^3

TEST(LucyKernel3d, NormalisedOverSpace)
{
  for (double h : {0.5, 1.0, 2.5, 5.0, 10.0}) {
    LucyKernel k(h, 3);
    const double total = integrate([&](double r) { return 4.0 * M_PI * r * r * k.w(r); }, h);
    EXPECT_NEAR(total, 1.0, 1e-13) << "h = " << h;
  }
}

TEST(LucyKernel3d, ValueAtOriginAndEdge)
{
  LucyKernel k(2.0, 3);
  EXPECT_EQ(k.dimension(), 3);
  EXPECT_DOUBLE_EQ(k.w(0.0), 105.0 / (16.0 * M_PI * 8.0));
  EXPECT_NEAR(k.w(2.0), 0.0, 1e-16);
  EXPECT_NEAR(k.dw_over_r(2.0), 0.0, 1e-16);
  EXPECT_NEAR(k.omega(2.0), 0.0, 1e-15);
}

TEST(LucyKernel3d, GradientMatchesFiniteDifference)
{
  LucyKernel k(2.5, 3);
  const double eps = 1e-6;
  for (double r = 0.05; r < 2.49; r += 0.07) {
    const double numeric = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.dw_over_r(r) * r, numeric, 1e-9 * std::fabs(k.w(0.0))) << "r = " << r;
  }
}

TEST(LucyKernel3d, OmegaIsThePotentialOfRw)
{
  const double h = 4.0;
  LucyKernel k(h, 3);
  // omega(0) = int_0^h r w dr = 105/(16 pi h) * (1/10)
  EXPECT_NEAR(k.omega(0.0), 105.0 / (160.0 * M_PI * h), 1e-15);
  const double eps = 1e-6;
  for (double r = 0.1; r < 3.9; r += 0.23) {
    const double numeric = (k.omega(r + eps) - k.omega(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(-numeric, r * k.w(r), 1e-9) << "r = " << r;
  }
}
