// Back-projected tactile points lie on the true surface (closed-form ellipsoid), within the
// depth noise; normals follow the surface; saturated pixels are left out.
#include "tactex/estimation/reconstruction/tactile_patch.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "reconstruction/synthetic_scene.hpp"

namespace tactex::estimation {
namespace {

struct PatchErrors {
  int points = 0;
  double rms = 0.0;
  double max = 0.0;
  double worst_normal_angle = 0.0;  // rad, interior points only
};

PatchErrors backProjectAndCompare(double noise, double indentation) {
  const robot::GripperModel model;
  const test::Ellipsoid object;
  test::ScanSettings scan;
  scan.turn = 0.0;
  scan.depth_noise = noise;
  scan.indentation = indentation;
  scan.initial = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  const test::SyntheticScan frames = test::rollEllipsoid(model, object, scan, 9);
  const robot::SensorFrame& frame = frames.frames.front();
  const Eigen::Isometry3d object_from_hand = frames.object_in_hand.front().inverse();
  PatchErrors errors;
  double sum = 0.0;
  for (robot::Side side : robot::kBothSides) {
    TactilePatch patch;
    backProjectMap(model, side, frame.joints, frame.tactile[robot::index(side)], patch);
    for (int i = 0; i < patch.count; ++i) {
      const Eigen::Vector3d p = object_from_hand * patch.points.col(i);
      const double distance = std::abs(object.signedDistance(p));
      sum += distance * distance;
      errors.max = std::max(errors.max, distance);
      const Eigen::Vector3d true_normal =
          p.cwiseQuotient(object.semi_axes.cwiseProduct(object.semi_axes)).normalized();
      const Eigen::Vector3d normal = object_from_hand.linear() * patch.normals.col(i);
      errors.worst_normal_angle = std::max(
          errors.worst_normal_angle, std::acos(std::clamp(normal.dot(true_normal), -1.0, 1.0)));
      EXPECT_LT(patch.depth[i], model.sensor.gel_thickness);
    }
    errors.points += patch.count;
  }
  errors.rms = std::sqrt(sum / std::max(1, errors.points));
  return errors;
}

TEST(BackProjection, NoiseFreePointsLieOnTheSurface) {
  const PatchErrors errors = backProjectAndCompare(0.0, 0.0012);
  ASSERT_GT(errors.points, 100);
  EXPECT_LT(errors.max, 1e-6);  // float depths, first-order distance: far below a micron
  // Grid normals from central differences on a surface of >= 9 mm curvature radius.
  EXPECT_LT(errors.worst_normal_angle, 0.1);
}

TEST(BackProjection, NoisyPointsLieOnTheSurfaceWithinTheNoise) {
  const double sigma = 1e-4;
  const PatchErrors errors = backProjectAndCompare(sigma, 0.0012);
  ASSERT_GT(errors.points, 100);
  // Depth noise acts along the pixel ray, at most sigma along the surface normal.
  EXPECT_LT(errors.rms, 1.2 * sigma);
  EXPECT_LT(errors.max, 5.0 * sigma);
}

TEST(BackProjection, SaturatedPixelsAreLeftOut) {
  // Pressed 4 mm into a 3 mm gel: the centre saturates; what remains is still on the surface.
  const PatchErrors errors = backProjectAndCompare(0.0, 0.004);
  ASSERT_GT(errors.points, 50);
  EXPECT_LT(errors.max, 1e-6);
}

}  // namespace
}  // namespace tactex::estimation
