// Closed loop in the kinematic simulator: the controller sees only the grasper (joint
// odometry plus the contact depth from the tactile maps); the test checks the result against
// the simulator's ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tactex/control/gripper_kinematics.hpp"
#include "tactex/control/velocity_controller.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The lever the rolling kinematics divides by, from what the robot measures. Each roller axis
// sits at finger_offset + finger on the grasp axis; the contact is the gel's deepest pixel, at
// arc angle phi on the roller circle and roller_radius - depth from its axis. With no slip at
// both contacts and the fingers free along the grasp axis, the object turns at
// r (w_L cos phi_L + w_R cos phi_R) / (d_L + d_R), d the contacts' distances from the centre
// along the grasp axis; for equal roll rates that is r w / (sum d / sum cos phi).
double measuredHalfSeparation(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  double lever_sum = 0.0;
  double cosine_sum = 0.0;
  for (robot::Side side : robot::kBothSides) {
    const auto& depth = frame.tactile[robot::index(side)].depth;
    Eigen::Index row = 0;
    Eigen::Index column = 0;
    const double indentation =
        depth.size() > 0 ? static_cast<double>(depth.maxCoeff(&row, &column)) : 0.0;
    const double arc = depth.size() > 0 ? model.sensor.arcAngle(static_cast<int>(row)) : 0.0;
    lever_sum += model.finger_offset + frame.joints[robot::fingerJoint(side)] -
                 (model.roller_radius - indentation) * std::cos(arc);
    cosine_sum += std::cos(arc);
  }
  return lever_sum / cosine_sum;
}

Eigen::Quaterniond trueObjectInFlange(const sim::KinematicWorld& world,
                                      const robot::SensorFrame& frame) {
  return Eigen::Quaterniond(frame.flange_pose.linear().transpose() *
                            world.oracle().objectPose().linear());
}

TEST(ClosedLoopKinematic, ReachesTargetsWithinThreeDegreesOfTruthUnderSlip) {
  sim::WorldConfig config;
  config.slip.fraction = 0.01;
  config.slip.noise_sigma = 0.005;
  config.encoder_noise_sigma = 1e-4;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 3; ++trial) {
    config.seed = 100 + trial;
    const Eigen::Quaterniond initial(
        Eigen::AngleAxisd(0.4 * trial, Eigen::Vector3d(1, 1, 0).normalized()));
    sim::KinematicWorld world(config, geometry::sphereMesh(0.02, 2), initial);
    robot::RollerGrasper& grasper = world.grasper();
    const robot::GripperModel& model = grasper.model();
    // Converge well inside the 3 degrees so the estimate's own drift stays within budget.
    VelocityControllerOptions options;
    options.tolerance = 1.0 * kDeg;
    const VelocityController controller{GripperKinematics(model), options};
    OrientationOdometry odometry(model);
    robot::SensorFrame frame = grasper.step(0.01);
    // The estimate starts where the reconstruction would put it; here, at the truth.
    odometry.reset(trueObjectInFlange(world, frame), frame.joints, frame.time);
    const Eigen::Quaterniond target =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    bool converged = false;
    for (int tick = 0; tick < 1500 && !converged; ++tick) {
      const double d = measuredHalfSeparation(model, frame);
      const VelocityCommand command =
          controller.update(odometry.objectInFlange(), target, frame.joints, d);
      converged = command.converged;
      grasper.commandJointRates(command.rates);
      frame = grasper.step(0.01);
      odometry.update(frame.joints, frame.time, measuredHalfSeparation(model, frame), true);
    }
    EXPECT_TRUE(converged) << "trial " << trial;
    // Odometry drifts with the slip (1 % of up to about 200 degrees of rolling, plus its
    // noise): the estimate and the truth part by a little, yet the truth is within 3 degrees.
    EXPECT_LT(trueObjectInFlange(world, frame).angularDistance(odometry.objectInFlange()),
              3.0 * kDeg)
        << "trial " << trial;
    EXPECT_LT(trueObjectInFlange(world, frame).angularDistance(target), 3.0 * kDeg)
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace tactex::control
