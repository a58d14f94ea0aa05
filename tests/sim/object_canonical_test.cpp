#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tactex/geometry/so3.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/insertion_error.hpp"

namespace tactex::sim {
namespace {

TEST(CanonicalObjects, FifteenDistinctSeeds) {
  const auto& seeds = canonicalSeeds();
  ASSERT_EQ(seeds.size(), 15u);
  for (std::size_t i = 1; i < seeds.size(); ++i)
    EXPECT_LT(seeds[i - 1], seeds[i]);
  EXPECT_THROW((void)canonicalTask(15), std::invalid_argument);
  EXPECT_THROW((void)canonicalTask(-1), std::invalid_argument);
}

// Each canonical task: a closed genus-0 object at most 50 mm wide, whose hole the target
// orientation passes, and that no orientation more than 20 degrees from the target passes.
class CanonicalTask : public ::testing::TestWithParam<int> {};

TEST_P(CanonicalTask, HoleAdmitsExactlyOneOrientationFamily) {
  const TaskOptions options;
  const InsertionTask task = canonicalTask(GetParam());
  EXPECT_EQ(task.seed, canonicalSeeds()[static_cast<std::size_t>(GetParam())]);
  EXPECT_EQ(task.attempt, canonicalAttempts()[static_cast<std::size_t>(GetParam())]);

  const geometry::MeshTopology topology = geometry::analyzeTopology(task.mesh);
  EXPECT_TRUE(topology.closedOrientedManifold());
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_LE(widestExtent(task.mesh), options.object.max_extent * (1.0 + 1e-9));

  // The generator's own grid check.
  EXPECT_TRUE(task.fit.uniqueFamily());
  EXPECT_GE(task.fit.closest_far_error, options.fit.min_far_error + options.fit.margin);

  // Independently: the full sectioned measure at the target and at random orientations off
  // the generator's grid.
  InsertionErrorEvaluator evaluator(task.mesh, task.hole);
  const Eigen::Matrix3d target = task.target.toRotationMatrix();
  const InsertionResult at_target = evaluator.evaluate(target);
  EXPECT_EQ(at_target.insertion_error, 0.0);
  EXPECT_NEAR(at_target.orientation_score, options.hole.clearance, 1e-9);
  std::mt19937_64 rng(1000 + GetParam());
  int far = 0;
  double closest_far_error = 1.0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Matrix3d orientation = uniformRotation(rng).toRotationMatrix();
    if (geometry::angularDistance(target, orientation) <= options.fit.family_angle) continue;
    ++far;
    closest_far_error = std::min(closest_far_error, evaluator.insertionError(orientation));
  }
  EXPECT_GT(far, 2800);
  EXPECT_GE(closest_far_error, options.fit.min_far_error);
  // Within the family, small turns of the target still pass or nearly so: the fit is a
  // family, not a single pose. A half-degree turn moves a point 25 mm out by 0.22 mm, a
  // quarter of the clearance.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& axis : axes) {
    const Eigen::Matrix3d nudged = Eigen::AngleAxisd(0.5 * M_PI / 180, axis) * target;
    EXPECT_LT(evaluator.insertionError(nudged), 1e-3) << axis.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Evaluation, CanonicalTask, ::testing::Range(0, 15));

TEST(CanonicalObjects, OtherSeedsGiveAcceptedTasksDeterministically) {
  // A coarser check grid keeps this quick; the canonical cases use the default one.
  TaskOptions options;
  options.fit.tilt_step = 9.0 * M_PI / 180;
  options.fit.spin_step = 5.0 * M_PI / 180;
  const InsertionTask first = generateTask(14, options);
  const InsertionTask again = generateTask(14, options);
  EXPECT_TRUE(first.fit.uniqueFamily());
  EXPECT_EQ(first.attempt, again.attempt);
  EXPECT_EQ(first.mesh.vertices, again.mesh.vertices);
  EXPECT_TRUE(first.target.isApprox(again.target, 0.0));
  EXPECT_EQ(first.hole.radius(), again.hole.radius());
}

}  // namespace
}  // namespace tactex::sim
