// EVALUATION code: reads the simulator's truth (see the header).
#include "tactex/evaluation/mission_truth.hpp"

#include <stdexcept>
#include <string>

#include "tactex/sim/insertion_error.hpp"

namespace tactex::evaluation {

MissionTruth::MissionTruth(const sim::Oracle& oracle, const robot::ObjectSensing& sensing,
                           const sim::InsertionTask& task, const estimation::FitScorerModel& scorer)
    : oracle_(oracle), sensing_(sensing), task_(task), scorer_(scorer) {}

Eigen::Isometry3d MissionTruth::estimatedFromTrue() const {
  return sensing_.objectInHand().inverse() * oracle_.objectInHand();
}

double MissionTruth::errorIn(const Eigen::Matrix3d& plate_from_true_object,
                             const std::optional<Eigen::Vector3d>& centre) const {
  geometry::TriangleMesh placed = task_.mesh;
  // The centre is a point of the sensing's frame; the hole receives it on its axis.
  if (centre) placed.vertices.colwise() -= estimatedFromTrue().inverse() * *centre;
  sim::InsertionErrorEvaluator truth(placed, task_.hole);
  return truth.insertionError(plate_from_true_object);
}

double MissionTruth::candidateError(int index, const std::optional<Eigen::Vector3d>& centre) const {
  if (index < 0 || index >= scorer_.orientations().size()) {
    throw std::out_of_range("candidate orientation " + std::to_string(index) +
                            " outside the scorer's grid of " +
                            std::to_string(scorer_.orientations().size()));
  }
  // A candidate turns the sensing's frame; the true frame differs from it by the estimate.
  const Eigen::Matrix3d plate_from_true =
      scorer_.orientations().rotation(index) * estimatedFromTrue().rotation();
  return errorIn(plate_from_true, centre);
}

}  // namespace tactex::evaluation
