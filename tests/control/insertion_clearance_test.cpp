#include "tactex/control/insertion_clearance.hpp"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "robot/rectangle_radii.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/robot/hole_plate_mesh.hpp"

namespace tactex::control {
namespace {

// Chord error of a regular polygon inscribed in a circle: how far its edges fall inside.
double chordError(double radius, int segments) {
  return radius * (1.0 - std::cos(M_PI / segments));
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fclModel(const geometry::TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points;
  for (int i = 0; i < mesh.vertexCount(); ++i)
    points.emplace_back(mesh.vertices.col(i));
  std::vector<fcl::Triangle> triangles;
  for (int f = 0; f < mesh.faceCount(); ++f)
    triangles.emplace_back(mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f));
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

robot::HolePlate circularPlate(double radius, int samples) {
  robot::HolePlate plate;
  plate.thickness = 0.01;
  plate.hole = robot::HoleContour::circle(radius, samples);
  return plate;
}

TEST(InsertionClearance, CylinderThroughCircularHoleMatchesTheAnalyticClearance) {
  constexpr int kCylinderSegments = 48;
  constexpr int kHoleSamples = 360;
  for (double cylinder_radius : {0.008, 0.010, 0.0115}) {
    const double hole_radius = 0.012;
    const auto cylinder = geometry::cylinderMesh(cylinder_radius, 0.03, kCylinderSegments);
    const ClearanceReport report = checkInsertionClearance(
        cylinder, Eigen::Quaterniond::Identity(), circularPlate(hole_radius, kHoleSamples));
    ASSERT_TRUE(report.passes) << cylinder_radius;
    const double tolerance =
        chordError(hole_radius, kHoleSamples) + chordError(cylinder_radius, kCylinderSegments);
    EXPECT_NEAR(report.min_clearance, hole_radius - cylinder_radius, tolerance + 1e-9);
    EXPECT_EQ(report.interference_depth, 0.0);
  }
}

TEST(InsertionClearance, OffAxisCylinderLosesClearanceOnOneSide) {
  const auto cylinder = geometry::cylinderMesh(0.010, 0.03, 64);
  ClearanceOptions options;
  options.lateral_offset = {0.0012, 0.0};
  const ClearanceReport report = checkInsertionClearance(cylinder, Eigen::Quaterniond::Identity(),
                                                         circularPlate(0.012, 360), options);
  ASSERT_TRUE(report.passes);
  EXPECT_NEAR(report.min_clearance, 0.002 - 0.0012,
              chordError(0.012, 360) + chordError(0.010, 64) + 1e-9);
}

TEST(InsertionClearance, OversizedCylinderReportsItsInterferenceDepth) {
  const ClearanceOptions options;
  const auto cylinder = geometry::cylinderMesh(0.014, 0.03, 64);
  const ClearanceReport report = checkInsertionClearance(cylinder, Eigen::Quaterniond::Identity(),
                                                         circularPlate(0.012, 360), options);
  EXPECT_FALSE(report.passes);
  // Vertices of the cylinder lie on r = 14 mm; the dilated hole's chords sit inside its
  // nominal radius by the chord error.
  EXPECT_NEAR(report.interference_depth, 0.002,
              chordError(0.014, 360) + chordError(0.014, 64) + options.depth_resolution);
}

TEST(InsertionClearance, AHoleNearThePlatesRimGrowsOnlyAsFarAsTheRim) {
  // A 32 mm hole in the default plate leaves 48 mm to the rim, less than the 50 mm the
  // bisection may grow a hole by: a cylinder of 85 mm jams even then, and reports that room
  // instead of asking for a plate mesh whose hole crosses the rim.
  const robot::HolePlate plate = circularPlate(0.032, 360);
  const double room = plate.rimRadius(0.0) - 0.032;
  ASSERT_LT(room, ClearanceOptions{}.max_depth);
  const auto cylinder = geometry::cylinderMesh(0.085, 0.03, 64);
  const ClearanceReport report =
      checkInsertionClearance(cylinder, Eigen::Quaterniond::Identity(), plate);
  EXPECT_FALSE(report.passes);
  EXPECT_NEAR(report.interference_depth, room, 1e-4);
  // One that the grown hole lets through still gets its own depth.
  const ClearanceReport smaller = checkInsertionClearance(geometry::cylinderMesh(0.040, 0.03, 64),
                                                          Eigen::Quaterniond::Identity(), plate);
  EXPECT_NEAR(smaller.interference_depth, 0.008,
              chordError(0.040, 360) + chordError(0.040, 64) + ClearanceOptions{}.depth_resolution);
}

TEST(InsertionClearance, OrientationDecides) {
  // A 10 x 10 x 40 mm bar passes a 12 mm hole upright and jams lying down.
  const auto bar = geometry::boxMesh(Eigen::Vector3d(0.010, 0.010, 0.040));
  const robot::HolePlate plate = circularPlate(0.012, 360);
  const ClearanceReport upright =
      checkInsertionClearance(bar, Eigen::Quaterniond::Identity(), plate);
  EXPECT_TRUE(upright.passes);
  // Corner of the 10 mm square at r = 7.07 mm: clearance about 12 - 7.07 mm.
  EXPECT_NEAR(upright.min_clearance, 0.012 - 0.005 * std::sqrt(2.0), chordError(0.012, 360) + 1e-9);
  const ClearanceReport lying = checkInsertionClearance(
      bar, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())), plate);
  EXPECT_FALSE(lying.passes);
  // The bar's 40 x 10 footprint has its corner at r = hypot(20, 5) mm.
  EXPECT_NEAR(lying.interference_depth, std::hypot(0.020, 0.005) - 0.012, 1e-4);
}

// The sweep measures each height's distance only against the smallest found so far (see
// sweep in insertion_clearance.cpp): it must report exactly the minimum of FCL's full distances
// over the swept heights, and the height where it lies.
TEST(InsertionClearance, TheClearanceIsTheExactMinimumOverTheSweptHeights) {
  const geometry::TriangleMesh ball = geometry::sphereMesh(0.009, 3);
  const robot::HolePlate plate = circularPlate(0.012, 180);
  const std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> ball_model = fclModel(ball);
  const std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> plate_model =
      fclModel(robot::holePlateMesh(plate));
  const Eigen::Quaterniond rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()))
          .normalized();
  for (const Eigen::Vector2d& offset :
       {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.0021, -0.001)}) {
    ClearanceOptions options;
    options.lateral_offset = offset;
    const ClearanceReport report = checkInsertionClearance(ball, rotation, plate, options);
    ASSERT_TRUE(report.passes);
    // The heights of the sweep (see ClearanceOptions): the object's rotated extent through the
    // slab, one step of margin on either side.
    Eigen::Isometry3d rotate = Eigen::Isometry3d::Identity();
    rotate.linear() = rotation.toRotationMatrix();
    const Eigen::AlignedBox3d bounds = ball.transformed(rotate).bounds();
    const double top = -bounds.min().z() + options.sweep_step;
    const double bottom = -plate.thickness - bounds.max().z() - options.sweep_step;
    const int steps = std::max(2, static_cast<int>(std::ceil((top - bottom) / options.sweep_step)));
    double nearest = std::numeric_limits<double>::infinity();
    double nearest_height = 0.0;
    const fcl::CollisionObjectd plate_object(plate_model, fcl::Transform3d::Identity());
    for (int i = 0; i <= steps; ++i) {
      const double z = top - (top - bottom) * i / steps;
      fcl::Transform3d pose = fcl::Transform3d::Identity();
      pose.linear() = rotation.toRotationMatrix();
      pose.translation() << offset, z;
      const fcl::CollisionObjectd moving(ball_model, pose);
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(&moving, &plate_object, request, result);
      if (result.min_distance < nearest) {
        nearest = result.min_distance;
        nearest_height = z;
      }
    }
    EXPECT_EQ(report.min_clearance, nearest);
    EXPECT_EQ(report.critical_height, nearest_height);
  }
}

