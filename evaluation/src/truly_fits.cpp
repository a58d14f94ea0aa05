// EVALUATION code: reads the simulator's truth (see the header).
#include "tactex/evaluation/truly_fits.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_values.hpp"
#include "tactex/robot/insertion_tolerance.hpp"

namespace tactex::evaluation {
namespace {

// robot::kInsertionTolerance as a port default: the success threshold the tasks were made for.
std::string toleranceText() {
  std::ostringstream text;
  text << robot::kInsertionTolerance;
  return text.str();
}

class TrulyFits final : public bt::ConditionNode {
 public:
  TrulyFits(const std::string& name, bt::NodeConfig config, const MissionTruth* truth,
            nodes::MissionLog* log)
      : bt::ConditionNode(name, std::move(config)), truth_(truth), log_(log) {}

  static bt::PortList providedPorts() {
    return {bt::Required(bt::InputPort<nodes::ScoresHandle>(
                "scores", "the scored belief whose best orientation is judged")),
            bt::InputPort<double>("max_error", toleranceText(),
                                  "true insertion error below which it fits [m], > 0")};
  }

 private:
  bt::NodeStatus tick() override {
    if (truth_ == nullptr) {
      throw bt::RuntimeError("node " + describe() +
                             ": declared only; the campaign's paper protocol runs it");
    }
    const double max_error = requireInput<double>("max_error");
    if (!(max_error > 0.0) || !std::isfinite(max_error)) {
      std::ostringstream message;
      message << "node " << describe() << ": port 'max_error' = " << max_error
              << ", expected a finite value > 0 (m)";
      throw bt::RuntimeError(message.str());
    }
    const auto scored = requireInput<nodes::ScoresHandle>("scores");
    if (!scored || scored->best < 0) {
      log_->note(name(), "no scored orientation to judge");
      return bt::NodeStatus::kFailure;
    }
    std::optional<Eigen::Vector3d> centre;
    if (scored->belief) centre = scored->belief->centre();
    const double error = truth_->candidateError(scored->best, centre);
    const bool fits = error < max_error;
    std::ostringstream text;
    text << "truth: orientation " << scored->best << " misses by " << error * 1e3 << " mm ("
         << (fits ? "<" : ">=") << " " << max_error * 1e3 << " mm)";
    log_->note(name(), text.str());
    return fits ? bt::NodeStatus::kSuccess : bt::NodeStatus::kFailure;
  }

  const MissionTruth* truth_;
  nodes::MissionLog* log_;
};

void registerOver(bt::Factory& factory, const MissionTruth* truth, nodes::MissionLog* log) {
  factory.registerBuilder(
      bt::NodeManifest{"TrulyFits", bt::NodeKind::kCondition, TrulyFits::providedPorts(),
                       "EVALUATION (paper protocol): the best orientation truly fits the hole"},
      [truth, log](const std::string& name,
                   bt::NodeConfig config) -> std::unique_ptr<bt::TreeNode> {
        return std::make_unique<TrulyFits>(name, std::move(config), truth, log);
      });
}

}  // namespace

void registerPaperProtocolNodes(bt::Factory& factory, const MissionTruth& truth,
                                nodes::MissionLog& log) {
  registerOver(factory, &truth, &log);
}

void declarePaperProtocolNodes(bt::Factory& factory) {
  registerOver(factory, nullptr, nullptr);
}

const std::vector<std::string>& paperProtocolNodeIds() {
  static const std::vector<std::string> ids{"TrulyFits"};
  return ids;
}

}  // namespace tactex::evaluation
