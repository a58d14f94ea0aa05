// The belief-calibration evaluation: the true outline along rays, the points it fits to, and
// the calibration of a belief whose model is right.
#include "tactex/evaluation/belief_calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <random>

#include "tactex/estimation/belief/gp_kernel.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::evaluation {
namespace {

// Two boxes as one mesh of two closed components: seen from the first one's centre the second
// hides part of the first's surface and its own near faces, so the object is not star-shaped.
geometry::TriangleMesh twoBoxes() {
  const geometry::TriangleMesh a = geometry::boxMesh(Eigen::Vector3d(0.02, 0.02, 0.02), 2);
  geometry::TriangleMesh b = geometry::boxMesh(Eigen::Vector3d(0.01, 0.01, 0.01), 2);
  b.vertices.colwise() += Eigen::Vector3d(0.03, 0.0, 0.0);
  geometry::TriangleMesh both;
  both.vertices.resize(3, a.vertexCount() + b.vertexCount());
  both.vertices << a.vertices, b.vertices;
  both.faces.resize(3, a.faceCount() + b.faceCount());
  both.faces << a.faces, (b.faces.array() + a.vertexCount()).matrix();
  return both;
}

TEST(SphereDirections, AreUnitAndSpreadEvenly) {
  const Eigen::Matrix3Xd d = sphereDirections(4000);
  EXPECT_LT((d.colwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
  EXPECT_LT(d.rowwise().mean().norm(), 2e-3);
  // A cap of polar angle 60 degrees holds (1 - cos 60) / 2 = 1/4 of the sphere.
  const double cap = (d.row(2).array() > 0.5).cast<double>().mean();
  EXPECT_NEAR(cap, 0.25, 2e-3);
  EXPECT_THROW((void)sphereDirections(0), std::invalid_argument);
}

TEST(OutermostCrossings, BoxRadiiAreTheDistanceToTheNearestFacePlane) {
  const Eigen::Vector3d half(0.02, 0.015, 0.01);
  const geometry::TriangleMesh box = geometry::boxMesh(2.0 * half, 3);
  const Eigen::Matrix3Xd d = sphereDirections(600);
  const Eigen::VectorXd radius = outermostCrossings(box, Eigen::Vector3d::Zero(), d);
  for (Eigen::Index i = 0; i < d.cols(); ++i) {
    const double expected = (half.array() / d.col(i).array().abs()).minCoeff();
    EXPECT_NEAR(radius(i), expected, 1e-12) << "direction " << i;
  }
  // From outside, a ray away from the box meets nothing; one through it meets the far side.
  Eigen::Matrix3Xd two(3, 2);
  two << -1, 1, 0, 0, 0, 0;
  // Off the face centres, where the triangles' diagonals meet.
  const Eigen::VectorXd outside =
      outermostCrossings(box, Eigen::Vector3d(0.05, 0.0013, 0.0007), two);
  EXPECT_NEAR(outside(0), 0.07, 1e-12);
  EXPECT_TRUE(std::isnan(outside(1)));
}

TEST(TrueSurfacePoints, OutlinePointsAreTheLastCrossingOfTheirRay) {
  const geometry::TriangleMesh mesh = twoBoxes();
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::mt19937_64 rng(3);
  auto hidden_share = [&](const Eigen::Matrix3Xd& points) {
    const Eigen::Matrix3Xd rays = points.colwise().normalized();
    const Eigen::VectorXd outline = outermostCrossings(mesh, centre, rays);
    int hidden = 0;
    for (Eigen::Index i = 0; i < points.cols(); ++i)
      hidden += outline(i) > points.col(i).norm() + 1e-7 ? 1 : 0;
    return static_cast<double>(hidden) / static_cast<double>(points.cols());
  };
  const Eigen::Matrix3Xd surface =
      trueSurfacePoints(mesh, centre, CalibrationPoints::kSurface, 3000, rng);
  const Eigen::Matrix3Xd outline =
      trueSurfacePoints(mesh, centre, CalibrationPoints::kOutline, 3000, rng);
  ASSERT_EQ(outline.cols(), 3000);
  // The small box hides its own near face and the patch of the large box behind it: about 4%
  // of the area (1.0e-4 + 1.6e-5 of 3.0e-3 m^2), here within its spread of 0.004.
  EXPECT_GT(hidden_share(surface), 0.025);
  EXPECT_EQ(hidden_share(outline), 0.0);
  // Every point lies on a face plane of one of the boxes.
  for (Eigen::Index i = 0; i < surface.cols(); ++i) {
    const Eigen::Vector3d p = surface.col(i);
    const Eigen::Vector3d q = p - Eigen::Vector3d(0.03, 0.0, 0.0);
    const bool on_large = std::abs(p.cwiseAbs().maxCoeff() - 0.01) < 1e-12;
    const bool on_small = std::abs(q.cwiseAbs().maxCoeff() - 0.005) < 1e-12;
    EXPECT_TRUE(on_large || on_small) << p.transpose();
  }
  EXPECT_THROW((void)trueSurfacePoints(mesh, centre, CalibrationPoints::kSurface, 0, rng),
               std::invalid_argument);
  EXPECT_EQ(parseCalibrationPoints("outline"), CalibrationPoints::kOutline);
  EXPECT_THROW((void)parseCalibrationPoints("inside"), std::invalid_argument);
}

// A belief with the true kernel and hyperparameters, fitted to a draw of that very GP, puts the
// truth inside mean +- 2 sd at 95.4% of the directions on average: the calibration measures
// what it claims. A belief far too sure of itself (a hundredth of the signal variance) does not.
TEST(CompareWithOutline, ACorrectModelIsCalibratedAndAnOverconfidentOneIsNot) {
  std::mt19937_64 rng(17);
  const Eigen::Matrix3Xd tests = sphereDirections(300);
  const int data_count = 60;
  const estimation::GpHyperparameters truth{0.5, 4e-6, 1e-10, 0.02};
  double coverage = 0.0, overconfident = 0.0;
  const int draws = 40;
  std::normal_distribution<double> normal;
  for (int draw = 0; draw < draws; ++draw) {
    Eigen::Matrix3Xd all(3, data_count + tests.cols());
    for (int i = 0; i < data_count; ++i)
      all.col(i) = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    all.rightCols(tests.cols()) = tests;
    Eigen::MatrixXd k(all.cols(), all.cols());
    estimation::gpCovariance(estimation::GpKernel::kMatern52, all, all, truth.length_scale,
                             truth.signal_variance, k);
    k.diagonal().array() += 1e-12;
    Eigen::VectorXd z(all.cols());
    for (Eigen::Index i = 0; i < z.size(); ++i)
      z(i) = normal(rng);
    const Eigen::VectorXd radius = (Eigen::LLT<Eigen::MatrixXd>(k).matrixL() * z).array() + 0.02;
    Eigen::Matrix3Xd points = all.leftCols(data_count);
    for (int i = 0; i < data_count; ++i)
      points.col(i) *= radius(i);
    estimation::ShapeBeliefOptions options;
    options.kernel = "matern52";
    options.centre = Eigen::Vector3d::Zero();
    estimation::ShapeBelief belief(options);
    belief.fit(points, truth);
    const BeliefCalibration right = compareWithOutline(belief, tests, radius.tail(tests.cols()));
    EXPECT_EQ(right.directions, tests.cols());
    EXPECT_EQ(right.missed, 0);
    EXPECT_GE(right.coverage_noisy, right.coverage);
    EXPECT_LE(right.median_error, right.p90_error);
    EXPECT_LE(right.p90_error, right.max_error);
    coverage += right.coverage / draws;
    estimation::GpHyperparameters sure = truth;
    sure.signal_variance *= 0.01;
    belief.fit(points, sure);
    overconfident += compareWithOutline(belief, tests, radius.tail(tests.cols())).coverage / draws;
  }
  std::printf("coverage over %d draws: right model %.3f, overconfident %.3f\n", draws, coverage,
              overconfident);
  // Directions of one draw are strongly correlated, so the mean over 40 draws spreads by about
  // 0.01-0.02; the bounds are several of those.
  EXPECT_NEAR(coverage, 0.954, 0.04);
  EXPECT_LT(overconfident, 0.6);
  const Eigen::VectorXd unknown = Eigen::VectorXd::Constant(tests.cols(), std::nan(""));
  estimation::ShapeBelief belief;
  belief.fit(tests.leftCols(20) * 0.02, truth);
  EXPECT_THROW((void)compareWithOutline(belief, tests, unknown), std::invalid_argument);
  EXPECT_THROW((void)compareWithOutline(belief, tests, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::evaluation