// Off the hole axis the object reaches farther on one side: the bisection must measure the
// interference there (it checks only the plate faces within the object's reach of the axis).
TEST(InsertionClearance, AnOffAxisBarJamsByItsFarthestCorner) {
  const auto bar = geometry::boxMesh(Eigen::Vector3d(0.010, 0.010, 0.040));
  const robot::HolePlate plate = circularPlate(0.012, 360);
  ClearanceOptions options;
  options.lateral_offset = {0.003, 0.0};
  const ClearanceReport lying = checkInsertionClearance(
      bar, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())), plate,
      options);
  EXPECT_FALSE(lying.passes);
  // Lying, the bar's footprint is 10 mm along x by 40 along y; shifted 3 mm along x, its far
  // corners are at r = hypot(8, 20) mm.
  EXPECT_NEAR(lying.interference_depth, std::hypot(0.008, 0.020) - 0.012, 1e-4);
}

// A bar in a slot one size longer, turned by a few degrees about the insertion axis: its two
// far corners stick out of the slot's long sides by 20 sin(a) + 3 cos(a) - 3 mm (0.70 mm at
// 2 degrees), which is the distance the slot must grow by in every direction to let it pass.
// Along the ray through such a corner the slot is only 16.4 mm deep against the corner's
// 20.2 mm, so a radial dilation would have asked for 3.8 mm.
TEST(InsertionClearance, TheInterferenceIsTheDistanceTheOutlineReachesOutsideTheHole) {
  constexpr int kSamples = 720;
  constexpr double kHalfLength = 0.022;
  constexpr double kHalfWidth = 0.003;
  robot::HolePlate plate;
  plate.thickness = 0.01;
  plate.hole =
      robot::HoleContour::fromUniformRadii(test::rectangleRadii(kHalfLength, kHalfWidth, kSamples));
  const auto bar = geometry::boxMesh(Eigen::Vector3d(0.040, 0.006, 0.010));
  const double turn = 2.0 * M_PI / 180.0;
  const ClearanceReport report = checkInsertionClearance(
      bar, Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())), plate);
  ASSERT_FALSE(report.passes);
  // The grown slot's sides are straight between samples; its rounded ends lie 0.5 degree
  // chords inside their arcs, far from the corners that jam.
  EXPECT_NEAR(report.interference_depth,
              0.020 * std::sin(turn) + kHalfWidth * std::cos(turn) - kHalfWidth,
              ClearanceOptions{}.depth_resolution + 1e-6);
}

TEST(InsertionClearance, RejectsAnEmptyMesh) {
  EXPECT_THROW(
      (void)checkInsertionClearance(geometry::TriangleMesh{}, Eigen::Quaterniond::Identity(),
                                    circularPlate(0.012, 64)),
      std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
