// The SO(3) exponential and logarithm and the angular distance between orientations.
#include "tactex/geometry/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace tactex::geometry {
namespace {

Eigen::Vector3d randomVector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  return {uniform(rng), uniform(rng), uniform(rng)};
}

TEST(So3, LogInvertsExpIncludingNearIdentityAndHalfTurn) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Vector3d v = randomVector(rng, 1.0);
    const double angle = trial < 100 ? 1e-9 * trial : 3.1 * v.norm() / std::sqrt(3.0);
    v = v.normalized() * angle;
    EXPECT_LT((logMap<double>(expMap<double>(v)) - v).norm(), 1e-9);
  }
  const Eigen::Vector3d half_turn = M_PI * Eigen::Vector3d(0, 0.6, 0.8);
  const Eigen::Vector3d back = logMap<double>(expMap<double>(half_turn));
  EXPECT_NEAR(back.norm(), M_PI, 1e-9);
  EXPECT_LT(std::min((back - half_turn).norm(), (back + half_turn).norm()), 1e-6);
}

TEST(So3, AngularDistanceIsTheAngleOfTheRelativeRotation) {
  const Eigen::Matrix3d a = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d b =
      a * Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_NEAR(angularDistance(a, b), 0.5, 1e-12);
  EXPECT_NEAR(angularDistance(a, a), 0.0, 1e-7);
}

TEST(So3, SkewIsTheCrossProductMatrix) {
  const Eigen::Vector3d v(0.3, -1.2, 2.0);
  const Eigen::Vector3d w(-0.7, 0.4, 1.1);
  EXPECT_TRUE((skew(v) * w).isApprox(v.cross(w), 1e-15));
  EXPECT_TRUE((skew(v) + skew(v).transpose()).isZero(0.0));
}

}  // namespace
}  // namespace tactex::geometry
