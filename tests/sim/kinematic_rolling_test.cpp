// Rolling in the kinematic world against independent predictions: a sphere's turn from its
// analytic contact geometry, a box's turn from a separately integrated support function, and
// the slip model's share.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::sim {
namespace {

const robot::GripperModel kModel{};
const KinematicOptions kOptions{};
constexpr double kRollRate = M_PI;  // rad/s: one roller revolution in 2 s
constexpr double kRevolution = 2.0;

WorldConfig quietConfig() {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  config.depth_noise_sigma = 0.0;
  return config;
}

struct Turn {
  Eigen::Quaterniond rotation;  // hand frame, end relative to start
  double about_minus_y = 0.0;   // rad, accumulated frame by frame (no wrapping)
};

// Rolls both rollers one revolution and returns the object's turn.
Turn rollOneRevolution(KinematicWorld& world) {
  const Eigen::Quaterniond start(world.oracle().objectInHand().linear());
  robot::JointRates rates;
  rates.roll = {kRollRate, kRollRate};
  world.grasper().commandJointRates(rates);
  const int frames = static_cast<int>(std::lround(kRevolution / 0.01));
  Turn turn;
  Eigen::Quaterniond previous = start;
  for (int i = 0; i < frames; ++i) {
    world.grasper().step(0.01);
    const Eigen::Quaterniond now(world.oracle().objectInHand().linear());
    Eigen::Quaterniond step = now * previous.inverse();
    if (step.w() < 0.0) step.coeffs() = -step.coeffs();  // q and -q are the same rotation
    turn.about_minus_y += 2.0 * std::atan2(-step.y(), step.w());
    previous = now;
  }
  turn.rotation = previous * start.inverse();
  return turn;
}

// Sphere centred `hang` below the axes plane: each contact lies on the line from the centre to
// a roller axis, at x = R cos(alpha) with sin(alpha) = hang / (R + rho).
struct SphereGrasp {
  double radius;
  double rho = kModel.roller_radius - kOptions.gel_indentation;
  double alpha() const { return std::asin(kOptions.hang_below_axes / (radius + rho)); }
  double halfSeparation() const { return radius * std::cos(alpha()); }
  double axisDistance() const { return (radius + rho) * std::cos(alpha()); }
};

TEST(KinematicRollingTest, SphereTurnsByTheRollingPrediction) {
  const double radius = 0.015;
  const geometry::TriangleMesh sphere = geometry::sphereMesh(radius, 4);
  KinematicWorld world(quietConfig(), sphere, Eigen::Quaterniond::Identity());
  const SphereGrasp grasp{radius};
  // Faceting moves the mesh inward by at most this much, which bounds every geometric error.
  const double facet_gap = radius - test::inscribedRadius(sphere);
  EXPECT_NEAR(world.grasper().latest().joints[robot::kLeftFinger],
              grasp.axisDistance() - kModel.finger_offset, 1.5 * facet_gap);

  const Eigen::Quaterniond turn = rollOneRevolution(world).rotation;
  // Each contact lies on the line of centres, where the sphere's surface moves at omega R and
  // the roller's at r w, both along the same tangent: no slip means omega = r w / R about the
  // roller axis (hand y), whatever the hang (the contacts' offset d = R cos(alpha) along the
  // grasp axis alone would overstate it by 1 / cos(alpha)).
  const double predicted = kModel.roller_radius * kRollRate * kRevolution / radius;
  const Eigen::AngleAxisd expected(-predicted, Eigen::Vector3d::UnitY());
  const double tolerance = predicted * 1.5 * facet_gap / grasp.halfSeparation() + 1e-6;
  EXPECT_GT(
      std::abs(predicted - kModel.roller_radius * kRollRate * kRevolution / grasp.halfSeparation()),
      3.0 * tolerance);  // the hang is large enough for the test to tell the two apart
  EXPECT_LT(turn.angularDistance(Eigen::Quaterniond(expected)), tolerance)
      << "predicted " << predicted << " rad";

  // The contacts stay centred (the centroid to within the faceting) and the gel reads the preload
  // indentation at each contact (less by at most the cap's fall-off to the nearest pixel, ~0.02 mm
  // here).
  EXPECT_NEAR(world.oracle().objectInHand().translation().x(), 0.0, facet_gap);
  for (const robot::TactileMap& map : world.grasper().latest().tactile) {
    EXPECT_GT(map.contactPixelCount(), 10);
    EXPECT_LE(map.depth.maxCoeff(), kOptions.gel_indentation + 1.5 * facet_gap);
    EXPECT_GE(map.depth.maxCoeff(), kOptions.gel_indentation - 3e-5);
  }
}

// The object's rate per unit roller surface speed (r w) for both rollers at the same rate: no
// slip at both contacts with the fingers free along x gives omega (x_R - x_L) = r w (cos L +
// cos R), where x is each contact's position along the grasp axis and cos the cosine of its
// angle on the roller circle from that axis (only the roller surface velocity across the axis
// turns the object; the finger takes up the rest).
double rollingRatePerSurfaceSpeed(double left_x, double left_cos, double right_x,
                                  double right_cos) {
  return (left_cos + right_cos) / (right_x - left_x);
}

// Independent support of a rectangle (half extents a along x, c along z, centred `hang` below
// the axes, turned by theta about -y) against the two roller circles, by dense sampling of
// its outline: returns the rolling rate per unit roller surface speed at that pose.
double rectangleRollingRate(double a, double c, double theta) {
  const double rho = kModel.roller_radius - kOptions.gel_indentation;
  const double h = kOptions.hang_below_axes;
  double best_left = INFINITY, best_right = -INFINITY, left_x = 0.0, right_x = 0.0;
  double left_cos = 1.0, right_cos = 1.0;
  const int samples = 1500;
  auto visit = [&](double x0, double z0) {
    // Rotation by -theta about y: x' = cos x - sin z, z' = sin x + cos z.
    const double x = std::cos(theta) * x0 - std::sin(theta) * z0;
    const double z = std::sin(theta) * x0 + std::cos(theta) * z0 - h;
    if (std::abs(z) > rho) return;
    const double reach = std::sqrt(rho * rho - z * z);
    if (x - reach < best_left) best_left = x - reach, left_x = x, left_cos = reach / rho;
    if (x + reach > best_right) best_right = x + reach, right_x = x, right_cos = reach / rho;
  };
  for (int i = 0; i <= samples; ++i) {
    const double s = -1.0 + 2.0 * i / samples;
    visit(s * a, -c);
    visit(s * a, c);
    visit(-a, s * c);
    visit(a, s * c);
  }
  return rollingRatePerSurfaceSpeed(left_x, left_cos, right_x, right_cos);
}

TEST(KinematicRollingTest, BoxTurnsByTheIntegratedRollingPrediction) {
  const double a = 0.012, c = 0.009;
  KinematicWorld world(quietConfig(), geometry::boxMesh(2.0 * Eigen::Vector3d(a, 0.015, c), 2),
                       Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond turn = rollOneRevolution(world).rotation;

  // The contacts move as corners pass the rollers: integrate dtheta/dt = r w k(theta) (RK4).
  const int steps = 2000;
  const double dt = kRevolution / steps;
  const double rate = kModel.roller_radius * kRollRate;
  double theta = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double k1 = rate * rectangleRollingRate(a, c, theta);
    const double k2 = rate * rectangleRollingRate(a, c, theta + 0.5 * dt * k1);
    const double k3 = rate * rectangleRollingRate(a, c, theta + 0.5 * dt * k2);
    const double k4 = rate * rectangleRollingRate(a, c, theta + dt * k3);
    theta += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
  }
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()));
  // The world holds the contacts for one 10 ms frame (first order in the frame period); the
  // issue asks for 5 degrees, the scheme stays well inside 1.
  EXPECT_LT(turn.angularDistance(expected), 1.0 * M_PI / 180.0) << "predicted " << theta;
  // A constant rate would be off: the contacts move between the faces and the corner reach.
  EXPECT_GT(std::abs(theta - rate * kRevolution * rectangleRollingRate(a, c, 0.0)), 0.1);
}

