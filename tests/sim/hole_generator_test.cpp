#include "tactex/sim/hole_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/object_generator.hpp"

namespace tactex::sim {
namespace {

constexpr double kMm = 1e-3;

TEST(HoleGenerator, TargetOrientationScoresExactlyTheClearance) {
  const geometry::TriangleMesh mesh = generateObject(21);
  std::mt19937_64 rng(4);
  for (const double clearance : {0.5 * kMm, 1.0 * kMm, 2.0 * kMm}) {
    const Eigen::Matrix3d target = uniformRotation(rng).toRotationMatrix();
    HoleOptions options;
    options.clearance = clearance;
    const robot::HoleContour hole = makeHole(mesh, target, options);
    EXPECT_EQ(hole.size(), 360);
    EXPECT_DOUBLE_EQ(hole.clearance(), clearance);
    InsertionErrorEvaluator evaluator(mesh, hole);
    // Never less than the clearance anywhere, and exactly it at the outline's farthest bin.
    EXPECT_NEAR(evaluator.orientationScore(target), clearance, 1e-12);
    const InsertionResult result = evaluator.evaluate(target);
    EXPECT_EQ(result.insertion_error, 0.0);
    EXPECT_GE(result.section_scores.minCoeff(), clearance - 1e-12);
  }
}

TEST(HoleGenerator, BoxHoleIsTheDilatedRectangle) {
  const double a = 15 * kMm, b = 6 * kMm, c = 1 * kMm;
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * Eigen::Vector3d(a, b, 10 * kMm));
  HoleOptions options;
  options.clearance = c;
  const robot::HoleContour hole = makeHole(box, Eigen::Matrix3d::Identity(), options);
  // Along the axes the sample takes the widest bin within one sample step: a / cos(1.25 deg).
  EXPECT_NEAR(hole.radiusAt(0.0), a / std::cos(1.25 * M_PI / 180) + c, 1e-9);
  EXPECT_NEAR(hole.radiusAt(M_PI / 2), b / std::cos(1.25 * M_PI / 180) + c, 1e-9);
  // At the corner's ray the hole reaches the corner plus the clearance.
  EXPECT_GE(hole.radiusAt(std::atan2(b, a)), std::hypot(a, b) + c - 1e-9);
}

TEST(HoleGenerator, SymmetricShapesDoNotGetAUniqueFamily) {
  // A box fits again when turned half a turn about the axis; so does an upright cylinder
  // turned by any angle.
  for (const geometry::TriangleMesh& mesh :
       {geometry::boxMesh(2.0 * Eigen::Vector3d(15 * kMm, 6 * kMm, 20 * kMm)),
        geometry::cylinderMesh(8 * kMm, 2.0 * 20 * kMm, 96)}) {
    const robot::HoleContour hole = makeHole(mesh, Eigen::Matrix3d::Identity());
    const FitFamilyReport report = checkFitFamily(mesh, hole, Eigen::Matrix3d::Identity());
    EXPECT_EQ(report.target_error, 0.0);
    EXPECT_FALSE(report.uniqueFamily());
    EXPECT_LT(report.closest_far_error, report.required_far_error);
    EXPECT_GT(report.closest_far_angle, 20.0 * M_PI / 180);
  }
}

TEST(HoleGenerator, FullScanFindsTheBoxHalfTurn) {
  const geometry::TriangleMesh box =
      geometry::boxMesh(2.0 * Eigen::Vector3d(15 * kMm, 6 * kMm, 20 * kMm));
  const robot::HoleContour hole = makeHole(box, Eigen::Matrix3d::Identity());
  FitFamilyOptions options;
  options.stop_at_first_fit = false;
  const FitFamilyReport report = checkFitFamily(box, hole, Eigen::Matrix3d::Identity(), options);
  // The half turns about x, y and z are exact symmetries: some far orientation fits exactly.
  EXPECT_EQ(report.closest_far_error, 0.0);
  EXPECT_GT(report.orientations_checked, 200000);
  InsertionErrorEvaluator evaluator(box, hole);
  EXPECT_EQ(evaluator.insertionError(report.closest_far_orientation), 0.0);
}

TEST(HoleGenerator, TheLocalSearchFindsAFarFitBetweenGridPoints) {
  // A prism over a parallelogram (a 30 x 12 x 40 mm box sheared along x): its outline is
  // symmetric under a half turn about the axis and under nothing else a 20 degree family
  // excludes, so the half turn fits exactly. A grid that turns by 70 degrees steps about the
  // axis passes 140 and 210 degrees, 30-40 degrees from it, and alone calls the hole unique;
  // the local search from those grid points reaches the half turn.
  geometry::TriangleMesh prism =
      geometry::boxMesh(2.0 * Eigen::Vector3d(15 * kMm, 6 * kMm, 20 * kMm));
  prism.vertices.row(0) += 0.8 * prism.vertices.row(1);
  const robot::HoleContour hole = makeHole(prism, Eigen::Matrix3d::Identity());
  FitFamilyOptions options;
  options.tilt_step = 50.0 * M_PI / 180;
  options.spin_step = 70.0 * M_PI / 180;
  options.refine_count = 0;
  const FitFamilyReport grid_only =
      checkFitFamily(prism, hole, Eigen::Matrix3d::Identity(), options);
  EXPECT_TRUE(grid_only.uniqueFamily()) << grid_only.closest_far_error;
  options.refine_count = FitFamilyOptions{}.refine_count;
  const FitFamilyReport refined = checkFitFamily(prism, hole, Eigen::Matrix3d::Identity(), options);
  EXPECT_FALSE(refined.uniqueFamily());
  EXPECT_EQ(refined.closest_far_error, 0.0);
  // A half turn about the axis, to within where the 1 mm clearance lets it pass (a turn of
  // 0.1 rad moves the corners, 27 mm out, by 2.7 mm).
  EXPECT_GT(refined.closest_far_angle, M_PI - 0.1);
  EXPECT_GT(refined.orientations_checked, grid_only.orientations_checked);
}

TEST(HoleGenerator, RotationHelpers) {
  for (const Eigen::Vector3d& up :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 2, -0.5)}) {
    const Eigen::Matrix3d r = orientationFromAxis(up, 0.7);
    EXPECT_TRUE((r * up.normalized()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  }
}

TEST(HoleGenerator, BadOptionsAreRejected) {
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * Eigen::Vector3d(0.01, 0.01, 0.01));
  HoleOptions options;
  options.clearance = 0.0;
  EXPECT_THROW((void)makeHole(box, Eigen::Matrix3d::Identity(), options), std::invalid_argument);
  options.clearance = 0.001;
  options.samples = 8;
  EXPECT_THROW((void)makeHole(box, Eigen::Matrix3d::Identity(), options), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::sim
