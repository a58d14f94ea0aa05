// The contact half-separation of the rolling kinematics: predicted from a predicted object
// surface, and measured from the tactile maps of a reading.
#include "tactex/control/grasp_width.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/geometry/so3.hpp"
#include "tactex/sim/kinematic_world.hpp"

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

// Object rotation per roll-sum radian in the kinematic world, from a short roll at pitch 0.
double worldRollingGain(sim::KinematicWorld& world) {
  robot::RollerGrasper& grasper = world.grasper();
  const Eigen::Matrix3d before = world.oracle().objectInHand().linear();
  robot::JointRates rates;
  rates.roll = {0.5, 0.5};
  grasper.commandJointRates(rates);
  grasper.step(0.01);
  grasper.commandJointRates(robot::JointRates{});
  const Eigen::Matrix3d after = world.oracle().objectInHand().linear();
  return geometry::angularDistance(before, after) / (1.0 * 0.01);
}

TEST(GraspWidth, TheMeasuredLeverGivesTheRateTheObjectTurnsAt) {
  // A sphere touches each roller below its axis (the object hangs below the axes plane), a
  // box held on two faces at the height of the axes. The lever comes from the deepest pixel,
  // whose arc angle is off by at most half a row (0.6 / 32 rad): cos(phi) within 0.2 % at
  // the contact angles here, so the predicted rate is within 0.5 % of the world's.
  sim::WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  const robot::GripperModel model;
  for (const geometry::TriangleMesh& mesh :
       {geometry::sphereMesh(0.018, 4), geometry::boxMesh(Eigen::Vector3d(0.03, 0.04, 0.035))}) {
    sim::KinematicWorld world(config, mesh, Eigen::Quaterniond::Identity());
    const std::optional<double> lever = measuredHalfSeparation(model, world.grasper().step(0.01));
    ASSERT_TRUE(lever.has_value());
    const double predicted_gain = model.roller_radius / (2.0 * *lever);
    EXPECT_NEAR(worldRollingGain(world), predicted_gain, 0.005 * predicted_gain)
        << "lever " << *lever;
  }
}

TEST(GraspWidth, NoContactOnARollerMeasuresNoLever) {
  const robot::GripperModel model;
  robot::SensorFrame frame;
  EXPECT_FALSE(measuredHalfSeparation(model, frame).has_value());  // no maps at all
  frame.tactile[0].resize(model.sensor.rows, model.sensor.cols);
  frame.tactile[1].resize(model.sensor.rows, model.sensor.cols);
  EXPECT_FALSE(measuredHalfSeparation(model, frame).has_value());  // maps without contact
}

}  // namespace
}  // namespace tactex::control
