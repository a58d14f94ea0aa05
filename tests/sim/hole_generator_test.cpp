#include "tactex/sim/hole_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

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

// Points on the boundary of the 2a x 2b rectangle grown by d: its sides moved out by d and
// quarter circles of radius d about its corners.
std::vector<Eigen::Vector2d> roundedRectangle(double a, double b, double d) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 100; ++i) {
    const double t = -1.0 + 2.0 * i / 100.0;
    points.emplace_back(a + d, t * b);
    points.emplace_back(t * a, b + d);
    points.emplace_back(-a - d, t * b);
    points.emplace_back(t * a, -b - d);
    const double angle = 0.5 * M_PI * i / 100.0;
    const Eigen::Vector2d arm(d * std::cos(angle), d * std::sin(angle));
    points.emplace_back(a + arm.x(), b + arm.y());
    points.emplace_back(-a - arm.x(), b + arm.y());
    points.emplace_back(-a - arm.x(), -b - arm.y());
    points.emplace_back(a + arm.x(), -b - arm.y());
  }
  return points;
}

TEST(HoleGenerator, BoxHoleIsTheRectangleGrownByTheClearance) {
  const double a = 15 * kMm, b = 6 * kMm, c = 1 * kMm;
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * Eigen::Vector3d(a, b, 10 * kMm));
  HoleOptions options;
  options.clearance = c;
  const robot::HoleContour hole = makeHole(box, Eigen::Matrix3d::Identity(), options);
  // The hole holds the rectangle grown by the clearance, rounded corners included. It is not
  // much more: each outline bin takes the widest of its neighbours (one 0.5 degree bin either
  // side, at most 16.2 mm x 1.25 deg = 0.36 mm sideways at the corners).
  // The hole's 1 degree samples, linear between, cut a rounded corner by at most the sagitta
  // of a 1 degree step 17 mm out against the corner's 1 mm radius: (0.3 mm)^2 / 8 mm = 11 um.
  const auto radiusOf = [](const Eigen::Vector2d& p) { return p.norm(); };
  const double sagitta = std::pow(17 * kMm * M_PI / 180, 2) / (8.0 * c);
  for (const Eigen::Vector2d& p : roundedRectangle(a, b, c)) {
    EXPECT_LE(radiusOf(p), hole.radiusAt(std::atan2(p.y(), p.x())) + sagitta) << p.transpose();
  }
  for (const Eigen::Vector2d& p : roundedRectangle(a, b, c + 0.36 * kMm)) {
    EXPECT_GE(radiusOf(p), hole.radiusAt(std::atan2(p.y(), p.x()))) << p.transpose();
  }
  // Above the corner, where adding the clearance to the rectangle's radius would stop short.
  const double above = std::atan2(b + c, a);
  EXPECT_GE(hole.radiusAt(above), std::hypot(a, b + c));
  EXPECT_GT(hole.radiusAt(above), b / std::sin(above) + c + 1.2 * kMm);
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
