// PCL point-to-plane ICP on tactile patches of the closed-form scene: recovery of a known
// motion, recentring, degenerate geometry keeping the seed, and rejection.
#include "tactex/estimation/reconstruction/patch_registration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "reconstruction/synthetic_scene.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"

namespace tactex::estimation {
namespace {

constexpr double kDegree = M_PI / 180.0;

using test::StackedPatches;

// Both rollers' patches of the ellipsoid at `hand_from_object`, stacked (hand frame).
StackedPatches scanAt(const robot::GripperModel& model, const test::Ellipsoid& object,
                      const Eigen::Isometry3d& hand_from_object, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  robot::JointVector joints = robot::JointVector::Zero();
  for (robot::Side side : robot::kBothSides) {
    const Eigen::Vector3d outward =
        hand_from_object.linear().transpose() * Eigen::Vector3d(robot::sign(side), 0, 0);
    const double extent =
        object.support(outward) + robot::sign(side) * hand_from_object.translation().x();
    joints[robot::fingerJoint(side)] = extent + model.roller_radius - 0.0012 - model.finger_offset;
  }
  StackedPatches stacked;
  for (robot::Side side : robot::kBothSides) {
    robot::TactileMap map;
    test::renderMap(model, side, joints, object, hand_from_object, noise, rng, map);
    TactilePatch patch;
    backProjectMap(model, side, joints, map, patch);
    stacked.append(patch);
  }
  return stacked;
}

Eigen::Isometry3d rotationAboutY(double angle) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return motion;
}

TEST(PatchRegistration, RecoversATurnOfTheEllipsoid) {
  const robot::GripperModel model;
  const test::Ellipsoid object;
  const Eigen::Isometry3d before = rotationAboutY(0.5);
  const Eigen::Isometry3d after = rotationAboutY(0.5 + 3.0 * kDegree);
  const StackedPatches target = scanAt(model, object, before, 0.0, 1);
  const StackedPatches source = scanAt(model, object, after, 0.0, 2);
  PatchRegistration registration;
  registration.setTarget(target.points, target.normals);
  // Seed: odometry that missed a third of the turn.
  const Eigen::Isometry3d truth = before * after.inverse();
  const Eigen::Isometry3d seed = rotationAboutY(-2.0 * kDegree);
  const RegistrationResult result = registration.align(source.points, source.normals, seed);
  const double error =
      geometry::rotationAngle((result.target_from_source * truth.inverse()).linear()) / kDegree;
  EXPECT_NE(result.status, RegistrationStatus::kRejected) << result.reason;
  EXPECT_LT(error, 0.1);
  EXPECT_LT(result.rms_residual, 5e-5);  // noise-free: only discretization remains
}

TEST(PatchRegistration, RecoversTheTurnAllAroundTheEllipsoid) {
  // Every 10 degrees of a revolution, noise-free: a 3 degree turn seeded 10% off (slip).
  // Near the axis ends the turn is observable only through second-order shape changes, so
  // this is where a broken registration would show.
  const robot::GripperModel model;
  const test::Ellipsoid object;
  for (int degrees = 0; degrees < 360; degrees += 10) {
    const Eigen::Isometry3d before = rotationAboutY(degrees * kDegree);
    const Eigen::Isometry3d after = rotationAboutY((degrees + 3.0) * kDegree);
    const StackedPatches target = scanAt(model, object, before, 0.0, 1);
    const StackedPatches source = scanAt(model, object, after, 0.0, 2);
    PatchRegistration registration;
    registration.setTarget(target.points, target.normals);
    const Eigen::Isometry3d truth = before * after.inverse();
    const RegistrationResult result =
        registration.align(source.points, source.normals, rotationAboutY(-3.3 * kDegree));
    EXPECT_NE(result.status, RegistrationStatus::kRejected) << degrees << ": " << result.reason;
    EXPECT_LT(geometry::rotationAngle((result.target_from_source * truth.inverse()).linear()),
              0.1 * kDegree)
        << degrees;
  }
}

TEST(PatchRegistration, PatchesThatDoNotOverlapAreRejectedWithoutConsoleOutput) {
  // The source lies 10 mm beside the target, beyond both correspondence distances: ICP finds no
  // pairs. The result says so; PCL's own console message must not reach the user.
  if (std::getenv("PCL_VERBOSITY_LEVEL") != nullptr) {
    GTEST_SKIP() << "PCL_VERBOSITY_LEVEL asks for PCL's console messages";
  }
  const robot::GripperModel model;
  const test::Ellipsoid object;
  const StackedPatches target = scanAt(model, object, rotationAboutY(0.5), 0.0, 1);
  Eigen::Matrix3Xd source = target.points;
  source.row(2).array() += 0.01;
  testing::internal::CaptureStderr();
  PatchRegistration registration;
  registration.setTarget(target.points, target.normals);
  const RegistrationResult result =
      registration.align(source, target.normals, Eigen::Isometry3d::Identity());
  const std::string console = testing::internal::GetCapturedStderr();
  EXPECT_EQ(result.status, RegistrationStatus::kRejected);
  EXPECT_STRNE(result.reason, "");
  EXPECT_EQ(console, "");
}

}  // namespace
}  // namespace tactex::estimation
