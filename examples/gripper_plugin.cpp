// A node plugin: a shared library that registers node types into the host's factory.
// Load it with `tactex exec TREE.xml --plugin libtactex_example_gripper_plugin.so` or
// Factory::loadPlugin.
#include "tactex/executive/factory.hpp"

namespace {

// Closes the fingers over a few ticks and reports the opening reached.
class CloseGripper : public tactex::bt::StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static tactex::bt::PortList providedPorts() {
    return {tactex::bt::InputPort<double>("target_width", "0.03", "opening to reach [m]"),
            tactex::bt::OutputPort<double>("width", "opening reached [m]")};
  }

 private:
  tactex::bt::NodeStatus onStart() override {
    width_ = 0.08;
    return tactex::bt::NodeStatus::kRunning;
  }
  tactex::bt::NodeStatus onRunning() override {
    const double target = requireInput<double>("target_width");
    width_ = std::max(target, width_ - 0.02);  // 2 cm per tick
    if (width_ > target) return tactex::bt::NodeStatus::kRunning;
    setOutput("width", width_);
    return tactex::bt::NodeStatus::kSuccess;
  }
  void onHalted() override {}
  double width_ = 0.08;
};

}  // namespace

extern "C" void tactex_register_nodes(tactex::bt::Factory& factory) {
  factory.registerNodeType<CloseGripper>("CloseGripper", "closes the fingers to target_width");
}
