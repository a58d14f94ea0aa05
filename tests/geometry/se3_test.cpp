// The SE(3) exponential, logarithm and adjoint.
#include "tactex/geometry/se3.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/random_twist.hpp"

namespace tactex::geometry {
namespace {

using testing::randomTwist;

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return se3Log(a.inverse() * b).norm();
}

TEST(Se3, ExpAndLogAreInverse) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector6d twist = randomTwist(rng, 0.8, 0.05);
    EXPECT_LT((se3Log(se3Exp(twist)) - twist).norm(), 1e-10);
    const Eigen::Isometry3d motion = se3Exp(twist);
    const Vector6d xi = randomTwist(rng, 0.1, 0.01);
    // T exp(xi) T^-1 = exp(Ad_T xi)
    const Eigen::Isometry3d left = motion * se3Exp(xi) * motion.inverse();
    EXPECT_LT(poseError(left, se3Exp(adjoint(motion) * xi)), 1e-10);
  }
}

}  // namespace
}  // namespace tactex::geometry
