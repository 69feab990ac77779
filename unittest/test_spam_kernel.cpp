// Unit tests of the SPAM kernels (spam_kernel.h), each in 2d and 3d: normalisation, value at
// the origin, derivative, potential omega, the run-time and compile-time forms, the names, and
// the sign of the Fourier transform that tells a pairing kernel from one that does not pair.

#include "spam_kernel.h"

#include "gtest/gtest.h"

#include <cmath>
#include <string>
#include <tuple>

using LAMMPS_NS::SPAM::Kernel;
using namespace LAMMPS_NS::SPAM;

namespace {

// integral of f over [0, h] by composite Gauss-Legendre (3 points per panel, exact for
// polynomials up to degree 5 per panel; the integrands here are smooth polynomials)
template <typename F> double integrate(F f, double h, int panels = 400)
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

// the shapes W(q) in factored form, written here independently of the header's expansions
double shape(int kind, double q)
{
  switch (kind) {
    case KERNEL_WENDLAND_C2:
      return std::pow(1.0 - q, 4) * (1.0 + 4.0 * q);
    case KERNEL_WENDLAND_C4:
      return std::pow(1.0 - q, 6) * (1.0 + 6.0 * q + 35.0 / 3.0 * q * q);
    default:
      return (1.0 + 3.0 * q) * std::pow(1.0 - q, 3);
  }
}

// C_d of w = C_d/h^d W(q), from the literature (Lucy: Nugent & Posch Eq. (11); Wendland:
// Dehnen & Aly 2012, Table 1)
double published_norm(int kind, int dim)
{
  const double pi = M_PI;
  if (dim == 2) return (kind == KERNEL_LUCY ? 5.0 : kind == KERNEL_WENDLAND_C2 ? 7.0 : 9.0) / pi;
  return kind == KERNEL_LUCY ? 105.0 / (16.0 * pi)
                             : kind == KERNEL_WENDLAND_C2 ? 21.0 / (2.0 * pi) : 495.0 / (32.0 * pi);
}

double shell(int dim, double r)
{
  return dim == 3 ? 4.0 * M_PI * r * r : 2.0 * M_PI * r;
}

class KernelTest : public ::testing::TestWithParam<std::tuple<int, int>> {
 protected:
  int kind() const { return std::get<0>(GetParam()); }
  int dim() const { return std::get<1>(GetParam()); }
};

}    // namespace

TEST_P(KernelTest, NormalisedOverSpace)
{
  for (double h : {0.5, 1.0, 2.5, 5.0, 10.0}) {
    Kernel k(h, dim(), kind());
    const double total = integrate([&](double r) { return shell(dim(), r) * k.w(r); }, h);
    EXPECT_NEAR(total, 1.0, 1e-12) << k.name() << " h = " << h;
  }
}

TEST_P(KernelTest, IsThePublishedFunction)
{
  const double h = 2.5;
  Kernel k(h, dim(), kind());
  EXPECT_EQ(k.kind(), kind());
  EXPECT_EQ(k.dimension(), dim());
  const double norm = published_norm(kind(), dim()) / std::pow(h, dim());
  EXPECT_DOUBLE_EQ(k.w(0.0), norm);
  for (double q = 0.0; q < 1.0; q += 0.05)
    EXPECT_NEAR(k.w(q * h), norm * shape(kind(), q), 1e-14 * norm) << k.name() << " q = " << q;
  EXPECT_NEAR(k.w(h), 0.0, 1e-16);
  EXPECT_NEAR(k.dw_over_r(h), 0.0, 1e-16);
  EXPECT_NEAR(k.omega(h), 0.0, 1e-15);
}

TEST_P(KernelTest, GradientMatchesFiniteDifference)
{
  const double h = 2.5;
  Kernel k(h, dim(), kind());
  const double eps = 1e-6;
  for (double r = 0.05; r < h - 0.01; r += 0.07) {
    const double numeric = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.dw_over_r(r) * r, numeric, 1e-9 * k.w(0.0)) << k.name() << " r = " << r;
  }
  // (dw/dr)/r is finite at r = 0: the kernels are smooth there
  EXPECT_TRUE(std::isfinite(k.dw_over_r(0.0)));
  EXPECT_LT(k.dw_over_r(0.0), 0.0);
}

