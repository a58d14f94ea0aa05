#include "grasp_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mission_geometry.hpp"
#include "node_support.hpp"
#include "tactex/control/grasp_width.hpp"
#include "tactex/control/grip_hold.hpp"
#include "tactex/nodes/mission_values.hpp"

namespace tactex::nodes {
namespace {

// Consecutive empty readings that count as a lost grasp, so one noisy reading does not.
constexpr int kLostFrames = 5;

double requirePositive(const bt::TreeNode& node, const std::string& port, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw bt::RuntimeError("node " + node.describe() + ": port '" + port +
                           "' = " + robot::formatParameterValue(value) + ", expected > 0");
  }
  return value;
}

}  // namespace

Grasp::Grasp(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::StatefulActionNode(name, std::move(config)), context_(context) {}

bt::PortList Grasp::providedPorts() {
  return {
      bt::InputPort<double>("squeeze", "0.005",
                            "finger setpoints this far inside the readings [m], > 0"),
      bt::InputPort<double>("timeout", "2.0", "longest wait for both rollers to touch [s], > 0"),
      detail::reasonPort()};
}

bt::NodeStatus Grasp::onStart() {
  squeeze_ = requirePositive(*this, "squeeze", requireInput<double>("squeeze"));
  timeout_ = requirePositive(*this, "timeout", requireInput<double>("timeout"));
  elapsed_ = 0.0;
  frames_in_contact_ = 0;
  for (robot::Side side : robot::kBothSides) {
    previous_fingers_[robot::index(side)] =
        context_.grasper->latest().joints[robot::fingerJoint(side)];
  }
  robot::stopAllMotion(*context_.grasper);
  return onRunning();
}

bt::NodeStatus Grasp::onRunning() {
  control::holdGrip(*context_.grasper, squeeze_);
  const robot::SensorFrame frame = context_.grasper->step(context_.control_period);
  elapsed_ += context_.control_period;
  // A finger squeezed toward a setpoint inside its reading and not moving is held by the
  // object, even when the contact lies off its sensor's arc and the map shows nothing.
  const double innermost = detail::leverFromFingers(context_.grasper->model(), frame);
  bool held = innermost > detail::kLostLever;
  for (robot::Side side : robot::kBothSides) {
    const int s = robot::index(side);
    const double finger = frame.joints[robot::fingerJoint(side)];
    const bool still = std::abs(finger - previous_fingers_[s]) < 1e-4;
    previous_fingers_[s] = finger;
    held = held && (frame.tactile[s].contactPixelCount() > 0 || (still && elapsed_ > 0.05));
  }
  frames_in_contact_ = held ? frames_in_contact_ + 1 : 0;
  // A few consecutive readings, so one noisy pixel does not count as a grasp.
  if (frames_in_contact_ >= 5) {
    std::ostringstream text;
    text << "both fingers hold the object (" << frame.tactile[0].contactPixelCount() << " and "
         << frame.tactile[1].contactPixelCount() << " contact pixels)";
    detail::noteNode(*this, context_, text.str());
    return bt::NodeStatus::kSuccess;
  }
  if (elapsed_ >= timeout_) {
    std::ostringstream reason;
    reason << "no grasp: after " << elapsed_ << " s the fingers still move or have closed ("
           << frame.joints[robot::kLeftFinger] * 1e3 << " and "
           << frame.joints[robot::kRightFinger] * 1e3 << " mm), the rollers show "
           << frame.tactile[0].contactPixelCount() << " (left) and "
           << frame.tactile[1].contactPixelCount() << " (right) contact pixels";
    return detail::failNode(*this, context_, reason.str());
  }
  return bt::NodeStatus::kRunning;
}

void Grasp::onHalted() {
  robot::stopAllMotion(*context_.grasper);
}

ExploreSection::ExploreSection(const std::string& name, bt::NodeConfig config,
                               MissionContext& context)
    : bt::StatefulActionNode(name, std::move(config)), context_(context) {}

bt::PortList ExploreSection::providedPorts() {
  return {
      bt::InputPort<double>("roll_rate", "2.0", "rate of each roller [rad/s], > 0"),
      bt::InputPort<double>("turns", "1.05",
                            "object turns to roll; a little over one closes the loop, > 0"),
      bt::InputPort<double>("squeeze", "0.005",
                            "finger setpoints this far inside the readings [m], > 0"),
      bt::OutputPort<PointsHandle>("points", "every surface point sensed so far (object frame)"),
      bt::OutputPort<Eigen::Vector3d>("axis", "the explored section's axis (object frame)"),
      bt::OutputPort<int>("step", "the exploration step just finished (1 for the first)"),
      detail::reasonPort()};
}

bt::NodeStatus ExploreSection::onStart() {
  roll_rate_ = requirePositive(*this, "roll_rate", requireInput<double>("roll_rate"));
  turns_ = requirePositive(*this, "turns", requireInput<double>("turns"));
  squeeze_ = requirePositive(*this, "squeeze", requireInput<double>("squeeze"));
  roll_rate_ = std::min(roll_rate_, context_.grasper->model().limits.roll_rate_max);
  duration_ = 0.0;
  elapsed_ = 0.0;
  empty_frames_ = 0;
  return onRunning();
}

bool ExploreSection::startRolling() {
  const robot::GripperModel& model = context_.grasper->model();
  const robot::SensorFrame& frame = context_.grasper->latest();
  // The object turns r / d radians per roller radian (d the contact half-separation), d from
  // the tactile maps; when a contact lies off a sensor's arc, from the finger readings as if
  // both contacts were on the grasp axis.
  std::optional<double> lever = control::measuredHalfSeparation(model, frame);
  if (!lever) {
    const double from_fingers = detail::leverFromFingers(model, frame);
    if (!(from_fingers > 0.0)) return false;
    lever = from_fingers;
    context_.log.note(name(), "a roller shows no contact; lever from the fingers: " +
                                  robot::formatParameterValue(from_fingers) + " m");
  }
  duration_ = turns_ * 2.0 * M_PI * *lever / (model.roller_radius * roll_rate_);
  context_.log.beginStep();
  context_.sensing->beginSection();
  return true;
}

bt::NodeStatus ExploreSection::onRunning() {
  if (duration_ <= 0.0) {
    if (startRolling()) return bt::NodeStatus::kRunning;
    return detail::failNode(*this, context_,
                            "lost grasp: the fingers have closed past the grasp centre");
  }
  if (elapsed_ >= duration_) return finish();
  control::holdGrip(*context_.grasper, squeeze_);
  robot::JointRates rates;
  rates.roll = {roll_rate_, roll_rate_};
  context_.grasper->commandJointRates(rates);
  const robot::SensorFrame frame = context_.grasper->step(context_.control_period);
  elapsed_ += context_.control_period;
  // Fingers closed to a lever below kLostLever with both maps empty: the object has
  // left the hand (pressed out mid-roll). Rolling on would turn empty rollers and the odometry
  // would integrate the collapsed lever into turns the object never made.
  const robot::GripperModel& model = context_.grasper->model();
  empty_frames_ = detail::holdsNothing(model, frame) ? empty_frames_ + 1 : 0;
  if (empty_frames_ >= kLostFrames) {
    robot::stopAllMotion(*context_.grasper);
    (void)context_.sensing->endSection();
    std::ostringstream reason;
    reason << "lost grasp after " << elapsed_ << " s of " << duration_
           << " s of rolling: " << detail::emptyHandText(model, frame);
    duration_ = 0.0;
    return detail::failNode(*this, context_, reason.str());
  }
  return bt::NodeStatus::kRunning;
}

GraspHeld::GraspHeld(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::ConditionNode(name, std::move(config)), context_(context) {}

bt::PortList GraspHeld::providedPorts() {
  return {detail::reasonPort()};
}

bt::NodeStatus GraspHeld::tick() {
  const robot::SensorFrame& frame = context_.grasper->latest();
  const robot::GripperModel& model = context_.grasper->model();
  if (!detail::holdsNothing(model, frame)) {
    loss_logged_ = false;
    return bt::NodeStatus::kSuccess;
  }
  const std::string reason = "lost grasp: " + detail::emptyHandText(model, frame);
  if (!loss_logged_) {
    loss_logged_ = true;
    return detail::failNode(*this, context_, reason);
  }
  detail::setOutputIfConnected(*this, "reason", bt::Value(reason));
  return bt::NodeStatus::kFailure;
}

bt::NodeStatus ExploreSection::finish() {
  robot::stopAllMotion(*context_.grasper);
  robot::SensedSection section = context_.sensing->endSection();
  const int step = context_.log.step();
  context_.log.explored(step, section);
  detail::setOutputIfConnected(*this, "step", bt::Value(step));
  if (!section.sensed()) {
    return detail::failNode(*this, context_,
                            std::string("section not sensed (") + robot::toString(section.status) +
                                "): " + section.reason);
  }
  setOutput("points", PointsHandle(std::make_shared<const Eigen::Matrix3Xd>(section.all_points)));
  detail::setOutputIfConnected(*this, "axis", bt::toValue(section.axis));
  std::ostringstream text;
  text << "step " << step << ": rolled " << elapsed_ << " s; " << section.reason;
  detail::noteNode(*this, context_, text.str());
  return bt::NodeStatus::kSuccess;
}

void ExploreSection::onHalted() {
  robot::stopAllMotion(*context_.grasper);
  if (duration_ > 0.0) (void)context_.sensing->endSection();
}

}  // namespace tactex::nodes
