// The smallest complete custom node: a class with typed ports, registered in a Factory under an
// XML ID, used from a tree, and its output read back from the blackboard.
#include <cstdio>
#include <exception>
#include <string>

#include "tactex/executive/factory.hpp"

namespace {

namespace bt = tactex::bt;

// Radial clearance of a round peg in a round hole; FAILURE when the peg does not fit.
class Clearance : public bt::ActionNode {
 public:
  using ActionNode::ActionNode;

  // Ports are declared once, with their types: the factory checks every tree against them when
  // the tree is built, and a literal in the XML is parsed into the type then.
  static bt::PortList providedPorts() {
    return {bt::InputPort<double>("hole_radius", "0.021", "hole radius [m]"),
            bt::Required(bt::InputPort<double>("peg_radius", "peg radius [m]")),
            bt::OutputPort<double>("clearance", "hole minus peg radius [m]")};
  }

 private:
  bt::NodeStatus tick() override {
    const double clearance =
        requireInput<double>("hole_radius") - requireInput<double>("peg_radius");
    setOutput("clearance", clearance);
    return clearance > 0.0 ? bt::NodeStatus::kSuccess : bt::NodeStatus::kFailure;
  }
};

// The first Clearance takes the hole radius's default, the second sets it; both read the peg
// from the blackboard entry the script writes.
constexpr const char* kTree = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="CheckPeg">
    <Sequence>
      <Script code="peg := 0.020"/>
      <Clearance peg_radius="{peg}" clearance="{in_default_hole}"/>
      <Clearance hole_radius="0.0205" peg_radius="{peg}" clearance="{in_tight_hole}"/>
    </Sequence>
  </BehaviorTree>
</root>)";

}  // namespace

int main() {
  try {
    bt::Factory factory;
    factory.registerNodeType<Clearance>("Clearance", "radial clearance of a peg in a hole");
    bt::Tree tree = factory.createTreeFromText(kTree);
    const bt::NodeStatus status = tree.tickWhileRunning();
    const bt::Blackboard::Ptr& blackboard = tree.rootBlackboard();
    std::printf("tree %s: clearance %.1f mm in the default hole, %.1f mm in the tight one\n",
                std::string(bt::toString(status)).c_str(),
                blackboard->get<double>("in_default_hole").value_or(-1.0) * 1e3,
                blackboard->get<double>("in_tight_hole").value_or(-1.0) * 1e3);
    return status == bt::NodeStatus::kSuccess ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "custom_node: %s\n", error.what());
    return 2;
  }
}
