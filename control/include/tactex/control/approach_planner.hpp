// Approach planning: a collision-free SE(3) path of the hand holding the object, from where
// the hand is to the pre-insertion pose above the hole, around the work cell's fixtures.
// OMPL plans (RRTConnect with path simplification by default, any listed planner by name);
// FCL checks every state of the hand-plus-object geometry against the fixtures, and OMPL's
// motion validator checks each path segment at a fine resolution.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::control {

struct ApproachOptions {
  std::string planner = "RRTConnect";
  double time_limit = 2.0;  // s of planning before giving up
  bool simplify = true;     // shortcutting and smoothing of the found path
  // Every pose the planner checks keeps this distance (m) from every fixture, and consecutive
  // checks along a motion move no point of the hand by more than it: then every pose between
  // two checks is within half a margin of a checked one, so the whole motion is collision-free
  // and not only its samples.
  double clearance_margin = 0.002;
  // m, world frame: the box the hand's origin stays in.
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.5, -0.5, 0.0), Eigen::Vector3d(0.8, 0.5, 0.6)};

  // planner (one of approachPlannerNames()), time_limit, simplify and clearance_margin.
  static const robot::ParameterList<ApproachOptions>& parameters();
  // Throws robot::InvalidParameter naming the first field out of range, or the workspace when
  // it is empty or not finite.
  void validate() const;
};

struct ApproachPath {
  std::vector<Eigen::Isometry3d> waypoints;  // world <- hand, first = start, last = goal
  std::string planner;
  double planning_seconds = 0.0;
  [[nodiscard]] double translationLength() const;
};

enum class ApproachPlanResult {
  kFound,
  kStartBlocked,  // the moving geometry at the start hits a fixture or is inside the margin
  kGoalBlocked,   // likewise at the goal
  kNoPath,        // no collision-free path within the time limit
};

struct ApproachPlanOutcome {
  ApproachPlanResult result = ApproachPlanResult::kNoPath;
  std::string reason;  // one line, naming the fixture or the planner and its time limit
  std::optional<ApproachPath> path;
  double planning_seconds = 0.0;
  [[nodiscard]] bool success() const { return result == ApproachPlanResult::kFound; }
};

// Planner names accepted by ApproachOptions::planner.
[[nodiscard]] const std::vector<std::string>& approachPlannerNames();

// The hand's own collision shape in the hand frame for the given joints: both rollers (as
// boxes around the cylinders) and the palm above them.
[[nodiscard]] geometry::TriangleMesh handCollisionMesh(const robot::GripperModel& model,
                                                       const robot::JointVector& joints);

class ApproachPlanner {
 public:
  // `fixtures`: world-frame meshes (see robot::WorkCell::obstacles). Throws std::invalid_argument
  // on an empty or malformed mesh.
  explicit ApproachPlanner(
      const std::vector<std::pair<std::string, geometry::TriangleMesh>>& fixtures);
  ~ApproachPlanner();
  ApproachPlanner(const ApproachPlanner&) = delete;
  ApproachPlanner& operator=(const ApproachPlanner&) = delete;

  // `moving`: the hand plus the held object (the object's predicted mesh, e.g. the GP mean
  // inflated by k sigma, placed by its estimated pose), in the hand frame.
  //
  // A start or goal whose moving geometry hits a fixture or comes within the clearance margin
  // is an outcome (kStartBlocked / kGoalBlocked, the reason naming the fixture), not an error:
  // it depends on the predicted object, which the caller cannot check beforehand, and a tree
  // can answer it (lift first, re-estimate, inflate less). So is finding no path in the time
  // limit (kNoPath). Throws std::invalid_argument for bad options (an unknown planner name,
  // listing the valid ones), an empty or non-finite mesh, or a start or goal outside the
  // workspace (options that do not fit the cell).
  //
  // The path is a function of `rng`: every plan re-seeds OMPL's process-wide seed generator
  // from it, so plans must not run concurrently in one process.
  [[nodiscard]] ApproachPlanOutcome plan(const geometry::TriangleMesh& moving,
                                         const Eigen::Isometry3d& start,
                                         const Eigen::Isometry3d& goal,
                                         const ApproachOptions& options,
                                         std::mt19937_64& rng) const;

  // The first fixture the moving geometry hits at `pose`, or an empty string.
  [[nodiscard]] std::string collidingFixture(const geometry::TriangleMesh& moving,
                                             const Eigen::Isometry3d& pose) const;

  // The planner's validity check: true when the moving geometry at `pose` is at least
  // `margin` (m, > 0) away from every fixture.
  [[nodiscard]] bool keepsMargin(const geometry::TriangleMesh& moving,
                                 const Eigen::Isometry3d& pose, double margin) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace tactex::control
