// EVALUATION code: where a simulated mission was lost, judged by the truth after the tree has
// finished. A mission fails at the first link of its chain that breaks:
//
//   time            the mission ran out of its wall time (MissionSpec::max_wall_seconds)
//   motion          the tree itself failed while grasping, exploring or reorienting (a lost
//                   grasp, a reorientation out of plans): the stage of the node that failed
//   reconstruction  the sensed cloud does not hold against the true surface (after its best
//                   rigid alignment: median <= 1.5 mm and <= 10% of points beyond 3 mm, the
//                   reconstruction evaluation's bar)
//   belief          the cloud holds, but the belief's best orientation truly misses the hole
//   reorientation   the best orientation fits, but the object ended in one that does not
//   insertion       the object reached a fitting orientation, but the insertion nodes refused
//                   or failed (clearance check, approach, descent)
//
// Each stage comes with the numbers that show it.
#pragma once

#include <string>
#include <vector>

#include "tactex/evaluation/reconstruction_evaluation.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::evaluation {

struct MissionDiagnosis {
  std::string stage;        // empty for a success; else grasp, exploration, ..., insertion
  std::string explanation;  // one line with the numbers
  // The sensed cloud against the true surface; not compared (no points) after a halt or a
  // failed motion, where the frames at the end no longer hold the object where it was sensed.
  CloudComparison cloud;
  bool cloud_holds = false;
};

// The stages a mission can be lost in, in the order it passes them (MissionDiagnosis::stage).
[[nodiscard]] const std::vector<std::string>& diagnosisStages();

// `object` is the true mesh in the object frame the outcome's truth refers to. Throws
// std::invalid_argument for a mesh without faces or a success error that is not positive.
[[nodiscard]] MissionDiagnosis diagnoseMission(const MissionOutcome& outcome,
                                               const geometry::TriangleMesh& object,
                                               double success_error,
                                               const TruthComparisonOptions& options = {});

}  // namespace tactex::evaluation