TEST(KinematicRollingTest, SlipFractionReducesTheTurn) {
  const double radius = 0.015;
  const geometry::TriangleMesh sphere = geometry::sphereMesh(radius, 3);
  WorldConfig no_slip = quietConfig();
  WorldConfig slipping = quietConfig();
  slipping.slip.fraction = 0.25;
  KinematicWorld ideal(no_slip, sphere, Eigen::Quaterniond::Identity());
  KinematicWorld slipped(slipping, sphere, Eigen::Quaterniond::Identity());
  const double full = rollOneRevolution(ideal).about_minus_y;
  const double reduced = rollOneRevolution(slipped).about_minus_y;
  // The two runs pass the facets at different orientations, so d agrees to the faceting.
  const double facet_share = (radius - test::inscribedRadius(sphere)) / radius;
  EXPECT_NEAR(reduced, (1.0 - 0.25) * full, 2.0 * facet_share * std::abs(full))
      << "no-slip turn " << full;

  // Noisy slip: the total turn scatters by sigma * turn / sqrt(frames) around the mean share.
  WorldConfig noisy = slipping;
  noisy.slip.noise_sigma = 0.1;
  noisy.seed = 99;
  KinematicWorld wobbly(noisy, sphere, Eigen::Quaterniond::Identity());
  const double noisy_turn = rollOneRevolution(wobbly).about_minus_y;
  const double spread = 0.1 * full / std::sqrt(200.0);
  EXPECT_NEAR(noisy_turn, 0.75 * full, 5.0 * std::abs(spread));
  EXPECT_GT(std::abs(noisy_turn - 0.75 * full), 1e-6);  // the noise does act
}

}  // namespace
}  // namespace tactex::sim