TEST_P(KernelTest, OmegaIsThePotentialOfRw)
{
  const double h = 4.0;
  Kernel k(h, dim(), kind());
  // omega(0) = int_0^h r w dr by quadrature
  const double omega0 = integrate([&](double r) { return r * k.w(r); }, h);
  EXPECT_NEAR(k.omega(0.0), omega0, 1e-14);
  const double eps = 1e-6;
  for (double r = 0.1; r < h - 0.1; r += 0.23) {
    const double numeric = (k.omega(r + eps) - k.omega(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(-numeric, r * k.w(r), 1e-8 * omega0) << k.name() << " r = " << r;
  }
}

TEST_P(KernelTest, RmsWidthIsTheSecondMoment)
{
  const double h = 2.0;
  Kernel k(h, dim(), kind());
  const double second = integrate([&](double r) { return shell(dim(), r) * r * r * k.w(r); }, h);
  EXPECT_NEAR(k.rms_width(), std::sqrt(second), 1e-12) << k.name();
  const Kernel lucy(h, dim(), KERNEL_LUCY);
  EXPECT_DOUBLE_EQ(k.width_over_lucy(), k.rms_width() / lucy.rms_width());
  if (kind() == KERNEL_LUCY) EXPECT_EQ(k.width_over_lucy(), 1.0);
}

TEST_P(KernelTest, RunTimeFormIsTheTemplate)
{
  Kernel k(3.0, dim(), kind());
  for (double r = 0.0; r < 3.0; r += 0.29) {
    double w, dw, om;
    switch (kind()) {
      case KERNEL_WENDLAND_C2:
        w = k.w<KERNEL_WENDLAND_C2>(r), dw = k.dw_over_r<KERNEL_WENDLAND_C2>(r),
        om = k.omega<KERNEL_WENDLAND_C2>(r);
        break;
      case KERNEL_WENDLAND_C4:
        w = k.w<KERNEL_WENDLAND_C4>(r), dw = k.dw_over_r<KERNEL_WENDLAND_C4>(r),
        om = k.omega<KERNEL_WENDLAND_C4>(r);
        break;
      default:
        w = k.w<KERNEL_LUCY>(r), dw = k.dw_over_r<KERNEL_LUCY>(r), om = k.omega<KERNEL_LUCY>(r);
    }
    EXPECT_EQ(k.w(r), w);
    EXPECT_EQ(k.dw_over_r(r), dw);
    EXPECT_EQ(k.omega(r), om);
  }
}

// 3d Fourier transform w-hat(k) = int 4 pi r^2 w(r) sin(k r)/(k r) dr: Lucy's is negative for
// 9.55 < k h < 11.22, Wendland's stays positive (Dehnen & Aly 2012)
TEST(KernelFourier3d, LucyPairsAndWendlandDoesNot)
{
  const double h = 1.0;
  auto transform = [&](const Kernel &k, double kh) {
    return integrate(
        [&](double r) { return 4.0 * M_PI * r * r * k.w(r) * std::sin(kh * r) / (kh * r); }, h,
        2000);
  };
  const Kernel lucy(h, 3, KERNEL_LUCY);
  EXPECT_LT(transform(lucy, 10.4), -1e-4);
  EXPECT_GT(transform(lucy, 9.4), 0.0);
  EXPECT_GT(transform(lucy, 11.4), 0.0);
  for (int kind : {KERNEL_WENDLAND_C2, KERNEL_WENDLAND_C4}) {
    const Kernel k(h, 3, kind);
    double lowest = 1.0;
    for (double kh = 0.5; kh < 60.0; kh += 0.1) lowest = std::min(lowest, transform(k, kh));
    EXPECT_GT(lowest, 0.0) << k.name();
  }
}

TEST(KernelNames, RoundTrip)
{
  for (int kind = 0; kind < NKERNEL; kind++) EXPECT_EQ(kernel_kind(kernel_name(kind)), kind);
  EXPECT_EQ(kernel_kind("lucy"), KERNEL_LUCY);
  EXPECT_EQ(kernel_kind("wendland/c2"), KERNEL_WENDLAND_C2);
  EXPECT_EQ(kernel_kind("wendland/c4"), KERNEL_WENDLAND_C4);
  EXPECT_EQ(kernel_kind("wendland"), -1);
  EXPECT_EQ(kernel_names(), std::string("lucy, wendland/c2, wendland/c4"));
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Combine(::testing::Values(KERNEL_LUCY, KERNEL_WENDLAND_C2,
                                                              KERNEL_WENDLAND_C4),
                                            ::testing::Values(2, 3)),
                         [](const ::testing::TestParamInfo<KernelTest::ParamType> &info) {
                           std::string name = kernel_name(std::get<0>(info.param));
                           for (auto &c : name)
                             if (c == '/') c = '_';
                           return name + "_" + std::to_string(std::get<1>(info.param)) + "d";
                         });
