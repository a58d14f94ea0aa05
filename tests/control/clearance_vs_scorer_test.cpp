// The FCL clearance check before inserting and the fit scorer's orientation score describe the
// same thing: by how much the object's outline along the insertion axis clears (or exceeds)
// the hole. Both are run here on one polyhedron, the zero-variance belief of a box (the
// star-shaped mesh over the scorer's direction grid, vertex i at the box's radius along grid
// direction i), so the shape itself cannot differ between them.
//
// What should agree, and why. For a circular hole of radius R and the object's origin on the
// hole axis:
//  - S_ori = min_k (R - r_outline(theta_k)) = R - r_max, where r_max is the largest distance of
//    any surface point from the axis (the contour takes the largest radius over each bin, so
//    the bin resolution drops out for a hole of constant radius).
//  - FCL's interference depth is the least distance the hole must grow by (for a circle, its
//    radius) to let the object through, r_max - R: it should equal -S_ori when S_ori < 0.
//  - FCL's clearance is a 3D minimum distance, but every object point passes through the
//    plate's slab during the sweep, and a point at distance r from the axis inside the slab is
//    R - r from the wall (points above or below the slab are farther from the plate's edges):
//    so the minimum is R - r_max = S_ori when S_ori > 0.
// For a hole that is not circular the two differ in a principled way (a 3D perpendicular
// distance against a radial margin at bin centres), which is why only the circular hole is
// compared exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "scoring/test_shapes.hpp"
#include "tactex/control/insertion_clearance.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"

namespace tactex::control {
namespace {

constexpr double kHoleRadius = 0.012;
constexpr int kHoleSamples = 720;
const Eigen::Vector3d kBoxHalf(0.006, 0.009, 0.020);

// The belief's surface as a triangle mesh: what the scorer cuts sections from.
geometry::TriangleMesh beliefMesh(const estimation::SurfaceSamples& samples) {
  geometry::TriangleMesh mesh;
  const estimation::DirectionGrid& grid = *samples.grid;
  mesh.vertices = grid.directions() * samples.radius.col(0).asDiagonal();
  mesh.faces = grid.triangles();
  return mesh;
}

Eigen::Matrix3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(ClearanceVersusScorer, FclClearanceAndInterferenceMatchTheOrientationScore) {
  const auto grid =
      std::make_shared<const estimation::DirectionGrid>(estimation::DirectionGrid::latLong(64, 32));
  const estimation::SurfaceSamples belief = estimation::testing::exactSamples(
      grid, [](const Eigen::Vector3d& d) { return estimation::testing::boxRadius(kBoxHalf, d); },
      1);
  const geometry::TriangleMesh mesh = beliefMesh(belief);

  // Upright (clears by about R - 10.8 mm), a slight tilt that still clears, tilts that jam by
  // 0.7 mm up to 9 mm, and a skew tilt.
  const std::vector<Eigen::Matrix3d> orientations = {
      Eigen::Matrix3d::Identity(),
      rotation(0.03, Eigen::Vector3d::UnitX()),
      rotation(0.15, Eigen::Vector3d::UnitY()),
      rotation(0.35, Eigen::Vector3d::UnitX()),
      rotation(1.0, Eigen::Vector3d(1, 1, 0)),
      rotation(0.5 * M_PI, Eigen::Vector3d::UnitX()),
  };
  // Against the hole itself (a success error of 0: the paper's eq. 3), as FCL measures it.
  estimation::ScoringOptions against_the_hole;
  against_the_hole.success_error = 0.0;
  estimation::FitScorer scorer(robot::HoleContour::circle(kHoleRadius, kHoleSamples), grid,
                               estimation::OrientationGrid::fromTilts(orientations, 1),
                               against_the_hole);
  const estimation::OrientationScores scores = scorer.scoreOrientations(belief);

  robot::HolePlate plate;
  plate.hole = robot::HoleContour::circle(kHoleRadius, kHoleSamples);
  ClearanceOptions options;
  options.depth_resolution = 1e-6;  // a micrometre, so the comparison is tight
  // The hole polygon's chords lie inside the circle by R (1 - cos(pi / n)) (0.1 um), and the
  // dilated holes of the bisection too; the bisection stops within depth_resolution; the
  // scorer keeps per-sample scores in float (about 1e-9 m here) and its hole radii come from
  // the same polygon at bin centres. The sum, with a micrometre for float rounding of the
  // bin-boundary crossings:
  const double chord = kHoleRadius * (1.0 - std::cos(M_PI / kHoleSamples));
  const double tolerance = 2.0 * chord + options.depth_resolution + 1e-6;

  int passing = 0;
  int jamming = 0;
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    const double s_ori = scores.mean[static_cast<int>(i)];
    const ClearanceReport report =
        checkInsertionClearance(mesh, Eigen::Quaterniond(orientations[i]), plate, options);
    const double fcl_margin = report.passes ? report.min_clearance : -report.interference_depth;
    std::printf("orientation %zu: S_ori %+.4f mm, FCL %s %.4f mm\n", i, s_ori * 1e3,
                report.passes ? "clearance" : "interference",
                (report.passes ? report.min_clearance : report.interference_depth) * 1e3);
    // Same sign: FCL passes exactly where the scorer predicts no insertion error (no case sits
    // within the tolerance of zero).
    ASSERT_GT(std::abs(s_ori), tolerance) << "orientation " << i << " is too close to call";
    EXPECT_EQ(report.passes, s_ori > 0.0) << "orientation " << i;
    EXPECT_NEAR(fcl_margin, s_ori, tolerance) << "orientation " << i;
    (report.passes ? passing : jamming) += 1;
  }
  // The set covers both outcomes.
  EXPECT_GE(passing, 1);
  EXPECT_GE(jamming, 3);
}

}  // namespace
}  // namespace tactex::control
