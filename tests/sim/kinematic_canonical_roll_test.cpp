// Rolling the canonical objects in the kinematic world: with the fingers servoed closed the
// grasp holds and each object turns at the no-slip rate of its own contact geometry, computed
// here independently from the mesh vertices; with the finger setpoints left where placement
// put them (initial_squeeze inside the first contact), an object whose width across the grasp
// shrinks by more than the squeeze leaves the grasp (the spring no longer pushes), and the
// kinematic mode, which has no free flight, leaves it where it was let go.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::sim {
namespace {

const robot::GripperModel kModel{};
const KinematicOptions kOptions{};
constexpr double kRollRate = M_PI;  // rad/s: one roller revolution in 2 s
constexpr double kPeriod = 0.01;    // s per frame
constexpr int kFrames = 200;        // one roller revolution

WorldConfig quietConfig() {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  config.depth_noise_sigma = 0.0;
  return config;
}

// Turn about -y (the rolling direction of equal roll rates at pitch 0) from one pose to the next.
double turnAboutMinusY(const Eigen::Quaterniond& now, const Eigen::Quaterniond& previous) {
  Eigen::Quaterniond step = now * previous.inverse();
  if (step.w() < 0.0) step.coeffs() = -step.coeffs();  // q and -q are the same rotation
  return 2.0 * std::atan2(-step.y(), step.w());
}

// No-slip rate per unit roller surface speed at an in-hand pose (pitch 0: roller axes along
// hand y in the plane z = 0): each roller touches where it first meets the object sliding in
// along x (vertex support, |z| <= rho, within the roller length), and only the roller surface
// velocity across the grasp axis, r w cos(phi), turns the object: omega (x_R - x_L) =
// r w (cos L + cos R).
double noSlipRatePerSurfaceSpeed(const geometry::TriangleMesh& mesh,
                                 const Eigen::Isometry3d& pose) {
  const double rho = kModel.roller_radius - kOptions.gel_indentation;
  double left = INFINITY, right = -INFINITY, left_x = 0.0, right_x = 0.0;
  double left_cos = 1.0, right_cos = 1.0;
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    const Eigen::Vector3d p = pose * mesh.vertices.col(i);
    if (std::abs(p.z()) > rho || std::abs(p.y()) > 0.5 * kModel.roller_length) continue;
    const double reach = std::sqrt(rho * rho - p.z() * p.z());
    if (p.x() - reach < left) left = p.x() - reach, left_x = p.x(), left_cos = reach / rho;
    if (p.x() + reach > right) right = p.x() + reach, right_x = p.x(), right_cos = reach / rho;
  }
  return (left_cos + right_cos) / (right_x - left_x);
}

struct Roll {
  double turned = 0.0;     // rad about -y, accumulated frame by frame
  double predicted = 0.0;  // rad, the no-slip rate integrated along the visited poses
  double last_half = 0.0;  // rad turned over the second half
  std::array<double, 2> final_fingers{};
};

Roll rollOneRevolution(KinematicWorld& world) {
  const geometry::TriangleMesh& mesh = world.oracle().objectMesh();
  robot::JointRates rates;
  rates.roll = {kRollRate, kRollRate};
  world.grasper().commandJointRates(rates);
  const double surface_speed = kModel.roller_radius * kRollRate;
  Eigen::Isometry3d previous = world.oracle().objectInHand();
  double previous_rate = noSlipRatePerSurfaceSpeed(mesh, previous);
  Roll roll;
  for (int i = 0; i < kFrames; ++i) {
    const robot::SensorFrame& frame = world.grasper().step(kPeriod);
    const Eigen::Isometry3d now = world.oracle().objectInHand();
    const double rate = noSlipRatePerSurfaceSpeed(mesh, now);
    const double turned =
        turnAboutMinusY(Eigen::Quaterniond(now.linear()), Eigen::Quaterniond(previous.linear()));
    roll.turned += turned;
    if (i >= kFrames / 2) roll.last_half += turned;
    roll.predicted += 0.5 * (rate + previous_rate) * surface_speed * kPeriod;  // trapezoid
    roll.final_fingers = {frame.joints[robot::kLeftFinger], frame.joints[robot::kRightFinger]};
    previous = now;
    previous_rate = rate;
  }
  return roll;
}

// Objects 0, 1, 2 and 4 narrow across the grasp by more than 2 x initial_squeeze within a
// revolution (with the placement setpoints they leave the grasp), so the fingers must follow.
TEST(KinematicCanonicalRollTest, HeldGraspTurnsEachObjectAtItsNoSlipRate) {
  for (int index = 0; index < 5; ++index) {
    const InsertionTask task = canonicalTask(index);
    KinematicWorld world(quietConfig(), task.mesh, Eigen::Quaterniond::Identity());
    for (robot::Side side : robot::kBothSides) {
      world.grasper().commandFingerSetpoint(side, kModel.limits.finger_min);
    }
    const Roll roll = rollOneRevolution(world);
    // The reference differs from the world only by its vertex support (the world's is exact
    // on the faces: the contact moves by a fraction of an edge) and by the trapezoid rule
    // where another lobe takes over a contact within a frame (up to half a frame's turn,
    // ~0.02 rad of ~6 rad, per take-over). Measured on the earlier canonical set: within
    // 0.05 %; 2 % leaves room for a few take-overs. A grasp that lost the object falls short by the
    // whole remaining turn (objects 0, 2, 5, 6, 8, 9 and 13 stop after 0.4-1.3 rad with the
    // placement setpoints).
    EXPECT_GT(roll.predicted, 4.0) << "object " << index;  // r w T / (half width ~ 20 mm) ~ 6
    EXPECT_NEAR(roll.turned / roll.predicted, 1.0, 0.02)
        << "object " << index << ": turned " << roll.turned << " rad, no-slip " << roll.predicted;
    EXPECT_GT(roll.last_half, 0.4 * roll.predicted) << "object " << index;
  }
}

TEST(KinematicCanonicalRollTest, ObjectNarrowerThanTheFingerSetpointLeavesTheGrasp) {
  // Object 0 from the identity: left at the placement setpoints, the rollers turn it by about
  // 1.1 rad before its width across the grasp shrinks by more than the squeeze (objects 2, 5,
  // 6, 8, 9 and 13 leave too; the others stay held through the revolution).
  const InsertionTask task = canonicalTask(0);
  KinematicWorld world(quietConfig(), task.mesh, Eigen::Quaterniond::Identity());
  const double setpoint =
      world.grasper().latest().joints[robot::kLeftFinger] - kOptions.initial_squeeze;
  const Roll roll = rollOneRevolution(world);
  // Released: the fingers rest at their setpoints and the object turns no further.
  for (double finger : roll.final_fingers)
    EXPECT_NEAR(finger, setpoint, 1e-12);
  EXPECT_LT(std::abs(roll.last_half), 1e-9);
  EXPECT_LT(roll.turned, 0.5 * 2.0 * M_PI);
}

}  // namespace
}  // namespace tactex::sim
