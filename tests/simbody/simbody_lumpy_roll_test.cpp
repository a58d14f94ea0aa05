// Rolling a lumpy object (a union of primitives from the canonical set) as a robot does, the
// fingers re-aimed a squeeze inside their readings every frame: the rollers must carry the
// object round at the rolling rate instead of spinning on it. The old model (rollers as rows of
// five spheres, gel friction 1.5) failed this: object 0 from the evaluation grid's grasp 0 stuck
// on a corner, a roller slid at about its full surface speed in 65 % of the frames, and the
// object turned 0.69 of the no-slip angle, swung 13 degrees off the roll axis and dropped out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "simbody/simbody_test_support.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

using testing::kDegPerRad;

constexpr double kSqueeze = 0.005;  // m, as control::holdGrip is used in the evaluation
constexpr double kRollRate = 3.14;  // rad/s, both rollers, the evaluation's default
constexpr double kSeconds = 1.2;    // 0.6 of a roller revolution
constexpr double kFrame = 0.01;     // s

struct LumpyRoll {
  double turned = 0.0;      // rad about the roller axis (hand y), summed frame increments
  double predicted = 0.0;   // rad, no-slip kinematics with the true contact half-separation
  double off_axis = 0.0;    // rad, largest |turn| about hand x or z at the end
  double slip_share = 0.0;  // share of frames with a roller contact sliding at > 20 % of w r
  bool held = true;         // both rollers touched the object in every frame
};

LumpyRoll roll(int object, const Eigen::Quaterniond& in_hand) {
  const InsertionTask task = canonicalTask(object);
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  config.cell.plate->hole = task.hole;
  SimbodyWorld world(config, task.mesh, in_hand);
  robot::RollerGrasper& grasper = world.grasper();
  const robot::GripperModel& model = grasper.model();
  robot::JointRates rates;
  rates.roll = {kRollRate, kRollRate};
  grasper.commandJointRates(rates);
  LumpyRoll result;
  Eigen::Vector3d turned = Eigen::Vector3d::Zero();
  int sliding_frames = 0;
  const int frames = static_cast<int>(std::lround(kSeconds / kFrame));
  const double surface_speed = kRollRate * model.roller_radius;
  for (int k = 0; k < frames; ++k) {
    for (robot::Side side : robot::kBothSides) {
      const double reading = grasper.latest().joints[robot::fingerJoint(side)];
      grasper.commandFingerSetpoint(side, std::max(model.limits.finger_min, reading - kSqueeze));
    }
    const Eigen::Isometry3d before = world.oracle().objectInHand();
    const robot::JointVector joints_before = grasper.latest().joints;
    const double d_before = testing::contactHalfSeparation(world.oracle(), model);
    grasper.step(kFrame);
    turned += testing::rotationIncrement(before, world.oracle().objectInHand());
    const double d_after = testing::contactHalfSeparation(world.oracle(), model);
    const double w0 = model.objectAngularVelocity(joints_before, rates, d_before, true).y();
    const double w1 =
        model.objectAngularVelocity(grasper.latest().joints, rates, d_after, true).y();
    result.predicted += 0.5 * (w0 + w1) * kFrame;
    bool touched[2] = {false, false};
    bool sliding = false;
    for (const RollerContact& c : world.rollerContacts()) {
      touched[robot::index(c.side)] = true;
      sliding = sliding || c.slip.norm() > 0.2 * surface_speed;
    }
    result.held = result.held && touched[0] && touched[1];
    sliding_frames += sliding ? 1 : 0;
  }
  result.turned = turned.y();
  result.off_axis = std::max(std::abs(turned.x()), std::abs(turned.z()));
  result.slip_share = static_cast<double>(sliding_frames) / frames;
  return result;
}

void expectRolled(const LumpyRoll& r, const char* name) {
  std::printf(
      "%s: turned %.1f deg, no-slip kinematics %.1f deg, off-axis %.1f deg, sliding in %.0f %% "
      "of frames, %s\n",
      name, r.turned * kDegPerRad, r.predicted * kDegPerRad, r.off_axis * kDegPerRad,
      100.0 * r.slip_share, r.held ? "held" : "dropped");
  EXPECT_TRUE(r.held);
  // The half-separation model takes the contacts on the grasp axis; on a lumpy object they
  // wander off it by up to the object's rounding, a few millimetres of the 12-25 mm
  // half-widths, so the rate may differ by about a fifth. Slipping rollers turn it far less.
  EXPECT_NEAR(r.turned / r.predicted, 1.0, 0.2);
  EXPECT_LT(r.off_axis * kDegPerRad, 10.0);
  EXPECT_LT(r.slip_share, 0.1);
}

// The hand <- object rotation of the evaluation's grasp grid (evaluation::initialGraspInHand):
// grasp 0, the section axis 15 degrees from vertical.
const Eigen::Quaterniond kGrasp0(0.70105738464997802, -0.70105738464997791, -0.09229595564125731,
                                 0.092295955641257296);
TEST(SimbodyLumpyRoll, ObjectZeroFromGraspZeroTurnsAtTheRollingRate) {
  expectRolled(roll(0, kGrasp0), "object 0, grasp 0");
}

}  // namespace
}  // namespace tactex::sim
