// The SE(3) pose graph: exactness on consistent data, averaging on conflicting data, error
// reduction on a noisy ring with a loop closure, and refusal of malformed input.
#include "tactex/estimation/reconstruction/pose_graph.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/random_twist.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {
namespace {

using geometry::testing::randomTwist;

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return geometry::se3Log(a.inverse() * b).norm();
}

// A ring of poses about the y axis (one revolution), as a rolled object traces.
std::vector<Eigen::Isometry3d> ringOfPoses(int count) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < count; ++k) {
    geometry::Vector6d twist = geometry::Vector6d::Zero();
    twist[1] = 2.0 * M_PI * k / count;
    twist[3] = 0.002 * std::sin(0.3 * k);
    poses.push_back(geometry::se3Exp(twist));
  }
  return poses;
}

TEST(PoseGraph, ConsistentMeasurementsAreReproducedExactly) {
  std::mt19937_64 rng(5);
  const std::vector<Eigen::Isometry3d> truth = ringOfPoses(40);
  PoseGraph graph;
  for (int k = 0; k < 40; ++k) {
    graph.addNode(k == 0 ? truth[0] : truth[k] * geometry::se3Exp(randomTwist(rng, 0.05, 0.002)));
  }
  for (int k = 0; k < 40; ++k) {
    const int next = (k + 1) % 40;
    graph.addEdge(
        {k, next, truth[k].inverse() * truth[next], geometry::Matrix6d::Identity() * 100.0});
  }
  const PoseGraphSummary summary = graph.optimize();
  EXPECT_TRUE(summary.converged);
  EXPECT_LT(summary.final_cost, 1e-16);
  for (int k = 0; k < 40; ++k)
    EXPECT_LT(poseError(graph.pose(k), truth[k]), 1e-8) << k;
}

TEST(PoseGraph, TwoConflictingMeasurementsAverageByInformation) {
  // One node pair, two measurements of a pure rotation about y: the optimum is the
  // information-weighted mean of the angles (exact for a rotation about a fixed axis).
  PoseGraph graph;
  graph.addNode(Eigen::Isometry3d::Identity());
  graph.addNode(Eigen::Isometry3d::Identity());
  geometry::Vector6d a = geometry::Vector6d::Zero(), b = geometry::Vector6d::Zero();
  a[1] = 0.10;
  b[1] = 0.16;
  graph.addEdge({0, 1, geometry::se3Exp(a), geometry::Matrix6d::Identity() * 3.0});
  graph.addEdge({0, 1, geometry::se3Exp(b), geometry::Matrix6d::Identity() * 1.0});
  graph.optimize();
  const geometry::Vector6d result = geometry::se3Log(graph.pose(1));
  EXPECT_NEAR(result[1], (3.0 * 0.10 + 1.0 * 0.16) / 4.0, 1e-9);
  EXPECT_NEAR(result.norm(), std::abs(result[1]), 1e-9);
}

TEST(PoseGraph, LoopClosureSpreadsOdometryDriftAroundTheRing) {
  // A ring whose chain measurements all under-turn (like slip) and one accurate loop edge:
  // the optimized end pose is far closer to the truth than the integrated chain.
  const int count = 60;
  const std::vector<Eigen::Isometry3d> truth = ringOfPoses(count);
  std::mt19937_64 rng(11);
  PoseGraph graph;
  Eigen::Isometry3d integrated = truth[0];
  graph.addNode(integrated);
  for (int k = 1; k < count; ++k) {
    geometry::Vector6d bias = geometry::Vector6d::Zero();
    bias[1] = -0.1 * 2.0 * M_PI / count;  // 10% slip
    const Eigen::Isometry3d measured =
        truth[k - 1].inverse() * truth[k] * geometry::se3Exp(bias + randomTwist(rng, 1e-3, 1e-5));
    integrated = integrated * measured;
    graph.addNode(integrated);
    graph.addEdge({k - 1, k, measured, geometry::Matrix6d::Identity()});
  }
  graph.addEdge(
      {count - 1, 0, truth[count - 1].inverse() * truth[0], geometry::Matrix6d::Identity()});
  const double before = poseError(graph.pose(count - 1), truth[count - 1]);
  const PoseGraphSummary summary = graph.optimize();
  const double after = poseError(graph.pose(count - 1), truth[count - 1]);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  // The loop edge carries 1/count of the weight, so 1/count of the drift stays at the end.
  EXPECT_LT(after, 3.0 * before / count + 0.01);
}

TEST(PoseGraph, ZeroInformationDirectionsAreFilledByOtherEdges) {
  // An ICP-like edge constrains everything except the rotation about y; an odometry-like edge
  // supplies it. The optimum takes y from the odometry and the rest from the ICP edge.
  PoseGraph graph;
  graph.addNode(Eigen::Isometry3d::Identity());
  graph.addNode(Eigen::Isometry3d::Identity());
  geometry::Vector6d icp = geometry::Vector6d::Zero(), odometry = geometry::Vector6d::Zero();
  icp << 0.01, 0.5, -0.02, 0.001, 0.0, 0.002;
  odometry << 0.0, 0.2, 0.0, 0.0, 0.0, 0.0;
  geometry::Matrix6d icp_information = geometry::Matrix6d::Identity() * 1e6;
  icp_information(1, 1) = 0.0;
  graph.addEdge({0, 1, geometry::se3Exp(icp), icp_information});
  graph.addEdge({0, 1, geometry::se3Exp(odometry), geometry::Matrix6d::Identity()});
  graph.optimize(50);
  const geometry::Vector6d result = geometry::se3Log(graph.pose(1));
  EXPECT_NEAR(result[1], 0.2, 5e-3);
  EXPECT_NEAR(result[0], 0.01, 5e-3);
  // A right perturbation about y leaves the translation alone: it is the ICP edge's.
  EXPECT_LT((graph.pose(1).translation() - geometry::se3Exp(icp).translation()).norm(), 1e-6);
}

TEST(PoseGraph, RejectsMalformedEdgesAndDisconnectedNodes) {
  PoseGraph graph;
  graph.addNode(Eigen::Isometry3d::Identity());
  graph.addNode(Eigen::Isometry3d::Identity());
  graph.addNode(Eigen::Isometry3d::Identity());
  EXPECT_THROW(graph.addEdge({0, 5, Eigen::Isometry3d::Identity(), geometry::Matrix6d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(graph.addEdge({1, 1, Eigen::Isometry3d::Identity(), geometry::Matrix6d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(
      graph.addEdge({0, 1, Eigen::Isometry3d::Identity(), -geometry::Matrix6d::Identity()}),
      std::invalid_argument);
  geometry::Matrix6d nan_information = geometry::Matrix6d::Identity();
  nan_information(2, 2) = std::nan("");
  EXPECT_THROW(graph.addEdge({0, 1, Eigen::Isometry3d::Identity(), nan_information}),
               std::invalid_argument);
  EXPECT_EQ(graph.edgeCount(), 0);
  graph.addEdge({0, 1, Eigen::Isometry3d::Identity(), geometry::Matrix6d::Identity()});
  EXPECT_THROW(graph.optimize(), std::runtime_error);  // node 2 is not connected
}

}  // namespace
}  // namespace tactex::estimation
