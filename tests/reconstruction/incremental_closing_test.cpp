// The pieces that let a revolution close against the settled past (earlier revolutions that no
// longer move): fixed anchors in the pose graph, the cells a new cloud adds to a settled one,
// the closure search restricted to new later keyframes, and the centring against a settled
// part of the cloud. The kinematic two-section check is in kinematic_sections_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "tactex/estimation/reconstruction/loop_closure.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"
#include "tactex/estimation/reconstruction/voxel_occupancy.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {
namespace {

Eigen::Isometry3d poseAt(double angle, double x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation().x() = x;
  return pose;
}

PoseGraphEdge edgeBetween(int from, int to, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                          double weight) {
  PoseGraphEdge edge;
  edge.from = from;
  edge.to = to;
  edge.measured = a.inverse() * b;
  edge.information = weight * geometry::Matrix6d::Identity();
  return edge;
}

// A fixed anchor other than node 0 keeps its pose to the last bit, however hard an edge pulls
// on it, and the free node between two anchors settles at the information-weighted compromise.
TEST(PoseGraphAnchors, FixedNodesStayAndFreeNodesMeetThemHalfway) {
  PoseGraph graph;
  graph.addNode(poseAt(0.0, 0.0));
  const Eigen::Isometry3d anchor = poseAt(0.3, 0.004);
  graph.addNode(anchor, true);
  graph.addNode(poseAt(0.1, 0.0));  // free, far from both measurements
  // The anchor says node 2 is at (0.5, 0.004); node 0 says (0.4, 0.002); equal weights.
  graph.addEdge(edgeBetween(1, 2, anchor, poseAt(0.5, 0.004), 1e4));
  graph.addEdge(edgeBetween(0, 2, poseAt(0.0, 0.0), poseAt(0.4, 0.002), 1e4));
  // An edge that would move the anchor if it could.
  graph.addEdge(edgeBetween(0, 1, poseAt(0.0, 0.0), poseAt(0.0, 0.0), 1e6));
  EXPECT_TRUE(graph.fixed(0));
  EXPECT_TRUE(graph.fixed(1));
  EXPECT_FALSE(graph.fixed(2));
  graph.optimize();
  EXPECT_TRUE(graph.pose(1).matrix() == anchor.matrix());
  const double angle =
      Eigen::AngleAxisd(graph.pose(2).linear()).angle() *
      Eigen::AngleAxisd(graph.pose(2).linear()).axis().dot(Eigen::Vector3d::UnitY());
  EXPECT_NEAR(angle, 0.45, 1e-3);
}

// A free node reached only from a fixed anchor (not node 0) is solvable; one reached from no
// fixed node is refused by name.
TEST(PoseGraphAnchors, AFreeNodeNeedsAPathToSomeFixedNode) {
  PoseGraph anchored;
  anchored.addNode(poseAt(0.0, 0.0));
  anchored.addNode(poseAt(1.0, 0.0), true);
  anchored.addNode(poseAt(0.0, 0.0));
  anchored.addEdge(edgeBetween(1, 2, poseAt(1.0, 0.0), poseAt(1.2, 0.001), 1.0));
  ASSERT_NO_THROW(anchored.optimize());
  EXPECT_LT(geometry::se3Log(anchored.pose(2).inverse() * poseAt(1.2, 0.001)).norm(), 1e-9);

  PoseGraph loose;
  loose.addNode(poseAt(0.0, 0.0));
  loose.addNode(poseAt(1.0, 0.0), true);
  loose.addNode(poseAt(0.0, 0.0));
  loose.addNode(poseAt(0.0, 0.0));
  loose.addEdge(edgeBetween(2, 3, poseAt(0.0, 0.0), poseAt(0.1, 0.0), 1.0));
  try {
    loose.optimize();
    ADD_FAILURE() << "a node without a path to a fixed node was optimized";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("node 2"), std::string::npos) << error.what();
  }
}

