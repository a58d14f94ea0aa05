// Distances to the truth: exact where geometry gives the answer, and the pruned search equal
// to a dense sampling of every triangle.
#include "tactex/figures/truth_distance.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "apps/truth_mesh.hpp"

namespace tactex::figures {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(TruthDistanceTest, OneTriangleFaceEdgeAndVertexRegions) {
  Eigen::Matrix3Xd vertices(3, 3);
  vertices << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  Eigen::Matrix3Xi faces(3, 1);
  faces << 0, 1, 2;
  Eigen::Matrix3Xd points(3, 4);
  points.col(0) << 0.2, 0.2, 0.5;   // above the interior: the height
  points.col(1) << 0.5, -1.0, 0.0;  // beside edge 0-1: distance to the edge
  points.col(2) << 2.0, -1.0, 0.0;  // beyond vertex 1: distance to the vertex
  points.col(3) << 1.0, 1.0, 1.0;   // beyond the hypotenuse, above the plane
  const Eigen::VectorXd d = distanceToMesh(points, vertices, faces);
  EXPECT_NEAR(d[0], 0.5, 1e-12);
  EXPECT_NEAR(d[1], 1.0, 1e-12);
  EXPECT_NEAR(d[2], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d[3], std::sqrt(0.5 + 1.0), 1e-12);
}

// The minimum over a dense barycentric sampling of each face is at most one sampling step
// (the longest edge / steps) above the true distance, and never below it.
TEST(TruthDistanceTest, PrunedSearchMatchesDenseSampling) {
  const testing::TestMesh mesh = testing::octahedron(0.03);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> coordinate(0.0, 0.03);
  Eigen::Matrix3Xd points(3, 60);
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    points.col(i) << coordinate(rng), coordinate(rng), coordinate(rng);
  const Eigen::VectorXd d = distanceToMesh(points, mesh.vertices, mesh.faces);
  constexpr int kSteps = 150;
  const double step = 0.03 * std::sqrt(2.0) / kSteps;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    double sampled = INFINITY;
    for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
      for (int u = 0; u <= kSteps; ++u) {
        for (int v = 0; u + v <= kSteps; ++v) {
          const double a = static_cast<double>(u) / kSteps;
          const double b = static_cast<double>(v) / kSteps;
          const Eigen::Vector3d q = (1 - a - b) * mesh.vertices.col(mesh.faces(0, f)) +
                                    a * mesh.vertices.col(mesh.faces(1, f)) +
                                    b * mesh.vertices.col(mesh.faces(2, f));
          sampled = std::min(sampled, (q - points.col(i)).norm());
        }
      }
    }
    EXPECT_LE(d[i], sampled + 1e-12) << i;
    EXPECT_GE(d[i], sampled - step) << i;
  }
}

TEST(TruthDistanceTest, NearestTruePoint) {
  Eigen::Matrix3Xd truth(3, 2);
  truth << 0, 1, 0, 0, 0, 0;
  Eigen::Matrix3Xd points(3, 2);
  points << 0.1, 3, 0, 0, 0, 4;
  const Eigen::VectorXd d = distanceToPoints(points, truth);
  EXPECT_NEAR(d[0], 0.1, 1e-12);
  EXPECT_NEAR(d[1], std::sqrt(4.0 + 16.0), 1e-12);
}

TEST(TruthDistanceTest, BadInputNamesTheProblem) {
  const testing::TestMesh mesh = testing::octahedron(1.0);
  const Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Zero(3, 1);
  EXPECT_THAT([&] { (void)distanceToMesh(points, Eigen::Matrix3Xd(3, 0), mesh.faces); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no vertices")));
  EXPECT_THAT([&] { (void)distanceToMesh(points, mesh.vertices, Eigen::Matrix3Xi(3, 0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no faces")));
  Eigen::Matrix3Xi bad = mesh.faces;
  bad(1, 3) = 6;
  EXPECT_THAT([&] { (void)distanceToMesh(points, mesh.vertices, bad); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("outside 0..5")));
  EXPECT_THAT([&] { (void)distanceToPoints(points, Eigen::Matrix3Xd(3, 0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no true points")));
}

}  // namespace
}  // namespace tactex::figures
