// The belief's kernels against their closed forms on the chordal distance, and their names.
#include "tactex/estimation/belief/gp_kernel.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <stdexcept>

#include "belief/belief_test_support.hpp"

namespace tactex::estimation {
namespace {

// The textbook forms, written from the distance itself (not from 1 - u.v as the library does).
double closedForm(GpKernel kernel, double distance, double length_scale, double variance) {
  const double r = distance / length_scale;
  switch (kernel) {
    case GpKernel::kSquaredExponential:
      return variance * std::exp(-0.5 * r * r);
    case GpKernel::kMatern52: {
      const double a = std::sqrt(5.0) * r;
      return variance * (1.0 + a + 5.0 * r * r / 3.0) * std::exp(-a);
    }
    case GpKernel::kMatern32: {
      const double a = std::sqrt(3.0) * r;
      return variance * (1.0 + a) * std::exp(-a);
    }
  }
  return 0.0;
}

class KernelFamily : public ::testing::TestWithParam<GpKernel> {};

TEST_P(KernelFamily, CovarianceMatrixEqualsTheClosedFormOnChordalDistances) {
  std::mt19937_64 rng(11);
  Eigen::Matrix3Xd a = testing::randomDirections(40, rng);
  Eigen::Matrix3Xd b = testing::randomDirections(30, rng);
  b.col(0) = a.col(0);   // distance 0: the variance itself
  b.col(1) = -a.col(1);  // antipodal: the largest chordal distance, 2
  const double length_scale = 0.37, variance = 2.5e-6;
  Eigen::MatrixXd k(a.cols(), b.cols());
  gpCovariance(GetParam(), a, b, length_scale, variance, k);
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      const double expected =
          closedForm(GetParam(), (a.col(i) - b.col(j)).norm(), length_scale, variance);
      // The library works from 1 - u.v, which loses about 1e-16 / d^2 relative near d = 0.
      EXPECT_NEAR(k(i, j), expected, 1e-12 * variance) << "pair " << i << ", " << j;
    }
  }
  EXPECT_NEAR(k(0, 0), variance, 1e-14 * variance);
  // A covariance of distinct directions is positive definite (the kernel is one in 3-D).
  Eigen::MatrixXd gram(a.cols(), a.cols());
  gpCovariance(GetParam(), a, a, length_scale, variance, gram);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(gram).info(), Eigen::Success);
  EXPECT_THROW(gpCovariance(GetParam(), a, b, length_scale, variance, gram), std::invalid_argument);
}

TEST_P(KernelFamily, NameRoundTrips) {
  EXPECT_EQ(parseGpKernel(toString(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelFamily,
                         ::testing::Values(GpKernel::kSquaredExponential, GpKernel::kMatern52,
                                           GpKernel::kMatern32),
                         [](const auto& test) { return toString(test.param); });

TEST(GpKernelNames, AnUnknownNameIsRefusedWithTheKnownOnes) {
  try {
    (void)parseGpKernel("matern12");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "GP kernel 'matern12' is unknown, expected squared_exponential, matern52 or "
                 "matern32");
  }
}

}  // namespace
}  // namespace tactex::estimation
