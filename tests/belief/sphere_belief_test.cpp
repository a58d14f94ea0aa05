// A 20 mm sphere scanned along three sections with 1 mm noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

constexpr double kRadius = 0.02;
constexpr double kNoise = 0.001;
constexpr double kHalfWidth = 0.003;

// Distance from the true sphere of the belief's mean surface point along direction u.
double surfaceError(const ShapeBelief& belief, const Eigen::Vector3d& true_centre,
                    const Eigen::Vector3d& u, double mean_radius) {
  return (belief.centre() + mean_radius * u - true_centre).norm() - kRadius;
}

TEST(SphereBelief, MeanWithinHalfMillimetreWhereTouchedAndStdLargerAway) {
  std::mt19937_64 rng(11);
  const Eigen::Vector3d true_centre(0.004, -0.003, 0.002);
  const Eigen::Matrix3Xd cloud =
      testing::sphereBands(true_centre, kRadius, 300, kHalfWidth, kNoise, rng);
  ShapeBelief belief;
  belief.fit(cloud, rng);

  // Touched: noise-free directions inside the three bands, seen from the true centre.
  const Eigen::Matrix3Xd touched_points =
      testing::sphereBands(true_centre, kRadius, 400, kHalfWidth, 0.0, rng);
  const Eigen::Matrix3Xd touched = touched_points.colwise() - belief.centre();
  Eigen::VectorXd mean, variance;
  belief.predict(touched, mean, variance);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < touched.cols(); ++i) {
    const Eigen::Vector3d u = touched.col(i).normalized();
    worst = std::max(worst, std::abs(surfaceError(belief, true_centre, u, mean(i))));
  }
  EXPECT_LT(worst, 0.0005) << "largest error of the mean surface on the scanned bands (m)";
  const double std_touched = variance.cwiseSqrt().maxCoeff();

  // Far: the eight octant centres, 35 degrees from every band.
  Eigen::Matrix3Xd far(3, 8);
  for (int i = 0; i < 8; ++i) {
    far.col(i) = Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1).normalized();
  }
  Eigen::VectorXd far_mean, far_variance;
  belief.predict(far, far_mean, far_variance);
  const double std_far = far_variance.cwiseSqrt().minCoeff();
  std::printf(
      "mean surface error on the bands at most %.3f mm; std on the bands at most %.3f "
      "mm, away from them at least %.3f mm\n",
      1e3 * worst, 1e3 * std_touched, 1e3 * std_far);
  EXPECT_GT(std_far, std_touched) << "largest std on the bands " << std_touched
                                  << " m, smallest away from them " << std_far << " m";
}

}  // namespace
}  // namespace tactex::estimation
