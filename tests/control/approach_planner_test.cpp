#include "tactex/control/approach_planner.hpp"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>

#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::control {
namespace {

using Fixtures = std::vector<std::pair<std::string, geometry::TriangleMesh>>;

Eigen::Isometry3d handAt(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, z;
  return pose;
}

// Hand plus a held cylinder, in the hand frame.
geometry::TriangleMesh handWithObject() {
  const robot::GripperModel model;
  geometry::TriangleMesh moving = handCollisionMesh(model, robot::JointVector::Zero());
  const geometry::TriangleMesh object = geometry::cylinderMesh(0.015, 0.04, 24);
  const int offset = moving.vertexCount();
  moving.vertices.conservativeResize(3, offset + object.vertexCount());
  moving.vertices.rightCols(object.vertexCount()) = object.vertices;
  moving.faces.conservativeResize(3, moving.faceCount() + object.faceCount());
  moving.faces.rightCols(object.faceCount()) = object.faces.array() + offset;
  return moving;
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fclModel(const geometry::TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points;
  for (int i = 0; i < mesh.vertexCount(); ++i)
    points.emplace_back(mesh.vertices.col(i));
  std::vector<fcl::Triangle> triangles;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    triangles.emplace_back(mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f));
  }
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

// Checks the path with FCL directly, independent of the planner's own checks: every waypoint
// and every 1 mm (and 0.5 deg) along each segment, interpolated as OMPL's SE(3) space does.
void expectCollisionFree(const ApproachPath& path, const geometry::TriangleMesh& moving,
                         const Fixtures& fixtures) {
  const auto moving_model = fclModel(moving);
  std::vector<fcl::CollisionObjectd> obstacles;
  for (const auto& fixture : fixtures) {
    obstacles.emplace_back(fclModel(fixture.second), fcl::Transform3d::Identity());
  }
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const Eigen::Isometry3d& a = path.waypoints[i];
    const Eigen::Isometry3d& b = path.waypoints[i + 1];
    const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
    const double distance = (b.translation() - a.translation()).norm();
    const int steps =
        std::max(2, static_cast<int>(std::max(distance / 0.001, qa.angularDistance(qb) / 0.0087)));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      fcl::Transform3d pose = fcl::Transform3d::Identity();
      pose.linear() = qa.slerp(t, qb).toRotationMatrix();
      pose.translation() = (1 - t) * a.translation() + t * b.translation();
      fcl::CollisionObjectd hand(moving_model, pose);
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(&hand, &obstacles[o], request, result);
        ASSERT_FALSE(result.isCollision())
            << "segment " << i << " t " << t << " hits " << fixtures[o].first;
      }
    }
  }
}

Fixtures wallBetween() {
  Eigen::Isometry3d wall = Eigen::Isometry3d::Identity();
  wall.translation() << 0.15, 0.0, 0.15;
  return {{"wall", geometry::boxMesh(Eigen::Vector3d(0.02, 0.6, 0.3)).transformed(wall)}};
}

TEST(ApproachPlanner, FindsAPathAroundAWallThatIsCollisionFree) {
  const Fixtures fixtures = wallBetween();
  const ApproachPlanner planner(fixtures);
  const geometry::TriangleMesh moving = handWithObject();
  std::mt19937_64 rng(1);
  for (const char* name : {"RRTConnect", "KPIECE1"}) {
    ApproachOptions options;
    options.planner = name;
    options.time_limit = 10.0;  // an upper bound for a loaded machine, not the expected time
    const Eigen::Isometry3d start = handAt(0.0, 0.0, 0.15);
    const Eigen::Isometry3d goal = handAt(0.3, 0.0, 0.15);
    const ApproachPlanOutcome outcome = planner.plan(moving, start, goal, options, rng);
    ASSERT_TRUE(outcome.path.has_value()) << outcome.reason;
    const ApproachPath& path = *outcome.path;
    ASSERT_GE(path.waypoints.size(), 3u) << "a straight line would cross the wall";
    EXPECT_LT((path.waypoints.front().translation() - start.translation()).norm(), 1e-9);
    EXPECT_LT((path.waypoints.back().translation() - goal.translation()).norm(), 1e-9);
    EXPECT_GT(path.translationLength(), 0.3);
    EXPECT_EQ(path.planner, name);
    expectCollisionFree(path, moving, fixtures);
  }
}

