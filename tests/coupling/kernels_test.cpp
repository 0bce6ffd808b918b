// Moment conditions of the IB kernels (lib/coupling/kernels.hpp), Peskin,
// Acta Numerica 11 (2002) 479, section 6: for every offset x,
// sum_i phi(i - x) = 1 and sum_i (i - x) phi(i - x) = 0; the 3- and 4-point
// kernels also have a constant sum of squares (1/2 and 3/8), and the 4-point
// kernel splits its weight evenly between even and odd nodes.
#include "coupling/kernels.hpp"

#include <gtest/gtest.h>

using namespace softpair::coupling;

class KernelMoments : public ::testing::TestWithParam<Kernel> {};

TEST_P(KernelMoments, ZerothAndFirstMoments) {
  const Kernel k = GetParam();
  for (double x = -0.5; x <= 0.5; x += 0.01) {
    double m0 = 0, m1 = 0;
    for (int i = -3; i <= 3; ++i) {
      m0 += phi(k, i - x);
      m1 += (i - x) * phi(k, i - x);
    }
    EXPECT_NEAR(m0, 1.0, 1e-14) << name(k) << " x=" << x;
    EXPECT_NEAR(m1, 0.0, 1e-14) << name(k) << " x=" << x;
  }
}

TEST_P(KernelMoments, SupportAndSymmetry) {
  const Kernel k = GetParam();
  EXPECT_EQ(phi(k, supportRadius(k)), 0.0);
  EXPECT_EQ(phi(k, supportRadius(k) + 0.3), 0.0);
  for (double r = 0; r < 2; r += 0.05) EXPECT_DOUBLE_EQ(phi(k, r), phi(k, -r));
  EXPECT_GT(phi(k, 0.0), phi(k, 0.5));
}

INSTANTIATE_TEST_SUITE_P(All, KernelMoments, ::testing::Values(Kernel::TwoPoint, Kernel::ThreePoint, Kernel::FourPoint));

TEST(Kernels, SumOfSquaresIsConstant) {
  for (double x = -0.5; x <= 0.5; x += 0.01) {
    double s3 = 0, s4 = 0, even = 0, odd = 0;
    for (int i = -3; i <= 3; ++i) {
      s3 += phi3(i - x) * phi3(i - x);
      s4 += phi4(i - x) * phi4(i - x);
      ((i % 2 == 0) ? even : odd) += phi4(i - x);
    }
    EXPECT_NEAR(s3, 0.5, 1e-14);
    EXPECT_NEAR(s4, 3.0 / 8.0, 1e-14);
    EXPECT_NEAR(even, 0.5, 1e-14);
    EXPECT_NEAR(odd, 0.5, 1e-14);
  }
}

TEST(Kernels, ParsesNames) {
  EXPECT_EQ(parseKernel("3pt"), Kernel::ThreePoint);
  EXPECT_THROW(parseKernel("5pt"), std::invalid_argument);
}
