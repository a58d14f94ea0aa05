#include "tactex/sim/insertion_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/object_generator.hpp"

namespace tactex::sim {
namespace {

constexpr double kMm = 1e-3;

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A rectangle A x B (half sides) in polar form, sampled uniformly.
robot::HoleContour rectangleHole(double a, double b, int samples = 360) {
  Eigen::VectorXd radius(samples);
  for (int j = 0; j < samples; ++j) {
    const double theta = 2.0 * M_PI * j / samples;
    const double c = std::abs(std::cos(theta));
    const double s = std::abs(std::sin(theta));
    radius[j] = std::min(c > 0 ? a / c : 1e9, s > 0 ? b / s : 1e9);
  }
  return robot::HoleContour::fromUniformRadii(radius);
}

TEST(InsertionError, UprightCylinderInCircularHoleScoresTheClearance) {
  const double r = 10 * kMm;
  const double c = 1 * kMm;
  // 720 sides put a rim vertex in every 0.5 degree bin, so the contour is r in each bin.
  const geometry::TriangleMesh cylinder = geometry::cylinderMesh(r, 2.0 * 15 * kMm, 720);
  InsertionErrorEvaluator evaluator(cylinder, robot::HoleContour::circle(r + c));
  const InsertionResult result = evaluator.evaluate(Eigen::Matrix3d::Identity());
  EXPECT_NEAR(result.orientation_score, c, 1e-9);
  EXPECT_EQ(result.insertion_error, 0.0);
  ASSERT_EQ(result.section_scores.size(), 6);  // 30 mm in 5 mm slabs
  for (int s = 0; s < 6; ++s)
    EXPECT_NEAR(result.section_scores[s], c, 1e-9) << "slab " << s;
  EXPECT_NEAR(result.z_min, -15 * kMm, 1e-12);
  EXPECT_NEAR(evaluator.orientationScore(Eigen::Matrix3d::Identity()), c, 1e-9);
}

TEST(InsertionError, TiltedCylinderStadiumReachMatchesGeometry) {
  // Tilted by alpha about x, the cylinder's outline reaches h sin(alpha) + r cos(alpha) along y.
  const double r = 8 * kMm;
  const double h = 20 * kMm;
  const double c = 1 * kMm;
  const geometry::TriangleMesh cylinder = geometry::cylinderMesh(r, 2.0 * h, 720);
  InsertionErrorEvaluator evaluator(cylinder, robot::HoleContour::circle(r + c));
  for (const double degrees : {5.0, 20.0, 45.0}) {
    const double alpha = degrees * M_PI / 180.0;
    const double reach = h * std::sin(alpha) + r * std::cos(alpha);
    const double expected = std::max(0.0, reach - (r + c));
    // The rim is a 720-gon, within r (1 - cos(pi / 720)) < 0.1 um of the circle.
    EXPECT_NEAR(evaluator.insertionError(about(Eigen::Vector3d::UnitX(), alpha)), expected, 1e-6)
        << degrees << " degrees";
  }
}

class BoxInRectangularHole : public ::testing::Test {
 protected:
  // Box 40 x 16 x 24 mm, hole 42 x 18 mm (1 mm clearance per side).
  const double a = 20 * kMm, b = 8 * kMm, h = 12 * kMm, c = 1 * kMm;
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * Eigen::Vector3d(a, b, h));
  InsertionErrorEvaluator evaluator{box, rectangleHole(a + c, b + c)};
};

TEST_F(BoxInRectangularHole, UprightFitsWithTheClearance) {
  const InsertionResult result = evaluator.evaluate(Eigen::Matrix3d::Identity());
  EXPECT_EQ(result.insertion_error, 0.0);
  // Hole and box sides are parallel and c apart, a radial gap of c / cos(theta). A bin takes
  // the box's largest radius over its +-0.25 degrees, which near the axes costs up to
  // a tan(theta) pi / 720 (4 um at 5 degrees) against the gap at the bin centre.
  EXPECT_LE(result.orientation_score, c + 1e-9);
  EXPECT_NEAR(result.orientation_score, c, 1e-5);
}

TEST_F(BoxInRectangularHole, QuarterTurnAboutTheLongAxisJamsAtTheCorner) {
  // Rotated 90 degrees about x the outline is a x h; it sticks out of the hole's side
  // y = b + c by h - (b + c), all along its top side, while along the corner's ray the radial
  // shortfall is larger: |corner| (1 - (b + c) / h).
  const Eigen::Matrix3d turned = about(Eigen::Vector3d::UnitX(), M_PI / 2);
  const double error = evaluator.insertionError(turned);
  // The corner's bin places its radius at both ends of the bin, up to 0.5 degrees from the
  // corner's ray: a (0.5 deg) = 0.17 mm higher at most.
  EXPECT_NEAR(error, h - (b + c), 0.2 * kMm);
  EXPECT_GE(error, h - (b + c) - 1e-9);
  EXPECT_LE(error, -evaluator.orientationScore(turned));
  EXPECT_GT(-evaluator.orientationScore(turned),
            std::hypot(a, h) * (1.0 - (b + c) / h) - 0.15 * kMm);
}

TEST_F(BoxInRectangularHole, QuarterTurnAboutTheAxisJamsByTheLengthDifference) {
  // The outline 2b x 2a in the 2(a + c) x 2(b + c) hole: its long sides stick out by
  // a - (b + c).
  const double error = evaluator.insertionError(about(Eigen::Vector3d::UnitZ(), M_PI / 2));
  EXPECT_NEAR(error, a - (b + c), 0.2 * kMm);
  // A half turn is a symmetry of the box: it fits again, as upright.
  EXPECT_EQ(evaluator.insertionError(about(Eigen::Vector3d::UnitZ(), M_PI)), 0.0);
  EXPECT_NEAR(evaluator.orientationScore(about(Eigen::Vector3d::UnitZ(), M_PI)),
              evaluator.orientationScore(Eigen::Matrix3d::Identity()), 1e-9);
}

TEST_F(BoxInRectangularHole, ASmallTurnAboutTheAxisErrsByItsSidewaysTravel) {
  // Turned by 6 degrees the corner (a, b) rises to a sin + b cos = 10.05 mm, 1.05 mm above the
  // hole's long side; along the corner's ray the hole's edge is 2.2 mm short of it.
  const double turn = 6.0 * M_PI / 180;
  const Eigen::Matrix3d turned = about(Eigen::Vector3d::UnitZ(), turn);
  const double sideways = a * std::sin(turn) + b * std::cos(turn) - (b + c);
  const double error = evaluator.insertionError(turned);
  EXPECT_NEAR(error, sideways, 0.2 * kMm);
  EXPECT_LT(error, -evaluator.orientationScore(turned) - 1.0 * kMm);
}

// Dense surface samples per slab: the outermost sampled point per bin, counting a sample in
// every slab whose z range widened by `widen` on both sides holds it. With widen = 0 the exact
// contour must never be below it (not optimistic); with a small widening, and a bin or two of
// slack in angle, it must not be above it by more than the sample spacing (not needlessly
// pessimistic: a thin sliver of a triangle in a slab may hold no sample, but samples lie
// just beside it).
Eigen::MatrixXd bruteForceContours(const geometry::TriangleMesh& mesh,
                                   const Eigen::Matrix3d& rotation, double slab_width, int bins,
                                   double z_min, int slabs, double widen) {
  Eigen::MatrixXd contours = Eigen::MatrixXd::Zero(bins, slabs);
  const double bin_width = 2.0 * M_PI / bins;
  constexpr int kSteps = 40;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d p0 = rotation * mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d p1 = rotation * mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d p2 = rotation * mesh.vertices.col(mesh.faces(2, f));
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; i + j <= kSteps; ++j) {
        const Eigen::Vector3d p = p0 + (p1 - p0) * i / kSteps + (p2 - p0) * j / kSteps;
        int k = static_cast<int>(std::floor(std::atan2(p.y(), p.x()) / bin_width + 0.5)) % bins;
        if (k < 0) k += bins;
        for (int slab = 0; slab < slabs; ++slab) {
          const double low = z_min + slab * slab_width - widen;
          const double high = z_min + (slab + 1) * slab_width + widen;
          const bool inside = slab == slabs - 1 ? p.z() >= low : (p.z() >= low && p.z() < high);
          if (inside) contours(k, slab) = std::max(contours(k, slab), p.head<2>().norm());
        }
      }
    }
  }
  return contours;
}