// The cells a cloud adds are its distinct cells minus those already occupied, on a grid fixed
// at the origin (negative coordinates included), compared with a set of floored triples, on
// clouds that fit a bitmap and on one that sprawls past it.
TEST(VoxelOccupancyCount, CountsTheCellsANewCloudAdds) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-0.02, 0.02);
  const auto cloud = [&](int n) {
    Eigen::Matrix3Xd points(3, n);
    for (int i = 0; i < n; ++i)
      points.col(i) = Eigen::Vector3d(coordinate(rng), coordinate(rng), 0.2 * coordinate(rng));
    return points;
  };
  const double leaf = 1e-3;
  using Cell = std::tuple<long, long, long>;
  const auto cellsOf = [&](const Eigen::Matrix3Xd& points) {
    std::set<Cell> cells;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      cells.emplace(static_cast<long>(std::floor(points(0, i) / leaf)),
                    static_cast<long>(std::floor(points(1, i) / leaf)),
                    static_cast<long>(std::floor(points(2, i) / leaf)));
    }
    return cells;
  };
  VoxelOccupancy occupancy(leaf);
  std::set<Cell> reference;
  VoxelOccupancy::Scratch scratch;
  // Rounds 0-3 fit the bitmaps; round 4 sprawls over tens of metres (the sorted fallbacks, for
  // its own cells and, once inserted, for the occupied ones), and round 5 is compact again.
  for (int round = 0; round < 6; ++round) {
    Eigen::Matrix3Xd points = cloud(3000);
    if (round == 4) points *= 1500.0;
    std::set<Cell> added = cellsOf(points);
    for (const Cell& cell : reference)
      added.erase(cell);
    EXPECT_EQ(occupancy.countAdded(points, scratch), static_cast<Eigen::Index>(added.size()));
    occupancy.insert(points);
    reference.merge(added);
    EXPECT_EQ(occupancy.occupied(), static_cast<Eigen::Index>(reference.size()));
    EXPECT_EQ(occupancy.countAdded(points, scratch), 0);
  }
  Eigen::Matrix3Xd bad = cloud(3);
  bad(1, 2) = NAN;
  EXPECT_THROW(occupancy.insert(bad), std::invalid_argument);
  bad(1, 2) = 3e3;  // 2^20 leaves of 1 mm is about 1 km
  EXPECT_THROW(static_cast<void>(occupancy.countAdded(bad, scratch)), std::invalid_argument);
  EXPECT_THROW(VoxelOccupancy(0.0), std::invalid_argument);
}

// With later keyframes only from `first_later` on, a revisit of a keyframe before it is still
// found (the settled past is a valid earlier partner), and no later keyframe before it is.
TEST(LoopCandidatesFromALaterKeyframe, OnlyNewLaterKeyframesButAnyEarlierOne) {
  std::vector<KeyframeFootprint> footprints;
  for (int k = 0; k < 200; ++k) {
    KeyframeFootprint footprint;
    footprint.turned = 0.05 * k;
    const double phi = footprint.turned;
    footprint.touching = {true, true};
    for (int s = 0; s < 2; ++s) {
      const double a = phi + M_PI * s;
      footprint.centre[s] = 0.02 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
      footprint.normal[s] = Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    }
    footprints.push_back(footprint);
  }
  LoopClosureOptions options;
  options.stride = 1;
  const std::vector<LoopCandidate> all = findLoopCandidates(footprints, options);
  const std::vector<LoopCandidate> late = findLoopCandidates(footprints, options, 150);
  ASSERT_FALSE(late.empty());
  bool reaches_back = false;
  for (const LoopCandidate& candidate : late) {
    EXPECT_GE(candidate.later, 150);
    if (candidate.earlier < 150) reaches_back = true;
  }
  EXPECT_TRUE(reaches_back);
  // With stride 1 the late search is the tail of the full one.
  std::vector<LoopCandidate> tail;
  for (const LoopCandidate& candidate : all)
    if (candidate.later >= 150) tail.push_back(candidate);
  ASSERT_EQ(tail.size(), late.size());
  for (std::size_t i = 0; i < tail.size(); ++i) {
    EXPECT_EQ(tail[i].earlier, late[i].earlier);
    EXPECT_EQ(tail[i].later, late[i].later);
  }
}

// The settled part of the cloud counts in every extent: a new keyframe whose own points are all
// on one side is centred on the settled cloud's extent, and the settled cloud does not move.
TEST(CentringAgainstASettledCloud, TheSettledPointsCountInTheExtent) {
  Eigen::Matrix3Xd settled(3, 2);
  settled.col(0) = Eigen::Vector3d(-0.02, 0.0, 0.0);
  settled.col(1) = Eigen::Vector3d(0.03, 0.0, 0.0);
  const std::vector<Eigen::Isometry3d> poses{Eigen::Isometry3d::Identity()};
  Eigen::Matrix3Xd own(3, 1);
  own.col(0) = Eigen::Vector3d(0.01, 0.0, 0.0);
  const std::vector<Eigen::Matrix3Xd> hand_points{own};
  const std::vector<Eigen::Isometry3d> centred =
      centredBetweenContacts(poses, hand_points, {0.0}, 1, 1e-4, settled);
  // Extent [-0.02, 0.03] in the object frame: its middle, 0.005, goes to the midpoint 0.
  EXPECT_NEAR(centred[0].translation().x(), -0.005, 1e-12);
  const std::vector<Eigen::Isometry3d> alone =
      centredBetweenContacts(poses, hand_points, {0.0}, 1, 1e-4);
  EXPECT_NEAR(alone[0].translation().x(), -0.01, 1e-4);  // its own voxel centroid only
}

}  // namespace
}  // namespace tactex::estimation
