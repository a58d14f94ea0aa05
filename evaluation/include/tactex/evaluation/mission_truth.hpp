// EVALUATION code: the ground truth of one simulated mission while it runs, for evaluation
// code only (the outcome after the tree, the paper protocol's stop, per-step records). The
// robot side never sees it: runSimulatedMission hands it to MissionSpec::prepare, never to the
// mission context.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/robot/object_sensing.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::evaluation {

class MissionTruth {
 public:
  // Keeps references: all four must outlive it.
  MissionTruth(const sim::Oracle& oracle, const robot::ObjectSensing& sensing,
               const sim::InsertionTask& task, const estimation::FitScorerModel& scorer);

  // The sensing's object frame <- the true object frame, now (identity when the sensing knows
  // the true pose, the reconstruction's error otherwise).
  [[nodiscard]] Eigen::Isometry3d estimatedFromTrue() const;

  // True insertion error (m) with the true object turned to `plate_from_true_object`
  // (rotation of the true object frame in the hole plate's frame) and placed as the nodes
  // place it: `centre`, the belief's centre (a point of the sensing's object frame), on the
  // hole axis; without one, the true centroid.
  [[nodiscard]] double errorIn(const Eigen::Matrix3d& plate_from_true_object,
                               const std::optional<Eigen::Vector3d>& centre) const;

  // True insertion error (m) of candidate orientation `index` of the scorer's grid, an
  // orientation of the sensing's object frame, placed as errorIn does. Throws
  // std::out_of_range for an index outside the grid.
  [[nodiscard]] double candidateError(int index,
                                      const std::optional<Eigen::Vector3d>& centre) const;

 private:
  const sim::Oracle& oracle_;
  const robot::ObjectSensing& sensing_;
  const sim::InsertionTask& task_;
  const estimation::FitScorerModel& scorer_;
};

}  // namespace tactex::evaluation
