// An assembly cell embedding tactex from its installed package: a behavior tree whose node sets
// the fit-score options by name through their parameter list (as a tree's ports would), and
// records the library's message when a value is refused.
#include <cstdio>
#include <string>

#include "tactex/estimation/scoring/scoring_options.hpp"
#include "tactex/executive/factory.hpp"

namespace {

using tactex::bt::NodeStatus;
using tactex::bt::TreeNode;

constexpr const char* kTree = R"(
<root BTCPP_format="4">
  <BehaviorTree ID="Configure">
    <Sequence>
      <SetScoringOption name="slab_width" value="0.004" error="{error}"/>
      <Inverter>
        <SetScoringOption name="success_error" value="-1" error="{error}"/>
      </Inverter>
    </Sequence>
  </BehaviorTree>
</root>)";

}  // namespace

int main() {
  tactex::estimation::ScoringOptions options;
  tactex::bt::Factory factory;
  factory.registerSimpleAction(
      "SetScoringOption",
      [&options](TreeNode& self) {
        try {
          tactex::estimation::ScoringOptions::parameters().set(
              options, self.requireInput<std::string>("name"),
              self.requireInput<std::string>("value"));
          return NodeStatus::kSuccess;
        } catch (const tactex::robot::InvalidParameter& error) {
          self.setOutput("error", std::string(error.what()));
          return NodeStatus::kFailure;
        }
      },
      {tactex::bt::InputPort<std::string>("name", "a ScoringOptions parameter"),
       tactex::bt::InputPort<std::string>("value", "its value as text"),
       tactex::bt::OutputPort<std::string>("error", "why the value was refused")});

  tactex::bt::Tree tree = factory.createTreeFromText(kTree);
  const NodeStatus status = tree.tickWhileRunning();
  const std::string error = tree.rootBlackboard()->get<std::string>("error").value_or("");
  std::printf("status %s, slab_width %g m, refused: %s\n",
              status == NodeStatus::kSuccess ? "SUCCESS" : "not SUCCESS", options.slab_width,
              error.c_str());
  const bool ok = status == NodeStatus::kSuccess && options.slab_width == 0.004 &&
                  options.success_error == tactex::estimation::ScoringOptions{}.success_error &&
                  error == "ScoringOptions.success_error = -1 m, expected >= 0 m";
  return ok ? 0 : 1;
}