TEST(ApproachPlanner, TheSameSeedGivesTheSamePathWithinOneProcess) {
  const ApproachPlanner planner(wallBetween());
  const geometry::TriangleMesh moving = handWithObject();
  auto planWithSeed = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ApproachPlanOutcome outcome = planner.plan(moving, handAt(0.0, 0.0, 0.15),
                                               handAt(0.3, 0.0, 0.15), ApproachOptions{}, rng);
    if (!outcome.path) throw std::runtime_error(outcome.reason);
    return *outcome.path;
  };
  const ApproachPath first = planWithSeed(7);
  (void)planWithSeed(8);  // moves OMPL's generators on
  const ApproachPath again = planWithSeed(7);
  ASSERT_EQ(first.waypoints.size(), again.waypoints.size());
  for (std::size_t i = 0; i < first.waypoints.size(); ++i) {
    EXPECT_TRUE(first.waypoints[i].isApprox(again.waypoints[i], 1e-12)) << "waypoint " << i;
  }
}

// The validity check answers "at least the margin away" without computing the distance (see
// keepsMargin in approach_planner.cpp); it must agree with FCL's exact distance, also for the
// poses just inside and just outside the margin.
TEST(ApproachPlanner, TheMarginCheckAgreesWithTheExactDistance) {
  Eigen::Isometry3d ball_pose = Eigen::Isometry3d::Identity();
  ball_pose.translation() << 0.0, 0.0, 0.1;
  const Fixtures fixtures{
      {"ball", geometry::sphereMesh(0.03, 3).transformed(ball_pose)},
      {"block", geometry::boxMesh(Eigen::Vector3d(0.2, 0.2, 0.02), 8)
                    .transformed(Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.01)))}};
  const ApproachPlanner planner(fixtures);
  const geometry::TriangleMesh moving = handWithObject();
  const auto moving_model = fclModel(moving);
  std::vector<fcl::CollisionObjectd> obstacles;
  for (const auto& fixture : fixtures)
    obstacles.emplace_back(fclModel(fixture.second), fcl::Transform3d::Identity());
  constexpr double kMargin = 0.002;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> lateral(-0.06, 0.06);
  std::uniform_real_distribution<double> height(0.03, 0.2);
  std::normal_distribution<double> normal;
  int just_inside = 0;   // exact distance in [margin - 1 mm, margin)
  int just_outside = 0;  // in [margin, margin + 1 mm)
  for (int i = 0; i < 1500; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                        .normalized()
                        .toRotationMatrix();
    pose.translation() << lateral(rng), lateral(rng), height(rng);
    double exact = std::numeric_limits<double>::infinity();
    fcl::CollisionObjectd hand(moving_model, pose);
    for (const fcl::CollisionObjectd& obstacle : obstacles) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(&hand, &obstacle, request, result);
      exact = std::min(exact, result.min_distance);
    }
    if (exact >= kMargin - 0.001 && exact < kMargin) ++just_inside;
    if (exact >= kMargin && exact < kMargin + 0.001) ++just_outside;
    ASSERT_EQ(planner.keepsMargin(moving, pose, kMargin), exact >= kMargin)
        << "pose " << i << ": exact distance " << exact << " m";
  }
  EXPECT_GE(just_inside, 10);
  EXPECT_GE(just_outside, 10);
  EXPECT_THROW((void)planner.keepsMargin(moving, Eigen::Isometry3d::Identity(), 0.0),
               std::invalid_argument);
}

TEST(ApproachPlanner, EnclosedGoalIsAFailureWithAReason) {
  // A closed cage of six walls around the goal: the goal itself is free but unreachable.
  Fixtures cage;
  const Eigen::Vector3d centre(0.3, 0.0, 0.25);
  const double inner = 0.3;
  const double wall = 0.02;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Eigen::Vector3d size = Eigen::Vector3d::Constant(inner + 2 * wall);
      size[axis] = wall;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = centre;
      pose.translation()[axis] += side * (0.5 * inner + 0.5 * wall);
      cage.emplace_back("cage" + std::to_string(axis) + (side > 0 ? "+" : "-"),
                        geometry::boxMesh(size).transformed(pose));
    }
  }
  const ApproachPlanner planner(cage);
  ApproachOptions options;
  options.time_limit = 0.5;
  std::mt19937_64 rng(2);
  const ApproachPlanOutcome outcome =
      planner.plan(handWithObject(), handAt(-0.2, 0.0, 0.25), handAt(0.3, 0.0, 0.25), options, rng);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ApproachPlanResult::kNoPath) << outcome.reason;
  EXPECT_FALSE(outcome.path.has_value());
  EXPECT_NE(outcome.reason.find("no collision-free path"), std::string::npos) << outcome.reason;
  EXPECT_NE(outcome.reason.find("0.5 s"), std::string::npos) << outcome.reason;
  EXPECT_GE(outcome.planning_seconds, options.time_limit);
}

