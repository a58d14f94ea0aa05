#include "reorientation_nodes.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "mission_geometry.hpp"
#include "node_support.hpp"
#include "tactex/control/grasp_width.hpp"

namespace tactex::nodes {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

}  // namespace

PlanReorientation::PlanReorientation(const std::string& name, bt::NodeConfig config,
                                     MissionContext& context)
    : bt::ActionNode(name, std::move(config)), context_(context) {}

bt::PortList PlanReorientation::providedPorts() {
  return {bt::Required(bt::InputPort<TargetHandle>("target", "the orientation to reach")),
          bt::InputPort<double>("half_separation",
                                "lever to assume when a roller shows no contact [m], > 0; "
                                "default: from the finger readings"),
          bt::OutputPort<PlanHandle>("plan", "the plan, with the flange target it reaches"),
          detail::reasonPort()};
}

bt::NodeStatus PlanReorientation::tick() {
  const auto target = requireInput<TargetHandle>("target");
  robot::RollerGrasper& grasper = *context_.grasper;
  const std::optional<double> given = getInput<double>("half_separation");
  // A bad value in the tree is the author's mistake; fingers closed to nothing are the robot's
  // state (the object has left the hand) and fail the node like any lost grasp.
  if (given && !(*given > 0.0)) {
    throw bt::NodeExecutionError("node " + describe() + ": port 'half_separation' = " +
                                 robot::formatParameterValue(*given) + ", expected > 0");
  }
  const double half_separation =
      given.value_or(detail::leverFromFingers(grasper.model(), grasper.latest()));
  if (!given && !(half_separation > detail::kLostLever)) {
    return detail::failNode(*this, context_,
                            "lost grasp: the fingers are closed to a lever of " +
                                robot::formatParameterValue(half_separation) +
                                " m, so no object lies between the rollers");
  }
  if (!target) return detail::failNode(*this, context_, "no target orientation");
  if (!motion_) motion_.emplace(grasper.model());
  const Eigen::Quaterniond estimate = detail::flangeFromObject(grasper, *context_.sensing);
  const Eigen::Quaterniond flange_target =
      target->purpose == OrientationTarget::Purpose::kInsert
          ? detail::flangeTargetForInsertion(
                grasper, context_.cell.requirePlate("PlanReorientation"), target->orientation)
          : detail::flangeTargetForExploration(grasper, *context_.sensing, target->orientation);
  const control::ReorientationRequest request =
      motion_->planRequest(grasper.latest(), flange_target, estimate, half_separation);
  const control::ReorientationPlanOutcome outcome = motion_->planner().plan(request);
  if (!outcome.success()) {
    return detail::failNode(*this, context_, "no reorientation plan: " + outcome.reason);
  }
  auto planned = std::make_shared<PlannedReorientation>();
  planned->plan = *outcome.plan;
  planned->flange_target = flange_target;
  planned->target = *target;
  planned->half_separation = request.half_separation;
  std::ostringstream text;
  text << "plan over " << angleBetween(estimate, flange_target) * kDegrees
       << " deg: " << planned->plan.motionDuration() << " s of rolling, "
       << planned->plan.pitchChanges().size() << " presses, solved in " << outcome.solve_seconds
       << " s";
  detail::noteNode(*this, context_, text.str());
  setOutput("plan", PlanHandle(std::move(planned)));
  return bt::NodeStatus::kSuccess;
}

ReorientWithSurfacePress::ReorientWithSurfacePress(const std::string& name, bt::NodeConfig config,
                                                   MissionContext& context)
    : bt::StatefulActionNode(name, std::move(config)), context_(context) {}

bt::PortList ReorientWithSurfacePress::providedPorts() {
  return {bt::Required(bt::InputPort<PlanHandle>("plan", "the plan to follow")),
          detail::reasonPort()};
}

bt::NodeStatus ReorientWithSurfacePress::onStart() {
  plan_ = requireInput<PlanHandle>("plan");
  if (!plan_) return detail::failNode(*this, context_, "no plan to follow");
  robot::RollerGrasper& grasper = *context_.grasper;
  if (!motion_) motion_.emplace(grasper.model());
  const Eigen::Quaterniond estimate = detail::flangeFromObject(grasper, *context_.sensing);
  motion_->start(grasper, plan_->flange_target, estimate, plan_->half_separation, plan_->plan);
  return onRunning();
}

bt::NodeStatus ReorientWithSurfacePress::onRunning() {
  // The sensing must know when pitching leaves the object still (while pressed).
  context_.sensing->setObjectPressed(motion_->pressing());
  const Eigen::Quaterniond estimate =
      detail::flangeFromObject(*context_.grasper, *context_.sensing);
  const control::MotionStatus status = motion_->tick(estimate);
  if (status == control::MotionStatus::kRunning) return bt::NodeStatus::kRunning;
  context_.sensing->setObjectPressed(false);
  const control::ReorientationMotionReport& report = motion_->report();
  if (status != control::MotionStatus::kSucceeded) {
    return detail::failNode(*this, context_, "reorientation failed: " + report.reason);
  }
  std::ostringstream text;
  text << "reached within " << report.final_error * kDegrees << " deg after " << report.seconds
       << " s, " << report.plans << " plans, " << report.presses << " presses";
  detail::noteNode(*this, context_, text.str());
  return bt::NodeStatus::kSuccess;
}

void ReorientWithSurfacePress::onHalted() {
  if (motion_) motion_->halt();
  context_.sensing->setObjectPressed(false);
  robot::stopAllMotion(*context_.grasper);
}

}  // namespace tactex::nodes
