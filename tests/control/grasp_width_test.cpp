// The predicted contact half-separation from a predicted object surface.
#include "tactex/control/grasp_width.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::control {
namespace {

Eigen::Isometry3d turnedAboutZ(double angle, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = offset;
  return pose;
}

TEST(GraspWidth, ABoxIsHalfItsWidthAlongTheGraspAxisWhicheverWayItIsTurned) {
  const geometry::TriangleMesh box = geometry::boxMesh(Eigen::Vector3d(0.03, 0.04, 0.05));
  const Eigen::Vector3d offset(0.002, -0.001, 0.003);  // the translation must not matter
  EXPECT_NEAR(predictedHalfSeparation(box, turnedAboutZ(0.0, offset)), 0.015, 1e-12);
  EXPECT_NEAR(predictedHalfSeparation(box, turnedAboutZ(M_PI / 2, offset)), 0.020, 1e-12);
  // Turned by a about z, the box spans 0.03 cos a + 0.04 sin a along x.
  const double a = 0.3;
  EXPECT_NEAR(predictedHalfSeparation(box, turnedAboutZ(a, offset)),
              0.5 * (0.03 * std::cos(a) + 0.04 * std::sin(a)), 1e-12);
}

TEST(GraspWidth, ASphereIsItsRadiusWithinTheTessellation) {
  // Subdivided icosahedron vertices lie on the sphere; the extremes miss +-x by at most the
  // chord sag of an edge, well under 1 % at four subdivisions.
  const geometry::TriangleMesh sphere = geometry::sphereMesh(0.02, 4);
  for (double angle : {0.0, 0.4, 1.1}) {
    EXPECT_NEAR(predictedHalfSeparation(sphere, turnedAboutZ(angle, Eigen::Vector3d::Zero())), 0.02,
                0.0002)
        << angle;
  }
}

TEST(GraspWidth, EmptyOrNonFiniteInputIsRefused) {
  EXPECT_THROW(
      (void)predictedHalfSeparation(geometry::TriangleMesh{}, Eigen::Isometry3d::Identity()),
      std::invalid_argument);
  geometry::TriangleMesh box = geometry::boxMesh(Eigen::Vector3d::Constant(0.02));
  box.vertices(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)predictedHalfSeparation(box, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
