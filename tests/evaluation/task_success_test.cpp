// Tasks and success judged by one number: the margin by which a generated hole must reject
// every orientation outside the target's family is the error below which an insertion
// counts as a success, so an orientation that succeeds is always one of the target's family.
#include <gtest/gtest.h>

#include <string>

#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/estimation/scoring/scoring_options.hpp"
#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/evaluation/truly_fits.hpp"
#include "tactex/geometry/so3.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/insertion_error.hpp"

namespace tactex::evaluation {
namespace {

TEST(InsertionTolerance, TheHolesAndEverySuccessJudgeReadOneNumber) {
  const double tolerance = robot::kInsertionTolerance;
  EXPECT_EQ(sim::FitFamilyOptions{}.min_far_error, tolerance);
  EXPECT_EQ(PaperModeSettings{}.success_error, tolerance);
  EXPECT_EQ(MissionSpec{}.success_error, tolerance);
  EXPECT_EQ(CampaignConfig{}.success_error, tolerance);
  EXPECT_EQ(estimation::ScoringOptions{}.success_error, tolerance);
  bt::Factory factory;
  declarePaperProtocolNodes(factory);
  const bt::NodeManifest& manifest = factory.manifests().at("TrulyFits");
  bool found = false;
  for (const bt::PortInfo& port : manifest.ports) {
    if (port.name != "max_error") continue;
    found = true;
    ASSERT_TRUE(port.default_text.has_value());
    EXPECT_EQ(std::stod(*port.default_text), tolerance);
  }
  EXPECT_TRUE(found);
}

// Over the scorer's whole candidate grid (the orientations a mission can insert in), the
// candidates of a canonical task that succeed all lie within the target's family, and there is
// at least one: the task can be solved, and only by knowing the shape.
class CanonicalSuccesses : public ::testing::TestWithParam<int> {};

TEST_P(CanonicalSuccesses, AreAllInTheTargetsFamilyAndExist) {
  const sim::InsertionTask task = sim::canonicalTask(GetParam());
  const sim::FitFamilyOptions family;
  const estimation::OrientationGrid grid = estimation::OrientationGrid::tiltGrid();
  sim::InsertionErrorEvaluator truth(task.mesh, task.hole);
  const Eigen::Matrix3d target = task.target.toRotationMatrix();
  int successes = 0;
  for (int o = 0; o < grid.size(); ++o) {
    const Eigen::Matrix3d orientation = grid.rotation(o);
    if (!(truth.insertionError(orientation) < robot::kInsertionTolerance)) continue;
    ++successes;
    EXPECT_LE(geometry::angularDistance(target, orientation), family.family_angle)
        << "candidate " << o << " succeeds far from the target";
  }
  EXPECT_GE(successes, 1);
}

INSTANTIATE_TEST_SUITE_P(Evaluation, CanonicalSuccesses, ::testing::Range(0, 15));

}  // namespace
}  // namespace tactex::evaluation
