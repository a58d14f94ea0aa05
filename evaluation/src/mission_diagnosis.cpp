#include "tactex/evaluation/mission_diagnosis.hpp"

#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tactex/evaluation/belief_calibration.hpp"

namespace tactex::evaluation {
namespace {

// True surface points the cloud is measured against: about 0.3 mm apart on the canonical
// objects' surfaces, so a point on the surface reads well under the 1.5 mm bar.
constexpr int kSurfacePoints = 40000;

bool motionStage(const std::string& stage) {
  return stage == "grasp" || stage == "exploration" || stage == "reorientation";
}

std::string millimetres(double metres) {
  std::ostringstream text;
  text.precision(3);
  text << metres * 1e3 << " mm";
  return text.str();
}

std::string percent(double share) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << 100.0 * share << "%";
  return text.str();
}

}  // namespace

const std::vector<std::string>& diagnosisStages() {
  static const std::vector<std::string> stages = {
      "time", "grasp", "exploration", "reorientation", "reconstruction", "belief", "insertion"};
  return stages;
}

MissionDiagnosis diagnoseMission(const MissionOutcome& outcome,
                                 const geometry::TriangleMesh& object, double success_error,
                                 const TruthComparisonOptions& options) {
  if (object.faceCount() == 0) throw std::invalid_argument("diagnoseMission: mesh without faces");
  if (!(success_error > 0.0)) {
    throw std::invalid_argument("diagnoseMission: success error " + millimetres(success_error) +
                                ", expected > 0");
  }
  MissionDiagnosis diagnosis;
  const bool failed = outcome.tree_status == bt::NodeStatus::kFailure;
  const bool motion_failed = failed && motionStage(outcome.failure_stage);
  // The frames at the end place the cloud on the truth only while the hand still holds the
  // object where the estimate has it: not after a halt or a failed motion (a dropped object).
  if (outcome.cloud.cols() > 0 && !outcome.timed_out && !motion_failed) {
    std::mt19937_64 rng(0);  // evaluation's own draw: the same surface for every mission
    const Eigen::Matrix3Xd surface = trueSurfacePoints(
        object, Eigen::Vector3d::Zero(), CalibrationPoints::kSurface, kSurfacePoints, rng);
    diagnosis.cloud =
        compareCloud(outcome.cloud, surface, {outcome.estimated_from_true.inverse()}, options);
    diagnosis.cloud_holds = holds(diagnosis.cloud, options);
  }
  if (outcome.success) {
    diagnosis.explanation = "inserted " + millimetres(outcome.achieved_error) + " off";
    return diagnosis;
  }
  std::ostringstream text;
  if (outcome.timed_out) {
    diagnosis.stage = "time";
    text << "halted after " << outcome.wall_seconds << " s of wall time, " << outcome.steps
         << " steps";
  } else if (motion_failed) {
    diagnosis.stage = outcome.failure_stage;
    text << outcome.failed_node << ": " << outcome.failure_reason;
  } else if (diagnosis.cloud.points > 0 && !diagnosis.cloud_holds) {
    diagnosis.stage = "reconstruction";
    text << "the sensed cloud lies " << millimetres(diagnosis.cloud.median)
         << " (median) from the true surface, " << percent(diagnosis.cloud.beyond_share)
         << " of its " << diagnosis.cloud.points << " points beyond "
         << millimetres(options.beyond_distance) << "; the best orientation truly errs "
         << millimetres(outcome.chosen_error);
  } else if (outcome.chosen_error < 0.0) {
    diagnosis.stage = outcome.failure_stage.empty() ? "belief" : outcome.failure_stage;
    text << "no orientation was chosen"
         << (outcome.failure_reason.empty() ? "" : ": " + outcome.failure_reason);
  } else if (outcome.chosen_error >= success_error) {
    diagnosis.stage = "belief";
    text << "the cloud holds (median " << millimetres(diagnosis.cloud.median)
         << "), but the belief's best orientation truly errs " << millimetres(outcome.chosen_error)
         << " (fit probability " << outcome.best_fit_probability << ")";
  } else if (!failed) {
    diagnosis.stage = "reorientation";
    text << "the best orientation errs " << millimetres(outcome.chosen_error)
         << ", but the object ended in one that errs " << millimetres(outcome.achieved_error);
  } else {
    diagnosis.stage = outcome.failure_stage.empty() ? "insertion" : outcome.failure_stage;
    text << "the best orientation truly errs " << millimetres(outcome.chosen_error) << ", but "
         << outcome.failed_node << ": " << outcome.failure_reason;
  }
  diagnosis.explanation = text.str();
  return diagnosis;
}

}  // namespace tactex::evaluation
