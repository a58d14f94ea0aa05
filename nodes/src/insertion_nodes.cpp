#include "insertion_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mission_geometry.hpp"
#include "node_support.hpp"
#include "tactex/control/approach_planner.hpp"
#include "tactex/control/insertion_clearance.hpp"

namespace tactex::nodes {
namespace {

geometry::TriangleMesh transformed(const geometry::TriangleMesh& mesh,
                                   const Eigen::Isometry3d& pose) {
  geometry::TriangleMesh out = mesh;
  out.vertices = pose * mesh.vertices;
  return out;
}

geometry::TriangleMesh joined(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  geometry::TriangleMesh out;
  out.vertices.resize(3, a.vertexCount() + b.vertexCount());
  out.vertices << a.vertices, b.vertices;
  out.faces.resize(3, a.faceCount() + b.faceCount());
  out.faces << a.faces, (b.faces.array() + a.vertexCount()).matrix();
  return out;
}

// The belief's surface `std_multiple` posterior standard deviations outside its mean (inside
// when negative), with its centre at the origin: the scorer and the clearance check put that
// centre on the hole axis.
geometry::TriangleMesh centredSurfaceMesh(const estimation::ShapeBelief& belief,
                                          const estimation::DirectionGrid& grid,
                                          double std_multiple = 0.0) {
  geometry::TriangleMesh mesh = belief.surfaceMesh(grid, std_multiple);
  mesh.vertices.colwise() -= belief.centre();
  return mesh;
}

void requireTarget(const bt::TreeNode& node, const TargetHandle& target) {
  if (!target || target->purpose != OrientationTarget::Purpose::kInsert) {
    throw bt::RuntimeError("node " + node.describe() +
                           ": port 'target' needs an insertion orientation (ScoreOrientations' "
                           "best), not an exploration target");
  }
}

}  // namespace

PlanApproach::PlanApproach(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::ActionNode(name, std::move(config)), context_(context) {
  detail::checkLiteralParameters(*this, control::ApproachOptions::parameters());
}

bt::PortList PlanApproach::providedPorts() {
  bt::PortList ports{
      bt::Required(bt::InputPort<BeliefHandle>("belief", "the object's shape belief")),
      bt::Required(bt::InputPort<TargetHandle>("target", "the insertion orientation")),
      bt::InputPort<double>("lift", "0.01",
                            "height of the object's lowest point above the plate at the path's "
                            "end [m], > 0"),
      bt::InputPort<double>("depth", "0.01", "how far below the plate top to insert [m], > 0"),
      bt::InputPort<double>("roller_margin", "0.002",
                            "least gap between the rollers and the plate when inserted [m], >= 0"),
      bt::OutputPort<ApproachHandle>("approach", "the path and the descent after it"),
      detail::reasonPort()};
  detail::addParameterPorts(ports, control::ApproachOptions::parameters());
  return ports;
}

bt::NodeStatus PlanApproach::tick() {
  const auto belief = requireInput<BeliefHandle>("belief");
  const auto target = requireInput<TargetHandle>("target");
  requireTarget(*this, target);
  const double lift = requireInput<double>("lift");
  const double depth = requireInput<double>("depth");
  const double roller_margin = requireInput<double>("roller_margin");
  if (!(lift > 0.0) || !(depth > 0.0) || !(roller_margin >= 0.0)) {
    throw bt::NodeExecutionError("node " + describe() +
                                 ": ports 'lift' and 'depth' must be > 0 and 'roller_margin' >= 0");
  }
  if (!belief || belief->empty()) return detail::failNode(*this, context_, "no belief");
  const auto options = detail::optionsFromPorts(*this, control::ApproachOptions::parameters());
  const robot::HolePlate& plate = context_.cell.requirePlate("PlanApproach");
  robot::RollerGrasper& grasper = *context_.grasper;

  // Where the object is in the hand, and the hand's shape now.
  const Eigen::Isometry3d hand_from_object = context_.sensing->objectInHand();
  const geometry::TriangleMesh object_in_hand =
      transformed(centredSurfaceMesh(*belief, context_.scorer->grid()),
                  hand_from_object * Eigen::Translation3d(belief->centre()));
  const geometry::TriangleMesh hand_mesh =
      control::handCollisionMesh(grasper.model(), grasper.latest().joints);

  // Goal: the hand turned as now, the belief's centre over the hole, the object's lowest point
  // `lift` above the plate's top face.
  const Eigen::Isometry3d start = detail::worldFromHand(grasper);
  const Eigen::Matrix3d rotation = start.rotation();
  const Eigen::Matrix3Xd object_offsets = rotation * object_in_hand.vertices;
  const Eigen::Vector3d centre_offset = rotation * (hand_from_object * belief->centre());
  const Eigen::Vector3d hole = plate.pose.translation();
  const double object_bottom = object_offsets.row(2).minCoeff();
  const double roller_bottom = (rotation * hand_mesh.vertices).row(2).minCoeff();
  const double hang = roller_bottom - object_bottom;  // how far the object reaches below
  const double reachable_depth = std::min(depth, hang - roller_margin);
  if (reachable_depth <= 0.0) {
    std::ostringstream reason;
    reason << "the object reaches only " << hang * 1e3 << " mm below the rollers (need "
           << roller_margin * 1e3 << " mm of margin): it cannot enter the hole";
    return detail::failNode(*this, context_, reason.str());
  }
  Eigen::Isometry3d goal = start;
  goal.translation() = Eigen::Vector3d(hole.x() - centre_offset.x(), hole.y() - centre_offset.y(),
                                       hole.z() + lift - object_bottom);

  const control::ApproachPlanner planner(context_.cell.obstacles());
  const control::ApproachPlanOutcome outcome =
      planner.plan(joined(hand_mesh, object_in_hand), start, goal, options, context_.rng);
  if (!outcome.success()) {
    return detail::failNode(*this, context_, "no approach path: " + outcome.reason);
  }
  auto approach = std::make_shared<PlannedApproach>();
  approach->path = *outcome.path;
  approach->target = *target;
  approach->required_descent = lift + reachable_depth;
  std::ostringstream text;
  text << approach->path.waypoints.size() << " waypoints, " << approach->path.translationLength()
       << " m, planned in " << outcome.planning_seconds << " s; then "
       << approach->required_descent * 1e3 << " mm down";
  detail::noteNode(*this, context_, text.str());
  setOutput("approach", ApproachHandle(std::move(approach)));
  return bt::NodeStatus::kSuccess;
}

CheckClearance::CheckClearance(const std::string& name, bt::NodeConfig config,
                               MissionContext& context)
    : bt::ConditionNode(name, std::move(config)), context_(context) {}

bt::PortList CheckClearance::providedPorts() {
  return {bt::Required(bt::InputPort<BeliefHandle>("belief", "the object's shape belief")),
          bt::Required(bt::InputPort<TargetHandle>("target", "the insertion orientation")),
          bt::InputPort<double>("max_interference", "0.003",
                                "deepest predicted overlap with the plate to accept [m], >= 0"),
          bt::InputPort<double>("std_multiple", "0",
                                "the predicted object: the belief's surface this many posterior "
                                "standard deviations outside its mean (negative: inside; 0: the "
                                "mean shape), finite"),
          detail::reasonPort()};
}

bt::NodeStatus CheckClearance::tick() {
  const auto belief = requireInput<BeliefHandle>("belief");
  const auto target = requireInput<TargetHandle>("target");
  requireTarget(*this, target);
  const double max_interference = requireInput<double>("max_interference");
  if (!(max_interference >= 0.0)) {
    throw bt::NodeExecutionError("node " + describe() + ": port 'max_interference' = " +
                                 robot::formatParameterValue(max_interference) + ", expected >= 0");
  }
  const double std_multiple = requireInput<double>("std_multiple");
  if (!std::isfinite(std_multiple)) {
    throw bt::NodeExecutionError("node " + describe() + ": port 'std_multiple' = " +
                                 robot::formatParameterValue(std_multiple) + ", expected finite");
  }
  if (!belief || belief->empty()) return detail::failNode(*this, context_, "no belief");
  const robot::HolePlate& plate = context_.cell.requirePlate("CheckClearance");
  const control::ClearanceReport report = control::checkInsertionClearance(
      centredSurfaceMesh(*belief, context_.scorer->grid(), std_multiple), target->orientation,
      plate);
  std::ostringstream text;
  if (std_multiple != 0.0) {
    text << "(the belief's surface " << std::abs(std_multiple) << " sd "
         << (std_multiple < 0.0 ? "inside" : "outside") << " its mean) ";
  }
  if (report.passes) {
    text << "the predicted object passes with " << report.min_clearance * 1e3 << " mm clearance";
  } else {
    text << "the predicted object overlaps the plate by " << report.interference_depth * 1e3
         << " mm (accepting " << max_interference * 1e3 << " mm)";
  }
  const bool accepted = report.passes || report.interference_depth <= max_interference;
  if (!accepted) return detail::failNode(*this, context_, text.str());
  detail::noteNode(*this, context_, text.str());
  return bt::NodeStatus::kSuccess;
}

Insert::Insert(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::StatefulActionNode(name, std::move(config)), context_(context) {
  detail::checkLiteralParameters(*this, control::InsertionOptions::parameters());
}

bt::PortList Insert::providedPorts() {
  bt::PortList ports{
      bt::Required(bt::InputPort<ApproachHandle>("approach", "the path and descent to follow")),
      detail::reasonPort()};
  detail::addParameterPorts(ports, control::InsertionOptions::parameters());
  return ports;
}

bt::NodeStatus Insert::onStart() {
  approach_ = requireInput<ApproachHandle>("approach");
  if (!approach_) return detail::failNode(*this, context_, "no approach path");
  control::PathFollowingOptions follow;
  follow.period = context_.control_period;
  path_.start(*context_.grasper, approach_->path.waypoints, follow);
  phase_ = Phase::kApproach;
  failure_.clear();
  return onRunning();
}

bt::NodeStatus Insert::startRetract(const std::string& why) {
  failure_ = why;
  phase_ = Phase::kRetract;
  // Back out along the hole axis to where the descent began.
  control::PathFollowingOptions follow;
  follow.period = context_.control_period;
  retract_.start(*context_.grasper, {approach_->path.waypoints.back()}, follow);
  return bt::NodeStatus::kRunning;
}

bt::NodeStatus Insert::onRunning() {
  switch (phase_) {
    case Phase::kApproach: {
      const control::MotionStatus status = path_.tick();
      if (status == control::MotionStatus::kRunning) return bt::NodeStatus::kRunning;
      if (status != control::MotionStatus::kSucceeded) {
        return detail::failNode(*this, context_, "approach: " + path_.report().reason);
      }
      auto options = detail::optionsFromPorts(*this, control::InsertionOptions::parameters());
      options.period = context_.control_period;
      insertion_.start(*context_.grasper, approach_->required_descent, options);
      phase_ = Phase::kDescend;
      return bt::NodeStatus::kRunning;
    }
    case Phase::kDescend: {
      const control::MotionStatus status = insertion_.tick();
      if (status == control::MotionStatus::kRunning) return bt::NodeStatus::kRunning;
      const control::InsertionOutcome& outcome = insertion_.outcome();
      if (outcome.success()) {
        detail::noteNode(*this, context_, outcome.reason);
        return bt::NodeStatus::kSuccess;
      }
      return startRetract("insertion stopped: " + outcome.reason);
    }
    case Phase::kRetract: {
      const control::MotionStatus status = retract_.tick();
      if (status == control::MotionStatus::kRunning) return bt::NodeStatus::kRunning;
      return detail::failNode(*this, context_,
                              failure_ + "; backed out (" + retract_.report().reason + ")");
    }
  }
  return bt::NodeStatus::kFailure;
}

void Insert::onHalted() {
  if (phase_ == Phase::kApproach) path_.halt();
  if (phase_ == Phase::kDescend) insertion_.halt();
  if (phase_ == Phase::kRetract) retract_.halt();
  robot::stopAllMotion(*context_.grasper);
}

}  // namespace tactex::nodes
