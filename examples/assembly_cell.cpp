// Embedding tactex in an assembly workflow: the cell registers its own nodes next to the
// built-ins, runs one tree per part, and reads each result from the blackboard.
#include <cstdio>
#include <string>
#include <vector>

#include "tactex/executive/factory.hpp"

namespace {

using tactex::bt::Factory;
using tactex::bt::NodeStatus;
using tactex::bt::TreeNode;

// The cell's conveyor: parts arrive with an ID and a difficulty (how many insertion attempts
// they need). A real cell would talk to its PLC here.
struct Part {
  std::string id;
  int attempts_needed;
};

constexpr const char* kCellTree = R"(
<root BTCPP_format="4" main_tree_to_execute="PlacePart">
  <BehaviorTree ID="PlacePart">
    <Sequence>
      <Script code="tries := 0"/>
      <RetryUntilSuccessful num_attempts="{max_tries}">
        <Sequence>
          <Script code="tries += 1"/>
          <TryInsert part="{part}" attempt="{tries}"/>
        </Sequence>
      </RetryUntilSuccessful>
      <Report part="{part}" tries="{tries}"/>
    </Sequence>
  </BehaviorTree>
</root>)";

void registerCellNodes(Factory& factory, const std::vector<Part>& parts) {
  factory.registerSimpleAction("TryInsert",
                               [&parts](TreeNode& self) {
                                 const auto id = self.requireInput<std::string>("part");
                                 const int attempt = self.requireInput<int>("attempt");
                                 for (const Part& part : parts) {
                                   if (part.id == id) {
                                     return attempt >= part.attempts_needed ? NodeStatus::kSuccess
                                                                            : NodeStatus::kFailure;
                                   }
                                 }
                                 return NodeStatus::kFailure;
                               },
                               {tactex::bt::InputPort<std::string>("part", "part ID"),
                                tactex::bt::InputPort<int>("attempt", "attempt number, from 1")});
  factory.registerSimpleAction(
      "Report",
      [](TreeNode& self) {
        std::printf("part %s inserted after %d attempt(s)\n",
                    self.requireInput<std::string>("part").c_str(),
                    self.requireInput<int>("tries"));
        return NodeStatus::kSuccess;
      },
      {tactex::bt::InputPort<std::string>("part"), tactex::bt::InputPort<int>("tries")});
}

}  // namespace

int main() {
  const std::vector<Part> parts{{"peg-A", 1}, {"peg-B", 2}, {"peg-C", 3}};
  Factory factory;
  registerCellNodes(factory, parts);
  factory.registerTreesFromText(kCellTree, "assembly_cell.cpp");

  int inserted = 0;
  for (const Part& part : parts) {
    auto blackboard = tactex::bt::Blackboard::create();
    blackboard->set("part", part.id);
    blackboard->set("max_tries", 3);
    tactex::bt::Tree tree = factory.createMainTree(blackboard);
    if (tree.tickWhileRunning() == NodeStatus::kSuccess) ++inserted;
  }
  std::printf("%d of %zu parts inserted\n", inserted, parts.size());
  return inserted == static_cast<int>(parts.size()) ? 0 : 1;
}