TEST(InsertionError, SectionContoursBoundDenseSamplesOfAGeneratedObject) {
  const geometry::TriangleMesh mesh = generateObject(7);
  PolarProjector projector(mesh, 720);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix3d rotation = uniformRotation(rng).toRotationMatrix();
    Eigen::MatrixXd contours;
    const double z_min = projector.sectionContours(rotation, 5 * kMm, contours);
    const int slabs = static_cast<int>(contours.cols());
    const Eigen::MatrixXd strict =
        bruteForceContours(mesh, rotation, 5 * kMm, 720, z_min, slabs, 0.0);
    EXPECT_GE((contours - strict).minCoeff(), -1e-12) << "a section contour is optimistic";
    // Triangle edges are under 8 mm, so samples are under 0.2 mm apart: from 15 mm out, two
    // bins (0.26 mm) always hold a sample beside the exact maximum.
    const Eigen::MatrixXd widened =
        bruteForceContours(mesh, rotation, 5 * kMm, 720, z_min, slabs, 0.2 * kMm);
    double worst_excess = 0.0;
    for (int s = 0; s < slabs; ++s) {
      for (int k = 0; k < 720; ++k) {
        if (contours(k, s) < 15 * kMm) continue;
        double nearby = 0.0;
        for (int d = -2; d <= 2; ++d)
          nearby = std::max(nearby, widened((k + d + 720) % 720, s));
        worst_excess = std::max(worst_excess, contours(k, s) - nearby);
      }
    }
    EXPECT_LT(worst_excess, 0.2 * kMm);
    // The whole outline is the largest section contour in every bin.
    Eigen::VectorXd outline;
    projector.outline(rotation, outline);
    EXPECT_LT((contours.rowwise().maxCoeff() - outline).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(InsertionError, OrientationScoreIsTheWorstSectionAndTurnsWithTheHole) {
  const geometry::TriangleMesh mesh = generateObject(11);
  std::mt19937_64 rng(5);
  const Eigen::Matrix3d target = uniformRotation(rng).toRotationMatrix();
  PolarProjector projector(mesh, 720);
  Eigen::VectorXd outline;
  projector.outline(target, outline);
  const robot::HoleContour hole =
      robot::HoleContour::fromUniformRadii(Eigen::VectorXd::Constant(360, outline.maxCoeff()));
  InsertionErrorEvaluator evaluator(mesh, hole);
  const InsertionResult result = evaluator.evaluate(target);
  EXPECT_DOUBLE_EQ(result.orientation_score, result.section_scores.minCoeff());
  EXPECT_NEAR(result.orientation_score, evaluator.orientationScore(target), 1e-12);
  // Turning the object by 30 bins about z shifts the outline by exactly 30 bins.
  const Eigen::Matrix3d turned = about(Eigen::Vector3d::UnitZ(), 30 * 2.0 * M_PI / 720) * target;
  EXPECT_NEAR(shiftedContourScore(evaluator.holeRadii(), outline, 30, -1.0),
              evaluator.orientationScore(turned), 1e-9);
}

TEST(InsertionError, BadOptionsAreRejected) {
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * Eigen::Vector3d(0.01, 0.01, 0.01));
  InsertionErrorOptions options;
  options.slab_width = 0.0;
  EXPECT_THROW(InsertionErrorEvaluator(box, robot::HoleContour::circle(0.02), options),
               std::invalid_argument);
  EXPECT_THROW(PolarProjector(box, 8), std::invalid_argument);
  EXPECT_THROW(PolarProjector(geometry::TriangleMesh{}, 720), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::sim