TEST(ApproachPlanner, ATinyTimeLimitIsAFailureWithAReason) {
  // Around a wall, with no time to grow trees: a path exists, but none is found.
  const ApproachPlanner planner(wallBetween());
  ApproachOptions options;
  options.time_limit = 1e-6;
  std::mt19937_64 rng(6);
  const ApproachPlanOutcome outcome =
      planner.plan(handWithObject(), handAt(0.0, 0.0, 0.15), handAt(0.3, 0.0, 0.15), options, rng);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ApproachPlanResult::kNoPath) << outcome.reason;
  EXPECT_FALSE(outcome.success());
  EXPECT_NE(outcome.reason.find("1e-06 s"), std::string::npos) << outcome.reason;
}

TEST(ApproachPlanner, AStartInsideTheClearanceMarginIsBlocked) {
  const ApproachPlanner planner(wallBetween());
  const geometry::TriangleMesh moving = handWithObject();
  // Bisect for the x where the hand first touches the wall, then back off by half a margin.
  double free_x = 0.0;
  double hit_x = 0.15;
  while (hit_x - free_x > 1e-5) {
    const double mid = 0.5 * (free_x + hit_x);
    (planner.collidingFixture(moving, handAt(mid, 0.0, 0.15)).empty() ? free_x : hit_x) = mid;
  }
  ApproachOptions options;
  std::mt19937_64 rng(5);
  const Eigen::Isometry3d start = handAt(free_x - 0.5 * options.clearance_margin, 0.0, 0.15);
  const ApproachPlanOutcome outcome =
      planner.plan(moving, start, handAt(0.3, 0.0, 0.15), options, rng);
  EXPECT_EQ(outcome.result, ApproachPlanResult::kStartBlocked) << outcome.reason;
  EXPECT_NE(outcome.reason.find("closer than the clearance margin"), std::string::npos)
      << outcome.reason;
}

TEST(ApproachPlanner, UnknownPlannerListsTheValidOnes) {
  const ApproachPlanner planner(wallBetween());
  ApproachOptions options;
  options.planner = "Dijkstra";
  std::mt19937_64 rng(3);
  try {
    (void)planner.plan(handWithObject(), handAt(0, 0, 0.15), handAt(0.3, 0, 0.15), options, rng);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("Dijkstra"), std::string::npos);
    for (const std::string& name : approachPlannerNames()) {
      EXPECT_NE(what.find(name), std::string::npos) << name;
    }
  }
}

TEST(ApproachPlanner, StartInCollisionNamesTheFixture) {
  const ApproachPlanner planner(wallBetween());
  std::mt19937_64 rng(4);
  const ApproachPlanOutcome outcome = planner.plan(handWithObject(), handAt(0.15, 0.0, 0.15),
                                                   handAt(0.3, 0, 0.15), ApproachOptions{}, rng);
  EXPECT_EQ(outcome.result, ApproachPlanResult::kStartBlocked) << outcome.reason;
  EXPECT_NE(outcome.reason.find("start pose collides with wall"), std::string::npos)
      << outcome.reason;
}

TEST(ApproachPlanner, GoalInCollisionNamesTheFixture) {
  const ApproachPlanner planner(wallBetween());
  std::mt19937_64 rng(4);
  const ApproachPlanOutcome outcome = planner.plan(handWithObject(), handAt(0.0, 0.0, 0.15),
                                                   handAt(0.15, 0, 0.15), ApproachOptions{}, rng);
  EXPECT_EQ(outcome.result, ApproachPlanResult::kGoalBlocked) << outcome.reason;
  EXPECT_NE(outcome.reason.find("goal pose collides with wall"), std::string::npos)
      << outcome.reason;
}

TEST(ApproachPlanner, APoseOutsideTheWorkspaceIsBadInput) {
  const ApproachPlanner planner(wallBetween());
  std::mt19937_64 rng(4);
  EXPECT_THROW((void)planner.plan(handWithObject(), handAt(0.0, 0.0, 0.15), handAt(2.0, 0, 0.15),
                                  ApproachOptions{}, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
