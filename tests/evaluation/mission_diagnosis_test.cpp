// Where a mission was lost: the first broken link of motion, reconstruction, belief,
// reorientation and insertion, each with its numbers. A 40 x 30 x 20 mm box stands for the
// object; its sensed cloud is points of its own surface (holds), or those points pushed 4 mm
// out along x (a cloud that no rigid motion lays on the box: half of it is 4 mm off).
#include "tactex/evaluation/mission_diagnosis.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "tactex/evaluation/belief_calibration.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::evaluation {
namespace {

constexpr double kTolerance = 0.002;

const geometry::TriangleMesh& box() {
  static const geometry::TriangleMesh mesh =
      geometry::boxMesh(Eigen::Vector3d(0.040, 0.030, 0.020));
  return mesh;
}

Eigen::Matrix3Xd surfaceCloud() {
  std::mt19937_64 rng(5);
  return trueSurfacePoints(box(), Eigen::Vector3d::Zero(), CalibrationPoints::kSurface, 400, rng);
}

MissionOutcome failedAtTheInsertion() {
  MissionOutcome outcome;
  outcome.tree_status = bt::NodeStatus::kFailure;
  outcome.steps = 10;
  outcome.cloud = surfaceCloud();
  outcome.chosen_error = 0.001;
  outcome.achieved_error = 0.006;
  outcome.failed_node = "CheckClearance";
  outcome.failure_stage = "insertion";
  outcome.failure_reason = "the predicted object overlaps the plate by 3.5 mm";
  return outcome;
}

TEST(MissionDiagnosis, ASuccessIsLostNowhere) {
  MissionOutcome outcome = failedAtTheInsertion();
  outcome.tree_status = bt::NodeStatus::kSuccess;
  outcome.success = true;
  outcome.achieved_error = 0.0012;
  const MissionDiagnosis diagnosis = diagnoseMission(outcome, box(), kTolerance);
  EXPECT_TRUE(diagnosis.stage.empty()) << diagnosis.stage;
  EXPECT_TRUE(diagnosis.cloud_holds);
  // Points of the surface, measured against a dense sampling of it.
  EXPECT_LT(diagnosis.cloud.median, 0.0005);
}

TEST(MissionDiagnosis, AFittingChoiceRefusedByTheClearanceCheckIsLostInTheInsertion) {
  const MissionDiagnosis diagnosis = diagnoseMission(failedAtTheInsertion(), box(), kTolerance);
  EXPECT_EQ(diagnosis.stage, "insertion");
  EXPECT_NE(diagnosis.explanation.find("CheckClearance"), std::string::npos)
      << diagnosis.explanation;
}

TEST(MissionDiagnosis, AGoodCloudUnderABadChoiceIsTheBeliefs) {
  MissionOutcome outcome = failedAtTheInsertion();
  outcome.chosen_error = 0.005;
  const MissionDiagnosis diagnosis = diagnoseMission(outcome, box(), kTolerance);
  EXPECT_EQ(diagnosis.stage, "belief");
  EXPECT_NE(diagnosis.explanation.find("errs 5 mm"), std::string::npos) << diagnosis.explanation;
}

TEST(MissionDiagnosis, ASmearedCloudIsTheReconstructions) {
  MissionOutcome outcome = failedAtTheInsertion();
  outcome.chosen_error = 0.005;
  for (Eigen::Index i = 0; i < outcome.cloud.cols(); i += 2)
    outcome.cloud(0, i) += 0.004;
  const MissionDiagnosis diagnosis = diagnoseMission(outcome, box(), kTolerance);
  EXPECT_EQ(diagnosis.stage, "reconstruction");
  EXPECT_FALSE(diagnosis.cloud_holds);
}

TEST(MissionDiagnosis, AFittingChoiceTheObjectNeverReachedIsTheReorientations) {
  MissionOutcome outcome = failedAtTheInsertion();
  outcome.tree_status = bt::NodeStatus::kSuccess;
  const MissionDiagnosis diagnosis = diagnoseMission(outcome, box(), kTolerance);
  EXPECT_EQ(diagnosis.stage, "reorientation");
  EXPECT_NE(diagnosis.explanation.find("errs 6 mm"), std::string::npos) << diagnosis.explanation;
}

TEST(MissionDiagnosis, AMotionThatFailedComesFirst) {
  MissionOutcome outcome = failedAtTheInsertion();
  outcome.chosen_error = 0.005;
  outcome.failed_node = "GraspHeld";
  outcome.failure_stage = "grasp";
  outcome.failure_reason = "lost grasp";
  const MissionDiagnosis lost = diagnoseMission(outcome, box(), kTolerance);
  EXPECT_EQ(lost.stage, "grasp");
  EXPECT_EQ(lost.cloud.points, 0);  // the frames at the end no longer hold the object
  outcome.timed_out = true;
  EXPECT_EQ(diagnoseMission(outcome, box(), kTolerance).stage, "time");
}

TEST(MissionDiagnosis, RefusesAnEmptyMeshAndANonPositiveTolerance) {
  EXPECT_THROW((void)diagnoseMission(failedAtTheInsertion(), geometry::TriangleMesh{}, kTolerance),
               std::invalid_argument);
  EXPECT_THROW((void)diagnoseMission(failedAtTheInsertion(), box(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::evaluation
