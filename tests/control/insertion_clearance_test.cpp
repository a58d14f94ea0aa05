#include "tactex/control/insertion_clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::control {
namespace {

// Chord error of a regular polygon inscribed in a circle: how far its edges fall inside.
double chordError(double radius, int segments) {
  return radius * (1.0 - std::cos(M_PI / segments));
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

TEST(InsertionClearance, RejectsAnEmptyMesh) {
  EXPECT_THROW(
      (void)checkInsertionClearance(geometry::TriangleMesh{}, Eigen::Quaterniond::Identity(),
                                    circularPlate(0.012, 64)),
      std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
