// The kinematic world's support search takes the last contact as a hint that only prunes
// earlier: with the hint it must return the same support, bit for bit, as without it, also for
// flat faces square to the roller (where many points tie) and for hints that are far off, off
// the surface or out of the roller's reach. The support finder is private to sim/, so this test
// includes its header from the source tree.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../sim/src/kinematic_support.hpp"
#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::sim::kinematic {
namespace {

constexpr double kRadius = 0.0195;
constexpr double kHalfLength = 0.025;

Eigen::Isometry3d pose(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& position) {
  Eigen::Isometry3d frame_from_object = Eigen::Isometry3d::Identity();
  frame_from_object.linear() = rotation.toRotationMatrix();
  frame_from_object.translation() = position;
  return frame_from_object;
}

void expectSameWithHint(const SupportFinder& finder, const Eigen::Isometry3d& frame_from_object,
                        const Eigen::Vector3d& hint, const char* what) {
  CylinderSupport plain, hinted;
  const bool found = finder.find(frame_from_object, kRadius, kHalfLength, plain);
  ASSERT_EQ(finder.find(frame_from_object, kRadius, kHalfLength, hinted, &hint), found) << what;
  if (!found) return;
  EXPECT_EQ(hinted.offset, plain.offset) << what;
  EXPECT_EQ(hinted.contact, plain.contact) << what;
}

TEST(SupportHint, TheHintChangesNothing) {
  const std::vector<geometry::TriangleMesh> meshes{
      geometry::boxMesh(Eigen::Vector3d(0.03, 0.02, 0.04), 2), geometry::sphereMesh(0.015, 3),
      test::makeTorus(0.014, 0.005, 32, 16)};
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> offset(-0.004, 0.004);
  for (const geometry::TriangleMesh& mesh : meshes) {
    const SupportFinder finder(mesh);
    // A square box face toward the roller: every point of the face's middle line ties.
    expectSameWithHint(finder, pose(Eigen::Quaterniond::Identity(), {0.04, 0.0, 0.0}),
                       mesh.vertices.col(0), "square pose");
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d position(0.04, 0.0, 0.0);
    CylinderSupport last;
    ASSERT_TRUE(finder.find(pose(rotation, position), kRadius, kHalfLength, last));
    for (int step = 0; step < 200; ++step) {
      // A small turn and shift, as between two frames, with the last contact as the hint.
      const Eigen::Vector3d previous_contact = pose(rotation, position).inverse() * last.contact;
      rotation = (Eigen::Quaterniond(Eigen::AngleAxisd(
                      0.05, Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized())) *
                  rotation)
                     .normalized();
      position.y() = offset(rng);
      const Eigen::Isometry3d now = pose(rotation, position);
      expectSameWithHint(finder, now, previous_contact, "last contact");
      // A vertex anywhere (a surface point, usually far from the support) and a point off the
      // surface and out of reach.
      expectSameWithHint(finder, now, mesh.vertices.col(step % mesh.vertexCount()), "vertex");
      expectSameWithHint(finder, now, Eigen::Vector3d(0.0, 0.0, 0.0), "the centre");
      expectSameWithHint(finder, now, Eigen::Vector3d(0.5, 0.5, 0.5), "out of reach");
      // In front of the object, between it and the roller: its value lies below the support's,
      // so it bounds nothing and the search must still find the support.
      expectSameWithHint(finder, now, now.inverse() * Eigen::Vector3d(-0.05, 0.0, 0.0),
                         "in front of the object");
      ASSERT_TRUE(finder.find(now, kRadius, kHalfLength, last));
    }
  }
}

}  // namespace
}  // namespace tactex::sim::kinematic
